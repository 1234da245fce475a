/**
 * The Euler method, written once for every order and frame: quaternion ⇄ Euler angles with
 * the sequence's axes, parity and kind as parameters. This is the source of truth for the
 * conversions; `./eulerKernels.ts` is generated from `fromEulerSequence` and
 * `toEulerSequence` below by `scripts/gen-euler-kernels.mjs` (`npm run gen:euler`), which
 * writes one slot's facts into each and folds what they decide, so every kernel is
 * straight-line code that V8 can inline. `npm test` checks that the generated file is current,
 * and the unit tests that every kernel returns exactly (bit for bit) what the method does.
 * Conventions: see `./types.ts`; the public API is `./euler.ts`.
 *
 * The sequence as evaluated: extrinsic 'ABC' (a, b, c) equals intrinsic 'CBA' (c, b, a),
 * so both frames run one intrinsic sequence I, J, K, with the angles reversed for extrinsic.
 * For proper orders (first axis = last) K is instead the axis that neither rotation uses.
 * The parity p is the sign in e_I e_J = p · e_K.
 *
 * fromEuler: the product (ca + sa e_I)(cb + sb e_J)(cc + sc e_K) of half-angle cosines and
 * sines (the third factor turns about I again for proper orders).
 *
 * toEuler (after Bernardes & Viollet 2022): with qk = p · q_K, the quaternion components pair
 * up as (norm)·(cos, sin) of the half-sum σ and half-difference δ of the outer angles:
 * Tait–Bryan s = (w + qj, qi + qk) = P(cos σ, sin σ) and d = (w − qj, qi − qk) = M(cos δ, sin δ)
 * with P, M = cos(b/2) ± sin(b/2), and σ, δ of a and p·c; proper s = (w, qi) = cos(b/2)(cos σ,
 * sin σ) and d = (qj, qk) = sin(b/2)(cos δ, sin δ). The middle angle comes from the squared
 * norms S = |s|², D = |d|² with one square root (for Tait–Bryan S − D = 4(w·qj + qi·qk),
 * without cancellation), the outer angles σ ± δ from the arguments of s·d and s·conj(d).
 * No asin or acos loses accuracy anywhere, next to the lock band included.
 *
 * What the generator folds (keep the two specialised functions to it; it stops on anything
 * else that reads `seq`): reads of `seq.<field>`; numeric module constants such as
 * GIMBAL_LOCK_EPSILON, written in as literals (a bundler turns module constants into `var`s,
 * which V8 reloads on every call); `?:`, `if`, `===`, `!==`, `!`, `||`, `&&` on known values;
 * products with ±1 and the sign rewrites that are exact in floating point (−x·y = −(x·y),
 * a − (−b) = a + b); a call of the function itself, which becomes a call of the same kernel.
 */
import type { Angles, EulerFrame, EulerOrder, Quat } from './types';
import { checkRotation } from './validate';

/** The 12 orders: Tait–Bryan first, then proper Euler. */
export const EULER_ORDERS: readonly EulerOrder[] = Object.freeze([
  'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX',
  'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
] as const);

export const EULER_FRAMES: readonly EulerFrame[] = Object.freeze(['intrinsic', 'extrinsic'] as const);

/**
 * Width, in radians, of the gimbal-lock band around the singular middle angle
 * (±π/2 Tait–Bryan, 0 or π proper): the value scipy uses, ≈ √(double ε); outside it the
 * first and third angles are still separable to ~1e-9 rad, inside it setting the third to 0
 * costs at most the band's width.
 */
export const GIMBAL_LOCK_EPSILON = 1e-7;

/**
 * Bounds on S + D (the squared norm, times 2 for Tait–Bryan) inside which S·D can neither
 * underflow nor overflow; other inputs are scaled to unit norm first.
 */
const SQUARED_NORM_MIN = 1e-150;
const SQUARED_NORM_MAX = 1e150;

export type Axis = 0 | 1 | 2;

/** What toEuler returns. */
export interface EulerResult {
  angles: Angles;
  gimbalLock: boolean;
}

/** One (order, frame) slot as the method evaluates it (see the top of this file). */
export interface EvaluatedSequence {
  /** Axis of the first rotation evaluated (x = 0, y = 1, z = 2). */
  readonly i: Axis;
  /** Axis of the middle rotation. */
  readonly j: Axis;
  /** Axis of the last rotation (Tait–Bryan), or the one neither rotation uses (proper). */
  readonly k: Axis;
  /** e_I e_J = parity · e_K: +1 when (I, J, K) is cyclic. */
  readonly parity: 1 | -1;
  /** True for proper-Euler orders (first axis = last axis). */
  readonly proper: boolean;
  /** True when the angles run reversed: the extrinsic frame. */
  readonly extrinsic: boolean;
}

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;

/** The order's three axis indices, from its letters. RangeError on an unknown order. */
export function orderAxes(order: EulerOrder): readonly [Axis, Axis, Axis] {
  if (!EULER_ORDERS.includes(order)) {
    throw new RangeError(`unknown Euler order ${JSON.stringify(order)}; expected one of ${EULER_ORDERS.join(' ')}`);
  }
  const [i, j, k] = [...order].map((c) => AXIS_INDEX[c as keyof typeof AXIS_INDEX]) as [Axis, Axis, Axis];
  return Object.freeze([i, j, k] as const);
}

/** The sequence that the method evaluates for the order and frame. */
export function evaluatedSequence(order: EulerOrder, frame: EulerFrame): EvaluatedSequence {
  const [a, b, c] = orderAxes(order);
  const proper = a === c;
  const extrinsic = frame === 'extrinsic';
  const i = proper || !extrinsic ? a : c;
  const j = b;
  const k = proper ? ((3 - a - b) as Axis) : extrinsic ? a : c;
  const parity = (j - i + 3) % 3 === 1 ? 1 : -1;
  return Object.freeze({ i, j, k, parity, proper, extrinsic });
}

/**
 * The unit quaternion of the angles (radians, in the order the sequence names them) for one
 * slot. The angles must be finite (the caller checks).
 */
export function fromEulerSequence(seq: EvaluatedSequence, a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * (seq.extrinsic ? a2 : a0), hb = 0.5 * a1, hc = 0.5 * (seq.extrinsic ? a0 : a2);
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  // The components of the product on the evaluated axes I, J, K.
  const w = seq.proper ? cb * (ca * cc - sa * sc) : ca * cb * cc - seq.parity * sa * sb * sc;
  const vi = seq.proper ? cb * (sa * cc + ca * sc) : sa * cb * cc + seq.parity * ca * sb * sc;
  const vj = seq.proper ? sb * (ca * cc + sa * sc) : ca * sb * cc - seq.parity * sa * cb * sc;
  const vk = seq.proper ? seq.parity * sb * (sa * cc - ca * sc) : ca * cb * sc + seq.parity * sa * sb * cc;
  return {
    w,
    x: seq.i === 0 ? vi : seq.j === 0 ? vj : vk,
    y: seq.i === 1 ? vi : seq.j === 1 ? vj : vk,
    z: seq.i === 2 ? vi : seq.j === 2 ? vj : vk,
  };
}

/**
 * Euler angles (radians) of the rotation q (need not be unit) for one slot, with the ranges
 * and lock reporting documented at toEuler in `./euler.ts`. RangeError on the zero
 * quaternion or non-finite input.
 */
export function toEulerSequence(seq: EvaluatedSequence, q: Quat): EulerResult {
  // The components on I, J, K, K's times the parity: then the pairs are those of a cyclic order.
  const w = q.w,
    qi = seq.i === 0 ? q.x : seq.i === 1 ? q.y : q.z,
    qj = seq.j === 0 ? q.x : seq.j === 1 ? q.y : q.z,
    qk = seq.parity * (seq.k === 0 ? q.x : seq.k === 1 ? q.y : q.z);
  const s1 = seq.proper ? w : w + qj, s2 = seq.proper ? qi : qi + qk, d1 = seq.proper ? qj : w - qj, d2 = seq.proper ? qk : qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > SQUARED_NORM_MIN && S + D < SQUARED_NORM_MAX)) return toEulerSequence(seq, scaledToUnit(q));
  const r = Math.sqrt(S * D);
  // Tait–Bryan: the angle is in [−π/2, π/2], so atan of the quotient (what atan2 computes
  // for a positive second argument, at less cost).
  const middle = seq.proper ? Math.atan2(2 * r, S - D) : Math.atan((2 * (w * qj + qi * qk)) / r);
  // The lock band (see lockBand), tested in one comparison for Tait–Bryan orders.
  if (seq.proper
    ? Math.abs(middle) < GIMBAL_LOCK_EPSILON || Math.abs(middle - Math.PI) < GIMBAL_LOCK_EPSILON
    : Math.abs(Math.abs(middle) - Math.PI / 2) < GIMBAL_LOCK_EPSILON) {
    return lockedAngles(seq.proper, seq.parity, seq.extrinsic, middle, s1, s2, d1, d2);
  }
  // σ + δ and σ − δ as arguments of (s1 + i s2)(d1 ± i d2): no wrapping needed.
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  // Tait–Bryan pairs measure p·c: undo the parity.
  const third = seq.proper || seq.parity === 1 ? diff : negOpen(diff);
  return { angles: seq.extrinsic ? [third, middle, first] : [first, middle, third], gimbalLock: false };
}

/**
 * +1 in the band where only the half-sum σ is determined, −1 where only the half-difference
 * δ is, else 0. |middle − singular| is exact here (Sterbenz), so the band edge is exactly
 * GIMBAL_LOCK_EPSILON.
 */
export function lockBand(proper: boolean, middle: number): 1 | -1 | 0 {
  if (proper) {
    if (Math.abs(middle) < GIMBAL_LOCK_EPSILON) return 1;
    if (Math.abs(middle - Math.PI) < GIMBAL_LOCK_EPSILON) return -1;
    return 0;
  }
  if (Math.abs(middle - Math.PI / 2) < GIMBAL_LOCK_EPSILON) return 1;
  if (Math.abs(middle + Math.PI / 2) < GIMBAL_LOCK_EPSILON) return -1;
  return 0;
}

/**
 * The result inside the lock band (out of line: rare). Only 2σ (band +1) or 2δ (band −1) is
 * determined: the argument of (s1 + i s2)² or (d1 + i d2)². The angle that carries it comes
 * first and the third is 0. The sequence evaluated runs reversed for the extrinsic frame, so
 * there the carrier is that sequence's third angle (its first is the one set to 0),
 * reflected as it needs.
 */
export function lockedAngles(
  proper: boolean, parity: 1 | -1, extrinsic: boolean, middle: number,
  s1: number, s2: number, d1: number, d2: number,
): EulerResult {
  const band = lockBand(proper, middle);
  const determined = band > 0 ? atan2Open(2 * s1 * s2, s1 * s1 - s2 * s2) : atan2Open(2 * d1 * d2, d1 * d1 - d2 * d2);
  const carried = !extrinsic ? determined : proper ? reflect(band, determined) : reflect(parity * band, determined);
  return { angles: [carried, middle, 0], gimbalLock: true };
}

/**
 * q/‖q‖ for a q that is zero, non-finite, or so small or large that S·D would under- or
 * overflow (out of line: rare). RangeError for the first two.
 */
export function scaledToUnit(q: Quat): Quat {
  checkRotation('toEuler', 'q', q);
  const n = Math.hypot(q.w, q.x, q.y, q.z);
  return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
}

/**
 * π − Math.PI (fdlibm's pi_lo): the part of π that the double Math.PI leaves out, which
 * atan2 adds back for x < 0.
 */
const PI_LO = 1.2246467991473532e-16;

/**
 * atan2Open takes the quotient path for x < 0 while |y/x| is in [1/ATAN_RATIO_MAX,
 * ATAN_RATIO_MAX]: fdlibm special-cases only ratios beyond 2^±60, and inside 2^±50 the result
 * stays at least 4 ulps inside ±π, so it needs no folding.
 */
const ATAN_RATIO_MAX = 1125899906842624; // 2^50

/**
 * atan2 with the result in (−π, π]: atan2(−0, x < 0) gives −π, which is folded to π.
 *
 * The same bits as Math.atan2, at the cost of one atan and a division: V8's atan2 is fdlibm's,
 * which for finite x > 0 returns atan(y/x), and for x < 0 π − (atan|y/x| − pi_lo) or its
 * negation; its checks for the other cases (ratios beyond 2^±60, zeros, infinities) cost
 * more than half again an atan, so only those cases go to Math.atan2 (atan2Rare).
 */
export function atan2Open(y: number, x: number): number {
  const t = y / x;
  if (x > 0 && x < Infinity) return Math.atan(t);
  const u = Math.abs(t);
  if (!(x < 0 && u <= ATAN_RATIO_MAX && u * ATAN_RATIO_MAX >= 1)) return atan2Rare(y, x);
  const z = Math.atan(u) - PI_LO;
  return y > 0 ? Math.PI - z : z - Math.PI;
}

/** Math.atan2 folded to (−π, π], for the cases atan2Open does not compute itself (out of line). */
function atan2Rare(y: number, x: number): number {
  const a = Math.atan2(y, x);
  return a === -Math.PI ? Math.PI : a;
}

/** −angle for an angle in (−π, π], kept in (−π, π]. */
export function negOpen(angle: number): number {
  return angle !== Math.PI ? -angle : Math.PI;
}

/** sign · angle for an angle in (−π, π], kept in (−π, π]. */
function reflect(sign: number, angle: number): number {
  return sign > 0 || angle !== Math.PI ? sign * angle : Math.PI;
}
