/**
 * Types of the math module, and the conventions every file of `src/math` follows.
 *
 * Conventions (stated here once; other files link to this comment):
 * - Quaternions are Hamilton's, scalar first: q = [w, (x, y, z)] = w + xi + yj + zk, ij = k.
 * - Rotations are active and right-handed: v' = q v q⁻¹ (for unit q, q v q̄).
 *   The unit quaternion for a rotation by θ about the unit axis n is [cos θ/2, n sin θ/2];
 *   q and −q are the same rotation (the double cover).
 * - Matrices act on column vectors, v' = M v, and are stored row-major:
 *   [m00, m01, m02, m10, m11, m12, m20, m21, m22].
 * - Angles are radians.
 * - Euler angles [a, b, c] in order 'ABC': intrinsic (rotations about the body's moved axes)
 *   gives M = R_A(a)·R_B(b)·R_C(c); extrinsic (fixed world axes, applied first to last)
 *   gives M = R_C(c)·R_B(b)·R_A(a).
 *
 * Values are plain objects typed `readonly`. Functions never mutate their inputs and
 * always return fresh objects (not frozen: freezing would triple the cost of a product).
 */

export interface Quat {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Row-major 3×3, column-vector convention: v' = M v. */
export type Mat3 = readonly [number, number, number, number, number, number, number, number, number];

/** Three Euler angles in radians, in the order the rotation sequence names them. */
export type Angles = readonly [number, number, number];

export type EulerOrder =
  | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'
  | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

export type EulerFrame = 'intrinsic' | 'extrinsic';

/** How keyframes are interpolated: Euler angles linearly, or one of the quaternion methods. */
export type Method = 'euler' | 'slerp' | 'nlerp' | 'squad';

/** The quaternion interpolation methods of `interpolate`. */
export type QuatMethod = 'slerp' | 'nlerp' | 'squad';

/** Which of the two arcs between q and ±b `slerp` follows. */
export type SlerpPath = 'shortest' | 'direct';
