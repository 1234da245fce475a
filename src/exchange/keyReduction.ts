// Keyframe reduction: the fewest of a long track's frames that, played back by the lab, keep
// the orientation within a tolerance of every frame.
//
// "Played back by the lab" means both ways the lab plays keys: SLERP between the kept keys
// (the short way, as glTF and VRML players do) and Euler angles interpolated linearly (the
// frames' own angles, in the track's order and frame). A span of frames i…j can be replaced
// by its two ends when every frame between is within the tolerance of both reconstructions.
//
// From each kept key the next one is the farthest frame whose span is valid, found by
// doubling and then bisection. For interpolation this is optimal whenever the spans inside a
// valid span are valid too, which holds for smooth tracks; every span taken is checked frame
// by frame, so the stated worst error is exact either way.
import { angleBetween, fromEuler, slerp, type EulerFrame, type EulerOrder, type Quat } from '../math';
import { DEG, type Degrees3 } from '../model/scene';

export interface Frame {
  readonly time: number;
  readonly q: Quat;
  /** Degrees, in the track's order and frame; fromEuler of them is q. */
  readonly euler: Degrees3;
}

export interface Reduction {
  /** Indices of the kept frames, first and last always among them. */
  readonly kept: readonly number[];
  /** Largest angle (rad) between a frame and the reduced track at its time, over both methods. */
  readonly worstError: number;
}

/** The reduced track's error at frame k, between kept frames i and j. */
function errorAt(frames: readonly Frame[], i: number, j: number, k: number, order: EulerOrder, frame: EulerFrame): number {
  const a = frames[i]!;
  const b = frames[j]!;
  const f = frames[k]!;
  const u = (f.time - a.time) / (b.time - a.time);
  const viaSlerp = angleBetween(slerp(a.q, b.q, u), f.q);
  const angles: [number, number, number] = [
    (a.euler[0] + (b.euler[0] - a.euler[0]) * u) * DEG,
    (a.euler[1] + (b.euler[1] - a.euler[1]) * u) * DEG,
    (a.euler[2] + (b.euler[2] - a.euler[2]) * u) * DEG,
  ];
  return Math.max(viaSlerp, angleBetween(fromEuler(angles, order, frame), f.q));
}

/** The span's worst error, or Infinity as soon as one frame exceeds `limit`. */
function spanError(frames: readonly Frame[], i: number, j: number, order: EulerOrder, frame: EulerFrame, limit: number): number {
  let worst = 0;
  for (let k = i + 1; k < j; k++) {
    const e = errorAt(frames, i, j, k, order, frame);
    if (e > limit) return Infinity;
    if (e > worst) worst = e;
  }
  return worst;
}

export function reduceKeys(frames: readonly Frame[], order: EulerOrder, frame: EulerFrame, toleranceRad: number): Reduction {
  const n = frames.length;
  if (n <= 2) return { kept: frames.map((_, i) => i), worstError: 0 };
  const kept = [0];
  let worstError = 0;
  let i = 0;
  while (i < n - 1) {
    const valid = (j: number) => spanError(frames, i, j, order, frame, toleranceRad) <= toleranceRad;
    // Doubling: the last valid end and the first invalid one.
    let good = i + 1;
    let step = 2;
    let bad = -1;
    while (good < n - 1) {
      const j = Math.min(n - 1, i + step);
      if (valid(j)) {
        good = j;
        step *= 2;
      } else {
        bad = j;
        break;
      }
    }
    if (bad > 0) {
      while (bad - good > 1) {
        const mid = (good + bad) >> 1;
        if (valid(mid)) good = mid;
        else bad = mid;
      }
    }
    worstError = Math.max(worstError, spanError(frames, i, good, order, frame, Infinity));
    kept.push(good);
    i = good;
  }
  return { kept, worstError };
}

/**
 * The smallest tolerance (rad, to 1% or 0.001°) at which the track keeps at most `maxKeys`
 * keys; what to suggest when the student's tolerance keeps too many.
 */
export function toleranceForKeys(frames: readonly Frame[], order: EulerOrder, frame: EulerFrame, maxKeys: number, fromRad: number): number {
  let low = fromRad;
  let high = Math.max(fromRad * 2, 1e-3);
  while (reduceKeys(frames, order, frame, high).kept.length > maxKeys) {
    low = high;
    high *= 2;
    if (high > Math.PI) return Math.PI;
  }
  while (high - low > Math.max(high * 0.01, (0.001 * Math.PI) / 180)) {
    const mid = (low + high) / 2;
    if (reduceKeys(frames, order, frame, mid).kept.length > maxKeys) low = mid;
    else high = mid;
  }
  return high;
}

/** Probes inside each frame interval when measuring against a continuous curve: 4 find the bulge of a cubic piece. */
const CURVE_PROBES = 4;

/**
 * Largest angle (rad) between the kept keys played back (SLERP and Euler angles, as errorAt) and
 * `curve`, the continuous track the frames were sampled from (a glTF cubic): at every frame and
 * at CURVE_PROBES points inside each interval between frames.
 */
export function curveError(
  frames: readonly Frame[], kept: readonly number[], order: EulerOrder, frame: EulerFrame, curve: (time: number) => Quat,
): number {
  let worst = 0;
  for (let s = 0; s + 1 < kept.length; s++) {
    const a = frames[kept[s]!]!;
    const b = frames[kept[s + 1]!]!;
    const at = (t: number): number => {
      const u = (t - a.time) / (b.time - a.time);
      const angles: [number, number, number] = [
        (a.euler[0] + (b.euler[0] - a.euler[0]) * u) * DEG,
        (a.euler[1] + (b.euler[1] - a.euler[1]) * u) * DEG,
        (a.euler[2] + (b.euler[2] - a.euler[2]) * u) * DEG,
      ];
      const q = curve(t);
      return Math.max(angleBetween(slerp(a.q, b.q, u), q), angleBetween(fromEuler(angles, order, frame), q));
    };
    for (let k = kept[s]!; k < kept[s + 1]!; k++) {
      const t0 = frames[k]!.time, t1 = frames[k + 1]!.time;
      for (let p = 0; p < CURVE_PROBES + 1; p++) worst = Math.max(worst, at(t0 + ((t1 - t0) * p) / (CURVE_PROBES + 1)));
    }
  }
  return worst;
}
