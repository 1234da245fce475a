/**
 * Euler angles in all 12 sequences (6 Tait–Bryan, 6 proper Euler), intrinsic or extrinsic.
 * Conventions: see `./types.ts`. In short, for order 'ABC' and angles [a, b, c]:
 * intrinsic M = R_A(a)·R_B(b)·R_C(c), extrinsic M = R_C(c)·R_B(b)·R_A(a).
 * An extrinsic sequence equals the intrinsic sequence of the reversed order with the
 * angles reversed, which is how both directions below handle the extrinsic frame.
 */
import type { Angles, EulerFrame, EulerOrder, Quat } from './types';
import { type Axis, EULER_FRAMES, EULER_ORDERS, evaluatedSequence, lockBand, orderAxes } from './eulerMethod';
import { FROM_EULER, TO_EULER } from './eulerKernels';
import { checkNumber } from './validate';

export { EULER_FRAMES, EULER_ORDERS, GIMBAL_LOCK_EPSILON } from './eulerMethod';
export type { Axis } from './eulerMethod';

/** The axis indices of each order, by order index. */
const AXES: readonly (readonly [Axis, Axis, Axis])[] = Object.freeze(EULER_ORDERS.map(orderAxes));

/** The sequence the method evaluates, by slot (see slotOf). */
const SEQUENCES = Object.freeze(EULER_ORDERS.flatMap((order) => EULER_FRAMES.map((frame) => evaluatedSequence(order, frame))));

/**
 * Slot of the (order, frame) pair in the kernel tables of `./eulerKernels.ts`: order index ·
 * 2 + extrinsic. RangeError on an unknown order or frame (the order is checked first).
 * Each kernel is the method of `./eulerMethod.ts` specialised to one slot: straight-line code
 * that V8 can inline where a call site keeps to one order and frame.
 */
function slotOf(order: EulerOrder, frame: EulerFrame, fn: string): number {
  return orderIndex(order, fn) * 2 + (isExtrinsic(frame, fn) ? 1 : 0);
}

/**
 * Index into EULER_ORDERS by order name. A keyed load is a few bytes of bytecode where a
 * switch over the 12 names is 130, and V8 inlines by bytecode size: with the switch, toEuler
 * and its kernel only just fitted its inlining budget, and as often not.
 */
const ORDER_INDEX: Readonly<Record<string, number>> = Object.freeze(Object.fromEntries(EULER_ORDERS.map((order, i) => [order, i])));

/** Index into EULER_ORDERS; RangeError on anything but one of the 12 order names. */
function orderIndex(order: EulerOrder, fn: string): number {
  // typeof: inherited names (constructor, __proto__) are not numbers; non-strings never match.
  const i = typeof order === 'string' ? ORDER_INDEX[order] : undefined;
  return typeof i === 'number' ? i : unknownOrder(order, fn);
}

/**
 * The errors are thrown out of line: V8 inlines a function by its bytecode size, and the
 * messages would double that of orderIndex and isExtrinsic, which every conversion runs.
 */
function unknownOrder(order: unknown, fn: string): never {
  throw new RangeError(`${fn}: unknown Euler order ${JSON.stringify(order)}; expected one of ${EULER_ORDERS.join(' ')}`);
}

function isExtrinsic(frame: EulerFrame, fn: string): boolean {
  if (frame === 'intrinsic') return false;
  if (frame !== 'extrinsic') unknownFrame(frame, fn);
  return true;
}

function unknownFrame(frame: unknown, fn: string): never {
  throw new RangeError(`${fn}: unknown Euler frame ${JSON.stringify(frame)}; expected 'intrinsic' or 'extrinsic'`);
}

/** The order's three axis indices (x = 0, y = 1, z = 2). RangeError on an unknown order. */
export function eulerAxes(order: EulerOrder): readonly [Axis, Axis, Axis] {
  return AXES[orderIndex(order, 'eulerAxes')]!;
}

/** True for the six proper-Euler orders (first axis = last axis), e.g. 'ZXZ'. */
export function isProperEuler(order: EulerOrder): boolean {
  const axes = AXES[orderIndex(order, 'isProperEuler')]!;
  return axes[0] === axes[2];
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
  const seq = SEQUENCES[slotOf(order, frame, 'lockedCombination')]!;
  checkNumber('lockedCombination', 'middleRad', middleRad);
  const band = lockBand(seq.proper, middleRad);
  if (band === 0) return null;
  if (seq.proper) return band > 0 ? 'a+c' : 'a-c';
  // Tait–Bryan: the method determines a + p·c at +π/2 and a − p·c at −π/2, p being the
  // parity of the sequence as evaluated (reversed, so negated, for extrinsic).
  return band * seq.parity > 0 ? 'a+c' : 'a-c';
}

/**
 * The unit quaternion of the Euler angles (radians) in the given order and frame
 * (default intrinsic). RangeError on an unknown order or frame, or a non-finite angle.
 */
export function fromEuler(angles: Angles, order: EulerOrder, frame: EulerFrame = 'intrinsic'): Quat {
  const kernel = FROM_EULER[slotOf(order, frame, 'fromEuler')]!;
  const a0 = angles[0], a1 = angles[1], a2 = angles[2];
  if (a0 * 0 + a1 * 0 + a2 * 0 !== 0) nonFiniteAngle(angles);
  return kernel(a0, a1, a2);
}

/** Throws the RangeError that names the first non-finite angle. */
function nonFiniteAngle(angles: Angles): void {
  checkNumber('fromEuler', 'angles[0]', angles[0]);
  checkNumber('fromEuler', 'angles[1]', angles[1]);
  checkNumber('fromEuler', 'angles[2]', angles[2]);
}

/**
 * Euler angles (radians) of the rotation q (need not be unit) in the given order and frame.
 *
 * Ranges: first and third in (−π, π]; middle in [−π/2, π/2] (Tait–Bryan) or [0, π]
 * (proper Euler). `gimbalLock` is true when the middle angle is within GIMBAL_LOCK_EPSILON
 * of its singular value; then the third angle is 0 and the first carries the determined
 * sum or difference (see lockedCombination), in both frames.
 *
 * Method (after Bernardes & Viollet 2022, described in `./eulerMethod.ts`): the quaternion
 * components are paired so that each pair is (norm)·(cos, sin) of the half-sum or
 * half-difference of the outer angles; the middle angle comes from the two squared norms,
 * the outer angles from atan2 of complex products of the pairs. No asin or acos loses
 * accuracy anywhere, next to the lock band included.
 * RangeError on the zero quaternion, non-finite input, unknown order or frame.
 */
export function toEuler(q: Quat, order: EulerOrder, frame: EulerFrame = 'intrinsic'): { angles: Angles; gimbalLock: boolean } {
  return TO_EULER[slotOf(order, frame, 'toEuler')]!(q);
}
