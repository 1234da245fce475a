// Whole-path sampling for the views and plots: each method's orientation on one shared
// grid of times over the key range, and what can be measured on it (angular speed, the
// rotation angle travelled, the geodesic total, how far apart two methods get, the nose-tip
// trace). Every orientation comes from orientationAt (sampling.ts), so what is drawn is what
// window.gimbalLab.sample reports. Angles are radians here; the views convert to degrees.
// Results are cached per scene object: scenes are immutable, so a new scene means new paths.
import { angleBetween, keySegment, rotate, type Method, type Quat, type Vec3 } from '../math';
import { nearLockSpans, type LockSpan } from './lockSpans';
import { eulerOf, orientationAt } from './sampling';
import type { Scene } from './scene';

/** Samples per key-to-key segment: smooth curves at a view's size, cheap to rebuild on every edit. */
export const SAMPLES_PER_SEGMENT = 64;
/** With many keys the segments get fewer samples, so a rebuild (on every edit of a drag) stays quick. */
export const MAX_PATH_SAMPLES = 1024;
/** Even a long imported track keeps this many samples per segment (its segments are short ones). */
export const MIN_SAMPLES_PER_SEGMENT = 4;

/** The samples per segment the views use for this scene: SAMPLES_PER_SEGMENT unless the keys are many. */
export function samplesPerSegmentOf(scene: Scene): number {
  const segments = Math.max(1, scene.keyframes.length - 1);
  return Math.max(MIN_SAMPLES_PER_SEGMENT, Math.min(SAMPLES_PER_SEGMENT, Math.floor(MAX_PATH_SAMPLES / segments)));
}

export interface PathSamples {
  readonly method: Method;
  /** Seconds, increasing; the keys' times are among them (every samplesPerSegment-th). */
  readonly times: Float64Array;
  /** Orientation at each time, exactly as orientationAt returns it (sign included). */
  readonly quats: readonly Quat[];
}

export interface SpeedSeries {
  /** Midpoints of successive sample times, seconds. */
  readonly times: Float64Array;
  /** Average angular speed |ω| over each interval, radians per second. */
  readonly radPerSecond: Float64Array;
}

type Cache = Map<string, unknown>;
const caches = new WeakMap<Scene, Cache>();

function cached<T>(scene: Scene, key: string, compute: () => T): T {
  let cache = caches.get(scene);
  if (!cache) {
    cache = new Map();
    caches.set(scene, cache);
  }
  if (cache.has(key)) return cache.get(key) as T;
  const value = compute();
  cache.set(key, value);
  return value;
}

function checkSamplesPerSegment(samplesPerSegment: number): void {
  if (!Number.isInteger(samplesPerSegment) || samplesPerSegment < 1) {
    throw new RangeError(`samplesPerSegment must be a positive integer, got ${samplesPerSegment}`);
  }
}

/** The shared grid: each segment split into samplesPerSegment equal steps, keys included. */
export function sampleTimes(scene: Scene, samplesPerSegment: number = samplesPerSegmentOf(scene)): Float64Array {
  checkSamplesPerSegment(samplesPerSegment);
  return cached(scene, `times:${samplesPerSegment}`, () => {
    const keys = scene.keyframes;
    const segments = keys.length - 1;
    const times = new Float64Array(segments * samplesPerSegment + 1);
    for (let s = 0; s < segments; s++) {
      const t0 = keys[s]!.time;
      const t1 = keys[s + 1]!.time;
      for (let j = 0; j < samplesPerSegment; j++) times[s * samplesPerSegment + j] = t0 + ((t1 - t0) * j) / samplesPerSegment;
    }
    times[segments * samplesPerSegment] = keys[segments]!.time;
    return times;
  });
}

/** The index of the grid sample nearest `time` (sampleTimes' grid: equal steps within each segment). */
export function nearestSampleIndex(scene: Scene, time: number, samplesPerSegment: number = samplesPerSegmentOf(scene)): number {
  const keys = scene.keyframes;
  const segment = keySegment(keys, time);
  if (!segment) return time <= keys[0]!.time ? 0 : (keys.length - 1) * samplesPerSegment;
  return segment.index * samplesPerSegment + Math.round(segment.u * samplesPerSegment);
}

export function samplePath(scene: Scene, method: Method, samplesPerSegment: number = samplesPerSegmentOf(scene)): PathSamples {
  const times = sampleTimes(scene, samplesPerSegment);
  return cached(scene, `path:${method}:${samplesPerSegment}`, () => ({
    method,
    times,
    quats: Array.from(times, (t) => orientationAt(scene, method, t)),
  }));
}

/**
 * |ω| from successive samples: the rotation angle between neighbours over their time step.
 * Over a SLERP segment the samples are equally spaced on a great circle, so the series is
 * exactly constant there; it jumps at keys where the segment's speed changes.
 */
export function angularSpeed(path: PathSamples): SpeedSeries {
  const n = path.times.length - 1;
  const times = new Float64Array(n);
  const radPerSecond = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const t0 = path.times[i]!;
    const t1 = path.times[i + 1]!;
    times[i] = (t0 + t1) / 2;
    radPerSecond[i] = angleBetween(path.quats[i]!, path.quats[i + 1]!) / (t1 - t0);
  }
  return { times, radPerSecond };
}

/** The rotation angle travelled along the path (radians): the integral of |ω| dt. */
export function pathLength(path: PathSamples): number {
  let total = 0;
  for (let i = 1; i < path.quats.length; i++) total += angleBetween(path.quats[i - 1]!, path.quats[i]!);
  return total;
}

/** The shortest possible total: the sum of the key-to-key rotation angles (radians). */
export function geodesicTotal(scene: Scene): number {
  let total = 0;
  const keys = scene.keyframes;
  for (let i = 1; i < keys.length; i++) total += angleBetween(keys[i - 1]!.q, keys[i]!.q);
  return total;
}

/** The largest angle (radians) between the two paths' orientations at the same time, and when. */
export function largestSeparation(a: PathSamples, b: PathSamples): { angle: number; time: number } {
  if (a.times !== b.times) throw new RangeError('largestSeparation: the paths must share one time grid (same scene and sampling)');
  let angle = -1;
  let time = a.times[0]!;
  for (let i = 0; i < a.quats.length; i++) {
    const d = angleBetween(a.quats[i]!, b.quats[i]!);
    if (d > angle) {
      angle = d;
      time = a.times[i]!;
    }
  }
  return { angle, time };
}

/** The body's nose vector rotated by every sample: a curve on the sphere of radius |nose|, as x,y,z triples. */
export function noseTrace(path: PathSamples, nose: Vec3): Float32Array {
  const out = new Float32Array(path.quats.length * 3);
  path.quats.forEach((q, i) => {
    const p = rotate(q, nose);
    out[3 * i] = p.x;
    out[3 * i + 1] = p.y;
    out[3 * i + 2] = p.z;
  });
  return out;
}

/** A jump this large (degrees) between neighbouring samples is a wrap of the angle range, not motion. */
export const WRAP_JUMP_DEGREES = 90;

/**
 * The three Euler angles (degrees, in the scene's order and frame) of a method along the
 * grid: for 'euler' the interpolated angles themselves, otherwise toEuler of the path.
 * Where an angle wraps (e.g. from +179° to −179°), the sample after the jump is null, so a
 * plot breaks the line there instead of drawing a false vertical stroke.
 */
export function eulerSeries(
  scene: Scene,
  method: Method,
  samplesPerSegment: number = samplesPerSegmentOf(scene),
): readonly [(number | null)[], (number | null)[], (number | null)[]] {
  const times = sampleTimes(scene, samplesPerSegment);
  return cached(scene, `euler:${method}:${samplesPerSegment}`, () => {
    const series: [(number | null)[], (number | null)[], (number | null)[]] = [[], [], []];
    const previous = [NaN, NaN, NaN];
    for (const t of times) {
      const { angles } = eulerOf(scene, method, t);
      for (let k = 0; k < 3; k++) {
        const value = angles[k]!;
        series[k]!.push(Math.abs(value - previous[k]!) > WRAP_JUMP_DEGREES ? null : value);
        previous[k] = value;
      }
    }
    return series;
  });
}

/** Where a method's Euler angles (in the scene's order and frame) come near gimbal lock, on the sample grid. */
export function lockSpansOf(scene: Scene, method: Method, samplesPerSegment: number = samplesPerSegmentOf(scene)): readonly LockSpan[] {
  const times = sampleTimes(scene, samplesPerSegment);
  return cached(scene, `lock:${method}:${samplesPerSegment}`, () =>
    nearLockSpans(Array.from(times), Array.from(times, (t) => eulerOf(scene, method, t).angles), scene.order),
  );
}
