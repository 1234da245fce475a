// Where an Euler-angle track comes near gimbal lock: the stretches of time when the middle
// angle is within a few degrees of its singular value (±90° for Tait–Bryan orders, 0° or 180°
// for proper Euler). There the outer and inner rings nearly line up, the first and third
// angles swing fast for a slow turn of the body, and noise in the data becomes large jumps.
// Pure: the import report lists these stretches and the Euler-angle plot shades them.
import { isProperEuler, type EulerOrder } from '../math';
import type { Degrees3 } from './scene';

/** "Near lock": the middle angle within 10° of singular, where the angle rates exceed 5.7× the body's. */
export const NEAR_LOCK_DEG = 10;

export interface LockSpan {
  /** First and last time (s) of the stretch. */
  readonly start: number;
  readonly end: number;
  /** Closest approach to the singular middle angle (degrees), and when. */
  readonly closestDeg: number;
  readonly at: number;
}

/** How far (degrees, in [0, 90]) the middle angle is from the nearest singular value. */
export function lockDistanceDeg(middleDeg: number, order: EulerOrder): number {
  const rad = (middleDeg * Math.PI) / 180;
  const s = isProperEuler(order) ? Math.abs(Math.sin(rad)) : Math.abs(Math.cos(rad));
  return (Math.asin(Math.min(1, s)) * 180) / Math.PI;
}

export function nearLockSpans(times: readonly number[], frames: readonly Degrees3[], order: EulerOrder, thresholdDeg = NEAR_LOCK_DEG): LockSpan[] {
  const spans: LockSpan[] = [];
  let open: { start: number; end: number; closestDeg: number; at: number } | null = null;
  frames.forEach((angles, i) => {
    const d = lockDistanceDeg(angles[1], order);
    const t = times[i]!;
    if (d < thresholdDeg) {
      if (!open) open = { start: t, end: t, closestDeg: d, at: t };
      open.end = t;
      if (d < open.closestDeg) {
        open.closestDeg = d;
        open.at = t;
      }
    } else if (open) {
      spans.push(open);
      open = null;
    }
  });
  if (open) spans.push(open);
  return spans;
}
