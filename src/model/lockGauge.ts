// How close the rig is to gimbal lock, as a continuous measure, and the direction it loses.
// Pure; angles in radians. Ring conventions: see ./rigRings.ts.
//
// Turning the rings at rates θ̇ = (θ̇_outer, θ̇_middle, θ̇_inner) spins the body at
// ω = J θ̇ with J = [u_outer u_middle u_inner], the rings' world axes as columns. The rig can
// turn the body about every direction exactly when J is invertible; the smallest singular
// value of J says how well. The middle axis is perpendicular to both others in every order
// (adjacent axes of a sequence differ, and each ring turns about its own axis), so JᵀJ is
//   [1 0 s; 0 1 0; s 0 1],  s = u_outer · u_inner,
// with eigenvalues 1, 1 + |s|, 1 − |s|: the smallest singular value is √(1 − |s|), already
// normalised (1 for mutually perpendicular axes, 0 in lock).
import { fromAxisAngle, fromEuler, isProperEuler, multiply, toEuler, type Angles, type EulerFrame, type EulerOrder, type Vec3 } from '../math';
import { ringAxesWorld } from './rigRings';

export type LockCombination = 'a+c' | 'a-c';

export interface LockMeasure {
  /** Smallest singular value of the angle-rate → angular-velocity map, in [0, 1]. */
  readonly span: number;
  /** u_outer · u_inner: ±1 when the outer and inner rings turn about the same axis. */
  readonly alignment: number;
  /**
   * Unit world direction about which the rings turn the body least well: the left singular
   * vector of the smallest singular value. In lock it is the lost axis, perpendicular to
   * all three ring axes.
   */
  readonly weakAxis: Vec3;
  /**
   * What the outer and inner angles still determine together when the axes align: with the
   * axes parallel (s > 0) the two rings add up, so only a + c counts; antiparallel, a − c.
   */
  readonly combination: LockCombination;
  /** Ring speed needed per unit of body speed about the weak axis, 1/span (Infinity in lock). */
  readonly rateGain: number;
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return { x: a.y * b.z - a.z * b.y, y: a.z * b.x - a.x * b.z, z: a.x * b.y - a.y * b.x };
}

function dotV(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

export function lockMeasure(anglesRad: Angles, order: EulerOrder, frame: EulerFrame): LockMeasure {
  const [outer, middle, inner] = ringAxesWorld(anglesRad, order, frame);
  const s = Math.max(-1, Math.min(1, dotV(outer, inner)));
  const sign = s < 0 ? -1 : 1;
  // √(1 − |s|) = |u_outer − sign·u_inner| / √2, which keeps its accuracy next to the lock,
  // where 1 − |s| would cancel to 0 long before the angle does.
  const span = Math.min(1, Math.hypot(outer.x - sign * inner.x, outer.y - sign * inner.y, outer.z - sign * inner.z) / Math.SQRT2);
  // JJᵀ keeps u_middle as an eigenvector (eigenvalue 1); in the plane of u_outer and u_inner
  // its eigenvectors are their bisectors u_outer ± u_inner, and the weak one is the bisector
  // perpendicular to u_outer + sign·u_inner. That sum never vanishes (its length is ≥ √2).
  const bisector = { x: outer.x + sign * inner.x, y: outer.y + sign * inner.y, z: outer.z + sign * inner.z };
  const w = cross(middle, bisector);
  const n = Math.hypot(w.x, w.y, w.z);
  return {
    span,
    alignment: s,
    weakAxis: { x: w.x / n, y: w.y / n, z: w.z / n },
    combination: s < 0 ? 'a-c' : 'a+c',
    rateGain: span === 0 ? Infinity : 1 / span,
  };
}

/** Degrees the "try to turn about the lost axis" action turns the body. */
export const LOST_AXIS_TURN_DEG = 10;

const TWO_PI = 2 * Math.PI;

function nearestTurn(angle: number, reference: number): number {
  return angle + TWO_PI * Math.round((reference - angle) / TWO_PI);
}

/**
 * The rig's angles along a turn of the body by `totalRad` about the world axis `axis`,
 * in `steps` equal steps, starting from `startRad` (steps + 1 triples, the first is the start).
 * Each step takes, of the two angle triples that give its orientation, the one nearest the
 * previous step (every angle unwrapped by whole turns), so any jump in the result is forced
 * by the geometry, not by the ranges toEuler reports in.
 */
export function turnPath(
  startRad: Angles,
  order: EulerOrder,
  frame: EulerFrame,
  axis: Vec3,
  totalRad: number,
  steps: number,
): Angles[] {
  if (!Number.isInteger(steps) || steps < 1) throw new RangeError(`steps must be a positive integer, got ${steps}`);
  const start = fromEuler(startRad, order, frame);
  const proper = isProperEuler(order);
  const path: Angles[] = [startRad];
  let previous = startRad;
  for (let k = 1; k <= steps; k++) {
    const turned = multiply(fromAxisAngle(axis, (totalRad * k) / steps), start);
    const [a, b, c] = toEuler(turned, order, frame).angles;
    // The same rotation written the other way: (a + π, π − b, c + π) for Tait–Bryan,
    // (a + π, −b, c + π) for proper Euler.
    const candidates: Angles[] = [
      [a, b, c],
      [a + Math.PI, proper ? -b : Math.PI - b, c + Math.PI],
    ];
    let best: Angles = previous;
    let bestDistance = Infinity;
    for (const candidate of candidates) {
      const unwrapped: Angles = [
        nearestTurn(candidate[0], previous[0]),
        nearestTurn(candidate[1], previous[1]),
        nearestTurn(candidate[2], previous[2]),
      ];
      const distance =
        (unwrapped[0] - previous[0]) ** 2 + (unwrapped[1] - previous[1]) ** 2 + (unwrapped[2] - previous[2]) ** 2;
      if (distance < bestDistance) {
        best = unwrapped;
        bestDistance = distance;
      }
    }
    path.push(best);
    previous = best;
  }
  return path;
}
