// The views in words, for a student who cannot see them: a short description of what each
// view shows now (its live region reads it out when the state settles) and a fuller one on
// demand (its Describe button), for the rig, the S³ view, the stage and the plots; and the
// line said once when playback passes near gimbal lock. Pure: the views call these with
// the state and put the words on the page. Angles in the words are DEGREES.
import { t } from '../i18n';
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
const percent = (u: number): string => `${Math.round(u * 100)} %`;
/** A length ratio: "1.25×". */
const ratio = (r: number): string => `${r.toFixed(2)}×`;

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
  return offDeg < 0.5 ? axis : `${deg(offDeg)} from ${axis}`;
}

/** A line through the origin (an axis to turn about, its sign immaterial): "the y axis", "a direction 11° from the y axis". */
export function lineText(v: Vec3): string {
  const { k, offDeg } = nearestAxis(v);
  const axis = `the ${AXIS_NAMES[k]} axis`;
  return offDeg < 0.5 ? axis : `a direction ${deg(offDeg)} from ${axis}`;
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
  return `the ${RING_NAMES[k]} ring (${ANGLE_NAMES[ring.angle]}, about ${AXIS_NAMES[ring.axis]})`;
}

function rigAngles(rig: RigState): string {
  return ([0, 1, 2] as const).map((i) => `${ANGLE_NAMES[i]} ${fmt(rig.angles[i], 1)}°`).join(', ');
}

/** What the rings can and cannot do now: aligned rings and the lost (or weakest) axis. */
function rigAlignment(rig: RigState): string {
  const weak = lineText(rig.measure.weakAxis);
  if (rig.locked) {
    return `Locked: ${ringName(rig, 0)} and ${ringName(rig, 2)} turn about the same axis, so only ${combinationText(rig.measure.combination)} counts; the body cannot turn about ${weak} now.`;
  }
  const gap = ringGapDeg(rig);
  if (gap < NEAR_LOCK_DEG) {
    return `Nearly locked: the outer and inner ring axes are ${fmt(gap, 1)}° from lining up; turning the body about ${weak} needs fast ring turns.`;
  }
  return `No two rings line up: the outer and inner ring axes are ${deg(gap)} from it; the body turns least easily about ${weak}.`;
}

/** The rig's live description: the three angles, which rings line up, which axis is lost. */
export function rigLive(rig: RigState): string {
  return `Rig, ${rig.frame} ${rig.order}: ${rigAngles(rig)}. ${rigAlignment(rig)}`;
}

/** The rig described in full: every ring, its axis and angle, and the lock. */
export function rigFull(rig: RigState): string {
  const rings = ([0, 1, 2] as const).map((k) => {
    const ring = rig.rings[k];
    return `${ringName(rig, k)} at ${fmt(rig.angles[ring.angle], 1)}°`;
  });
  return (
    `The gimbal rig nests three rings for ${rig.frame} ${rig.order}: ${rings.join('; ')}; the body rides on the inner ring. ` +
    `${rigAlignment(rig)} Lock comes at ${singularText(rig.order)}; the lock gauge reads ${Math.round(rig.measure.span * 100)} %.`
  );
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
  return `Passing near gimbal lock at ${fmtSeconds(time)}: b is ${fmt(rig.angles[1], 1)}°, the outer and inner rings ${fmt(ringGapDeg(rig), 1)}° from lining up.`;
}

// ---------------------------------------------------------------------------------------
// Where the playhead is, for every view

function playheadText(scene: Scene, time: number): string {
  const keys = scene.keyframes;
  const at = keys.findIndex((key) => Math.abs(key.time - time) < 1e-9);
  if (at >= 0) return `at K${at + 1} (${fmtSeconds(time)})`;
  const segment = keySegment(keys, time);
  if (!segment) return `at ${fmtSeconds(time)}`;
  return `between K${segment.index + 1} and K${segment.index + 2}, ${percent(segment.u)} of the way (${fmtSeconds(time)})`;
}

/** The key-to-key segment that contains a time, in words ("from K1 to K2"). */
function segmentAt(scene: Scene, time: number): string {
  const segment = keySegment(scene.keyframes, time);
  const i = segment ? segment.index : time <= scene.keyframes[0]!.time ? 0 : scene.keyframes.length - 2;
  return `from K${i + 1} to K${i + 2}`;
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
  if (geodesic < 1e-9) return `${name} stays at one point`;
  const r = length / geodesic;
  if (r < 1.005) return `${name} runs along the great-circle arcs from key to key, ${degOf(length)} of turning, the shortest way`;
  const worst = segmentDetours(scene, method).reduce((a, b) => (b.ratio > a.ratio ? b : a));
  return (
    `${name} turns ${degOf(length)}, a detour of ${ratio(r)} the shortest way; ` +
    `it strays most from K${worst.index + 1} to K${worst.index + 2} (${ratio(worst.ratio)} that arc)`
  );
}

/** With more keys than this, their distances are summed up as a range, not listed. */
const MAX_LISTED_GAPS = 6;

/** How far apart the successive keys are, as the turns from one to the next. */
function keyGaps(scene: Scene): string {
  const keys = scene.keyframes;
  const gaps = keys.slice(1).map((key, i) => angleBetween(keys[i]!.q, key.q));
  if (gaps.length > MAX_LISTED_GAPS) {
    return `from key to key the body turns between ${degOf(Math.min(...gaps))} and ${degOf(Math.max(...gaps))}`;
  }
  return `from key to key the body turns ${gaps.map((g, i) => `${degOf(g)} (K${i + 1} to K${i + 2})`).join(', ')}`;
}

/** Where the playheads are in the projection: how far each is turned from the identity (the centre). */
function sphereHeads(scene: Scene, time: number): string {
  const identity: Quat = { w: 1, x: 0, y: 0, z: 0 };
  const [m0, m1] = scene.compare;
  const q0 = orientationAtPlayhead(scene, m0, time);
  const q1 = orientationAtPlayhead(scene, m1, time);
  return (
    `The playhead is ${playheadText(scene, time)}; there ${METHOD_LABELS[m0]} is turned ${degOf(angleBetween(identity, q0))} from the identity (the centre), ` +
    `${METHOD_LABELS[m1]} ${degOf(angleBetween(identity, q1))}, the two ${degOf(angleBetween(q0, q1))} apart`
  );
}

/** Where the two paths part most. */
function sphereApart(scene: Scene): string {
  const [m0, m1] = scene.compare;
  const apart = largestSeparation(samplePath(scene, m0), samplePath(scene, m1));
  if (apart.angle / DEG < 0.5) return 'The two paths run together all the way.';
  return `The two paths part most ${segmentAt(scene, apart.time)}: ${degOf(apart.angle)} apart at ${fmtSeconds(apart.time)}.`;
}

export function sphereLive(scene: Scene, time: number): string {
  const [m0, m1] = scene.compare;
  const detour = (m: Method) => pathLength(samplePath(scene, m)) / Math.max(1e-9, geodesicTotal(scene));
  return (
    `S³: ${scene.keyframes.length} keys; ${keyGaps(scene)}. ${sphereHeads(scene, time)}. ` +
    `Path lengths against the shortest way: ${METHOD_LABELS[m0]} ${ratio(detour(m0))}, ${METHOD_LABELS[m1]} ${ratio(detour(m1))}.`
  );
}

export function sphereFull(scene: Scene, time: number, mode: SphereMode, antipodes: boolean): string {
  const [m0, m1] = scene.compare;
  const projection =
    mode === 'stereographic'
      ? 'The S³ view projects unit quaternions stereographically from −1: the identity is at the centre, 180° turns lie on the unit sphere and a great circle of S³ (a SLERP arc) shows as a circle or a line.'
      : 'The S³ view shows the w ≥ 0 ball: the identity at the centre, 180° turns on its rim.';
  return (
    `${projection} ${scene.keyframes.length} keyframes, K1 to K${scene.keyframes.length}; ${keyGaps(scene)}. ` +
    `${pathText(scene, m0)}. ${pathText(scene, m1)}. ${sphereApart(scene)} ${sphereHeads(scene, time)}. ` +
    `Antipodes −q are ${antipodes ? 'shown, faint' : 'hidden'}.`
  );
}

// ---------------------------------------------------------------------------------------
// The stage

/** A nose direction as heading and elevation: "35° up, heading 90° (from +x towards +y), nearest +y". */
export function noseText(v: Vec3): string {
  const n = Math.hypot(v.x, v.y, v.z);
  const elevation = Math.asin(Math.max(-1, Math.min(1, v.z / n))) / DEG;
  const level = Math.abs(elevation) < 0.5 ? 'level' : `${deg(Math.abs(elevation))} ${elevation > 0 ? 'up' : 'down'}`;
  const heading = Math.hypot(v.x, v.y) / n < 1e-3 ? '' : `, heading ${deg(Math.atan2(v.y, v.x) / DEG)}`;
  return `${level}${heading} (${directionText(v)})`;
}

function noses(scene: Scene, time: number, nose: Vec3): [string, string] {
  return scene.compare.map((m) => `${METHOD_LABELS[m]}: nose ${noseText(rotate(orientationAtPlayhead(scene, m, time), nose))}`) as [string, string];
}

export function stageLive(scene: Scene, time: number, nose: Vec3): string {
  const [m0, m1] = scene.compare;
  const apart = angleBetween(orientationAtPlayhead(scene, m0, time), orientationAtPlayhead(scene, m1, time));
  const [n0, n1] = noses(scene, time, nose);
  return `Stage ${playheadText(scene, time)}: ${n0}; ${n1}; the bodies are ${degOf(apart)} apart.`;
}

export function stageFull(scene: Scene, time: number, nose: Vec3, layout: 'side' | 'overlay'): string {
  const [m0, m1] = scene.compare;
  const a = samplePath(scene, m0);
  const b = samplePath(scene, m1);
  const apart = largestSeparation(a, b);
  return (
    `The stage shows two airplanes, ${METHOD_LABELS[m0]} (${colorName(m0)}) and ${METHOD_LABELS[m1]} (${colorName(m1)}), ` +
    `${layout === 'side' ? 'side by side' : `overlaid with ${METHOD_LABELS[m1]} as a ghost`}; heading is measured from +x towards +y, z is up. ` +
    `${stageLive(scene, time, nose)} Over the whole animation ${METHOD_LABELS[m0]} turns ${degOf(pathLength(a))} and ${METHOD_LABELS[m1]} ${degOf(pathLength(b))} ` +
    `(the shortest way is ${degOf(geodesicTotal(scene))}); they are furthest apart, ${degOf(apart.angle)}, at ${fmtSeconds(apart.time)}.`
  );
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
  if (gap.value / DEG < 0.5) return 'The two speeds are the same all the way.';
  return `The speeds differ most at ${fmtSeconds(gap.time)} (${segmentAt(scene, gap.time)}), by ${speedText(gap.value)}.`;
}

export function plotsLive(scene: Scene, time: number): string {
  const { times, values } = speeds(scene);
  const i = Math.max(0, Math.min(times.length - 1, nearestSampleIndex(scene, time) - 1));
  const parts = scene.compare.map((m, k) => {
    const peak = peakOf(times, values[k]!);
    const low = Math.min(...values[k]!);
    const shape = peak.value - low < 0.5 * DEG ? `steady at ${speedText(peak.value)}` : `peaks at ${speedText(peak.value)} at ${fmtSeconds(peak.time)}`;
    return `${METHOD_LABELS[m]} ${shape}, now ${speedText(values[k]![i]!)}`;
  });
  return `Plots, playhead ${playheadText(scene, time)}: ${parts.join('; ')}. ${speedGap(scene)}`;
}

export function plotsFull(scene: Scene, time: number): string {
  const [m0] = scene.compare;
  const spans = lockSpansOf(scene, m0);
  const who = m0 === 'euler' ? 'The interpolated Euler angles' : `${METHOD_LABELS[m0]}'s Euler angles`;
  const lock = spans.length
    ? `${who} come near gimbal lock (b within ${NEAR_LOCK_DEG}° of ${singularText(scene.order).replaceAll('b = ', '')}) ` +
      spans.map((s) => `from ${fmtSeconds(s.start)} to ${fmtSeconds(s.end)}, closest ${fmt(s.closestDeg, 1)}° at ${fmtSeconds(s.at)}`).join('; ') + '.'
    : `${who} stay clear of gimbal lock.`;
  const times = sampleTimes(scene);
  return (
    `Two plots against time from ${fmtSeconds(times[0]!)} to ${fmtSeconds(times[times.length - 1]!)}: the angular speed |ω| of both methods, ` +
    `and their three ${scene.frame} ${scene.order} Euler angles; ${METHOD_LABELS[scene.compare[1]]} is dashed. ${plotsLive(scene, time)} ${lock}`
  );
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
