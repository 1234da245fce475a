/**
 * The exponential map between pure quaternions (3-vectors) and unit quaternions, and powers.
 * For a unit q = [cos φ, n sin φ] (a rotation by θ = 2φ about n): log q = φ n = (θ/2) n,
 * exp(φ n) = q, and q^t = exp(t log q), the rotation by tθ about n.
 * Conventions: see `./types.ts`.
 */
import type { Quat, Vec3 } from './types';
import { checkNumber, checkRotation, checkVec, overflow } from './validate';

/**
 * The vector part φ·n of the principal logarithm of q/‖q‖, with φ = atan2(‖v‖, w) ∈ [0, π]:
 * (θ/2)·n for a unit q rotating by θ about n. (The scalar part ln‖q‖ of the full logarithm
 * is dropped; it is 0 for unit q.) log(q) and log(−q) differ: −q takes the other way round.
 * For q = −1 (φ = π, no axis) it returns (π, 0, 0). RangeError on zero or non-finite q.
 */
export function log(q: Quat): Vec3 {
  checkRotation('log', 'q', q);
  return logUnchecked(q.w, q.x, q.y, q.z);
}

export function logUnchecked(w: number, x: number, y: number, z: number): Vec3 {
  const s = Math.hypot(x, y, z);
  if (s === 0) return { x: w < 0 ? Math.PI : 0, y: 0, z: 0 };
  const half = Math.atan2(s, w);
  if (s < 1e-280) {
    // Tiny (possibly subnormal) vector part: half/s would overflow; take the axis from the
    // vector scaled up by 2^600 instead.
    const ux = x * 2 ** 600, uy = y * 2 ** 600, uz = z * 2 ** 600;
    const n = Math.hypot(ux, uy, uz);
    return { x: (ux / n) * half, y: (uy / n) * half, z: (uz / n) * half };
  }
  const k = half / s;
  return { x: x * k, y: y * k, z: z * k };
}

/**
 * exp of the pure quaternion [0, v]: [cos ‖v‖, (v/‖v‖) sin ‖v‖], a unit quaternion
 * (the rotation by 2‖v‖ about v). sin(x)/x is exact at 0 and accurate for every other x,
 * so no series or cut-off is needed. RangeError on non-finite v.
 */
export function exp(v: Vec3): Quat {
  checkVec('exp', 'v', v);
  const r = expUnchecked(v.x, v.y, v.z);
  if ((r.w + r.x) * 0 !== 0) overflow('exp', `v = (${v.x}, ${v.y}, ${v.z})`);
  return r;
}

export function expUnchecked(x: number, y: number, z: number): Quat {
  const angle = Math.hypot(x, y, z);
  const k = angle === 0 ? 1 : Math.sin(angle) / angle;
  return { w: Math.cos(angle), x: x * k, y: y * k, z: z * k };
}

/**
 * q^t = ‖q‖^t · exp(t · log q): for unit q, the rotation by t times q's angle about q's axis
 * (taking q's own way round: pow(−q, t) ≠ pow(q, t) unless t is an even integer).
 * For q a negative real, q^t turns about the x axis, as log does.
 * RangeError on zero or non-finite q or non-finite t.
 */
export function pow(q: Quat, t: number): Quat {
  checkRotation('pow', 'q', q);
  checkNumber('pow', 't', t);
  const s = Math.hypot(q.x, q.y, q.z);
  const scale = Math.pow(Math.hypot(q.w, s), t);
  const angle = t * Math.atan2(s, q.w);
  // The axis first, then the sine: sin(angle)/s overflows when s is tiny (even subnormal)
  // and angle is not, e.g. q near −1 with t ≠ 0. The axis of a tiny s is scaled up first.
  const up = s < 1e-280 ? 2 ** 600 : 1;
  const su = s * up;
  const k = Math.sin(angle) * scale;
  const r = s === 0
    ? { w: Math.cos(angle) * scale, x: Math.sin(angle) * scale, y: 0, z: 0 }
    : { w: Math.cos(angle) * scale, x: ((q.x * up) / su) * k, y: ((q.y * up) / su) * k, z: ((q.z * up) / su) * k };
  if ((r.w + r.x + r.y + r.z) * 0 !== 0) overflow('pow', `q^${t}`);
  return r;
}
