// Where a track's Euler-angle curves jump, and the Euler filter that removes the jumps.
//
// The same orientation has many Euler angles: each angle plus any multiple of 360°, and for
// every order a second solution, (a + 180°, 180° − b, c + 180°) for Tait–Bryan orders and
// (a + 180°, −b, c + 180°) for proper Euler orders (in either frame). A track that hops from
// one to another between two frames has curves that jump although the body barely moves:
//  - a wrap: one angle crosses ±180° and comes back on the other side (e.g. 179° → −179°);
//  - a flip: the track changes to the other solution, typically while passing near gimbal
//    lock, where the first and third angles swing through 180° together.
// Interpolating such angles linearly turns the body the long way round between the frames.
// The filter (as in animation packages) picks, frame by frame, the equivalent angles nearest
// the previous frame's, so every curve is continuous and the orientations are unchanged.
import { isProperEuler, type EulerOrder } from '../math';
import type { Degrees3 } from './scene';

export type JumpKind = 'wrap' | 'flip';

export interface AngleJump {
  /** The frame the jump lands on (the one before it is index − 1). */
  readonly index: number;
  readonly time: number;
  readonly kind: JumpKind;
  /** Which angles jump: 0 first, 1 middle, 2 third. */
  readonly angles: readonly (0 | 1 | 2)[];
  /** The largest jump among them, in degrees, as the curves show it. */
  readonly sizeDeg: number;
}

/** The other solution for the same orientation. */
export function alternativeAngles(angles: Degrees3, order: EulerOrder): Degrees3 {
  const [a, b, c] = angles;
  return isProperEuler(order) ? [a + 180, -b, c + 180] : [a + 180, 180 - b, c + 180];
}

/** `angle` plus the multiple of 360° that brings it nearest `reference`. */
export function unwrapNear(angle: number, reference: number): number {
  return angle - 360 * Math.round((angle - reference) / 360);
}

function nearest(angles: Degrees3, reference: Degrees3): Degrees3 {
  return [unwrapNear(angles[0], reference[0]), unwrapNear(angles[1], reference[1]), unwrapNear(angles[2], reference[2])];
}

function distance(a: Degrees3, b: Degrees3): number {
  return Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
}

/** Continuous angles for the same orientations; the first frame is kept as it is. */
export function eulerFilter(frames: readonly Degrees3[], order: EulerOrder): Degrees3[] {
  const out: Degrees3[] = [];
  frames.forEach((angles, i) => {
    const previous = out[i - 1];
    if (!previous) {
      out.push(angles);
      return;
    }
    const same = nearest(angles, previous);
    const other = nearest(alternativeAngles(angles, order), previous);
    out.push(distance(other, previous) < distance(same, previous) ? other : same);
  });
  return out;
}

/** Jumps larger than this between two frames are never motion: the other side of ±180° is nearer. */
const WRAP_DEG = 180;

/** The jumps between consecutive frames, in frame order. */
export function angleJumps(times: readonly number[], frames: readonly Degrees3[], order: EulerOrder): AngleJump[] {
  const jumps: AngleJump[] = [];
  for (let i = 1; i < frames.length; i++) {
    const a = frames[i - 1]!;
    const b = frames[i]!;
    const raw = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const same = nearest(b, a);
    const other = nearest(alternativeAngles(b, order), a);
    if (distance(other, a) < distance(same, a)) {
      const moved = ([0, 1, 2] as const).filter((k) => Math.abs(raw[k]!) > 90);
      jumps.push({ index: i, time: times[i]!, kind: 'flip', angles: moved.length ? moved : [0, 2], sizeDeg: Math.max(...raw.map(Math.abs)) });
      continue;
    }
    const wrapped = ([0, 1, 2] as const).filter((k) => Math.abs(raw[k]!) > WRAP_DEG);
    if (wrapped.length > 0) {
      jumps.push({ index: i, time: times[i]!, kind: 'wrap', angles: wrapped, sizeDeg: Math.max(...wrapped.map((k) => Math.abs(raw[k]!))) });
    }
  }
  return jumps;
}
