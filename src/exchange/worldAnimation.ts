// What a VRML97 / X3D world animates, as a player would play it: each interpolator's keys,
// timed by the TimeSensor routed into it, its values in the lab's axes.
//
// Timing: a `key` is a fraction of the cycle of the TimeSensor whose fraction_changed is
// routed to the interpolator's set_fraction; the time of a key is key × cycleInterval seconds.
// With no TimeSensor routed in (an interpolator cut out alone, like the lecture's example),
// the cycle is taken as 1 s, so key [ 0 1 ] is a one-second animation.
//
// Axes: an OrientationInterpolator routed to a node's rotation (a Transform) turns that node
// in its parent's axes. Those axes are the file's Y-up world turned by the parents' own
// rotations; the values are re-expressed in the lab's Z-up axes (basis.ts), so the same turns
// happen about the same world directions. A world exported by the lab wraps its bodies in the
// Z-up → Y-up Transform, so its values come back unchanged. An interpolator routed nowhere
// says nothing about axes: its values are read as written.
//
// Orientations: a keyValue (x, y, z, θ) is the rotation by θ (radians, or the file's UNIT
// angle) about (x, y, z), the quaternion [cos θ/2, n sin θ/2] (conventions in
// src/math/types.ts); θ > π keeps its sign (−q's way of writing the same turn). `0 0 0 0` is the
// identity, as players read it; a zero axis with a non-zero angle is refused.
import { t } from '../i18n';
import { fromAxisAngle, IDENTITY, multiply, slerp, type Quat, type Vec3 } from '../math';
import { labFromYUpParent, reexpress } from './basis';
import { sampleCurve } from './gltfImport';
import { expandPrototypes } from './protoExpand';
import { problem, type ImportProblem } from '../text/importProblem';
import { ParseError, quoteToken, type Atom, type GraphField, type GraphNode, type InstanceScope, type SceneGraph } from './sceneGraph';
import { toNumber } from './vrmlSyntax';

interface TrackBase {
  /** The DEF name (inside a prototype instance, the instance's path and the DEF name: Rotor@40.I), or null when the node has none. */
  readonly name: string | null;
  /** Inside a prototype instance: which one, in words; null outside prototypes. */
  readonly scope: string | null;
  /** Line of the node, 1-based. */
  readonly line: number;
  /** The keys as written: fractions of the cycle. */
  readonly fractions: readonly number[];
  /** Seconds per cycle: the routed TimeSensor's cycleInterval, or 1. */
  readonly cycleInterval: number;
  /** DEF name of the TimeSensor routed in, or null. */
  readonly clock: string | null;
  /** Key times in seconds: fraction × cycleInterval. */
  readonly times: readonly number[];
  /** Where value_changed is routed, such as "Body.set_rotation"; null when nowhere. */
  readonly target: string | null;
  /** What is worth knowing about this track alone (its TimeSensor's loop, keys past 0…1), in words. */
  readonly notes: readonly string[];
}

export interface OrientationTrack extends TrackBase {
  readonly kind: 'orientation';
  /** In the lab's axes (see above). */
  readonly values: readonly Quat[];
  /** True when the values were turned from the file's axes into the lab's. */
  readonly reexpressed: boolean;
  /** The Transforms from the world's root to the one it turns (DEF names, or Transform@line); empty when it turns none. */
  readonly chain: readonly string[];
  /** The turned Transform's world orientation over the track (see worldOrientation); null when it turns no Transform. */
  readonly world: (() => WorldOrientation) | null;
}

/**
 * A Transform's world orientation while an interpolator turns it: its parents' rotations
 * composed, root first, W(t) = R_root(t) · … · R_parent(t) · q(t), each parent's rotation that of
 * the interpolator routed to it at the same time (the one on the same TimeSensor when several
 * are; its cycle, looping if it loops; the clocks taken to start together, as at a world's load),
 * or its fixed rotation; in the lab's
 * axes. Sampled at every key time of the chain and between them until slerp is within
 * CUBIC_FIT_RAD of W (a product of slerps is not a slerp).
 */
export interface WorldOrientation {
  readonly times: readonly number[];
  readonly values: readonly Quat[];
  readonly curve: (time: number) => Quat;
  /** The Transforms of the chain that an interpolator turns (the track's own included). */
  readonly animated: readonly string[];
}

export interface PositionTrack extends TrackBase {
  readonly kind: 'position';
  readonly values: readonly Vec3[];
}

/** An interpolator that could not be read (5 keys, 3 values…): listed, skipped, the others still offered. */
export interface BrokenTrack {
  readonly kind: 'broken';
  readonly type: string;
  readonly name: string | null;
  readonly scope: string | null;
  readonly line: number;
  /** What is wrong, and the line where it is. */
  readonly error: string;
  readonly errorLine: number;
  /** The same, as a code and values for the page's language (null where the parser gave text). */
  readonly problem: ImportProblem | null;
}

export type InterpolatorTrack = OrientationTrack | PositionTrack | BrokenTrack;

export interface WorldAnimation {
  readonly tracks: readonly InterpolatorTrack[];
  /** What was read past, in words (node types with counts, fields, statements, ROUTEs). */
  readonly ignored: readonly string[];
  /** Other things worth knowing about the whole file, in words (each track has its own notes). */
  readonly notes: readonly string[];
}

/** A frame this close to the identity (|w| within 1e-12 of 1) is the lab's own axes: nothing to report. */
const SAME_AXES = 1e-12;

const INTERPOLATORS = { OrientationInterpolator: 4, PositionInterpolator: 3 } as const;
type InterpolatorType = keyof typeof INTERPOLATORS;

/** Fields of the nodes read here that are understood (used, or without effect on orientation). */
const KNOWN_FIELDS: Readonly<Record<string, ReadonlySet<string>>> = {
  OrientationInterpolator: new Set(['key', 'keyValue']),
  PositionInterpolator: new Set(['key', 'keyValue']),
  TimeSensor: new Set(['cycleInterval', 'loop', 'enabled']),
  Transform: new Set(['rotation', 'children', 'translation', 'scale', 'scaleOrientation', 'center', 'bboxCenter', 'bboxSize']),
};

function numbers(field: GraphField, what: ImportProblem): { values: number[]; lines: number[] } {
  const values: number[] = [];
  const lines: number[] = [];
  for (const atom of field.atoms) {
    if (atom.kind !== 'number') throw new ParseError(problem('world.number', { got: quoteToken(atom.text) }, { what }), atom.line);
    values.push(toNumber(atom));
    lines.push(atom.line);
  }
  if (field.nodes.length > 0) throw new ParseError(problem('world.numbersNode', {}, { what }), field.line);
  return { values, lines };
}

function single(field: GraphField, what: ImportProblem): number {
  const { values } = numbers(field, what);
  if (values.length !== 1) throw new ParseError(problem('world.single', { count: values.length }, { what }), field.line);
  return values[0]!;
}

function bool(atoms: readonly Atom[]): boolean | null {
  const text = atoms[0]?.text;
  if (text === 'TRUE' || text === 'true') return true;
  if (text === 'FALSE' || text === 'false') return false;
  return null;
}

function rotationOf(node: GraphNode, angleUnit: number): Quat {
  const field = node.fields.get('rotation');
  if (!field) return IDENTITY;
  const { values } = numbers(field, problem('world.what.rotation', { type: node.type }));
  if (values.length !== 4) throw new ParseError(problem('world.rotation', { count: values.length }), field.line);
  const [x, y, z, angle] = values as [number, number, number, number];
  if (x === 0 && y === 0 && z === 0) return IDENTITY;
  return fromAxisAngle({ x, y, z }, angle * angleUnit);
}

function readKeys(node: GraphNode, type: InterpolatorType, angleUnit: number): { fractions: number[]; values: Quat[] | Vec3[] } {
  const keyField = node.fields.get('key');
  const valueField = node.fields.get('keyValue');
  if (!keyField) throw new ParseError(problem('world.noField', { type, field: 'key' }), node.line);
  if (!valueField) throw new ParseError(problem('world.noField', { type, field: 'keyValue' }), node.line);
  const keys = numbers(keyField, problem('world.what.field', { field: 'key' }));
  const keyValues = numbers(valueField, problem('world.what.field', { field: 'keyValue' }));
  const width = INTERPOLATORS[type];
    if (keyValues.values.length % width !== 0) {
    throw new ParseError(
      problem('world.width', { count: keyValues.values.length, kind: type === 'OrientationInterpolator' ? 'rotation' : 'position', width }),
      keyValues.lines[keyValues.lines.length - 1] ?? valueField.line,
    );
  }
  const count = keyValues.values.length / width;
  if (count !== keys.values.length) {
    throw new ParseError(problem('world.counts', { keys: keys.values.length, values: count }), valueField.line);
  }
  for (let i = 1; i < keys.values.length; i++) {
    if (!(keys.values[i]! > keys.values[i - 1]!)) {
      throw new ParseError(problem('world.increase', { n: i + 1, value: keys.values[i]!, previous: i, previousValue: keys.values[i - 1]! }), keys.lines[i] ?? keyField.line);
    }
  }
  const v = keyValues.values;
  if (type === 'PositionInterpolator') {
    return { fractions: keys.values, values: Array.from({ length: count }, (_, i) => ({ x: v[3 * i]!, y: v[3 * i + 1]!, z: v[3 * i + 2]! })) };
  }
  const values = Array.from({ length: count }, (_, i) => {
    const [x, y, z, angle] = [v[4 * i]!, v[4 * i + 1]!, v[4 * i + 2]!, v[4 * i + 3]!];
    // 0 0 0 0: no axis, no angle, the identity to every player.
    if (x === 0 && y === 0 && z === 0 && angle === 0) return IDENTITY;
    if (x === 0 && y === 0 && z === 0) {
      throw new ParseError(problem('world.zeroAxis', { n: i + 1 }), keyValues.lines[4 * i] ?? valueField.line);
    }
    return fromAxisAngle({ x, y, z }, angle * angleUnit);
  });
  return { fractions: keys.values, values };
}

function countLabel(counts: Map<string, number>): string {
  return [...counts]
    .sort((a, b) => b[1] - a[1] || a[0].localeCompare(b[0]))
    .map(([name, n]) => (n === 1 ? name : `${name} ×${n}`))
    .join(', ');
}

/**
 * When a world offers no track, a prototype may say why, at its line: an interpolator inside one
 * that is never instanced, or an EXTERNPROTO (defined in another file, not loaded). Throws if so.
 */
function explainNoTrack(graph: SceneGraph): void {
  const unused = graph.expansion?.unused[0];
  if (unused) {
    throw new ParseError(
      problem('world.uninstanced', { type: unused.interpolator!.type, line: unused.interpolator!.line, keyword: unused.keyword, name: unused.name }),
      unused.line,
    );
  }
  const external = findExternal(graph.prototypes);
  if (external) {
    throw new ParseError(
      problem('world.externalOnly', { keyword: external.keyword, name: external.name }),
      external.line,
    );
  }
}

function findExternal(protos: SceneGraph['prototypes']): SceneGraph['prototypes'][number] | null {
  for (const p of protos) {
    if (p.external) return p;
    const inner = findExternal(p.protos);
    if (inner) return inner;
  }
  return null;
}

/** A node's name for picking, and its instance in words. */
function naming(node: GraphNode): { name: string | null; scope: string | null } {
  const where: InstanceScope | undefined = node.scope;
  if (!where) return { name: node.def, scope: null };
  return { name: node.def ? `${where.path}.${node.def}` : null, scope: where.text };
}

/**
 * One interpolator's track: its keys, timed by the TimeSensor routed in, its values in the lab's
 * axes. Marks the ROUTEs it uses in `used`. Throws ParseError with the line of its first problem.
 */
/** What the world-orientation pass needs of a track: the Transform it turns, its values as written, whether its clock loops. */
interface TrackExtras {
  readonly turned: GraphNode | null;
  readonly raw: readonly Quat[];
  readonly loop: boolean;
}

function readTrack(
  graph: SceneGraph, node: GraphNode, used: Set<number>, parentWorld: (node: GraphNode) => Quat, extras: Map<OrientationTrack, TrackExtras>,
): OrientationTrack | PositionTrack {
  const notes: string[] = [];
  const type = node.type as InterpolatorType;
  const { fractions, values } = readKeys(node, type, graph.angleUnit);
  const { name, scope } = naming(node);
  const label = name ? `${type} ${name}` : t('world.onLine', { type, line: String(node.line) });
  let cycleInterval = 1;
  let clock: string | null = null;
  let target: string | null = null;
  let frame: Quat | null = null;
  let turned: GraphNode | null = null;
  let loops = false;
  graph.routes.forEach((route, index) => {
    const from = route.from ?? graph.defs.get(route.fromNode);
    const to = route.to ?? graph.defs.get(route.toNode);
    if (to === node && route.toField === 'set_fraction' && from?.type === 'TimeSensor' && route.fromField === 'fraction_changed') {
      used.add(index);
      if (clock !== null) {
        notes.push(t('world.twoClocks', { label, clock }));
        return;
      }
      clock = route.fromNode;
      const interval = from.fields.get('cycleInterval');
      cycleInterval = interval ? single(interval, problem('world.what.cycle', { clock })) : 1;
      if (!(cycleInterval > 0)) throw new ParseError(problem('world.cycle', { clock, value: cycleInterval }), interval!.line);
      const loop = from.fields.get('loop');
      loops = loop !== undefined && bool(loop.atoms) === true;
      if (loop && bool(loop.atoms) === false) notes.push(t('world.noLoop', { clock }));
    } else if (to === node && from && /^(set_)?(keyValue|key)$/.test(route.toField)) {
      notes.push(t('world.setsKeys', { from: from.def ? `${from.type} ${from.def}` : t('world.onLine', { type: from.type, line: String(from.line) }), field: route.toField.replace(/^set_/, ''), label, line: String(route.line) }));
    } else if (from === node && route.fromField === 'value_changed' && to) {
      used.add(index);
      if (target !== null) return;
      target = `${route.toNode}.${route.toField}`;
      const field = route.toField.replace(/^set_/, '');
      if (type === 'OrientationInterpolator' && (field === 'rotation' || field === 'orientation')) frame = labFromYUpParent(parentWorld(to));
      if (type === 'OrientationInterpolator' && field === 'rotation' && to.type === 'Transform') turned = to;
    }
  });
  const times = fractions.map((f) => f * cycleInterval);
  if (fractions.some((f) => f < 0 || f > 1) && clock !== null) {
    notes.push(t('world.outside', { label }));
  }
  if (type === 'PositionInterpolator') {
    return { kind: 'position', name, scope, line: node.line, fractions, cycleInterval, clock, times, target, notes, values: values as Vec3[] };
  }
  const quats = values as Quat[];
  const f = frame as Quat | null;
  const track: OrientationTrack = {
    kind: 'orientation', name, scope, line: node.line, fractions, cycleInterval, clock, times, target, notes,
    values: f ? quats.map((q) => reexpress(q, f)) : quats,
    reexpressed: f !== null && Math.abs(Math.abs(f.w) - 1) > SAME_AXES,
    chain: [],
    world: null,
  };
  extras.set(track, { turned, raw: quats, loop: loops });
  return track;
}

/** The animation a world plays. Throws ParseError with the line of the problem when it offers no track. */
export function readAnimation(parsed: SceneGraph): WorldAnimation {
  const graph = expandPrototypes(parsed);
  // Every node once, with its first parent (where it is DEF'd; a USE elsewhere shares it).
  const parent = new Map<GraphNode, GraphNode | null>();
  const order: GraphNode[] = [];
  const stack: [GraphNode, GraphNode | null][] = graph.roots.map((n) => [n, null] as [GraphNode, GraphNode | null]).reverse();
  while (stack.length > 0) {
    const [node, up] = stack.pop()!;
    if (parent.has(node)) continue;
    parent.set(node, up);
    order.push(node);
    for (let i = node.children.length - 1; i >= 0; i--) stack.push([node.children[i]!, node]);
  }

  const ignored: string[] = [];
  const notes: string[] = [];
  const otherNodes = new Map<string, number>();
  const ignoredFields = new Set<string>();
  for (const node of order) {
    const known = KNOWN_FIELDS[node.type];
    if (!known) {
      otherNodes.set(node.type, (otherNodes.get(node.type) ?? 0) + 1);
      continue;
    }
    for (const name of node.fields.keys()) if (!known.has(name)) ignoredFields.add(`${node.type}.${name}`);
  }
  if (otherNodes.size > 0) ignored.push(t('world.otherNodes', { nodes: countLabel(otherNodes) }));
  if (ignoredFields.size > 0) ignored.push(t('world.fields', { fields: [...ignoredFields].join(', ') }));
  ignored.push(...graph.skipped);

  /** The parents' rotations of a node, root first, in the file's Y-up world. */
  const parentWorld = (node: GraphNode): Quat => {
    let q = IDENTITY;
    for (let up = parent.get(node) ?? null; up; up = parent.get(up) ?? null) {
      if (up.type === 'Transform') q = multiply(rotationOf(up, graph.angleUnit), q);
    }
    return q;
  };

  const used = new Set<number>();
  const unusedRoutes: number[] = [];
  const tracks: InterpolatorTrack[] = [];
  const extras = new Map<OrientationTrack, TrackExtras>();
  for (const node of order) {
    if (!(node.type in INTERPOLATORS)) continue;
    try {
      tracks.push(readTrack(graph, node, used, parentWorld, extras));
    } catch (error) {
      if (!(error instanceof ParseError)) throw error;
      tracks.push({ kind: 'broken', type: node.type, ...naming(node), line: node.line, error: error.message, errorLine: error.line, problem: error.problem });
    }
  }
  withWorldOrientations(tracks, extras, parent, graph.angleUnit);
  const readable = tracks.filter((t) => t.kind !== 'broken');
  const broken = tracks.find((t): t is BrokenTrack => t.kind === 'broken');
  // Nothing to offer: the first broken interpolator's error, else why none was found.
  if (readable.length === 0 && broken) throw new ParseError(broken.problem ?? broken.error, broken.errorLine);
  if (readable.length === 0) explainNoTrack(graph);
  const expansion = graph.expansion!;
  for (const p of expansion.unused) {
    ignored.push(t('world.neverInstanced', { type: p.interpolator!.type, line: String(p.interpolator!.line), keyword: p.keyword, name: p.name, protoLine: String(p.line) }));
  }
  for (const [name, count] of expansion.external) {
    ignored.push(t('world.external', { count, name }));
  }
  if (expansion.unknownFields.length > 0) ignored.push(t('world.unknownFields', { fields: expansion.unknownFields.join('; ') }));
  if (expansion.instances.size > 0) notes.push(t('world.expanded', { instances: countLabel(new Map(expansion.instances)) }));
  graph.routes.forEach((route, index) => {
    if (used.has(index)) return;
    const fromKnown = route.from ?? graph.defs.get(route.fromNode);
    const toKnown = route.to ?? graph.defs.get(route.toNode);
    if (!fromKnown || !toKnown) {
      const missing = fromKnown ? route.toNode : route.fromNode;
      ignored.push(t('world.routeMissing', { line: String(route.line), node: missing }));
    } else {
      unusedRoutes.push(route.line);
    }
  });
  if (unusedRoutes.length > 0) {
    ignored.push(t('world.unusedRoutes', { count: unusedRoutes.length, lines: unusedRoutes.join(', ') }));
  }
  return { tracks, ignored, notes };
}

/** A Transform's name in a chain: its DEF name (with its instance's path), or Transform@line. */
function transformName(node: GraphNode): string {
  return naming(node).name ?? `${node.type}@${node.line}`;
}

/** An interpolator's value at time t (s) as a player plays it: its keys slerped the short way, its cycle repeating if its clock loops. */
function playedAt(track: OrientationTrack, raw: readonly Quat[], loop: boolean, time: number): Quat {
  let f = time / track.cycleInterval;
  if (loop && f > 1) f -= Math.floor(f);
  const keys = track.fractions;
  const n = keys.length;
  if (f <= keys[0]!) return raw[0]!;
  if (f >= keys[n - 1]!) return raw[n - 1]!;
  let k = 0;
  while (keys[k + 1]! <= f) k++;
  return slerp(raw[k]!, raw[k + 1]!, (f - keys[k]!) / (keys[k + 1]! - keys[k]!), 'shortest');
}

/** Gives each orientation track that turns a Transform its chain and world orientation (replacing it in `tracks`). */
function withWorldOrientations(
  tracks: InterpolatorTrack[], extras: ReadonlyMap<OrientationTrack, TrackExtras>, parent: ReadonlyMap<GraphNode, GraphNode | null>, angleUnit: number,
): void {
  // Several interpolators may turn one Transform (an H-Anim figure's stand, walk and run): a
  // parent is played by the one on the same TimeSensor, else the first.
  const byTransform = new Map<GraphNode, OrientationTrack[]>();
  for (const [track, extra] of extras) if (extra.turned) byTransform.set(extra.turned, [...(byTransform.get(extra.turned) ?? []), track]);
  const turning = (n: GraphNode, track: OrientationTrack): OrientationTrack | null => {
    const list = byTransform.get(n);
    return list ? list.find((p) => p.clock !== null && p.clock === track.clock) ?? list[0]! : null;
  };
  const toLab = labFromYUpParent(IDENTITY);
  tracks.forEach((track, index) => {
    if (track.kind !== 'orientation') return;
    const own = extras.get(track)!;
    if (!own.turned) return;
    const chain: GraphNode[] = [own.turned];
    for (let up = parent.get(own.turned) ?? null; up; up = parent.get(up) ?? null) if (up.type === 'Transform') chain.unshift(up);
    const world = (): WorldOrientation => {
      const players = chain.map((n) => (n === own.turned ? track : turning(n, track)));
      const statics = chain.map((n) => rotationOf(n, angleUnit));
      const curve = (t: number): Quat => {
        let q = IDENTITY;
        chain.forEach((_, k) => {
          const p = players[k];
          q = multiply(q, p ? playedAt(p, extras.get(p)!.raw, p === track ? false : extras.get(p)!.loop, t) : statics[k]!);
        });
        return reexpress(q, toLab);
      };
      const t0 = track.times[0]!, t1 = track.times[track.times.length - 1]!;
      const keyTimes = new Set<number>(track.times);
      for (const p of players) {
        if (!p || p === track) continue;
        const cycle = p.cycleInterval;
        const loop = extras.get(p)!.loop;
        for (let start = 0; start <= t1; start += cycle) {
          for (const f of p.fractions) {
            const t = start + f * cycle;
            if (t > t0 && t < t1) keyTimes.add(t);
          }
          if (!loop || keyTimes.size > 100_000) break;
        }
      }
      const times = [...keyTimes].sort((a, b) => a - b);
      const out = { times: [times[0]!], values: [curve(times[0]!)] };
      for (let k = 0; k + 1 < times.length; k++) sampleCurve(curve, times[k]!, out.values[out.values.length - 1]!, times[k + 1]!, curve(times[k + 1]!), 0, out);
      return { times: out.times, values: out.values, curve, animated: chain.filter((n, k) => players[k]).map(transformName) };
    };
    tracks[index] = { ...track, chain: chain.map(transformName), world };
  });
}
