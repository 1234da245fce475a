/**
 * Spherical linear interpolation on the unit quaternion sphere S³.
 * Conventions: see `./types.ts`.
 */
import type { Quat, SlerpPath } from './types';
import { checkNumber, checkRotation, describeQuat, overflow } from './validate';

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
 * Accuracy: written as â cos(tφ) + ê sin(tφ), where ê is the unit vector orthogonal to a in
 * the plane of a and b, obtained from b ∓ a (exact by Sterbenz's lemma when b is close to
 * ±a), and φ = atan2(‖b⊥‖, b∥). There is no acos and no linear fallback, so the result is
 * accurate to ~1e-16 for nearly equal, nearly opposite and in-between inputs alike.
 * t outside [0, 1] extrapolates along the same circle.
 * RangeError on zero or non-finite a or b, non-finite t, or an unknown path.
 */
export function slerp(a: Quat, b: Quat, t: number, path: SlerpPath = 'shortest'): Quat {
  if (path !== 'shortest' && path !== 'direct') {
    throw new RangeError(`slerp: unknown path ${JSON.stringify(path)}; expected 'shortest' or 'direct'`);
  }
  const r = slerpCore(a, b, t, path === 'shortest');
  if ((r.w + r.x + r.y + r.z) * 0 !== 0) {
    checkRotation('slerp', 'a', a);
    checkRotation('slerp', 'b', b);
    checkNumber('slerp', 't', t);
    overflow('slerp', `${describeQuat(a)} → ${describeQuat(b)}`);
  }
  return r;
}

/** Relative difference of ‖a‖² and ‖b‖² below which both count as unit (no rescaling of b). */
const SAME_LENGTH = 1e-8;

/** slerp from a to b (to −b instead when `shortest` and a·b < 0), without input checks. */
export function slerpCore(a: Quat, b: Quat, t: number, shortest: boolean): Quat {
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  const aa = aw * aw + ax * ax + ay * ay + az * az;
  const bb = b.w * b.w + b.x * b.x + b.y * b.y + b.z * b.z;
  const flip = shortest && aw * b.w + ax * b.x + ay * b.y + az * b.z < 0;
  // Bring b to a's length when they differ (non-unit input), so that b ∓ a below is small
  // for b near ±a. Unit inputs are left untouched: rescaling by ≈1 would round b.
  const sg = (flip ? -1 : 1) * (Math.abs(aa - bb) > SAME_LENGTH * aa ? Math.sqrt(aa / bb) : 1);
  const bw = sg * b.w, bx = sg * b.x, by = sg * b.y, bz = sg * b.z;
  const ab = aw * bw + ax * bx + ay * by + az * bz;
  // base = b − a (or b + a): same span with a as b, and small, hence exact, when b ≈ ±a.
  const s = ab < 0 ? -1 : 1;
  const ew0 = bw - s * aw, ex0 = bx - s * ax, ey0 = by - s * ay, ez0 = bz - s * az;
  // Remove the component along a: e is b's part orthogonal to a.
  const c = (aw * ew0 + ax * ex0 + ay * ey0 + az * ez0) / aa;
  const ew = ew0 - c * aw, ex = ex0 - c * ax, ey = ey0 - c * ay, ez = ez0 - c * az;
  const ee = ew * ew + ex * ex + ey * ey + ez * ez;
  const na = Math.sqrt(aa);
  if (ee === 0 || ee === Infinity || aa === Infinity) return slerpDegenerate(a, b, t, shortest, ab, na);
  const ne = Math.sqrt(ee);
  const phi = Math.atan2(ne * na, ab);
  const ca = Math.cos(t * phi) / na, se = Math.sin(t * phi) / ne;
  return { w: aw * ca + ew * se, x: ax * ca + ex * se, y: ay * ca + ey * se, z: az * ca + ez * se };
}

/** b is a multiple of a (or zero, or huge): checks the inputs, then handles b = ±a. */
function slerpDegenerate(a: Quat, b: Quat, t: number, shortest: boolean, ab: number, na: number): Quat {
  checkRotation('slerp', 'a', a);
  checkRotation('slerp', 'b', b);
  checkNumber('slerp', 't', t);
  if (na === Infinity || !Number.isFinite(ab)) {
    const sa = Math.hypot(a.w, a.x, a.y, a.z), sb = Math.hypot(b.w, b.x, b.y, b.z);
    const ua = { w: a.w / sa, x: a.x / sa, y: a.y / sa, z: a.z / sa };
    const ub = { w: b.w / sb, x: b.x / sb, y: b.y / sb, z: b.z / sb };
    return slerpCore(ua, ub, t, shortest);
  }
  if (ab > 0) return { w: a.w / na, x: a.x / na, y: a.y / na, z: a.z / na };
  // Exactly opposite: turn about a's body x axis, through â·i = (−x, w, z, −y)/‖a‖.
  const ca = Math.cos(Math.PI * t) / na, se = Math.sin(Math.PI * t) / na;
  return {
    w: a.w * ca - a.x * se,
    x: a.x * ca + a.w * se,
    y: a.y * ca + a.z * se,
    z: a.z * ca - a.y * se,
  };
}
