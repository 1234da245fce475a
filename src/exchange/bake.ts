// A method's motion as keys a player's slerp reproduces: Euler angles, NLERP or SQUAD, which no
// VRML, X3D or glTF player interpolates the lab's way, are sampled on a grid that holds every
// key time and is refined where slerp between neighbouring samples strays from the lab.
import { angleBetween, dot, negate, slerp, type Method, type Quat } from '../math';
import { orientationAt } from '../model/sampling';
import type { Scene } from '../model/scene';

/** Aimed-for error (rad), half the promised 0.1°: the check probes points, the promise is for every instant. */
export const BAKE_TOLERANCE_RAD = (0.05 * Math.PI) / 180;
/** Probes inside each interval: 7 catch a turn that leaves and comes back within it. */
const PROBES = 7;
/** Halvings of a key interval at most: 2⁻¹⁶ of a segment is finer than any player's frame. */
const MAX_DEPTH = 16;
/** Samples at most, so that a wild scene (angles of 10⁶ degrees) still exports. */
export const MAX_BAKED_SAMPLES = 50_000;

export interface BakedTrack {
  readonly times: readonly number[];
  /** Each on the same side of S³ as the one before, so a player's slerp between them is the short arc. */
  readonly values: readonly Quat[];
  /** Largest error found at the probes (rad). */
  readonly worstError: number;
}

export function bakeMethod(scene: Scene, method: Method, tolerance = BAKE_TOLERANCE_RAD): BakedTrack {
  const times: number[] = [];
  const values: Quat[] = [];
  let worstError = 0;
  const lab = (t: number) => orientationAt(scene, method, t);
  const push = (t: number, q: Quat) => {
    const previous = values[values.length - 1];
    times.push(t);
    values.push(previous && dot(previous, q) < 0 ? negate(q) : q);
  };
  /** Error of slerp from (t0, q0) to (t1, q1) against the lab, at the probes. */
  const error = (t0: number, q0: Quat, t1: number, q1: Quat): number => {
    let worst = 0;
    for (let k = 1; k <= PROBES; k++) {
      const u = k / (PROBES + 1);
      worst = Math.max(worst, angleBetween(slerp(q0, q1, u), lab(t0 + u * (t1 - t0))));
    }
    return worst;
  };
  const refine = (t0: number, q0: Quat, t1: number, q1: Quat, depth: number): void => {
    const e = error(t0, q0, t1, q1);
    if (e > tolerance && depth < MAX_DEPTH && times.length < MAX_BAKED_SAMPLES) {
      const tm = (t0 + t1) / 2;
      const qm = lab(tm);
      refine(t0, q0, tm, qm, depth + 1);
      refine(tm, qm, t1, q1, depth + 1);
      return;
    }
    worstError = Math.max(worstError, e);
    push(t1, q1);
  };
  const keys = scene.keyframes;
  push(keys[0]!.time, lab(keys[0]!.time));
  for (let i = 1; i < keys.length; i++) {
    const t0 = keys[i - 1]!.time;
    const t1 = keys[i]!.time;
    refine(t0, lab(t0), t1, lab(t1), 0);
  }
  return { times, values, worstError };
}
