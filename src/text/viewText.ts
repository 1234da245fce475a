// The views in words, for a student who cannot see them: a short description of what each
// view shows now (its live region reads it out when the state settles) and a fuller one on
// demand (its Describe button), for the rig, the S³ view, the stage and the plots; and the
// line said once when playback passes near gimbal lock. Pure: the views call these with
// the state and put the words on the page. Angles in the words are DEGREES.
import { listSeparator, t } from '../i18n';
import { angleBetween, keySegment, rotate, type Method, type Quat, type Vec3 } from '../math';
import { NEAR_LOCK_DEG } from '../model/lockSpans';
import { angularSpeed, geodesicTotal, largestSeparation, lockSpansOf, nearestSampleIndex, pathLength, samplePath, sampleTimes } from '../model/paths';
import { ANGLE_NAMES, AXIS_NAMES, RING_NAMES } from '../model/rigRings';
import type { RigState } from '../model/rigState';
import { orientationAtPlayhead } from '../model/sampling';
import { DEG, type Scene } from '../model/scene';
import type { SphereMode } from '../model/store';
import { fmt, fmtSeconds } from './format';
import { colorName, METHOD_LABELS } from './methods';
import { combinationText, singularText } from './rigText';

/** Whole degrees with a true minus: "−30°". */
const deg = (degrees: number): string => `${fmt(degrees, 0)}°`;
const degOf = (rad: number): string => deg(rad / DEG);
/** A length ratio: "1.25×" ("1,25×" in Spanish). */
const ratio = (r: number): string => `${fmt(r, 2)}×`;
/** The frame and order as the page's language writes them: "intrinsic XYZ", "XYZ intrínseco". */
const frameOrder = (frame: string, order: string): string => t('order.caption', { frame, order });

function nearestAxis(v: Vec3): { k: 0 | 1 | 2; negative: boolean; offDeg: number } {
  const parts = [v.x, v.y, v.z];
  let k: 0 | 1 | 2 = 0;
  for (const i of [1, 2] as const) if (Math.abs(parts[i]!) > Math.abs(parts[k]!)) k = i;
  const offDeg = Math.acos(Math.min(1, Math.abs(parts[k]!) / Math.hypot(v.x, v.y, v.z))) / DEG;
  return { k, negative: parts[k]! < 0, offDeg };
}

/** A unit direction in words: its nearest world axis (signed), and how far off it is: "+y", "11° from +y". */
export function directionText(v: Vec3): string {
  const { k, negative, offDeg } = nearestAxis(v);
  const axis = `${negative ? '−' : '+'}${AXIS_NAMES[k]}`;
  return offDeg < 0.5 ? axis : t('words.fromAxis', { angle: deg(offDeg), axis });
}

/** A line through the origin (an axis to turn about, its sign immaterial): "the y axis", "a direction 11° from the y axis". */
export function lineText(v: Vec3): string {
  const { k, offDeg } = nearestAxis(v);
  const axis = AXIS_NAMES[k];
  return offDeg < 0.5 ? t('words.line.axis', { axis }) : t('words.line.near', { angle: deg(offDeg), axis });
}

// ---------------------------------------------------------------------------------------
// The rig

/** The angle (degrees) between the outer and the inner ring's axes, up to their sign: 0 in lock. */
export function ringGapDeg(rig: RigState): number {
  // span = |u_outer ∓ u_inner| / √2 = √2 sin(θ/2): accurate next to the lock, unlike acos.
  return (2 * Math.asin(Math.min(1, rig.measure.span / Math.SQRT2))) / DEG;
}

function ringName(rig: RigState, k: 0 | 1 | 2): string {
  const ring = rig.rings[k];
  return t('words.rig.ring', { ring: String(k), angle: ANGLE_NAMES[ring.angle], axis: AXIS_NAMES[ring.axis] });
}

function rigAngles(rig: RigState): string {
  return ([0, 1, 2] as const).map((i) => `${ANGLE_NAMES[i]} ${fmt(rig.angles[i], 1)}°`).join(`${listSeparator()} `);
}

/** What the rings can and cannot do now: aligned rings and the lost (or weakest) axis. */
function rigAlignment(rig: RigState): string {
  const weak = lineText(rig.measure.weakAxis);
  if (rig.locked) {
    return t('words.rig.locked', { outer: ringName(rig, 0), inner: ringName(rig, 2), combination: combinationText(rig.measure.combination), weak });
  }
  const gap = ringGapDeg(rig);
  if (gap < NEAR_LOCK_DEG) return t('words.rig.nearlyLocked', { gap: `${fmt(gap, 1)}°`, weak });
  return t('words.rig.free', { gap: deg(gap), weak });
}

/** The rig's live description: the three angles, which rings line up, which axis is lost. */
export function rigLive(rig: RigState): string {
  return t('words.rig.live', { frameOrder: frameOrder(rig.frame, rig.order), angles: rigAngles(rig), alignment: rigAlignment(rig) });
}

/** The rig described in full: every ring, its axis and angle, and the lock. */
export function rigFull(rig: RigState): string {
  const rings = ([0, 1, 2] as const).map((k) => {
    const ring = rig.rings[k];
    return t('words.rig.ringAt', { ring: ringName(rig, k), angle: `${fmt(rig.angles[ring.angle], 1)}°` });
  });
  return t('words.rig.full', {
    frameOrder: frameOrder(rig.frame, rig.order), rings: rings.join('; '), alignment: rigAlignment(rig),
    singular: singularText(rig.order), gauge: fmt(Math.round(rig.measure.span * 100), 0),
  });
}

// ---------------------------------------------------------------------------------------
// Passing near the lock while playing: said once per pass

/** Hysteresis: a pass ends only when the rings are this much further apart than NEAR_LOCK_DEG. */
const LOCK_PASS_EXIT_DEG = 2;

/** One step of the near-lock watch: `entered` is true on the step a new pass begins. */
export function lockPassStep(wasNear: boolean, gapDeg: number): { near: boolean; entered: boolean } {
  const near = wasNear ? gapDeg < NEAR_LOCK_DEG + LOCK_PASS_EXIT_DEG : gapDeg < NEAR_LOCK_DEG;
  return { near, entered: near && !wasNear };
}

export function lockPassText(rig: RigState, time: number): string {
  return t('words.lockPass', { time: fmtSeconds(time), b: `${fmt(rig.angles[1], 1)}°`, gap: `${fmt(ringGapDeg(rig), 1)}°` });
}

// ---------------------------------------------------------------------------------------
// Where the playhead is, for every view

function playheadText(scene: Scene, time: number): string {
  const keys = scene.keyframes;
  const at = keys.findIndex((key) => Math.abs(key.time - time) < 1e-9);
  if (at >= 0) return t('words.at.key', { n: at + 1, time: fmtSeconds(time) });
  const segment = keySegment(keys, time);
  if (!segment) return t('words.at.time', { time: fmtSeconds(time) });
  return t('words.at.between', { a: segment.index + 1, b: segment.index + 2, percent: Math.round(segment.u * 100), time: fmtSeconds(time) });
}

/** The key-to-key segment that contains a time, in words ("from K1 to K2"). */
function segmentAt(scene: Scene, time: number): string {
  const segment = keySegment(scene.keyframes, time);
  const i = segment ? segment.index : time <= scene.keyframes[0]!.time ? 0 : scene.keyframes.length - 2;
  return t('words.segment', { a: i + 1, b: i + 2 });
}

// ---------------------------------------------------------------------------------------
// The S³ view

interface SegmentDetour {
  readonly index: number;
  readonly ratio: number;
}

/** Path length over the geodesic, per key-to-key segment (1 where a segment does not turn). */
function segmentDetours(scene: Scene, method: Method): SegmentDetour[] {
  const path = samplePath(scene, method);
  const perSegment = (path.times.length - 1) / (scene.keyframes.length - 1);
  return scene.keyframes.slice(1).map((key, i) => {
    let length = 0;
    for (let j = i * perSegment + 1; j <= (i + 1) * perSegment; j++) length += angleBetween(path.quats[j - 1]!, path.quats[j]!);
    const geodesic = angleBetween(scene.keyframes[i]!.q, key.q);
    return { index: i, ratio: geodesic < 1e-9 ? 1 : length / geodesic };
  });
}

/** One method's path against the geodesic: its length ratio and its largest detour. */
function pathText(scene: Scene, method: Method): string {
  const geodesic = geodesicTotal(scene);
  const length = pathLength(samplePath(scene, method));
  const name = `${METHOD_LABELS[method]} (${colorName(method)})`;
  if (geodesic < 1e-9) return t('words.sphere.still', { name });
  const r = length / geodesic;
  if (r < 1.005) return t('words.sphere.geodesic', { name, length: degOf(length) });
  const worst = segmentDetours(scene, method).reduce((a, b) => (b.ratio > a.ratio ? b : a));
  return t('words.sphere.detour', { name, length: degOf(length), ratio: ratio(r), a: worst.index + 1, b: worst.index + 2, worst: ratio(worst.ratio) });
}

/** With more keys than this, their distances are summed up as a range, not listed. */
const MAX_LISTED_GAPS = 6;

/** How far apart the successive keys are, as the turns from one to the next. */
function keyGaps(scene: Scene): string {
  const keys = scene.keyframes;
  const gaps = keys.slice(1).map((key, i) => angleBetween(keys[i]!.q, key.q));
  if (gaps.length > MAX_LISTED_GAPS) {
    return t('words.sphere.gapRange', { min: degOf(Math.min(...gaps)), max: degOf(Math.max(...gaps)) });
  }
  return t('words.sphere.gaps', { gaps: gaps.map((g, i) => t('words.sphere.gap', { angle: degOf(g), a: i + 1, b: i + 2 })).join(', ') });
}

/** Where the playheads are in the projection: how far each is turned from the identity (the centre). */
function sphereHeads(scene: Scene, time: number): string {
  const identity: Quat = { w: 1, x: 0, y: 0, z: 0 };
  const [m0, m1] = scene.compare;
  const q0 = orientationAtPlayhead(scene, m0, time);
  const q1 = orientationAtPlayhead(scene, m1, time);
  return t('words.sphere.heads', {
    at: playheadText(scene, time), first: METHOD_LABELS[m0], firstAngle: degOf(angleBetween(identity, q0)),
    second: METHOD_LABELS[m1], secondAngle: degOf(angleBetween(identity, q1)), apart: degOf(angleBetween(q0, q1)),
  });
}

/** Where the two paths part most. */
function sphereApart(scene: Scene): string {
  const [m0, m1] = scene.compare;
  const apart = largestSeparation(samplePath(scene, m0), samplePath(scene, m1));
  if (apart.angle / DEG < 0.5) return t('words.sphere.together');
  return t('words.sphere.apart', { segment: segmentAt(scene, apart.time), angle: degOf(apart.angle), time: fmtSeconds(apart.time) });
}

export function sphereLive(scene: Scene, time: number): string {
  const [m0, m1] = scene.compare;
  const detour = (m: Method) => pathLength(samplePath(scene, m)) / Math.max(1e-9, geodesicTotal(scene));
  return t('words.sphere.live', {
    count: scene.keyframes.length, gaps: keyGaps(scene), heads: sphereHeads(scene, time),
    first: METHOD_LABELS[m0], firstRatio: ratio(detour(m0)), second: METHOD_LABELS[m1], secondRatio: ratio(detour(m1)),
  });
}

export function sphereFull(scene: Scene, time: number, mode: SphereMode, antipodes: boolean): string {
  const [m0, m1] = scene.compare;
  return t('words.sphere.full', {
    mode: mode === 'stereographic' ? 'stereographic' : 'ball', count: scene.keyframes.length, gaps: keyGaps(scene),
    firstPath: pathText(scene, m0), secondPath: pathText(scene, m1), apart: sphereApart(scene), heads: sphereHeads(scene, time),
    antipodes: antipodes ? 'yes' : 'no',
  });
}

// ---------------------------------------------------------------------------------------
// The stage

/** A nose direction as heading and elevation: "35° up, heading 90° (from +x towards +y), nearest +y". */
export function noseText(v: Vec3): string {
  const n = Math.hypot(v.x, v.y, v.z);
  const elevation = Math.asin(Math.max(-1, Math.min(1, v.z / n))) / DEG;
  const level = t('words.nose.elevation', { dir: Math.abs(elevation) < 0.5 ? 'level' : elevation > 0 ? 'up' : 'down', angle: deg(Math.abs(elevation)) });
  const direction = directionText(v);
  if (Math.hypot(v.x, v.y) / n < 1e-3) return t('words.nose.vertical', { elevation: level, direction });
  return t('words.nose.heading', { elevation: level, heading: deg(Math.atan2(v.y, v.x) / DEG), direction });
}

function noses(scene: Scene, time: number, nose: Vec3): [string, string] {
  return scene.compare.map((m) => t('words.stage.nose', { method: METHOD_LABELS[m], nose: noseText(rotate(orientationAtPlayhead(scene, m, time), nose)) })) as [string, string];
}

export function stageLive(scene: Scene, time: number, nose: Vec3): string {
  const [m0, m1] = scene.compare;
  const apart = angleBetween(orientationAtPlayhead(scene, m0, time), orientationAtPlayhead(scene, m1, time));
  const [n0, n1] = noses(scene, time, nose);
  return t('words.stage.live', { at: playheadText(scene, time), first: n0, second: n1, apart: degOf(apart) });
}

export function stageFull(scene: Scene, time: number, nose: Vec3, layout: 'side' | 'overlay'): string {
  const [m0, m1] = scene.compare;
  const a = samplePath(scene, m0);
  const b = samplePath(scene, m1);
  const apart = largestSeparation(a, b);
  return t('words.stage.full', {
    first: METHOD_LABELS[m0], firstColor: colorName(m0), second: METHOD_LABELS[m1], secondColor: colorName(m1),
    layout: layout === 'side' ? 'side' : 'overlay', live: stageLive(scene, time, nose),
    firstTurns: degOf(pathLength(a)), secondTurns: degOf(pathLength(b)), shortest: degOf(geodesicTotal(scene)),
    apart: degOf(apart.angle), time: fmtSeconds(apart.time),
  });
}

// ---------------------------------------------------------------------------------------
// The plots

interface Peak {
  readonly value: number;
  readonly time: number;
}

function peakOf(times: Float64Array, values: ArrayLike<number>): Peak {
  let best = 0;
  for (let i = 1; i < values.length; i++) if (values[i]! > values[best]!) best = i;
  return { value: values[best] ?? 0, time: times[best] ?? 0 };
}

function speeds(scene: Scene): { times: Float64Array; values: [Float64Array, Float64Array] } {
  const [s0, s1] = scene.compare.map((m) => angularSpeed(samplePath(scene, m)));
  return { times: s0!.times, values: [s0!.radPerSecond, s1!.radPerSecond] };
}

const speedText = (radPerSecond: number): string => `${fmt(radPerSecond / DEG, 0)}°/s`;

/** Where the two speeds differ most. */
function speedGap(scene: Scene): string {
  const { times, values } = speeds(scene);
  const gaps = values[0].map((v, i) => Math.abs(v - values[1][i]!));
  const gap = peakOf(times, gaps);
  if (gap.value / DEG < 0.5) return t('words.plots.same');
  return t('words.plots.differ', { time: fmtSeconds(gap.time), segment: segmentAt(scene, gap.time), speed: speedText(gap.value) });
}

export function plotsLive(scene: Scene, time: number): string {
  const { times, values } = speeds(scene);
  const i = Math.max(0, Math.min(times.length - 1, nearestSampleIndex(scene, time) - 1));
  const parts = scene.compare.map((m, k) => {
    const peak = peakOf(times, values[k]!);
    const low = Math.min(...values[k]!);
    const steady = peak.value - low < 0.5 * DEG;
    return t('words.plots.speed', {
      method: METHOD_LABELS[m], shape: steady ? 'steady' : 'peaks', peak: speedText(peak.value), time: fmtSeconds(peak.time), now: speedText(values[k]![i]!),
    });
  });
  return t('words.plots.live', { at: playheadText(scene, time), parts: parts.join('; '), gap: speedGap(scene) });
}

export function plotsFull(scene: Scene, time: number): string {
  const [m0] = scene.compare;
  const spans = lockSpansOf(scene, m0);
  const who = { euler: m0 === 'euler' ? 'yes' : 'no', method: METHOD_LABELS[m0] };
  const lock = spans.length
    ? t('words.plots.nearLock', {
      ...who, degrees: NEAR_LOCK_DEG, singular: singularText(scene.order).replaceAll('b = ', ''),
      spans: spans.map((s) => t('words.plots.span', { start: fmtSeconds(s.start), end: fmtSeconds(s.end), closest: `${fmt(s.closestDeg, 1)}°`, at: fmtSeconds(s.at) })).join('; '),
    })
    : t('words.plots.clear', who);
  const times = sampleTimes(scene);
  return t('words.plots.full', {
    from: fmtSeconds(times[0]!), to: fmtSeconds(times[times.length - 1]!), frameOrder: frameOrder(scene.frame, scene.order),
    dashed: METHOD_LABELS[scene.compare[1]], live: plotsLive(scene, time), lock,
  });
}

// ---------------------------------------------------------------------------------------
// The words on the views' own controls

export type ViewName = 'rig' | 'sphere' | 'stage' | 'plots';

/** The Describe button (its visible text, its accessible name) and the region of the full description. */
export function describeWords(view: ViewName): { text: string; label: string; region: string } {
  return { text: t('view.describe'), label: t('view.describeLabel', { view }), region: t('view.describeRegion', { view }) };
}

/** The S³ legend's fold button. */
export const LEGEND_TOGGLE = {
  get text() {
    return t('sphere.legendToggle');
  },
  get label() {
    return t('sphere.legendToggleLabel');
  },
};

/** The accessible name of the keyboard control of rig ring k: "Outer ring a, about x". */
export function ringSliderName(rig: RigState, k: 0 | 1 | 2): string {
  const ring = rig.rings[k];
  const ringName = RING_NAMES[k];
  return t('rig.ringSlider', { ring: String(k), angle: ANGLE_NAMES[ring.angle], axis: AXIS_NAMES[ring.axis] });
}

/** How to turn a ring from the keyboard (the rig's ring controls' description). */
export const RING_KEYS_HINT = t('rig.ringKeys');

/** At most this many runs are written out in a merged label; the rest are counted. */
const MAX_LABEL_RUNS = 3;

/**
 * One label for several keys whose marks coincide on screen: runs of consecutive keys as
 * ranges ("K1–K3, K5"), the rest counted ("K1, K3, K5 and 4 more"). Indices from 0.
 */
export function keyRunsLabel(prefix: string, indices: readonly number[]): string {
  const sorted = [...new Set(indices)].sort((a, b) => a - b);
  const runs: [number, number][] = [];
  for (const i of sorted) {
    const last = runs[runs.length - 1];
    if (last && i === last[1] + 1) last[1] = i;
    else runs.push([i, i]);
  }
  const name = ([a, b]: [number, number]) => (a === b ? `${prefix}${a + 1}` : `${prefix}${a + 1}${b === a + 1 ? ', ' : '–'}${prefix}${b + 1}`);
  const shown = runs.slice(0, MAX_LABEL_RUNS).map(name).join(', ');
  const rest = runs.slice(MAX_LABEL_RUNS).reduce((n, [a, b]) => n + b - a + 1, 0);
  return rest > 0 ? t('view.moreKeys', { shown, rest }) : shown;
}
