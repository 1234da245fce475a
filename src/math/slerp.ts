/**
 * Spherical linear interpolation on the unit quaternion sphere S³.
 * Conventions: see `./types.ts`.
 */
import type { Quat, SlerpPath } from './types';
import { normalizeUnchecked } from './quat';
import { checkNumber, checkRotation } from './validate';

/**
 * The point a fraction t along the great-circle arc from a to b (normalised; a and b need
 * not be unit). Equals a (a⁻¹b)^t and the seed's sin((1−t)φ)/sin φ · a + sin(tφ)/sin φ · b.
 *
 * path 'shortest' (default) replaces b by −b when a·b < 0, so the arc is at most 90° on S³,
 * i.e. a rotation of at most 180° (VRML, X3D, glTF players do this). At t = 1 it then returns
 * −b, the same rotation as b, so the path stays continuous. 'direct' follows the seed's
 * formula literally and may go the long way round. For exactly opposite a and b with 'direct'
 * there is no unique great circle; the path chosen is a·exp(i·πt), a full turn about a's
 * own (body) x axis.
 *
 * Accuracy: there is no acos and no linear fallback. The usual case (a and b of one length,
 * t in [0, 1], an arc of at most 90°) uses the chord frame: σ = b + a and δ = b − a are
 * orthogonal, a and b lie at ∓h from σ̂ towards δ̂ with h = atan(‖δ‖/‖σ‖) half the arc, and
 * the result is cos θ σ̂ + sin θ δ̂ with θ = (2t − 1)h. Everything else goes through â and
 * the unit ê orthogonal to it towards b: â cos(tφ) + ê sin(tφ). Either way the one small
 * vector (δ, or b̂ ∓ â) is a difference of nearly equal numbers, exact by Sterbenz's lemma,
 * so the result is accurate to ~1e-16 for nearly equal, nearly opposite and in-between
 * inputs alike.
 * t outside [0, 1] extrapolates along the same circle.
 * RangeError on zero or non-finite a or b, non-finite t, or an unknown path.
 */
export function slerp(a: Quat, b: Quat, t: number, path: SlerpPath = 'shortest'): Quat {
  if (path !== 'shortest' && path !== 'direct') unknownPath(path);
  return slerpCore(a, b, t, path === 'shortest');
}

function unknownPath(path: unknown): never {
  throw new RangeError(`slerp: unknown path ${JSON.stringify(path)}; expected 'shortest' or 'direct'`);
}

/**
 * Largest |σ·δ| / (‖σ‖² + ‖δ‖²), i.e. |‖b‖² − ‖a‖²| / 2(‖a‖² + ‖b‖²), for the chord frame. It
 * tilts the frame and costs about that much accuracy, so it is held to an ulp or two: unit
 * inputs pass; others, say products of unit quaternions, may go the general way.
 */
const SAME_LENGTH = 2.5e-16;

/** ‖a‖² + ‖b‖² outside (TINY_SQUARES, HUGE_SQUARES) may have lost digits to under- or overflow. */
const TINY_SQUARES = 1e-150;
const HUGE_SQUARES = 1e150;

/**
 * slerp from a to b (to −b instead when `shortest` and a·b < 0); RangeError on invalid input.
 *
 * Here the usual case takes the chord frame (see slerp). Not the long way round: there σ is
 * the small vector, and its rounding (σ·δ = ‖b‖² − ‖a‖² ≠ 0 by an ulp) would tilt σ̂ by
 * ε/‖σ‖ at the middle of the arc. slerpCore and shortArc are each small enough for V8 to
 * inline (at most 460 bytes of bytecode), so a caller that only reads the result never
 * allocates it.
 */
export function slerpCore(a: Quat, b: Quat, t: number, shortest: boolean): Quat {
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  // For a·b < 0 the short arc goes to −b (shortest), the long one to b (direct). Negating b
  // is exact and makes σ and δ those of the pair (a, −b), −δ and −σ bit for bit, so one
  // branch here serves where the arc's formula would otherwise branch on the sign thrice.
  const obtuse = aw * b.w + ax * b.x + ay * b.y + az * b.z < 0;
  const k = shortest && obtuse ? -1 : 1;
  const bw = k * b.w, bx = k * b.x, by = k * b.y, bz = k * b.z;
  const sw = bw + aw, sx = bx + ax, sy = by + ay, sz = bz + az;
  const dw = bw - aw, dx = bx - ax, dy = by - ay, dz = bz - az;
  const ss = sw * sw + sx * sx + sy * sy + sz * sz, dd = dw * dw + dx * dx + dy * dy + dz * dz;
  const n2 = ss + dd, sd = sw * dw + sx * dx + sy * dy + sz * dz; // sd = ‖b‖² − ‖a‖²
  if (n2 > TINY_SQUARES && n2 < HUGE_SQUARES && Math.abs(sd) <= SAME_LENGTH * n2
    && ss * dd > 0 && t >= 0 && t <= 1 && (shortest || !obtuse)) {
    return shortArc(sw, sx, sy, sz, dw, dx, dy, dz, ss, dd, t);
  }
  return slerpGeneral(a, b, t, shortest);
}

/** cos θ σ̂ + sin θ δ̂ with θ = (2t − 1)h, h = atan(‖δ‖/‖σ‖) ≤ π/4 (up to rounding). */
function shortArc(
  sw: number, sx: number, sy: number, sz: number, dw: number, dx: number, dy: number, dz: number,
  ss: number, dd: number, t: number,
): Quat {
  const nS = Math.sqrt(ss), nD = Math.sqrt(dd);
  const s = Math.sin((2 * t - 1) * Math.atan(nD / nS));
  const c = Math.sqrt(1 - s * s); // cos θ, θ within about ±π/4: no cancellation
  const kS = c / nS, kD = s / nD;
  return { w: kS * sw + kD * dw, x: kS * sx + kD * dx, y: kS * sy + kD * dy, z: kS * sz + kD * dz };
}

/**
 * Any valid input (RangeError otherwise), by the frame of â and the unit ê orthogonal to it
 * towards b: â cos(tφ) + ê sin(tφ), ê being b̂ ∓ â with its part along â removed. For b = −a
 * exactly and 'direct' the path is a full turn about a's body x axis, through
 * â·i = (−x, w, z, −y).
 */
function slerpGeneral(a: Quat, b: Quat, t: number, shortest: boolean): Quat {
  checkRotation('slerp', 'a', a);
  checkRotation('slerp', 'b', b);
  checkNumber('slerp', 't', t);
  const ua = normalizeUnchecked(a), ub = normalizeUnchecked(b);
  const aw = ua.w, ax = ua.x, ay = ua.y, az = ua.z;
  // The sign of a·b as given (as the fast path and dot() see it), unless that overflowed.
  const d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const sg = shortest && (Number.isFinite(d) ? d : aw * ub.w + ax * ub.x + ay * ub.y + az * ub.z) < 0 ? -1 : 1;
  const bw = sg * ub.w, bx = sg * ub.x, by = sg * ub.y, bz = sg * ub.z;
  const ab = aw * bw + ax * bx + ay * by + az * bz;
  const s = ab < 0 ? -1 : 1;
  const ew0 = bw - s * aw, ex0 = bx - s * ax, ey0 = by - s * ay, ez0 = bz - s * az;
  const c = aw * ew0 + ax * ex0 + ay * ey0 + az * ez0;
  const ew = ew0 - c * aw, ex = ex0 - c * ax, ey = ey0 - c * ay, ez = ez0 - c * az;
  const ee = ew * ew + ex * ex + ey * ey + ez * ez;
  if (ee === 0) {
    if (ab > 0) return ua;
    const ca = Math.cos(Math.PI * t), se = Math.sin(Math.PI * t);
    return { w: aw * ca - ax * se, x: ax * ca + aw * se, y: ay * ca + az * se, z: az * ca - ay * se };
  }
  const ne = Math.sqrt(ee);
  const phi = Math.atan2(ne, ab);
  const ca = Math.cos(t * phi), se = Math.sin(t * phi) / ne;
  return { w: aw * ca + ew * se, x: ax * ca + ex * se, y: ay * ca + ey * se, z: az * ca + ez * se };
}
