/**
 * Input checks shared by the math module (internal, not re-exported).
 *
 * Hot functions compute first and check the result with one comparison
 * (`(a + b + c + d) * 0 === 0` fails for any NaN or ±Infinity); only on failure do they
 * call one of the `fail…` functions below, which find the offending input and name it.
 */
import type { Quat, Vec3 } from './types';

/** Formats a number so that NaN, ±Infinity and −0 stay visible in messages. */
function num(value: unknown): string {
  if (typeof value !== 'number') return `${typeof value} ${String(value)}`;
  return Object.is(value, -0) ? '-0' : String(value);
}

export function describeQuat(q: Quat): string {
  return `(w=${num(q.w)}, x=${num(q.x)}, y=${num(q.y)}, z=${num(q.z)})`;
}

export function describeVec(v: Vec3): string {
  return `(x=${num(v.x)}, y=${num(v.y)}, z=${num(v.z)})`;
}

export function isFiniteNumber(value: unknown): value is number {
  return typeof value === 'number' && Number.isFinite(value);
}

export function isFiniteQuat(q: Quat): boolean {
  return isFiniteNumber(q.w) && isFiniteNumber(q.x) && isFiniteNumber(q.y) && isFiniteNumber(q.z);
}

export function isFiniteVec(v: Vec3): boolean {
  return isFiniteNumber(v.x) && isFiniteNumber(v.y) && isFiniteNumber(v.z);
}

function requireObject(fn: string, name: string, value: unknown, kind: string): void {
  if (typeof value !== 'object' || value === null) {
    throw new TypeError(`${fn}: ${name} must be a ${kind} object, got ${String(value)}`);
  }
}

/** Throws unless `q` is a quaternion with finite components. */
export function checkQuat(fn: string, name: string, q: Quat): void {
  requireObject(fn, name, q, 'quaternion');
  if (!isFiniteQuat(q)) {
    throw new RangeError(`${fn}: ${name} must have finite components, got ${describeQuat(q)}`);
  }
}

/** Throws unless `q` has finite components and is not zero (it must stand for a rotation). */
export function checkRotation(fn: string, name: string, q: Quat): void {
  checkQuat(fn, name, q);
  if (q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0) {
    throw new RangeError(`${fn}: ${name} is the zero quaternion, which is no rotation`);
  }
}

export function checkVec(fn: string, name: string, v: Vec3): void {
  requireObject(fn, name, v, 'vector');
  if (!isFiniteVec(v)) {
    throw new RangeError(`${fn}: ${name} must have finite components, got ${describeVec(v)}`);
  }
}

export function checkNumber(fn: string, name: string, value: number): void {
  if (!isFiniteNumber(value)) {
    throw new RangeError(`${fn}: ${name} must be a finite number, got ${num(value)}`);
  }
}

/**
 * Called when a computed result is not finite although each input passed the checks:
 * the inputs were finite but so large that the arithmetic overflowed.
 */
export function overflow(fn: string, detail: string): never {
  throw new RangeError(`${fn}: result overflowed for ${detail}`);
}
