/**
 * Keyframe interpolation of orientations: piecewise SLERP, NLERP, SQUAD, and the naive
 * per-angle Euler interpolation. Conventions: see `./types.ts`.
 *
 * Keyframe tracks follow the VRML/X3D OrientationInterpolator rules: keys sorted by time,
 * the value held constant before the first key and after the last. Keys may share a time
 * (a jump): the later key holds from that time on, and no tangent is taken across the jump.
 */
import type { Angles, EulerFrame, EulerOrder, Quat, QuatMethod, Vec3 } from './types';
import { fromEuler } from './euler';
import { sameHemisphere } from './quat';
import { expUnchecked, logUnchecked } from './logexp';
import { slerpCore } from './slerp';
import { checkNumber, checkRotation, isFiniteNumber } from './validate';

export interface QuatKey { readonly time: number; readonly q: Quat }
export interface EulerKey { readonly time: number; readonly angles: Angles }

function checkKeys(fn: string, keys: readonly { time: number }[]): void {
  if (!Array.isArray(keys)) throw new TypeError(`${fn}: keys must be an array, got ${String(keys)}`);
  if (keys.length === 0) throw new RangeError(`${fn}: keys is empty; at least one keyframe is needed`);
  let previous = -Infinity;
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i];
    if (typeof key !== 'object' || key === null) throw new TypeError(`${fn}: keys[${i}] must be an object, got ${String(key)}`);
    if (!isFiniteNumber(key.time)) throw new RangeError(`${fn}: keys[${i}].time must be a finite number, got ${String(key.time)}`);
    if (key.time < previous) {
      throw new RangeError(`${fn}: keys must be sorted by time, but keys[${i}].time = ${key.time} < keys[${i - 1}].time = ${previous}`);
    }
    previous = key.time;
  }
}

/**
 * The segment [keys[index], keys[index + 1]] around `time` and the fraction u ∈ [0, 1) of the
 * way through it; null at or outside the first and last key, where that key holds. Keys must
 * be sorted by time (not checked: callers check once). Binary search.
 */
export function keySegment(keys: readonly { time: number }[], time: number): { index: number; u: number } | null {
  const n = keys.length;
  if (n < 2 || !(time > keys[0]!.time) || !(time < keys[n - 1]!.time)) return null;
  const index = segmentIndex(keys, time);
  const t0 = keys[index]!.time;
  return { index, u: (time - t0) / (keys[index + 1]!.time - t0) };
}

/** Index i of the segment [t_i, t_{i+1}) that contains time, for t_0 ≤ time < t_last. */
function segmentIndex(keys: readonly { time: number }[], time: number): number {
  let lo = 0, hi = keys.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (keys[mid]!.time <= time) lo = mid; else hi = mid;
  }
  return lo;
}

/**
 * Unit keys made sign-consistent: each key is flipped into the hemisphere of its
 * predecessor (q and −q are the same rotation), so consecutive keys are ≤ 90° apart on S³.
 * Only keys 0..last are computed.
 */
function consistentKeys(keys: readonly QuatKey[], last: number): Quat[] {
  const out: Quat[] = [];
  for (let i = 0; i <= last; i++) {
    const q = keys[i]!.q;
    checkRotation('interpolate', `keys[${i}].q`, q);
    const n = Math.hypot(q.w, q.x, q.y, q.z);
    const unit = { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
    out.push(i === 0 ? unit : sameHemisphere(out[i - 1]!, unit));
  }
  return out;
}

/** log(a⁻¹ b) for unit a, b. */
function relativeLog(a: Quat, b: Quat): Vec3 {
  const w = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const x = a.w * b.x - a.x * b.w - a.y * b.z + a.z * b.y;
  const y = a.w * b.y + a.x * b.z - a.y * b.w - a.z * b.x;
  const z = a.w * b.z - a.x * b.y + a.y * b.x - a.z * b.w;
  return logUnchecked(w, x, y, z);
}

/** q · exp(v) for unit q. */
function timesExp(q: Quat, vx: number, vy: number, vz: number): Quat {
  const e = expUnchecked(vx, vy, vz);
  return {
    w: q.w * e.w - q.x * e.x - q.y * e.y - q.z * e.z,
    x: q.w * e.x + q.x * e.w + q.y * e.z - q.z * e.y,
    y: q.w * e.y - q.x * e.z + q.y * e.w + q.z * e.x,
    z: q.w * e.z + q.x * e.y - q.y * e.x + q.z * e.w,
  };
}

/**
 * Largest angle on S³ (the length of log(q_i⁻¹ s)) a SQUAD control point may lie from its
 * key. Beyond π the exponential map wraps around and the control point stops encoding the
 * tangent; π/2 keeps a margin. Only extreme keys (half turns a fraction of a second apart
 * next to long pauses) need the tangent shortened to respect it.
 */
const SQUAD_MAX_CONTROL_ANGLE = Math.PI / 2;

/**
 * The largest λ ∈ [0, 1] with ‖(λ·v − l)/2‖ ≤ SQUAD_MAX_CONTROL_ANGLE, where v is a tangent
 * times a duration and l the log to the neighbouring key (‖l‖ ≤ π/2, so λ = 0 always fits).
 */
function tangentScale(vx: number, vy: number, vz: number, l: Vec3): number {
  const r = 2 * SQUAD_MAX_CONTROL_ANGLE;
  const a = vx * vx + vy * vy + vz * vz;
  const b = vx * l.x + vy * l.y + vz * l.z;
  const c = l.x * l.x + l.y * l.y + l.z * l.z;
  if (a - 2 * b + c <= r * r) return 1;
  return (b + Math.sqrt(b * b - a * (c - r * r))) / a;
}

/**
 * SQUAD's inner control points at key i, one for the segment arriving (`into`) and one
 * for the segment leaving (`outOf`).
 *
 * In q_i's body frame, with L⁺ = log(q_i⁻¹ q_{i+1}), L⁻ = log(q_i⁻¹ q_{i−1}) and segment
 * durations Δ⁻, Δ⁺, the derivative q⁻¹ dq/dt of squad at the key is (L⁺ + 2 log(q_i⁻¹ s_out))/Δ⁺
 * leaving and (−L⁻ − 2 log(q_i⁻¹ s_in))/Δ⁻ arriving. Both are set to the same ω, the
 * derivative at 0 of the parabola through L⁻, 0, L⁺ at times −Δ⁻, 0, Δ⁺:
 *   s_out = q_i exp((Δ⁺ω − L⁺)/2),  s_in = q_i exp(−(Δ⁻ω + L⁻)/2).
 * So the angular velocity is continuous in direction and magnitude for uneven key times;
 * for even times both reduce to Shoemake's s_i = q_i exp(−(L⁺ + L⁻)/4). If either control
 * point would lie beyond SQUAD_MAX_CONTROL_ANGLE, ω is shortened for both, which keeps C1.
 * At an end key (or next to a jump) s = q_i: the segment starts or ends like a slerp.
 */
function squadControls(keys: readonly QuatKey[], q: readonly Quat[], i: number): { into: Quat; outOf: Quat } {
  const qi = q[i]!;
  if (i === 0 || i + 1 >= keys.length || i + 1 >= q.length) return { into: qi, outOf: qi };
  const dm = keys[i]!.time - keys[i - 1]!.time;
  const dp = keys[i + 1]!.time - keys[i]!.time;
  if (!(dm > 0 && dp > 0)) return { into: qi, outOf: qi };
  const lp = relativeLog(qi, q[i + 1]!);
  const lm = relativeLog(qi, q[i - 1]!);
  const wp = dm / (dm + dp) / dp, wm = dp / (dm + dp) / dm;
  let ox = wp * lp.x - wm * lm.x, oy = wp * lp.y - wm * lm.y, oz = wp * lp.z - wm * lm.z;
  const k = Math.min(
    tangentScale(dp * ox, dp * oy, dp * oz, lp),
    tangentScale(dm * ox, dm * oy, dm * oz, { x: -lm.x, y: -lm.y, z: -lm.z }),
  );
  ox *= k; oy *= k; oz *= k;
  return {
    outOf: timesExp(qi, (dp * ox - lp.x) / 2, (dp * oy - lp.y) / 2, (dp * oz - lp.z) / 2),
    into: timesExp(qi, -(dm * ox + lm.x) / 2, -(dm * oy + lm.y) / 2, -(dm * oz + lm.z) / 2),
  };
}

/**
 * Keyframes checked, normalised and made sign-consistent once, for evaluating many times
 * (interpolateTrack): a path sampled at n times through k keys then costs n + k, not n·k.
 * SQUAD's control points are computed on first use and kept.
 */
export interface KeyTrack {
  readonly keys: readonly { time: number; q: Quat }[];
  /** The keys, unit and each in the hemisphere of the one before. */
  readonly q: readonly Quat[];
  readonly controls: ({ into: Quat; outOf: Quat } | undefined)[];
}

/** TypeError/RangeError on an empty, unsorted or non-finite key list, or a zero key. */
export function prepareKeys(keys: readonly { time: number; q: Quat }[], fn = 'prepareKeys'): KeyTrack {
  checkKeys(fn, keys);
  return { keys, q: consistentKeys(keys, keys.length - 1), controls: [] };
}

function controlsAt(track: KeyTrack, i: number): { into: Quat; outOf: Quat } {
  return (track.controls[i] ??= squadControls(track.keys, track.q, i));
}

/**
 * Orientation at `time` along a prepared track; held constant outside its keys, with the
 * methods of interpolate. RangeError on a non-finite time or an unknown method.
 */
export function interpolateTrack(track: KeyTrack, time: number, method: QuatMethod): Quat {
  if (method !== 'slerp' && method !== 'nlerp' && method !== 'squad') {
    throw new RangeError(`interpolate: unknown method ${JSON.stringify(method)}; expected 'slerp', 'nlerp' or 'squad'`);
  }
  checkNumber('interpolate', 'time', time);
  const { keys, q } = track;
  const n = keys.length;
  if (time <= keys[0]!.time) return q[0]!;
  if (time >= keys[n - 1]!.time) return q[n - 1]!;
  const i = segmentIndex(keys, time);
  const t0 = keys[i]!.time, t1 = keys[i + 1]!.time;
  const h = (time - t0) / (t1 - t0);
  const a = q[i]!, b = q[i + 1]!;
  if (method === 'slerp') return slerpCore(a, b, h, false);
  if (method === 'nlerp') {
    const w = a.w + h * (b.w - a.w), x = a.x + h * (b.x - a.x);
    const y = a.y + h * (b.y - a.y), z = a.z + h * (b.z - a.z);
    const m = Math.sqrt(w * w + x * x + y * y + z * z);
    return { w: w / m, x: x / m, y: y / m, z: z / m };
  }
  const sa = controlsAt(track, i).outOf;
  const sb = controlsAt(track, i + 1).into;
  return slerpCore(slerpCore(a, b, h, false), slerpCore(sa, sb, h, false), 2 * h * (1 - h), false);
}

/**
 * Orientation at `time` through keyframes sorted by time; held constant outside them.
 * Keys need not be unit (they are normalised) and are first made sign-consistent, so each
 * segment takes the shortest way; the value after the last key is that consistent key,
 * which may be −q of the key given (the same rotation).
 *  - 'slerp': piecewise SLERP, constant angular speed per segment, kinks at the keys.
 *  - 'nlerp': normalised linear interpolation per segment (same path, uneven speed).
 *  - 'squad': Shoemake's spherical quadrangle with tangents scaled by the segment
 *    durations (see squadControls): passes through every key with a continuous angular
 *    velocity at interior keys, also for uneven key times.
 * For many times through the same keys, prepareKeys once and call interpolateTrack.
 * TypeError/RangeError on an empty, unsorted or non-finite key list, a zero key, a
 * non-finite time or an unknown method.
 */
export function interpolate(keys: readonly { time: number; q: Quat }[], time: number, method: QuatMethod): Quat {
  if (method !== 'slerp' && method !== 'nlerp' && method !== 'squad') {
    throw new RangeError(`interpolate: unknown method ${JSON.stringify(method)}; expected 'slerp', 'nlerp' or 'squad'`);
  }
  checkNumber('interpolate', 'time', time);
  return interpolateTrack(prepareKeys(keys, 'interpolate'), time, method);
}

/**
 * The naive method: each Euler angle (radians) linearly per segment, then fromEuler in the
 * given order and frame (default intrinsic); held constant outside the keys. Angles are
 * not wrapped, so keys at −175° and +175° turn the long way, through 0.
 * TypeError/RangeError on an empty, unsorted or non-finite key list, a non-finite time,
 * an unknown order or frame.
 */
export function interpolateEuler(
  keys: readonly { time: number; angles: Angles }[],
  time: number,
  order: EulerOrder,
  frame: EulerFrame = 'intrinsic',
): Quat {
  return fromEuler(interpolateAngles(keys, time, 'interpolateEuler'), order, frame);
}

/** Euler-angle keyframes checked once, for evaluating many times (interpolateAngleTrack). */
export interface AngleTrack {
  readonly keys: readonly { time: number; angles: Angles }[];
}

/** TypeError/RangeError on an empty, unsorted or non-finite key list. */
export function prepareAngleKeys(keys: readonly { time: number; angles: Angles }[], fn = 'prepareAngleKeys'): AngleTrack {
  checkKeys(fn, keys);
  keys.forEach((key, i) => {
    if (!Array.isArray(key.angles) || key.angles.length !== 3 || !key.angles.every(isFiniteNumber)) {
      throw new RangeError(`${fn}: keys[${i}].angles must be three finite numbers, got ${String(key.angles)}`);
    }
  });
  return { keys };
}

/** The three angles along a prepared track: each linearly per segment, held outside the keys. RangeError on a non-finite time. */
export function interpolateAngleTrack(track: AngleTrack, time: number): Angles {
  checkNumber('interpolateAngles', 'time', time);
  const keys = track.keys;
  const segment = keySegment(keys, time);
  if (!segment) return (time <= keys[0]!.time ? keys[0]! : keys[keys.length - 1]!).angles;
  const a = keys[segment.index]!.angles, b = keys[segment.index + 1]!.angles, h = segment.u;
  return [a[0] + h * (b[0] - a[0]), a[1] + h * (b[1] - a[1]), a[2] + h * (b[2] - a[2])];
}

/**
 * The naive method's angles: each of the three linearly per segment, held constant outside
 * the keys, in whatever unit the keys use. Not wrapped (see interpolateEuler).
 * TypeError/RangeError on an empty, unsorted or non-finite key list or a non-finite time.
 */
export function interpolateAngles(keys: readonly { time: number; angles: Angles }[], time: number, fn = 'interpolateAngles'): Angles {
  return interpolateAngleTrack(prepareAngleKeys(keys, fn), time);
}

/**
 * World-frame angular velocity ω (radians per unit of dt) of the uniform rotation that takes
 * orientation a to orientation b in time dt the shortest way: ω = 2 log(b a⁻¹) / dt.
 * Useful for plotting angular speed from sampled orientations.
 * RangeError on zero or non-finite a or b, or dt that is zero or not finite.
 */
export function angularVelocity(a: Quat, b: Quat, dt: number): Vec3 {
  checkRotation('angularVelocity', 'a', a);
  checkRotation('angularVelocity', 'b', b);
  checkNumber('angularVelocity', 'dt', dt);
  if (dt === 0) throw new RangeError('angularVelocity: dt must not be 0');
  // r = b · ā (a need not be unit: the log is scale-invariant).
  const w = b.w * a.w + b.x * a.x + b.y * a.y + b.z * a.z;
  const x = -b.w * a.x + b.x * a.w - b.y * a.z + b.z * a.y;
  const y = -b.w * a.y + b.x * a.z + b.y * a.w - b.z * a.x;
  const z = -b.w * a.z - b.x * a.y + b.y * a.x + b.z * a.w;
  const s = w < 0 ? -1 : 1;
  const l = logUnchecked(s * w, s * x, s * y, s * z);
  const k = 2 / dt;
  return { x: l.x * k, y: l.y * k, z: l.z * k };
}
