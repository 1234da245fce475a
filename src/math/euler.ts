/**
 * Euler angles in all 12 sequences (6 Tait–Bryan, 6 proper Euler), intrinsic or extrinsic.
 * Conventions: see `./types.ts`. In short, for order 'ABC' and angles [a, b, c]:
 * intrinsic M = R_A(a)·R_B(b)·R_C(c), extrinsic M = R_C(c)·R_B(b)·R_A(a).
 * An extrinsic sequence equals the intrinsic sequence of the reversed order with the
 * angles reversed, which is how both directions below handle the extrinsic frame.
 */
import type { Angles, EulerFrame, EulerOrder, Quat } from './types';
import { checkNumber, checkRotation, overflow } from './validate';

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

export type Axis = 0 | 1 | 2;

interface OrderInfo {
  /** Axis indices of the three rotations (x = 0, y = 1, z = 2). */
  readonly axes: readonly [Axis, Axis, Axis];
  readonly proper: boolean;
  /**
   * e_i e_j = parity · e_o, where o is the third axis (not i or j): +1 when (i, j, o) is
   * cyclic. For Tait–Bryan o is the last axis of the order.
   */
  readonly parity: 1 | -1;
  /** The axis index that neither the first nor the middle rotation uses. */
  readonly other: Axis;
}

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;

function makeInfo(order: EulerOrder): OrderInfo {
  const [i, j, k] = [...order].map((c) => AXIS_INDEX[c as 'X' | 'Y' | 'Z']) as [Axis, Axis, Axis];
  const other = (3 - i - j) as Axis;
  const parity = (j - i + 3) % 3 === 1 ? 1 : -1;
  return Object.freeze({ axes: Object.freeze([i, j, k] as const), proper: i === k, parity, other });
}

const INFO: readonly OrderInfo[] = Object.freeze(EULER_ORDERS.map(makeInfo));

/**
 * The axes (I, J, K) of the sequence as evaluated, as an index into PERMUTATIONS. Extrinsic
 * 'ABC' (a, b, c) is evaluated as intrinsic 'CBA' (c, b, a); for proper orders K is the
 * other axis. The hot paths read a flat table and place components with a switch on this
 * index: branchy per-axis ternaries cost about half the speed of fromEuler.
 */
const PERMUTATIONS: readonly (readonly [Axis, Axis, Axis])[] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/** Per (order, frame) slot (order index · 2 + extrinsic): permutation, parity, proper, extrinsic. */
const TABLE = new Int8Array(EULER_ORDERS.length * 2 * 4);
INFO.forEach((info, o) => {
  for (const extrinsic of [0, 1]) {
    const [i, j, k] = info.axes;
    const axes = info.proper ? [i, j, info.other] : extrinsic ? [k, j, i] : [i, j, k];
    const perm = PERMUTATIONS.findIndex((p) => p[0] === axes[0] && p[1] === axes[1] && p[2] === axes[2]);
    const slot = (o * 2 + extrinsic) * 4;
    TABLE[slot] = perm;
    TABLE[slot + 1] = info.proper || !extrinsic ? info.parity : -info.parity;
    TABLE[slot + 2] = info.proper ? 1 : 0;
    TABLE[slot + 3] = extrinsic;
  }
});

/** Offset of the (order, frame) slot in TABLE. RangeError on an unknown order or frame. */
function slotOf(order: EulerOrder, frame: EulerFrame, fn: string): number {
  const o = orderIndex(order, fn);
  return (o * 2 + (isExtrinsic(frame, fn) ? 1 : 0)) * 4;
}

/** Index into EULER_ORDERS; a switch on interned strings is faster than a keyed lookup. */
function orderIndex(order: EulerOrder, fn: string): number {
  switch (order) {
    case 'XYZ': return 0;
    case 'XZY': return 1;
    case 'YXZ': return 2;
    case 'YZX': return 3;
    case 'ZXY': return 4;
    case 'ZYX': return 5;
    case 'XYX': return 6;
    case 'XZX': return 7;
    case 'YXY': return 8;
    case 'YZY': return 9;
    case 'ZXZ': return 10;
    case 'ZYZ': return 11;
    default:
      throw new RangeError(`${fn}: unknown Euler order ${JSON.stringify(order)}; expected one of ${EULER_ORDERS.join(' ')}`);
  }
}

function isExtrinsic(frame: EulerFrame, fn: string): boolean {
  if (frame === 'intrinsic') return false;
  if (frame === 'extrinsic') return true;
  throw new RangeError(`${fn}: unknown Euler frame ${JSON.stringify(frame)}; expected 'intrinsic' or 'extrinsic'`);
}

/** The order's three axis indices (x = 0, y = 1, z = 2). RangeError on an unknown order. */
export function eulerAxes(order: EulerOrder): readonly [Axis, Axis, Axis] {
  return INFO[orderIndex(order, 'eulerAxes')]!.axes;
}

/** True for the six proper-Euler orders (first axis = last axis), e.g. 'ZXZ'. */
export function isProperEuler(order: EulerOrder): boolean {
  return INFO[orderIndex(order, 'isProperEuler')]!.proper;
}

/** The middle angle at which the order locks: ±π/2 for Tait–Bryan, 0 and π for proper Euler. */
export function singularMiddleAngles(order: EulerOrder): readonly [number, number] {
  return isProperEuler(order) ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
}

/**
 * In gimbal lock only one combination of the first and third angle is determined. Returns
 * which one ('a+c' or 'a-c') for the given middle angle, or null when it is outside the
 * lock band.
 */
export function lockedCombination(order: EulerOrder, middleRad: number, frame: EulerFrame = 'intrinsic'): 'a+c' | 'a-c' | null {
  const info = INFO[orderIndex(order, 'lockedCombination')]!;
  const extrinsic = isExtrinsic(frame, 'lockedCombination');
  checkNumber('lockedCombination', 'middleRad', middleRad);
  const band = lockBand(info.proper, middleRad);
  if (band === 0) return null;
  if (info.proper) return band > 0 ? 'a+c' : 'a-c';
  // Tait–Bryan: the core below determines a + s·c at +π/2 and a − s·c at −π/2, where s is
  // the parity of the sequence as evaluated (reversed, so negated, for extrinsic).
  const s = extrinsic ? -info.parity : info.parity;
  return band * s > 0 ? 'a+c' : 'a-c';
}

/** +1 in the band where the half-sum is determined, −1 where the half-difference is, else 0. */
function lockBand(proper: boolean, middle: number): 1 | -1 | 0 {
  // |middle − singular| is exact here (Sterbenz), so the band edge is exactly as documented.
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
 * The unit quaternion of the Euler angles (radians) in the given order and frame
 * (default intrinsic). RangeError on an unknown order or frame, or a non-finite angle.
 */
export function fromEuler(angles: Angles, order: EulerOrder, frame: EulerFrame = 'intrinsic'): Quat {
  const slot = slotOf(order, frame, 'fromEuler');
  // Extrinsic 'ABC' (a, b, c) = intrinsic 'CBA' (c, b, a); TABLE holds the evaluated axes.
  const extrinsic = TABLE[slot + 3]!;
  const a = extrinsic ? angles[2] : angles[0], b = angles[1], c = extrinsic ? angles[0] : angles[2];
  if (a * 0 + b * 0 + c * 0 !== 0) nonFiniteAngle(angles);
  const ha = 0.5 * a, hb = 0.5 * b, hc = 0.5 * c;
  return eulerProduct(TABLE[slot]!, TABLE[slot + 1]!, TABLE[slot + 2]!,
    Math.cos(ha), Math.sin(ha), Math.cos(hb), Math.sin(hb), Math.cos(hc), Math.sin(hc));
}

/** Throws the RangeError that names the first non-finite angle. */
function nonFiniteAngle(angles: Angles): void {
  checkNumber('fromEuler', 'angles[0]', angles[0]);
  checkNumber('fromEuler', 'angles[1]', angles[1]);
  checkNumber('fromEuler', 'angles[2]', angles[2]);
}

/**
 * (ca + sa e_I)(cb + sb e_J)(cc + sc e_K) for the evaluated axes of a TABLE slot (K = I for
 * proper orders), placed into x, y, z. Split from fromEuler so that each stays under V8's
 * inlining limit (460 bytes of bytecode), with one object literal: a caller that inlines
 * them and only reads the result need not allocate it.
 */
function eulerProduct(
  perm: number, p: number, proper: number,
  ca: number, sa: number, cb: number, sb: number, cc: number, sc: number,
): Quat {
  let w: number, vi: number, vj: number, vk: number;
  if (proper) {
    // e_I e_J = p · e_K, K being the other axis.
    w = cb * (ca * cc - sa * sc);
    vi = cb * (sa * cc + ca * sc);
    vj = sb * (ca * cc + sa * sc);
    vk = p * sb * (sa * cc - ca * sc);
  } else {
    w = ca * cb * cc - p * sa * sb * sc;
    vi = sa * cb * cc + p * ca * sb * sc;
    vj = ca * sb * cc - p * sa * cb * sc;
    vk = ca * cb * sc + p * sa * sb * cc;
  }
  let x: number, y: number, z: number;
  switch (perm) {
    case 0: x = vi; y = vj; z = vk; break;
    case 1: x = vi; y = vk; z = vj; break;
    case 2: x = vj; y = vi; z = vk; break;
    case 3: x = vk; y = vi; z = vj; break;
    case 4: x = vj; y = vk; z = vi; break;
    default: x = vk; y = vj; z = vi;
  }
  return { w, x, y, z };
}

/** atan2 with the result in (−π, π]: atan2(−0, x < 0) gives −π, which is folded to π. */
function atan2Open(y: number, x: number): number {
  const a = Math.atan2(y, x);
  return a === -Math.PI ? Math.PI : a;
}

/** sign · angle for an angle in (−π, π], kept in (−π, π]. */
function reflect(sign: 1 | -1, angle: number): number {
  return sign > 0 || angle !== Math.PI ? sign * angle : Math.PI;
}

/**
 * Euler angles (radians) of the rotation q (need not be unit) in the given order and frame.
 *
 * Ranges: first and third in (−π, π]; middle in [−π/2, π/2] (Tait–Bryan) or [0, π]
 * (proper Euler). `gimbalLock` is true when the middle angle is within GIMBAL_LOCK_EPSILON
 * of its singular value; then the third angle is 0 and the first carries the determined
 * sum or difference (see lockedCombination), in both frames.
 *
 * Method (after Bernardes & Viollet 2022): the quaternion components are paired so that
 * each pair is (norm)·(cos, sin) of the half-sum σ or half-difference δ of the outer angles;
 * the middle angle comes from atan2 of the two squared norms' difference and product, the
 * outer angles σ ± δ from atan2 of complex products of the pairs. No asin or acos loses
 * accuracy anywhere, next to the lock band included.
 * RangeError on the zero quaternion, non-finite input, unknown order or frame.
 */
export function toEuler(q: Quat, order: EulerOrder, frame: EulerFrame = 'intrinsic'): { angles: Angles; gimbalLock: boolean } {
  const slot = slotOf(order, frame, 'toEuler');
  const perm = TABLE[slot]!, parity = TABLE[slot + 1]!, proper = TABLE[slot + 2]! === 1, extrinsic = TABLE[slot + 3]! === 1;
  const w = q.w, x = q.x, y = q.y, z = q.z;
  // The components on the evaluated axes I, J, K (see PERMUTATIONS), K's times the parity.
  let qi: number, qj: number, qk: number;
  switch (perm) {
    case 0: qi = x; qj = y; qk = z; break;
    case 1: qi = x; qj = z; qk = y; break;
    case 2: qi = y; qj = x; qk = z; break;
    case 3: qi = y; qj = z; qk = x; break;
    case 4: qi = z; qj = x; qk = y; break;
    default: qi = z; qj = y; qk = x;
  }
  qk *= parity;
  let s1: number, s2: number, d1: number, d2: number;
  if (proper) {
    // w = cos(b/2)cos σ, qi = cos(b/2)sin σ, qj = sin(b/2)cos δ, qk = sin(b/2)sin δ
    // with σ = (a+c)/2, δ = (a−c)/2.
    s1 = w; s2 = qi; d1 = qj; d2 = qk;
  } else {
    // With P = cos(b/2)+sin(b/2), M = cos(b/2)−sin(b/2): w+qj = P cos σ, qi+qk = P sin σ,
    // w−qj = M cos δ, qi−qk = M sin δ, where σ = (a+c')/2, δ = (a−c')/2, c' = parity·c.
    s1 = w + qj; s2 = qi + qk; d1 = w - qj; d2 = qi - qk;
  }
  // S = P² (or cos²(b/2)), D = M² (or sin²(b/2)), times ‖q‖²; atan2 of their sum and
  // difference gives the middle angle with a single square root.
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) {
    // Zero, non-finite, or so small or large that S·D would under- or overflow.
    checkRotation('toEuler', 'q', q);
    return toEuler(scaleToUnit(q), order, frame);
  }
  const r = Math.sqrt(S * D);
  const middle = proper
    ? Math.atan2(2 * r, S - D)
    // S − D = 4(w·qj + qi·qk), without cancellation; the angle is in [−π/2, π/2], so atan of
    // the quotient (what atan2 computes for a positive second argument, at less cost).
    : Math.atan((2 * (w * qj + qi * qk)) / r);
  const band = lockBand(proper, middle);
  let first: number, third: number;
  if (band === 0) {
    // σ + δ and σ − δ as arguments of (s1 + i s2)(d1 ± i d2): no wrapping needed.
    first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
    const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
    third = proper ? diff : reflect(parity as 1 | -1, diff);
  } else {
    // Only 2σ (band +1) or 2δ (band −1) is determined: the argument of (s1 + i s2)² or
    // (d1 + i d2)². The sequence evaluated here runs reversed for extrinsic frames, so there
    // its first angle is the one set to 0.
    const determined = band > 0 ? atan2Open(2 * s1 * s2, s1 * s1 - s2 * s2) : atan2Open(2 * d1 * d2, d1 * d1 - d2 * d2);
    if (extrinsic) {
      first = 0;
      third = proper ? reflect(band, determined) : reflect((parity * band) as 1 | -1, determined);
    } else {
      first = determined;
      third = 0;
    }
  }
  const angles: Angles = extrinsic ? [third, middle, first] : [first, middle, third];
  return { angles, gimbalLock: band !== 0 };
}

/** q/‖q‖ for inputs whose squares under- or overflow. */
function scaleToUnit(q: Quat): Quat {
  const n = Math.hypot(q.w, q.x, q.y, q.z);
  return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
}
