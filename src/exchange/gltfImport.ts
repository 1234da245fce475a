// glTF 2.0 animations (.gltf JSON with its buffers, or .glb), read as rotation tracks: one
// per channel that targets a node's rotation.
//
// Samplers (glTF 2.0 §3.11): LINEAR keys are slerped (the short way), STEP keys hold their
// value until the next key, CUBICSPLINE keys carry an in-tangent, a value and an out-tangent
// each (in that order), and between keys k and k+1, with d = t_{k+1} − t_k and s ∈ [0, 1],
//   p(s) = (2s³ − 3s² + 1) v_k + d (s³ − 2s² + s) b_k + (−2s³ + 3s²) v_{k+1} + d (s³ − s²) a_{k+1},
// normalised. The lab interpolates keys by SLERP or Euler angles, so STEP and CUBICSPLINE are
// sampled into frames (each STEP value held until just before the next key; CUBICSPLINE where
// slerp between samples strays from the cubic by more than CUBIC_FIT_RAD), which keyframe
// reduction then thins; the import's error is then measured against the cubic itself.
//
// Axes: glTF is Y-up; a node's rotation is in its parent's axes, re-expressed in the lab's
// Z-up axes (basis.ts). A glb exported by the lab keeps its bodies under a "Z-up to Y-up"
// root, so its rotations come back unchanged.
// Quaternions: glTF stores x, y, z, w; ours are [w, (x, y, z)].
// Buffers: a glb's binary chunk, data: URIs, or other files given with the .gltf (its .bin),
// matched by name. Errors name the byte offset (glb container) or the JSON path (the document).
import { angleBetween, fromMatrix, IDENTITY, multiply, normalize, quat, slerp, type Quat } from '../math';
import { labFromYUpParent, reexpress } from './basis';
import { jsonSyntaxError } from '../text/jsonSyntax';
import { englishText, problem, type ImportProblem } from '../text/importProblem';

/** What is wrong in a glTF and where: its message English, its problem (a code and values) for the page's language. */
export class GltfError extends Error {
  readonly problem: ImportProblem;
  constructor(
    problem: ImportProblem,
    /** JSON path ("animations[0].samplers[1].output") or "byte 20". */
    readonly where: string,
    /** Line in a .gltf text, when known; else 0. */
    readonly line = 0,
  ) {
    super(englishText(problem));
    this.problem = problem;
  }
}

export type GltfInterpolation = 'LINEAR' | 'STEP' | 'CUBICSPLINE';

export interface GltfTrack {
  readonly node: number;
  readonly nodeName: string | null;
  readonly animation: number;
  readonly animationName: string | null;
  readonly channel: number;
  readonly interpolation: GltfInterpolation;
  /** Keys in the file. */
  readonly keyCount: number;
  /** Frames the lab reads (keys, or samples of STEP and CUBICSPLINE), times in seconds. */
  readonly times: readonly number[];
  /** In the lab's axes. */
  readonly values: readonly Quat[];
  readonly reexpressed: boolean;
  /** CUBICSPLINE: the curve itself at time t (s, in the keys' range), in the lab's axes; null otherwise. */
  readonly curve: ((time: number) => Quat) | null;
  /** Depth in the node hierarchy (0 for a root), and the node names from the root to it. */
  readonly depth: number;
  readonly chain: readonly string[];
  /** The node's world orientation (see worldTrack), computed on demand. */
  readonly world: () => GltfWorld;
}

/**
 * A node's world orientation over its animation: the parent chain composed, root first,
 * W(t) = R_root(t) · … · R_parent(t) · q(t), each node's rotation at t as a player plays it (its
 * channel in the same animation, LINEAR slerped the short way, STEP held, CUBICSPLINE on the
 * cubic; its static rotation when it has none), in the lab's axes. Sampled at every key time of
 * the chain's channels and between them until slerp between samples is within CUBIC_FIT_RAD
 * of W: a product of slerps is not a slerp.
 */
export interface GltfWorld {
  readonly times: readonly number[];
  readonly values: readonly Quat[];
  readonly curve: (time: number) => Quat;
  /** The animated nodes of the chain (the node itself included), by name or index. */
  readonly animated: readonly string[];
}

/** Every rotation channel, in the file's hierarchy order (a parent before its children), then by animation and channel. */
export interface GltfAnimations {
  readonly tracks: readonly GltfTrack[];
  /** Channels not read that the lab cannot use: rotation channels without a node, in words. */
  readonly ignored: readonly string[];
  /** Channels that animate what the lab does not (translation, scale, morph weights), in words. */
  readonly unused: readonly string[];
}

/**
 * How closely the CUBICSPLINE samples follow the cubic (rad): slerp between neighbouring samples
 * stays this near the curve at the probes, far below the smallest reduction tolerance (0.001°).
 */
export const CUBIC_FIT_RAD = 2e-6;
/** Halvings of a key interval at most while sampling a cubic: 2¹⁰ samples, far past any smooth curve's need. */
const CUBIC_MAX_DEPTH = 10;
/** Probes inside each piece when checking the fit: 3 catch a bulge between samples. */
const CUBIC_PROBES = 3;
/** Samples of one cubic track at most (then the fit is left looser; the error is still measured on the curve): a hostile file stays quick. */
export const MAX_CUBIC_FRAMES = 10_000;
/** A STEP value is held until this long before the next key (s), or a tenth of the interval if shorter. */
export const STEP_EDGE_S = 1e-3;
/** Most keys read from one sampler: motion capture at 120 Hz for over two hours. */
export const MAX_GLTF_KEYS = 1_000_000;
/** Largest file read. */
export const MAX_GLTF_BYTES = 64 * 1024 * 1024;

/** A rotation channel whose target names no node (allowed by extensions): nothing to turn. */
const NO_NODE = 'rotation without a node';

const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

const COMPONENTS: Readonly<Record<number, { bytes: number; read: (v: DataView, at: number) => number; normalise: number }>> = {
  5126: { bytes: 4, read: (v, at) => v.getFloat32(at, true), normalise: 0 },
  5120: { bytes: 1, read: (v, at) => v.getInt8(at), normalise: 127 },
  5121: { bytes: 1, read: (v, at) => v.getUint8(at), normalise: 255 },
  5122: { bytes: 2, read: (v, at) => v.getInt16(at, true), normalise: 32767 },
  5123: { bytes: 2, read: (v, at) => v.getUint16(at, true), normalise: 65535 },
};
const TYPE_SIZES: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT4: 16 };

type Json = Record<string, unknown>;

function isObject(value: unknown): value is Json {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** Splits a .glb into its JSON text and binary chunk. */
function readGlb(bytes: Uint8Array): { json: string; bin: Uint8Array | null } {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20) throw new GltfError(problem('gltf.glbShort', { size: bytes.length }), 'byte 0');
  const version = view.getUint32(4, true);
  if (version !== 2) throw new GltfError(problem('gltf.glbVersion', { version }), 'byte 4');
  const length = view.getUint32(8, true);
  if (length !== bytes.length) throw new GltfError(problem('gltf.glbLength', { said: length, size: bytes.length }), 'byte 8');
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== CHUNK_JSON) throw new GltfError(problem('gltf.firstChunk'), 'byte 16');
  if (20 + jsonLength > bytes.length) throw new GltfError(problem('gltf.jsonChunkLong', { size: jsonLength }), 'byte 12');
  let json: string;
  try {
    json = new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(20, 20 + jsonLength));
  } catch {
    throw new GltfError(problem('gltf.jsonNotText'), 'byte 20');
  }
  let bin: Uint8Array | null = null;
  const at = 20 + jsonLength + ((4 - (jsonLength % 4)) % 4);
  if (at + 8 <= bytes.length) {
    const binLength = view.getUint32(at, true);
    if (view.getUint32(at + 4, true) === CHUNK_BIN) {
      if (at + 8 + binLength > bytes.length) throw new GltfError(problem('gltf.binChunkLong', { size: binLength }), `byte ${at}`);
      bin = bytes.subarray(at + 8, at + 8 + binLength);
    }
  }
  return { json, bin };
}

/** The other files given with a .gltf (its .bin buffers), by file name. */
export type GltfResources = ReadonlyMap<string, Uint8Array>;

/** A relative URI's file name as given beside the .gltf: percent-decoded, without ./ or folders. */
export function resourceName(uri: string): string {
  let path = uri.split(/[?#]/, 1)[0]!;
  try {
    path = decodeURIComponent(path);
  } catch {
    // A stray % stays as written.
  }
  return path.slice(path.lastIndexOf('/') + 1);
}

/** A buffer in another file: looked up among `resources` by its path, then by its file name alone. */
function externalBuffer(uri: string, resources: GltfResources, where: string): Uint8Array {
  if (/^[a-z][a-z0-9+.-]*:/i.test(uri)) {
    throw new GltfError(problem('gltf.bufferRemote', { uri: quoteUri(uri) }), where);
  }
  const found = resources.get(uri) ?? resources.get(resourceName(uri));
  if (found) return found;
  const given = resources.size > 0 ? [...resources.keys()].map(quoteUri).join(', ') : 'none';
  throw new GltfError(problem('gltf.bufferMissing', { name: quoteUri(resourceName(uri)), given }), where);
}

function quoteUri(uri: string): string {
  return `“${uri.length > 60 ? `${uri.slice(0, 60)}…` : uri}”`;
}

function decodeDataUri(uri: string, where: string): Uint8Array {
  const match = /^data:[^,]*;base64,(.*)$/s.exec(uri);
  if (!match) throw new GltfError(problem('gltf.dataNotBase64'), where);
  let text: string;
  try {
    text = atob(match[1]!.replace(/\s/g, ''));
  } catch {
    throw new GltfError(problem('gltf.badBase64'), where);
  }
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) out[i] = text.charCodeAt(i);
  return out;
}

class Document {
  private readonly buffers = new Map<number, Uint8Array>();

  constructor(
    readonly root: Json,
    private readonly bin: Uint8Array | null,
    private readonly resources: GltfResources,
  ) {}

  array(path: string, value: unknown): unknown[] {
    if (value === undefined) return [];
    if (!Array.isArray(value)) throw new GltfError(problem('gltf.array'), path);
    return value;
  }

  item(collection: string, index: unknown, path: string): Json {
    const list = this.root[collection];
    if (typeof index !== 'number' || !Number.isInteger(index) || index < 0) throw new GltfError(problem('gltf.index', { collection, got: JSON.stringify(index) ?? 'undefined' }), path);
    const item = Array.isArray(list) ? list[index] : undefined;
    if (!isObject(item)) throw new GltfError(problem('gltf.noItem', { item: `${collection}[${index}]` }), path);
    return item;
  }

  count(value: unknown, path: string, max: number): number {
    if (typeof value !== 'number' || !Number.isInteger(value) || value < 0) throw new GltfError(problem('gltf.whole', { got: JSON.stringify(value) ?? 'undefined' }), path);
    if (value > max) throw new GltfError(problem('gltf.tooMany', { value, max }), path);
    return value;
  }

  buffer(index: number, path: string): Uint8Array {
    const cached = this.buffers.get(index);
    if (cached) return cached;
    const buffer = this.item('buffers', index, path);
    const where = `buffers[${index}]`;
    const byteLength = this.count(buffer.byteLength, `${where}.byteLength`, MAX_GLTF_BYTES);
    let data: Uint8Array;
    if (typeof buffer.uri === 'string') {
      data = buffer.uri.startsWith('data:') ? decodeDataUri(buffer.uri, `${where}.uri`) : externalBuffer(buffer.uri, this.resources, `${where}.uri`);
    }
    else if (index === 0 && this.bin) data = this.bin;
    else throw new GltfError(problem('gltf.noBufferData'), where);
    if (data.length < byteLength) throw new GltfError(problem('gltf.byteLength', { said: byteLength, size: data.length }), `${where}.byteLength`);
    this.buffers.set(index, data);
    return data;
  }

  /** An accessor's numbers, normalised integers as floats; `type` and component types checked. */
  accessor(index: unknown, path: string, type: 'SCALAR' | 'VEC4', float: boolean): { values: Float64Array; count: number } {
    const accessor = this.item('accessors', index, path);
    const where = `accessors[${index as number}]`;
    if (accessor.type !== type) throw new GltfError(problem('gltf.type', { type, got: JSON.stringify(accessor.type) ?? 'undefined' }), `${where}.type`);
    if (accessor.sparse !== undefined) throw new GltfError(problem('gltf.sparse'), `${where}.sparse`);
    const component = COMPONENTS[accessor.componentType as number];
    if (!component || (float && accessor.componentType !== 5126)) {
      throw new GltfError(problem('gltf.componentType', { got: JSON.stringify(accessor.componentType) ?? 'undefined', times: float ? 'yes' : 'no' }), `${where}.componentType`);
    }
    if (component.normalise > 0 && accessor.normalized !== true) throw new GltfError(problem('gltf.normalized'), `${where}.normalized`);
    const count = this.count(accessor.count, `${where}.count`, MAX_GLTF_KEYS * 3);
    const width = TYPE_SIZES[type]!;
    const values = new Float64Array(count * width);
    if (accessor.bufferView === undefined) return { values, count };
    const view = this.item('bufferViews', accessor.bufferView, `${where}.bufferView`);
    const viewWhere = `bufferViews[${accessor.bufferView as number}]`;
    const data = this.buffer(view.buffer as number, `${viewWhere}.buffer`);
    const viewOffset = view.byteOffset === undefined ? 0 : this.count(view.byteOffset, `${viewWhere}.byteOffset`, MAX_GLTF_BYTES);
    const viewLength = this.count(view.byteLength, `${viewWhere}.byteLength`, MAX_GLTF_BYTES);
    if (viewOffset + viewLength > data.length) throw new GltfError(problem('gltf.viewPastEnd', { size: data.length }), viewWhere);
    const element = component.bytes * width;
    const stride = view.byteStride === undefined ? element : this.count(view.byteStride, `${viewWhere}.byteStride`, 252);
    if (stride < element) throw new GltfError(problem('gltf.stride', { stride, element }), `${viewWhere}.byteStride`);
    const offset = accessor.byteOffset === undefined ? 0 : this.count(accessor.byteOffset, `${where}.byteOffset`, MAX_GLTF_BYTES);
    if (count > 0 && offset + stride * (count - 1) + element > viewLength) {
      throw new GltfError(problem('gltf.elementsFit', { count, offset, view: accessor.bufferView as number, size: viewLength }), where);
    }
    const dv = new DataView(data.buffer, data.byteOffset + viewOffset, viewLength);
    for (let i = 0; i < count; i++) {
      for (let c = 0; c < width; c++) {
        const raw = component.read(dv, offset + i * stride + c * component.bytes);
        values[i * width + c] = component.normalise > 0 ? Math.max(raw / component.normalise, -1) : raw;
      }
    }
    return { values, count };
  }
}

function nodeRotation(node: Json, path: string): Quat {
  if (Array.isArray(node.matrix)) {
    const m = node.matrix as number[];
    if (m.length !== 16 || !m.every((v) => typeof v === 'number' && Number.isFinite(v))) throw new GltfError(problem('gltf.matrix'), `${path}.matrix`);
    // Column-major; normalise the columns to drop scale.
    const col = (c: number) => {
      const l = Math.hypot(m[4 * c]!, m[4 * c + 1]!, m[4 * c + 2]!) || 1;
      return [m[4 * c]! / l, m[4 * c + 1]! / l, m[4 * c + 2]! / l];
    };
    const [x, y, z] = [col(0), col(1), col(2)];
    return fromMatrix([x[0]!, y[0]!, z[0]!, x[1]!, y[1]!, z[1]!, x[2]!, y[2]!, z[2]!]);
  }
  if (Array.isArray(node.rotation)) {
    const r = node.rotation as number[];
    if (r.length !== 4 || !r.every((v) => typeof v === 'number' && Number.isFinite(v))) throw new GltfError(problem('gltf.rotation'), `${path}.rotation`);
    if (r.every((v) => v === 0)) throw new GltfError(problem('gltf.zeroRotation'), `${path}.rotation`);
    return normalize(quat(r[3]!, r[0]!, r[1]!, r[2]!));
  }
  return IDENTITY;
}

function quatAt(values: Float64Array, i: number, where: string): Quat {
  const [x, y, z, w] = [values[4 * i]!, values[4 * i + 1]!, values[4 * i + 2]!, values[4 * i + 3]!];
  if (![x, y, z, w].every(Number.isFinite)) throw new GltfError(problem('gltf.rotationFinite', { i }), where);
  if (x === 0 && y === 0 && z === 0 && w === 0) throw new GltfError(problem('gltf.rotationZero', { i }), where);
  return normalize(quat(w, x, y, z));
}

function cubicAt(values: Float64Array, k: number, s: number, d: number): [number, number, number, number] {
  // Element 3k is the in-tangent a_k, 3k+1 the value v_k, 3k+2 the out-tangent b_k.
  const s2 = s * s;
  const s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1, h10 = d * (s3 - 2 * s2 + s), h01 = -2 * s3 + 3 * s2, h11 = d * (s3 - s2);
  const out: [number, number, number, number] = [0, 0, 0, 0];
  for (let c = 0; c < 4; c++) {
    out[c] = h00 * values[4 * (3 * k + 1) + c]! + h10 * values[4 * (3 * k + 2) + c]! + h01 * values[4 * (3 * k + 4) + c]! + h11 * values[4 * (3 * k + 3) + c]!;
  }
  return out;
}

/** The CUBICSPLINE curve at time t (s): the Hermite cubic of its key interval, normalised (glTF 2.0 §3.11). */
function cubicCurve(times: Float64Array, values: Float64Array, where: string): (time: number) => Quat {
  const n = times.length;
  return (time: number) => {
    let k = 0;
    let hi = n - 1;
    if (time >= times[n - 1]!) return quatAt(values, 3 * (n - 1) + 1, where);
    if (time <= times[0]!) return quatAt(values, 1, where);
    while (hi - k > 1) {
      const mid = (k + hi) >> 1;
      if (times[mid]! <= time) k = mid; else hi = mid;
    }
    const d = times[k + 1]! - times[k]!;
    const [x, y, z, w] = cubicAt(values, k, (time - times[k]!) / d, d);
    if (x === 0 && y === 0 && z === 0 && w === 0) throw new GltfError(problem('gltf.splineZero', { from: k, to: k + 1 }), where);
    return normalize(quat(w, x, y, z));
  };
}

/** A sampler as players play it at time t (s, clamped to its keys), in the file's axes: LINEAR slerped the short way, STEP held, CUBICSPLINE the cubic. */
function samplerAt(times: Float64Array, values: Float64Array, interpolation: GltfInterpolation, where: string): (time: number) => Quat {
  if (interpolation === 'CUBICSPLINE') return cubicCurve(times, values, where);
  const n = times.length;
  return (time: number) => {
    if (time <= times[0]!) return quatAt(values, 0, where);
    if (time >= times[n - 1]!) return quatAt(values, n - 1, where);
    let k = 0;
    let hi = n - 1;
    while (hi - k > 1) {
      const mid = (k + hi) >> 1;
      if (times[mid]! <= time) k = mid; else hi = mid;
    }
    if (interpolation === 'STEP') return quatAt(values, k, where);
    return slerp(quatAt(values, k, where), quatAt(values, k + 1, where), (time - times[k]!) / (times[k + 1]! - times[k]!), 'shortest');
  };
}

/**
 * Samples of `curve` from t0 to t1 (t0 excluded, t1 included) such that slerp between neighbours
 * is within CUBIC_FIT_RAD of the curve at the probes: halving each piece until it fits.
 */
export function sampleCurve(curve: (t: number) => Quat, t0: number, q0: Quat, t1: number, q1: Quat, depth: number, out: { times: number[]; values: Quat[] }): void {
  let fits = true;
  for (let p = 1; p <= CUBIC_PROBES && fits; p++) {
    const u = p / (CUBIC_PROBES + 1);
    fits = angleBetween(slerp(q0, q1, u), curve(t0 + u * (t1 - t0))) <= CUBIC_FIT_RAD;
  }
  // At least one halving: the probes alone could miss a curve that leaves and comes back.
  if ((!fits || depth === 0) && depth < CUBIC_MAX_DEPTH && out.times.length < MAX_CUBIC_FRAMES) {
    const tm = (t0 + t1) / 2;
    const qm = curve(tm);
    sampleCurve(curve, t0, q0, tm, qm, depth + 1, out);
    sampleCurve(curve, tm, qm, t1, q1, depth + 1, out);
    return;
  }
  out.times.push(t1);
  out.values.push(q1);
}

/** The sampler's frames: keys for LINEAR, holds for STEP, samples of the cubic for CUBICSPLINE. */
function frames(times: Float64Array, values: Float64Array, interpolation: GltfInterpolation, where: string): { times: number[]; values: Quat[] } {
  const n = times.length;
  const outTimes: number[] = [];
  const outValues: Quat[] = [];
  if (interpolation === 'LINEAR') {
    for (let i = 0; i < n; i++) {
      outTimes.push(times[i]!);
      outValues.push(quatAt(values, i, where));
    }
  } else if (interpolation === 'STEP') {
    for (let i = 0; i < n; i++) {
      const q = quatAt(values, i, where);
      outTimes.push(times[i]!);
      outValues.push(q);
      if (i + 1 < n) {
        const edge = Math.min(STEP_EDGE_S, (times[i + 1]! - times[i]!) / 10);
        outTimes.push(times[i + 1]! - edge);
        outValues.push(q);
      }
    }
  } else {
    const curve = cubicCurve(times, values, where);
    const out = { times: [times[0]!], values: [quatAt(values, 1, where)] };
    for (let k = 0; k + 1 < n; k++) {
      sampleCurve(curve, times[k]!, out.values[out.values.length - 1]!, times[k + 1]!, quatAt(values, 3 * (k + 1) + 1, where), 0, out);
    }
    return out;
  }
  return { times: outTimes, values: outValues };
}

function parseDocument(data: Uint8Array | string, resources: GltfResources): Document {
  let text: string;
  let bin: Uint8Array | null = null;
  if (typeof data === 'string') {
    text = data;
  } else if (data.length >= 4 && new DataView(data.buffer, data.byteOffset, data.byteLength).getUint32(0, true) === GLB_MAGIC) {
    ({ json: text, bin } = readGlb(data));
  } else {
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(data);
    } catch {
      throw new GltfError(problem('gltf.neither'), 'byte 0');
    }
  }
  let root: unknown;
  try {
    // A byte-order mark before the text is no part of it (TextDecoder drops it from bytes; a pasted text may keep it).
    root = JSON.parse(text.startsWith('\uFEFF') ? text.slice(1) : text);
  } catch (error) {
    // The app's own words and position, never the engine's message (its wording differs by browser, in English only).
    const syntax = jsonSyntaxError(text);
    if (!syntax) throw error;
    const { line, column } = syntax;
    const inText = typeof data === 'string';
    const values = inText ? { at: 'column', line, column } : { at: 'chunk', line, column };
    throw new GltfError(problem('gltf.json', values, { detail: syntax.problem }), inText ? `line ${line}` : 'byte 20', inText ? line : 0);
  }
  if (!isObject(root)) throw new GltfError(problem('gltf.object'), '$');
  if (!isObject(root.asset) || typeof root.asset.version !== 'string') throw new GltfError(problem('gltf.version'), 'asset');
  if (!/^2\./.test(root.asset.version)) throw new GltfError(problem('gltf.oldVersion', { version: root.asset.version }), 'asset.version');
  return new Document(root, bin, resources);
}

/**
 * Every rotation channel of every animation; buffers in other files are taken from `resources`
 * (by name). Throws GltfError naming where.
 */
export function readGltfAnimations(data: Uint8Array | string, resources: GltfResources = new Map()): GltfAnimations {
  const doc = parseDocument(data, resources);
  const nodes = doc.array('nodes', doc.root.nodes);
  const parentOf = new Map<number, number>();
  nodes.forEach((node, i) => {
    if (!isObject(node)) throw new GltfError(problem('gltf.nodeObject'), `nodes[${i}]`);
    doc.array(`nodes[${i}].children`, node.children).forEach((child, c) => {
      const path = `nodes[${i}].children[${c}]`;
      doc.item('nodes', child, path);
      if (parentOf.has(child as number)) throw new GltfError(problem('gltf.twoParents', { node: child as number }), path);
      parentOf.set(child as number, i);
    });
  });
  /** The parents' rotations, root first, in glTF's Y-up world. */
  const parentWorld = (index: number): Quat => {
    let q = IDENTITY;
    const seen = new Set<number>([index]);
    for (let up = parentOf.get(index); up !== undefined; up = parentOf.get(up)) {
      if (seen.has(up)) throw new GltfError(problem('gltf.loop', { node: up }), `nodes[${up}].children`);
      seen.add(up);
      q = multiply(nodeRotation(nodes[up] as Json, `nodes[${up}]`), q);
    }
    return q;
  };

  /** The nodes from the root to `index`. */
  const chainOf = (index: number): number[] => {
    const chain = [index];
    for (let up = parentOf.get(index); up !== undefined; up = parentOf.get(up)) chain.unshift(up);
    return chain;
  };
  const nameOf = (index: number) => {
    const name = (nodes[index] as Json).name;
    return typeof name === 'string' && name !== '' ? name : `node ${index}`;
  };
  const toLab = labFromYUpParent(IDENTITY);

  const tracks: GltfTrack[] = [];
  const ignoredPaths = new Map<string, number>();
  doc.array('animations', doc.root.animations).forEach((animation, a) => {
    const path = `animations[${a}]`;
    if (!isObject(animation)) throw new GltfError(problem('gltf.animationObject'), path);
    const samplers = doc.array(`${path}.samplers`, animation.samplers);
    /** This animation's rotation channels, by node: as played, in the file's axes, with their frame times. */
    const played = new Map<number, { at: (t: number) => Quat; times: readonly number[] }>();
    const worldOf = (nodeIndex: number): GltfWorld => {
      const chain = chainOf(nodeIndex);
      const animated = chain.filter((i) => played.has(i));
      const keyTimes = [...new Set(animated.flatMap((i) => played.get(i)!.times))].sort((x, y) => x - y);
      const statics = chain.map((i) => nodeRotation(nodes[i] as Json, `nodes[${i}]`));
      const curve = (t: number): Quat => {
        let q = IDENTITY;
        chain.forEach((i, k) => {
          q = multiply(q, played.get(i)?.at(t) ?? statics[k]!);
        });
        return reexpress(q, toLab);
      };
      const out = { times: [keyTimes[0]!], values: [curve(keyTimes[0]!)] };
      for (let k = 0; k + 1 < keyTimes.length; k++) {
        sampleCurve(curve, keyTimes[k]!, out.values[out.values.length - 1]!, keyTimes[k + 1]!, curve(keyTimes[k + 1]!), 0, out);
      }
      return { times: out.times, values: out.values, curve, animated: animated.map(nameOf) };
    };
    doc.array(`${path}.channels`, animation.channels).forEach((channel, c) => {
      const where = `${path}.channels[${c}]`;
      if (!isObject(channel) || !isObject(channel.target)) throw new GltfError(problem('gltf.target'), where);
      const targetPath = channel.target.path;
      if (targetPath !== 'rotation') {
        ignoredPaths.set(String(targetPath), (ignoredPaths.get(String(targetPath)) ?? 0) + 1);
        return;
      }
      if (channel.target.node === undefined) {
        ignoredPaths.set(NO_NODE, (ignoredPaths.get(NO_NODE) ?? 0) + 1);
        return;
      }
      const node = doc.item('nodes', channel.target.node, `${where}.target.node`);
      const nodeIndex = channel.target.node as number;
      const samplerIndex = channel.sampler;
      if (typeof samplerIndex !== 'number' || !isObject(samplers[samplerIndex])) throw new GltfError(problem('gltf.sampler', { sampler: JSON.stringify(samplerIndex) ?? 'undefined' }), `${where}.sampler`);
      const sampler = samplers[samplerIndex] as Json;
      const samplerWhere = `${path}.samplers[${samplerIndex}]`;
      const interpolation = (sampler.interpolation ?? 'LINEAR') as GltfInterpolation;
      if (!['LINEAR', 'STEP', 'CUBICSPLINE'].includes(interpolation)) {
        throw new GltfError(problem('gltf.interpolation', { got: JSON.stringify(sampler.interpolation) ?? 'undefined' }), `${samplerWhere}.interpolation`);
      }
      const input = doc.accessor(sampler.input, `${samplerWhere}.input`, 'SCALAR', true);
      if (input.count > MAX_GLTF_KEYS) throw new GltfError(problem('gltf.tooManyKeys', { count: input.count, max: MAX_GLTF_KEYS }), `${samplerWhere}.input`);
      const output = doc.accessor(sampler.output, `${samplerWhere}.output`, 'VEC4', false);
      const expected = interpolation === 'CUBICSPLINE' ? 3 * input.count : input.count;
      if (output.count !== expected) {
        throw new GltfError(problem('gltf.outputCount', { rotations: output.count, keys: input.count, interpolation, expected }), `${samplerWhere}.output`);
      }
      if (input.count < 2) throw new GltfError(problem('gltf.fewKeys', { count: input.count }), `${samplerWhere}.input`);
      for (let i = 0; i < input.count; i++) {
        if (!Number.isFinite(input.values[i]!)) throw new GltfError(problem('gltf.timeFinite', { i }), `${samplerWhere}.input`);
        if (i > 0 && !(input.values[i]! > input.values[i - 1]!)) {
          throw new GltfError(problem('gltf.timesIncrease', { i, value: String(input.values[i]), previous: i - 1, previousValue: String(input.values[i - 1]) }), `${samplerWhere}.input`);
        }
      }
      const sampled = frames(input.values, output.values, interpolation, `${samplerWhere}.output`);
      if (!played.has(nodeIndex)) played.set(nodeIndex, { at: samplerAt(input.values, output.values, interpolation, `${samplerWhere}.output`), times: sampled.times });
      const frame = labFromYUpParent(parentWorld(nodeIndex));
      const cubic = interpolation === 'CUBICSPLINE' ? cubicCurve(input.values, output.values, `${samplerWhere}.output`) : null;
      const identity = Math.abs(Math.abs(frame.w) - 1) < 1e-15;
      tracks.push({
        node: nodeIndex,
        nodeName: typeof node.name === 'string' ? node.name : null,
        animation: a,
        animationName: typeof animation.name === 'string' ? animation.name : null,
        channel: c,
        interpolation,
        keyCount: input.count,
        times: sampled.times,
        values: sampled.values.map((q) => reexpress(q, frame)),
        reexpressed: !identity,
        curve: cubic ? (t) => reexpress(cubic(t), frame) : null,
        depth: chainOf(nodeIndex).length - 1,
        chain: chainOf(nodeIndex).map(nameOf),
        world: () => worldOf(nodeIndex),
      });
    });
  });
  // The file's hierarchy order (depth first from the roots, children as listed), so the track list shows a skeleton as a tree.
  const rank = new Map<number, number>();
  const visit = (i: number) => {
    if (rank.has(i)) return;
    rank.set(i, rank.size);
    for (const child of doc.array(`nodes[${i}].children`, (nodes[i] as Json).children)) visit(child as number);
  };
  nodes.forEach((_, i) => { if (!parentOf.has(i)) visit(i); });
  tracks.sort((x, y) => (rank.get(x.node) ?? 0) - (rank.get(y.node) ?? 0) || x.animation - y.animation || x.channel - y.channel);
  const count = (p: string, n: number) => `${n} ${p} channel${n === 1 ? '' : 's'}`;
  const unused = [...ignoredPaths].filter(([p]) => p !== NO_NODE).map(([p, n]) => `${count(p, n)}${p === 'translation' ? ' (positions, root motion)' : ''}`);
  const ignored = ignoredPaths.has(NO_NODE) ? [count(NO_NODE, ignoredPaths.get(NO_NODE)!)] : [];
  return { tracks, ignored, unused };
}
