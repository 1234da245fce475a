/**
 * Quaternion algebra: construction, Hamilton product, conjugate, inverse, norm.
 * Conventions: see `./types.ts`.
 */
import type { Quat, Vec3 } from './types';
import { checkNumber, checkQuat, checkRotation, describeQuat, overflow } from './validate';

/** A quaternion w + xi + yj + zk. RangeError if a component is not a finite number. */
export function quat(w: number, x: number, y: number, z: number): Quat {
  checkNumber('quat', 'w', w);
  checkNumber('quat', 'x', x);
  checkNumber('quat', 'y', y);
  checkNumber('quat', 'z', z);
  return { w, x, y, z };
}

/** A 3-vector. RangeError if a component is not a finite number. */
export function vec3(x: number, y: number, z: number): Vec3 {
  checkNumber('vec3', 'x', x);
  checkNumber('vec3', 'y', y);
  checkNumber('vec3', 'z', z);
  return { x, y, z };
}

/** The identity rotation [1, (0, 0, 0)]. */
export const IDENTITY: Quat = Object.freeze({ w: 1, x: 0, y: 0, z: 0 });

/**
 * Hamilton product a·b = [a.w b.w − a·b, a.w b + b.w a + a × b].
 * As rotations, a·b applies b first, then a. RangeError on non-finite input or overflow.
 */
export function multiply(a: Quat, b: Quat): Quat {
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  const bw = b.w, bx = b.x, by = b.y, bz = b.z;
  const w = aw * bw - ax * bx - ay * by - az * bz;
  const x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx;
  const z = aw * bz + ax * by - ay * bx + az * bw;
  if ((w + x + y + z) * 0 !== 0) {
    checkQuat('multiply', 'a', a);
    checkQuat('multiply', 'b', b);
    overflow('multiply', `${describeQuat(a)} · ${describeQuat(b)}`);
  }
  return { w, x, y, z };
}

/** q̄ = [w, −v]. For a unit quaternion this is the inverse rotation. */
export function conjugate(q: Quat): Quat {
  checkQuat('conjugate', 'q', q);
  return { w: q.w, x: -q.x, y: -q.y, z: -q.z };
}

/** −q: the other quaternion of the same rotation. */
export function negate(q: Quat): Quat {
  checkQuat('negate', 'q', q);
  return { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
}

/**
 * q or −q, whichever lies in the hemisphere of `reference` (⟨reference, ·⟩ ≥ 0): the same
 * rotation, written so that a path through both is continuous on S³ (and a slerp between
 * them short). Returns q itself when it already is.
 */
export function sameHemisphere(reference: Quat, q: Quat): Quat {
  return reference.w * q.w + reference.x * q.x + reference.y * q.y + reference.z * q.z < 0 ? { w: -q.w, x: -q.x, y: -q.y, z: -q.z } : q;
}

/** Each quaternion in the hemisphere of the one before (the first in that of `start`): a sign-continuous path. */
export function signContinuous(quats: readonly Quat[], start: Quat): Quat[] {
  const out: Quat[] = [];
  let previous = start;
  for (const q of quats) {
    previous = sameHemisphere(previous, q);
    out.push(previous);
  }
  return out;
}

/** The 4D dot product ⟨a, b⟩ = cos of the angle between unit a and b on S³. */
export function dot(a: Quat, b: Quat): number {
  const d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (d * 0 !== 0) {
    checkQuat('dot', 'a', a);
    checkQuat('dot', 'b', b);
    overflow('dot', `${describeQuat(a)} · ${describeQuat(b)}`);
  }
  return d;
}

/** ‖q‖ = √(w² + x² + y² + z²), without overflow or underflow for extreme components. */
export function norm(q: Quat): number {
  checkQuat('norm', 'q', q);
  return Math.hypot(q.w, q.x, q.y, q.z);
}

/** q⁻¹ = q̄ / ‖q‖². RangeError on the zero quaternion or non-finite input. */
export function inverse(q: Quat): Quat {
  checkRotation('inverse', 'q', q);
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (n2 === 0 || n2 === Infinity) {
    // ‖q‖² under- or overflows: fall back to the scaled norm.
    const n = Math.hypot(q.w, q.x, q.y, q.z);
    const w = q.w / n / n, x = -q.x / n / n, y = -q.y / n / n, z = -q.z / n / n;
    if ((w + x + y + z) * 0 !== 0) overflow('inverse', describeQuat(q));
    return { w, x, y, z };
  }
  return { w: q.w / n2, x: -q.x / n2, y: -q.y / n2, z: -q.z / n2 };
}

/** q / ‖q‖. RangeError on the zero quaternion or non-finite input. */
export function normalize(q: Quat): Quat {
  checkRotation('normalize', 'q', q);
  return normalizeUnchecked(q);
}

/** normalize without the input checks; q must be finite and non-zero. */
export function normalizeUnchecked(q: Quat): Quat {
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  const n = n2 > 1e-300 && n2 < 1e300 ? Math.sqrt(n2) : Math.hypot(q.w, q.x, q.y, q.z);
  return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
}
