// The math behind the concept check's keys: small predicates over src/math that the items'
// `verify` functions use to pick the option the math agrees with (tests/unit/check checks
// every key against them). Pure: math only.
import {
  angleBetween, conjugate, fromAxisAngle, fromEuler, interpolate, interpolateEuler, multiply, negate,
  rotate, toMatrix, angularVelocity, type Angles, type EulerOrder, type Quat, type Vec3,
} from '../math';

/** Two orientations this close (radians) are the same; far below any item's differences. */
export const SAME_ROTATION_RAD = 1e-9;
/** Componentwise closeness of two quaternions or vectors (not up to sign). */
const SAME_COMPONENTS = 1e-9;
/** A small angle step for numerical derivatives (radians). */
const STEP_RAD = 1e-4;

export const DEG = Math.PI / 180;
export const X: Vec3 = { x: 1, y: 0, z: 0 };
export const Y: Vec3 = { x: 0, y: 1, z: 0 };
export const Z: Vec3 = { x: 0, y: 0, z: 1 };
/** Vectors that between them reveal any difference of rotations. */
const PROBES: readonly Vec3[] = [X, Y, Z, { x: 0.3, y: -1.2, z: 2 }];

export const turn = (axis: Vec3, degrees: number): Quat => fromAxisAngle(axis, degrees * DEG);
export const eulerDeg = (degrees: Angles, order: EulerOrder, frame: 'intrinsic' | 'extrinsic' = 'intrinsic'): Quat =>
  fromEuler([degrees[0] * DEG, degrees[1] * DEG, degrees[2] * DEG], order, frame);

/** Same orientation (q and −q count as the same). */
export const sameRotation = (a: Quat, b: Quat): boolean => angleBetween(a, b) < SAME_ROTATION_RAD;

/** Same quaternion, component by component (q and −q differ). */
export const sameQuat = (a: Quat, b: Quat): boolean =>
  Math.abs(a.w - b.w) + Math.abs(a.x - b.x) + Math.abs(a.y - b.y) + Math.abs(a.z - b.z) < SAME_COMPONENTS;

export const sameVec = (a: Vec3, b: Vec3): boolean => Math.abs(a.x - b.x) + Math.abs(a.y - b.y) + Math.abs(a.z - b.z) < SAME_COMPONENTS;

/** q and p turn every probe vector to the same place. */
export const rotateAlike = (q: Quat, p: Quat): boolean => PROBES.every((v) => sameVec(rotate(q, v), rotate(p, v)));

/** The vector part of q̄ v q: the "other" sandwich, as some texts write it. */
export function reverseSandwich(q: Quat, v: Vec3): Vec3 {
  const r = multiply(multiply(conjugate(q), { w: 0, ...v }), q);
  return { x: r.x, y: r.y, z: r.z };
}

/** The sum of two quaternions, normalised: a tempting but wrong way to compose. */
export function normalisedSum(p: Quat, q: Quat): Quat {
  const s = { w: p.w + q.w, x: p.x + q.x, y: p.y + q.y, z: p.z + q.z };
  const n = Math.hypot(s.w, s.x, s.y, s.z);
  return { w: s.w / n, x: s.x / n, y: s.y / n, z: s.z / n };
}

/**
 * True when, at middle angle `middleDeg`, changing the first angle and changing the third turn
 * the body about the same axis (one degree of freedom lost): the definition of gimbal lock.
 */
export function outerAndInnerAlign(order: EulerOrder, middleDeg: number, first = 25, third = -40): boolean {
  const base: Angles = [first * DEG, middleDeg * DEG, third * DEG];
  const at = (da: number, dc: number) => fromEuler([base[0] + da, base[1], base[2] + dc], order);
  const viaFirst = at(STEP_RAD, 0);
  return sameRotation(viaFirst, at(0, STEP_RAD)) || sameRotation(viaFirst, at(0, -STEP_RAD));
}

/** The column `index` of q's rotation matrix (column vectors): where q sends that axis. */
export function matrixColumn(q: Quat, index: 0 | 1 | 2): Vec3 {
  const m = toMatrix(q);
  return { x: m[index]!, y: m[3 + index]!, z: m[6 + index]! };
}

/** The angle (radians) turned along Euler-angle interpolation between two keys, summed over `steps` pieces. */
export function eulerPathAngle(from: Angles, to: Angles, order: EulerOrder, steps = 400): number {
  const keys = [{ time: 0, angles: from.map((d) => d * DEG) as unknown as Angles }, { time: 1, angles: to.map((d) => d * DEG) as unknown as Angles }];
  let total = 0;
  let previous = interpolateEuler(keys, 0, order);
  for (let i = 1; i <= steps; i++) {
    const q = interpolateEuler(keys, i / steps, order);
    total += angleBetween(previous, q);
    previous = q;
  }
  return total;
}

/** Where NLERP between q0 and q1 is at u: the angle from q0 and whether it is on SLERP's arc. */
export function nlerpProgress(q0: Quat, q1: Quat, u: number): { angle: number; onArc: boolean } {
  const keys = [{ time: 0, q: q0 }, { time: 1, q: q1 }];
  const n = interpolate(keys, u, 'nlerp');
  const angle = angleBetween(q0, n);
  const onArc = sameRotation(n, interpolate(keys, angle / angleBetween(q0, q1), 'slerp'));
  return { angle, onArc };
}

/** How much the angular velocity jumps (radians per second) at the key at `time` of a method. */
export function velocityJump(keys: readonly { time: number; q: Quat }[], time: number, method: 'slerp' | 'squad'): number {
  const h = 1e-5;
  const at = (t: number) => interpolate(keys, t, method);
  const before = angularVelocity(at(time - 2 * h), at(time - h), h);
  const after = angularVelocity(at(time + h), at(time + 2 * h), h);
  return Math.hypot(after.x - before.x, after.y - before.y, after.z - before.z);
}

export { negate, multiply, rotate, toMatrix, angleBetween, interpolate };
