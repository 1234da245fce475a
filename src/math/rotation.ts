/**
 * Quaternions as rotations: axis–angle, rotating vectors, the angle between orientations.
 * Conventions: see `./types.ts`.
 */
import type { Quat, Vec3 } from './types';
import { checkNumber, checkRotation, checkVec, describeVec, overflow } from './validate';

/**
 * The unit quaternion [cos θ/2, n sin θ/2] of the rotation by `angleRad` about `axis`
 * (right-handed). The axis need not be unit; RangeError on a zero or non-finite axis.
 */
export function fromAxisAngle(axis: Vec3, angleRad: number): Quat {
  checkVec('fromAxisAngle', 'axis', axis);
  checkNumber('fromAxisAngle', 'angleRad', angleRad);
  const n = Math.hypot(axis.x, axis.y, axis.z);
  if (n === 0) throw new RangeError(`fromAxisAngle: axis is the zero vector ${describeVec(axis)}`);
  const half = angleRad / 2;
  const s = Math.sin(half) / n;
  return { w: Math.cos(half), x: axis.x * s, y: axis.y * s, z: axis.z * s };
}

/**
 * The rotation of q (need not be unit) as a unit axis and an angle in [0, π].
 * Uses θ = 2·atan2(‖v‖, |w|), accurate for tiny angles and half turns alike; when w < 0 the
 * axis is flipped so that the angle stays ≤ π. The identity has no axis: it returns
 * axis (1, 0, 0) with angle 0. RangeError on the zero quaternion.
 */
export function toAxisAngle(q: Quat): { axis: Vec3; angle: number } {
  checkRotation('toAxisAngle', 'q', q);
  const s = Math.hypot(q.x, q.y, q.z);
  if (s === 0) return { axis: { x: 1, y: 0, z: 0 }, angle: 0 };
  const angle = 2 * Math.atan2(s, Math.abs(q.w));
  // Scale tiny (possibly subnormal) vector parts up by 2^600 before dividing, so the axis
  // keeps full precision.
  const k = (q.w < 0 ? -1 : 1) * (s < 1e-280 ? 2 ** 600 : 1);
  const x = q.x * k, y = q.y * k, z = q.z * k;
  const n = Math.hypot(x, y, z);
  return { axis: { x: x / n, y: y / n, z: z / n }, angle };
}

/**
 * The active rotation q v q⁻¹ of v (q need not be unit). Computed as
 * v + w t + u × t with t = (2/‖q‖²)(u × v), which equals q v q⁻¹ for any non-zero q.
 */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const w = q.w, ux = q.x, uy = q.y, uz = q.z;
  const n2 = w * w + ux * ux + uy * uy + uz * uz;
  const s = 2 / n2;
  const tx = s * (uy * v.z - uz * v.y);
  const ty = s * (uz * v.x - ux * v.z);
  const tz = s * (ux * v.y - uy * v.x);
  const x = v.x + w * tx + (uy * tz - uz * ty);
  const y = v.y + w * ty + (uz * tx - ux * tz);
  const z = v.z + w * tz + (ux * ty - uy * tx);
  if ((x + y + z) * 0 !== 0 || n2 === 0) {
    checkRotation('rotate', 'q', q);
    checkVec('rotate', 'v', v);
    overflow('rotate', describeVec(v));
  }
  return { x, y, z };
}

/**
 * The rotation angle, in [0, π], of a⁻¹b: how far apart the orientations a and b are.
 * q and −q are the same orientation, so angleBetween(q, −q) = 0. Computed as
 * 2·atan2(‖vec(ā b)‖, |scalar(ā b)|) (no acos, so accurate for nearly equal orientations);
 * a and b need not be unit. RangeError on zero or non-finite input.
 */
export function angleBetween(a: Quat, b: Quat): number {
  const aw = a.w, ax = -a.x, ay = -a.y, az = -a.z;
  const w = aw * b.w - ax * b.x - ay * b.y - az * b.z;
  const x = aw * b.x + ax * b.w + ay * b.z - az * b.y;
  const y = aw * b.y - ax * b.z + ay * b.w + az * b.x;
  const z = aw * b.z + ax * b.y - ay * b.x + az * b.w;
  const s = Math.sqrt(x * x + y * y + z * z);
  const angle = 2 * Math.atan2(s, Math.abs(w));
  if (angle * 0 !== 0 || (w === 0 && s === 0)) {
    checkRotation('angleBetween', 'a', a);
    checkRotation('angleBetween', 'b', b);
    return angleBetweenScaled(a, b);
  }
  return angle;
}

/** angleBetween for inputs whose product under- or overflows: rescale both first. */
function angleBetweenScaled(a: Quat, b: Quat): number {
  const na = Math.hypot(a.w, a.x, a.y, a.z), nb = Math.hypot(b.w, b.x, b.y, b.z);
  const aw = a.w / na, ax = -a.x / na, ay = -a.y / na, az = -a.z / na;
  const bw = b.w / nb, bx = b.x / nb, by = b.y / nb, bz = b.z / nb;
  const w = aw * bw - ax * bx - ay * by - az * bz;
  const x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx;
  const z = aw * bz + ax * by - ay * bx + az * bw;
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}
