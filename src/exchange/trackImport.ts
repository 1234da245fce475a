// Import: a file (VRML97, X3D classic or XML, glTF, BVH) → its tracks → the one the student
// picks → frames → keyframe reduction → the scene change, with a report in words.
//
// Two steps, so that picking another track, another tolerance or the Euler filter does not read
// the file again: readTracks (parse, may be slow for a big file) and buildImport (fast).
// Neither throws: problems come back as values naming the line (or glTF's byte offset or JSON
// path), and nothing changes until the caller applies the scene input.
import { angleBetween, fromEuler, toEuler, type EulerFrame, type EulerOrder, type Quat } from '../math';
import { DEG, MAX_KEYS, MIN_KEYS, toDegrees, type Degrees3 } from '../model/scene';
import type { SceneInput } from '../model/sceneInput';
import { decimalMark, t } from '../i18n';
import { importFailure, problem, problemWords, sameProblem, type ImportProblem } from '../text/importProblem';
import { jointAngles, jointWorld, looksLikeBvh, parseBvh, type BvhJoint, type BvhMotion } from './bvhImport';
import { angleJumps, eulerFilter, type AngleJump } from '../model/eulerFilter';
import { CUBIC_FIT_RAD, GltfError, STEP_EDGE_S, MAX_GLTF_BYTES, readGltfAnimations, type GltfResources, type GltfTrack } from './gltfImport';
import { curveError, reduceKeys, toleranceForKeys, type Frame } from './keyReduction';
import { nearLockSpans, type LockSpan } from '../model/lockSpans';
import { ParseError, type Encoding } from './sceneGraph';
import { parseClassic } from './vrmlSyntax';
import { readAnimation, type BrokenTrack, type InterpolatorTrack } from './worldAnimation';
import { looksLikeXml, parseX3dXml } from './x3dXml';

export type ImportFormat = Encoding | 'glTF' | 'BVH';

/** Largest file read at all: a long motion capture or a glb with meshes and textures. */
export const MAX_IMPORT_BYTES = MAX_GLTF_BYTES;
/** Default reduction tolerance (degrees): below what a student sees on the stage. */
export const DEFAULT_TOLERANCE_DEG = 0.5;
/** Tolerances accepted (degrees). */
export const MIN_TOLERANCE_DEG = 0.001;
export const MAX_TOLERANCE_DEG = 45;
/** Tracks with more frames than this are sampled data, not hand-set keys: they are reduced. */
export const LONG_TRACK_FRAMES = 32;
/** Names of the keys track in the lab's own exports (worldExport.ts, gltfExport.ts). */
const LAB_KEYS = { world: 'OI', worldTarget: 'SLERP_BODY.set_rotation', gltfNode: 'SLERP', gltfAnimation: 'Gimbal Lab' } as const;
/** A track whose frames turn less than this in all (degrees) does not move: far below what the stage shows. */
export const STILL_DEG = 0.01;

export interface TrackSource {
  readonly label: string;
  /** The name a caller may pick it by (DEF, node or joint name), or null. */
  readonly name: string | null;
  /** False for tracks the lab cannot animate (positions, joints without rotation): why. */
  readonly unusable: string | null;
  /** Line (1-based) for text formats, 0 otherwise. */
  readonly line: number;
  /** True when the track does not move (its frames all within STILL_DEG of each other): a stand pose, a fixed root. */
  readonly still: boolean;
  /** Its first and last time (s). */
  readonly clip: TimeWindow;
  /** Depth in the file's hierarchy (BVH joints; 0 otherwise), and the joints from the root to it. */
  readonly depth: number;
  readonly chain: readonly string[];
}

interface Candidate extends TrackSource {
  /** The frames, in the order/frame given (BVH: the joint's; else the scene's). */
  frames(order: EulerOrder, frame: EulerFrame): { times: readonly number[]; euler: readonly Degrees3[] | null; q: readonly Quat[] | null };
  readonly bvhOrder: EulerOrder | null;
  /** Sampled (STEP, CUBICSPLINE): always reduced. */
  readonly sampled: boolean;
  /** The continuous track the frames sample (a glTF cubic), in the scene's axes; null when the frames are the track. */
  readonly curve: ((time: number) => Quat) | null;
  /** How time was read, in words. */
  readonly timing: string;
  readonly notes: readonly string[];
  /** How far the track moves in all (degrees): the turn along its frames, or for BVH the angles' travel. */
  readonly motion: number;
  /** The keys of a world or glb the lab exported (OI → SLERP_BODY, node SLERP): the default, so an export comes back as it left. */
  readonly labKeys: boolean;
  /**
   * The world orientation, frame by frame (the parent chain composed): BVH joints, glTF nodes
   * (sampled where parents animate, `curve` the continuous product); null for other tracks.
   */
  readonly world: ((order: EulerOrder, frame: EulerFrame) => WorldFrames) | null;
}

interface WorldFrames {
  readonly times: readonly number[];
  readonly euler: readonly Degrees3[];
  readonly q: readonly Quat[];
  /** Set when the frames sample a continuous curve (glTF): reduce, and measure on the curve. */
  readonly curve: ((time: number) => Quat) | null;
  /** In words: what was composed and how it was sampled. */
  readonly note: string | null;
}

export interface ParsedFile {
  readonly format: ImportFormat;
  readonly tracks: readonly Candidate[];
  readonly ignored: readonly string[];
  /** What the file animates that the lab does not (positions, scale, root motion), in words. */
  readonly unused: readonly string[];
  readonly notes: readonly string[];
}

export type ReadResult =
  | { readonly ok: true; readonly file: ParsedFile }
  | { readonly ok: false; readonly error: string; readonly line: number; readonly where?: string };

/** A stretch of a track's time (s, the file's own times): the part of a long clip to import. */
export interface TimeWindow {
  readonly start: number;
  readonly end: number;
}

export interface ImportOptions {
  /** The track's index in the file's list, or its name. Default: the lab's own keys, else the track that moves most. */
  readonly track?: number | string;
  readonly toleranceDeg?: number;
  readonly eulerFilter?: boolean;
  /** Only the frames in this window (a clip too long for the lab's 256 keys); default the whole track. */
  readonly window?: TimeWindow;
  /** 'local' (default): the rotation relative to the parent; 'world': a BVH joint's parent chain composed. */
  readonly space?: RotationSpace;
}

export type RotationSpace = 'local' | 'world';

export interface ImportReport {
  readonly format: ImportFormat;
  readonly tracks: readonly TrackSource[];
  readonly track: number;
  readonly label: string;
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  /** Why the import uses that order and frame, in words. */
  readonly orderReason: string;
  /** Which rotation was imported: relative to the parent, or the parent chain composed (BVH). */
  readonly space: RotationSpace;
  /** That in words. */
  readonly spaceText: string;
  /** The whole track's first and last time (s), and the window imported (null: all of it). */
  readonly clip: TimeWindow;
  readonly window: TimeWindow | null;
  /** Frames read from the track (in the window), and keys kept. */
  readonly frames: number;
  readonly kept: number;
  readonly reduced: boolean;
  readonly toleranceDeg: number;
  /** Worst angle between a frame and the imported keys' playback (SLERP and Euler angles), degrees. */
  readonly worstErrorDeg: number;
  readonly eulerFilter: boolean;
  /** Where the imported angles come near lock (times in the scene). */
  readonly nearLock: readonly LockSpan[];
  /** Jumps in the track's angle curves as read: what the Euler filter removes. */
  readonly jumps: readonly AngleJump[];
  readonly timing: string;
  readonly ignored: readonly string[];
  readonly unused: readonly string[];
  /** The chosen track's notes and the file's, each once. */
  readonly notes: readonly string[];
}

export type ImportBuild =
  | { readonly ok: true; readonly input: SceneInput; readonly summary: string; readonly report: ImportReport }
  | { readonly ok: false; readonly error: string; readonly line: number; readonly where?: string };

/** "1 key", "3 frames": a count and its noun, in the page's language. */
function plural(n: number, word: 'key' | 'frame' | 'time' | 'interpolator' | 'track' | 'position channel'): string {
  return t('import.count', { count: n, n: String(n), word: word === 'position channel' ? 'channel' : word });
}

const fmt = (value: number, digits = 3) => String(+value.toFixed(digits));
/** A number fmt wrote, for words in the page's language (a decimal comma in Spanish). */
const local = (text: string): string => (decimalMark() === ',' ? text.replace('.', ',') : text);

/** First and last of a track's times (0 to 0 when it has none). */
function clipOf(times: readonly number[]): TimeWindow {
  return { start: times[0] ?? 0, end: times[times.length - 1] ?? 0 };
}

/** The turn along a quaternion track, frame to frame (degrees). */
function quatMotion(values: readonly Quat[]): number {
  let total = 0;
  for (let i = 1; i < values.length; i++) total += angleBetween(values[i - 1]!, values[i]!);
  return total / DEG;
}

/** How far a joint's three angles travel, frame to frame (degrees): enough to rank joints and find still ones. */
function angleMotion(angles: readonly Degrees3[]): number {
  let total = 0;
  for (let i = 1; i < angles.length; i++) {
    const a = angles[i - 1]!, b = angles[i]!;
    total += Math.abs(b[0] - a[0]) + Math.abs(b[1] - a[1]) + Math.abs(b[2] - a[2]);
  }
  return total;
}

function quatFrames(times: readonly number[], values: readonly Quat[]) {
  return (order: EulerOrder, frame: EulerFrame) => ({
    times,
    q: values,
    euler: values.map((q) => toDegrees(toEuler(q, order, frame).angles as [number, number, number]) as Degrees3),
  });
}

/** A broken interpolator in the list: shown, not animatable, its error and line said. */
function brokenCandidate(track: BrokenTrack): Candidate {
  const name = track.name ?? `on line ${track.line}`;
  return {
    label: `${track.type} ${name} (skipped: it cannot be read, line ${track.errorLine})${track.scope ? ` ${track.scope}` : ''}`,
    name: track.name,
    unusable: `skipped, it cannot be read: line ${track.errorLine}: ${track.error}`,
    line: track.line,
    bvhOrder: null,
    sampled: false,
    timing: '',
    notes: [],
    curve: null,
    depth: 0,
      chain: [],
      world: null,
      clip: { start: 0, end: 0 },
    motion: 0,
    still: false,
    labKeys: false,
    frames: () => ({ times: [], q: null, euler: null }),
  };
}

function worldCandidates(tracks: readonly InterpolatorTrack[]): Candidate[] {
  return tracks.map((track) => {
    if (track.kind === 'broken') return brokenCandidate(track);
    const type = track.kind === 'orientation' ? 'OrientationInterpolator' : 'PositionInterpolator';
    const name = track.name ?? t('import.onLine', { line: String(track.line) });
    const clock = track.clock ? `TimeSensor ${track.clock}, ${fmt(track.cycleInterval)} s` : t('import.noClock');
    const target = track.target ? ` → ${track.target}` : '';
    const timing = track.clock
      ? t('import.timing.clock', { clock: track.clock, seconds: fmt(track.cycleInterval) })
      : t('import.timing.noClock');
    const notes: string[] = [...track.notes];
    if (track.kind === 'orientation' && track.reexpressed) notes.push(t('import.note.reexpressedWorld', { target: track.target ?? '' }));
    if (track.kind === 'orientation' && !track.target) notes.push(t('import.note.nowhere'));
    return {
      label: `${type} ${name} (${plural(track.times.length, 'key')}, ${clock}${target})${track.scope ? ` ${track.scope}` : ''}`,
      name: track.name,
      unusable: track.kind === 'position' ? t('import.positionUnused') : null,
      line: track.line,
      bvhOrder: null,
      sampled: false,
      timing,
      notes,
      curve: null,
      depth: 0,
      chain: track.kind === 'orientation' ? track.chain : [],
      world: track.kind === 'orientation' && track.world ? worldFrames(track.world, 'Transforms', 'the clocks taken to start together') : null,
      clip: clipOf(track.times),
      motion: track.kind === 'orientation' ? quatMotion(track.values) : 0,
      labKeys: track.name === LAB_KEYS.world && track.target === LAB_KEYS.worldTarget,
      still: track.kind === 'orientation' && quatMotion(track.values) < STILL_DEG,
      frames: track.kind === 'orientation' ? quatFrames(track.times, track.values) : () => ({ times: track.times, q: null, euler: null }),
    } satisfies Candidate;
  });
}

/** A world orientation (glTF node, VRML/X3D Transform) as frames in an order and frame, with what it composed in words. */
function worldFrames(
  compute: () => { times: readonly number[]; values: readonly Quat[]; curve: (t: number) => Quat; animated: readonly string[] },
  what: string, timing: string | null,
): (order: EulerOrder, frame: EulerFrame) => WorldFrames {
  return (order, frame) => {
    const world = compute();
    const parents = world.animated.slice(0, -1);
    return {
      times: world.times,
      q: world.values,
      euler: world.values.map((q) => toDegrees(toEuler(q, order, frame).angles as [number, number, number]) as Degrees3),
      curve: world.curve,
      note: `world orientation: ${parents.length > 0 ? `the animated parents (${parents.join(', ')}) played at the same times as this one${timing ? ` (${timing})` : ''}` : `no parent is animated, so the parent ${what} turn it by their fixed rotations`}, sampled at ${plural(world.times.length, 'time')} (every key of the chain, and between them until slerp is within ${CUBIC_FIT_RAD} rad of the product), and reduced; the worst error is measured on the product itself`,
    };
  };
}

function gltfCandidates(tracks: readonly GltfTrack[]): Candidate[] {
  return tracks.map((track) => {
    const node = track.nodeName ? `node “${track.nodeName}”` : `node ${track.node}`;
    const animation = track.animationName ? `animation “${track.animationName}”` : `animation ${track.animation}`;
    const notes: string[] = [];
    if (track.interpolation === 'STEP') {
      notes.push(t('import.note.step', { ms: String(STEP_EDGE_S * 1000) }));
    }
    if (track.interpolation === 'CUBICSPLINE') notes.push(t('import.note.cubic'));
    if (track.reexpressed) notes.push(t('import.note.reexpressedGltf'));
    return {
      label: t('import.label.gltf', { node, animation, keys: plural(track.keyCount, 'key'), interpolation: track.interpolation }),
      name: track.nodeName,
      unusable: null,
      line: 0,
      bvhOrder: null,
      sampled: track.interpolation !== 'LINEAR',
      timing: t('import.timing.gltf'),
      notes,
      curve: track.curve,
      depth: track.depth,
      chain: track.chain,
      world: worldFrames(track.world, 'nodes', null),
      clip: clipOf(track.times),
      motion: quatMotion(track.values),
      still: quatMotion(track.values) < STILL_DEG,
      labKeys: track.nodeName === LAB_KEYS.gltfNode && track.animationName === LAB_KEYS.gltfAnimation,
      frames: quatFrames(track.times, track.values),
    };
  });
}

function bvhCandidates(motion: BvhMotion): Candidate[] {
  const times = Array.from({ length: motion.frameCount }, (_, f) => f * motion.frameTime);
  return motion.joints.map((joint: BvhJoint) => {
    const travel = joint.order ? angleMotion(jointAngles(motion, joint)) : 0;
    return {
    label: t('import.label.joint', { name: joint.name, order: joint.order ?? 'none', frames: plural(motion.frameCount, 'frame') }),
    name: joint.name,
    unusable: joint.order ? null : t('import.noRotationChannels'),
    line: joint.line,
    bvhOrder: joint.order,
    sampled: false,
    timing: t('import.timing.bvh', { seconds: fmt(motion.frameTime, 6) }),
    notes: ['the joint’s rotation relative to its parent, in the file’s own axes and channel order'],
    curve: null,
    clip: clipOf(times),
    depth: joint.depth,
    chain: chainOf(motion, joint),
    world: joint.order ? () => {
      const q = jointWorld(motion, joint);
      return { times, q, euler: q.map((r) => toDegrees(toEuler(r, joint.order!, 'intrinsic').angles as [number, number, number]) as Degrees3), curve: null, note: null };
    } : null,
    motion: travel,
    still: joint.order !== null && travel < STILL_DEG,
    labKeys: false,
    frames: () => ({ times, q: null, euler: jointAngles(motion, joint) }),
    };
  });
}

/** The joints from the root to `joint`, by name. */
function chainOf(motion: BvhMotion, joint: BvhJoint): string[] {
  const names: string[] = [];
  for (let j: BvhJoint | undefined = joint; j; j = j.parent >= 0 ? motion.joints[j.parent] : undefined) names.unshift(j.name);
  return names;
}

/** Position channels, by joint: the root's are root motion. The lab animates orientations. */
function bvhUnused(motion: BvhMotion): string[] {
  return motion.joints
    .filter((j) => j.positions > 0)
    .map((j) => t('import.jointPositions', { count: plural(j.positions, 'position channel'), name: j.name, root: j.depth === 0 ? 'yes' : 'no' }));
}

function failure(error: unknown): ReadResult & { ok: false } {
  if (error instanceof ParseError) {
    const detail = error.problem ?? problem('import.detail', { detail: error.message });
    if (error.line > 0) return importFailure('import.atLine', { line: String(error.line) }, error.line, undefined, detail);
    return error.problem ? importFailure('import.detail', {}, 0, undefined, error.problem) : { ok: false, error: error.message, line: error.line };
  }
  if (error instanceof GltfError) {
    // A .gltf's JSON is read by lines ("line 3"), a glb by bytes and a document by its JSON paths.
    return error.line > 0 && error.where === `line ${error.line}`
      ? importFailure('import.atLine', { line: String(error.line) }, error.line, error.where, error.problem)
      : importFailure('import.atPlace', { where: error.where }, error.line, error.where, error.problem);
  }
  if (error instanceof RangeError && /call stack/i.test(error.message)) return importFailure('import.tooDeep', {}, 0);
  return importFailure('import.unreadable', { detail: String(error) }, 0);
}

/** One file of several given at once (a .gltf with its .bin): its name and bytes. */
export interface NamedFile {
  readonly name: string;
  readonly bytes: Uint8Array;
}

/** Files that only ever accompany a model: buffers and images. */
const RESOURCE_FILE = /\.(bin|png|jpe?g|webp|ktx2|dds|gif)$/i;

/**
 * Reads files given together: one model (world, glTF, BVH) and the files its buffers are in
 * (a .gltf's .bin), matched by name. Never throws.
 */
export function readFiles(files: readonly NamedFile[]): ReadResult & { readonly name?: string } {
  if (!Array.isArray(files) || files.length === 0) return importFailure('import.noFile', {}, 0);
  const models = files.filter((f) => !RESOURCE_FILE.test(f.name));
  if (models.length !== 1) {
    return models.length === 0
      ? importFailure('import.onlyBuffers', { names: files.map((f) => f.name).join(', ') }, 0)
      : importFailure('import.severalModels', { count: models.length, names: models.map((f) => f.name).join(', ') }, 0);
  }
  const resources = new Map(files.filter((f) => f !== models[0]).map((f) => [f.name, f.bytes] as const));
  const read = readTracks(models[0]!.bytes, resources);
  return sameProblem(read, { ...read, name: models[0]!.name });
}

/** Reads every track of a file (text or bytes); a .gltf's buffers in other files come from `resources`. Never throws. */
export function readTracks(data: string | Uint8Array, resources: GltfResources = new Map()): ReadResult {
  try {
    if (typeof data !== 'string' && !(data instanceof Uint8Array)) return importFailure('import.notData', { got: typeof data }, 0);
    const size = typeof data === 'string' ? data.length : data.byteLength;
    if (size > MAX_IMPORT_BYTES) return importFailure('import.tooBig', { size: String(size), max: String(MAX_IMPORT_BYTES) }, 0);
    let text: string;
    if (typeof data === 'string') text = data;
    else if (data.length >= 4 && data[0] === 0x67 && data[1] === 0x6c && data[2] === 0x54 && data[3] === 0x46) return fromGltf(data, resources);
    else {
      try {
        text = new TextDecoder('utf-8', { fatal: true }).decode(data);
      } catch {
        return importFailure('import.notText', {}, 0, 'byte 0');
      }
    }
    const start = text.slice(0, 200).replace(/^\uFEFF/, '').trimStart();
    if (start.startsWith('{')) return fromGltf(text, resources);
    if (looksLikeBvh(text)) {
      const motion = parseBvh(text);
      const tracks = bvhCandidates(motion);
      if (!tracks.some((t) => !t.unusable)) return importFailure('import.bvhNoRotation', {}, 1);
      return { ok: true, file: { format: 'BVH', tracks, ignored: [], unused: bvhUnused(motion), notes: [] } };
    }
    const graph = looksLikeXml(text) ? parseX3dXml(text) : parseClassic(text);
    const animation = readAnimation(graph);
    const tracks = worldCandidates(animation.tracks);
    const broken = animation.tracks.filter((t) => t.kind === 'broken');
    const ignored = broken.length > 0
      ? [...animation.ignored, t('import.broken', { count: plural(broken.length, 'interpolator'), list: broken.map((b) => t('import.brokenItem', { name: b.name ?? b.type, line: String(b.line), errorLine: String(b.errorLine), error: b.problem ? problemWords(b.problem, true) : b.error })).join('; ') })]
      : animation.ignored;
    if (tracks.length === 0) {
      const lines = text.split('\n').length;
      return importFailure('import.noInterpolator', { line: String(lines) }, lines);
    }
    const unused = animation.tracks.filter((p) => p.kind === 'position').map((p) => t('import.positionsItem', { name: p.name ?? t('import.onLine', { line: String(p.line) }), line: String(p.line) }));
    return { ok: true, file: { format: graph.encoding, tracks, ignored, unused, notes: animation.notes } };
  } catch (error) {
    return failure(error);
  }
}

function fromGltf(data: string | Uint8Array, resources: GltfResources): ReadResult {
  const animations = readGltfAnimations(data, resources);
  if (animations.tracks.length === 0) {
    return importFailure('import.gltfNoRotation', {}, 0, 'animations');
  }
  return { ok: true, file: { format: 'glTF', tracks: gltfCandidates(animations.tracks), ignored: animations.ignored, unused: animations.unused, notes: [] } };
}

/** Which rotation a track's keys are, in words. */
function spaceText(track: Candidate, space: RotationSpace): string {
  const bvh = track.bvhOrder !== null;
  const kind = bvh ? 'bvh' : 'node';
  if (space === 'world') {
    return track.chain.length > 1
      ? t('import.space.chain', { chain: track.chain.join(' → '), kind })
      : t('import.space.root', { kind });
  }
  if (!track.world) return t('import.space.own');
  return t('import.space.local', { kind });
}

/** A window's share of a clip that fits: the keys needed grow about as the time, less a margin for busier stretches. */
const WINDOW_MARGIN = 0.8;

/** The frames within `window` (both ends included), or why there are too few. */
function windowed<T extends { times: readonly number[]; euler: readonly Degrees3[] | null; q: readonly Quat[] | null }>(
  all: T, window: TimeWindow,
): { times: readonly number[]; euler: readonly Degrees3[] | null; q: readonly Quat[] | null } | ImportProblem {
  const { start, end } = window;
  if (typeof start !== 'number' || typeof end !== 'number' || !Number.isFinite(start) || !Number.isFinite(end) || !(start < end)) {
    return { key: 'import.windowOrder', values: { start: String(start), end: String(end) } };
  }
  const first = all.times.findIndex((t) => t >= start);
  let last = -1;
  for (let i = all.times.length - 1; i >= 0; i--) if (all.times[i]! <= end) { last = i; break; }
  const count = first < 0 ? 0 : Math.max(0, last - first + 1);
  if (count < MIN_KEYS) {
    return {
      key: 'import.windowShort',
      values: { start: fmt(start), end: fmt(end), count: String(count), first: fmt(all.times[0] ?? 0), last: fmt(all.times[all.times.length - 1] ?? 0), min: MIN_KEYS },
    };
  }
  return {
    times: all.times.slice(first, last + 1),
    euler: all.euler ? all.euler.slice(first, last + 1) : null,
    q: all.q ? all.q.slice(first, last + 1) : null,
  };
}

function pick(file: ParsedFile, choice: number | string | undefined): number | ImportProblem {
  if (choice === undefined) {
    // The lab's own keys in its exports; else the track that moves most (the first of equals),
    // not a fixed root or a stand pose.
    const lab = file.tracks.findIndex((t) => t.labKeys && !t.unusable);
    if (lab >= 0) return lab;
    let best = -1;
    file.tracks.forEach((t, i) => {
      if (!t.unusable && (best < 0 || t.motion > file.tracks[best]!.motion)) best = i;
    });
    return best >= 0 ? best : { key: 'import.noTrack', values: { count: file.tracks.length, n: String(file.tracks.length) } };
  }
  if (typeof choice === 'number') {
    if (!Number.isInteger(choice) || choice < 0 || choice >= file.tracks.length) return { key: 'import.trackIndex', values: { choice: String(choice), count: String(file.tracks.length), last: String(file.tracks.length - 1) } };
    return choice;
  }
  const index = file.tracks.findIndex((t) => t.name === choice);
  return index >= 0 ? index : { key: 'import.trackName', values: { name: String(choice).slice(0, 40) } };
}

/** The scene change for one track of a parsed file, in the current scene's order and frame. Never throws. */
export function buildImport(file: ParsedFile, current: { order: EulerOrder; frame: EulerFrame }, options: ImportOptions = {}): ImportBuild {
  const tolerance = options.toleranceDeg ?? DEFAULT_TOLERANCE_DEG;
  if (typeof tolerance !== 'number' || !(tolerance >= MIN_TOLERANCE_DEG && tolerance <= MAX_TOLERANCE_DEG)) {
    return importFailure('import.tolerance', { min: String(MIN_TOLERANCE_DEG), max: String(MAX_TOLERANCE_DEG), got: String(tolerance) }, 0);
  }
  const index = pick(file, options.track);
  if (typeof index !== 'number') return importFailure(index.key, index.values, 0);
  const track = file.tracks[index]!;
  const at = track.line > 0 ? `line ${track.line}: ` : '';
  if (track.unusable) return { ok: false, error: `${at}${track.label}: ${track.unusable}`, line: track.line };
  const order = track.bvhOrder ?? current.order;
  const frame: EulerFrame = track.bvhOrder ? 'intrinsic' : current.frame;
  const space = options.space ?? 'local';
  if (space !== 'local' && space !== 'world') return { ok: false, error: `the rotation is 'local' or 'world', got ${JSON.stringify(space)}`, line: 0 };
  if (space === 'world' && !track.world) {
    return { ok: false, error: `${at}${track.label}: a world orientation is composed for BVH joints, glTF nodes and interpolators routed to a Transform's rotation; this track is read as the file gives it`, line: track.line };
  }
  const world = space === 'world' ? track.world!(order, frame) : null;
  const all = world ?? track.frames(order, frame);
  const clip = track.clip;
  const cut = options.window === undefined ? all : windowed(all, options.window);
  if ('key' in cut) return importFailure(cut.key, { ...cut.values, line: String(track.line) }, track.line);
  const raw = cut;
  const n = raw.times.length;
  if (n < MIN_KEYS) return importFailure('import.tooFewKeys', { line: String(track.line), min: MIN_KEYS, track: track.label, count: String(n) }, track.line);
  const rawAngles = raw.euler!;
  const jumps = angleJumps(raw.times, rawAngles, order);
  const filter = options.eulerFilter === true;
  const angles = filter ? eulerFilter(rawAngles, order) : rawAngles;
  const frames: Frame[] = raw.times.map((time, i) => ({
    time,
    euler: angles[i]!,
    q: raw.q ? raw.q[i]! : fromEuler([angles[i]![0] * DEG, angles[i]![1] * DEG, angles[i]![2] * DEG], order, frame),
  }));
  const curve = world ? world.curve : track.curve;
  const reduce = track.sampled || n > LONG_TRACK_FRAMES || curve !== null;
  const toleranceRad = tolerance * DEG;
  // A cubic's frames follow it within CUBIC_FIT_RAD: reduce within what is left, then measure on the curve itself.
  const reduceTo = curve ? Math.max(toleranceRad - CUBIC_FIT_RAD, toleranceRad / 2) : toleranceRad;
  const reduced = reduce ? reduceKeys(frames, order, frame, reduceTo) : { kept: frames.map((_, i) => i), worstError: 0 };
  const reduction = curve ? { kept: reduced.kept, worstError: Math.max(reduced.worstError, curveError(frames, reduced.kept, order, frame, curve)) } : reduced;
  if (reduction.kept.length > MAX_KEYS) {
    const needed = toleranceForKeys(frames, order, frame, MAX_KEYS, toleranceRad) / DEG;
    const span = raw.times[n - 1]! - raw.times[0]!;
    const fits = Math.floor(((span * MAX_KEYS) / reduction.kept.length) * WINDOW_MARGIN * 10) / 10;
    return importFailure('import.tooManyKeys', {
      line: String(track.line), tolerance: fmt(tolerance), count: String(reduction.kept.length), max: MAX_KEYS,
      needed: fmt(Math.ceil(needed * 100) / 100, 2), fits: fmt(fits, 1), span: fmt(span),
    }, track.line);
  }
  const kept = reduction.kept.map((i) => frames[i]!);
  const input: SceneInput = {
    ...(track.bvhOrder ? { order, frame } : {}),
    slerpPath: 'shortest',
    keyframes: kept.map((f) => ({
      time: f.time,
      euler: [f.euler[0], f.euler[1], f.euler[2]],
      ...(raw.q ? { q: { w: f.q.w, x: f.q.x, y: f.q.y, z: f.q.z } } : {}),
    })),
    time: kept[0]!.time,
  };
  const keptTimes = kept.map((f) => f.time);
  const report: ImportReport = {
    format: file.format,
    tracks: file.tracks.map(({ label, name, unusable, line, still, clip, depth, chain }) => ({ label, name, unusable, line, still, clip, depth, chain })),
    track: index,
    label: track.label,
    order,
    frame,
    clip,
    window: options.window === undefined ? null : { start: raw.times[0]!, end: raw.times[n - 1]! },
    space,
    spaceText: spaceText(track, space),
    orderReason: t('import.orderReason', { reason: track.bvhOrder && space === 'world' ? 'bvhWorld' : track.bvhOrder ? 'bvh' : 'scene' }),
    frames: n,
    kept: kept.length,
    reduced: reduce,
    toleranceDeg: tolerance,
    worstErrorDeg: reduction.worstError / DEG,
    eulerFilter: filter,
    nearLock: nearLockSpans(raw.times, angles, order),
    jumps,
    timing: track.timing,
    ignored: file.ignored,
    unused: file.unused,
    // The local values' re-expression says nothing of a world orientation, which says its own.
    notes: [...new Set([...(world ? track.notes.filter((n) => !n.startsWith('rotations re-expressed')) : track.notes), ...(world?.note ? [world.note] : []), ...file.notes])],
  };
  const span = keptTimes[keptTimes.length - 1]! - keptTimes[0]!;
  const how = reduce
    ? t('import.summary.reduced', { kept: String(kept.length), frames: String(n), worst: local(fmt(report.worstErrorDeg, 2)), tolerance: local(fmt(tolerance)) })
    : plural(kept.length, 'key');
  const part = report.window
    ? t('import.summary.window', { start: local(fmt(report.window.start)), end: local(fmt(report.window.end)), clipStart: local(fmt(clip.start)), clipEnd: local(fmt(clip.end)) })
    : '';
  const summary = t('import.summary', { track: track.label.replace(/ \(.*$/, ''), format: file.format, how, span: local(fmt(span)), part });
  return { ok: true, input, summary, report };
}
