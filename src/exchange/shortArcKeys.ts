// Keys that every player's short-arc interpolation plays along the lab's own path.
//
// VRML, X3D and glTF players interpolate rotations the short way (they flip b when a·b < 0).
// The lab's 'direct' SLERP follows the stored signs and may go the long way round S³ (the
// double-cover lesson); and a segment that turns by nearly 180° is one a player may take
// either way round, as rounding tips a·b's sign. Splitting every segment longer than
// MAX_PIECE_RAD on S³ into equal pieces makes each piece's short arc the lab's, and since SLERP
// moves at constant speed along its circle, the pieces played one after another are the lab's
// path exactly.
import { dot, slerp, type Quat } from '../math';
import type { SlerpPath } from '../model/scene';

/** Longest piece on S³ (rad): below π/2 by a margin (a·b > 0.15, a turn under 162°), so its short arc is unambiguous. */
export const MAX_PIECE_RAD = 0.45 * Math.PI;

export interface TimedQuat {
  readonly time: number;
  readonly q: Quat;
}

export interface ShortArcKeys {
  readonly keys: TimedQuat[];
  /** Keys inserted where 'direct' goes the long way round. */
  readonly addedForDirect: number;
  /** Keys inserted in segments that turn nearly 180° the lab's way. */
  readonly addedForHalfTurns: number;
}

export function shortArcKeys(keys: readonly TimedQuat[], path: SlerpPath): ShortArcKeys {
  const out: TimedQuat[] = [];
  let addedForDirect = 0;
  let addedForHalfTurns = 0;
  keys.forEach((b, i) => {
    const a = keys[i - 1];
    if (a) {
      const d = dot(a.q, b.q);
      const long = path === 'direct' && d < 0;
      // The lab's arc on S³: the direct one when it is long, else the short one.
      const arc = Math.acos(Math.min(1, long ? -Math.abs(d) : Math.abs(d)));
      const pieces = Math.ceil(arc / MAX_PIECE_RAD);
      for (let k = 1; k < pieces; k++) {
        const u = k / pieces;
        out.push({ time: a.time + u * (b.time - a.time), q: slerp(a.q, b.q, u, path) });
        if (long) addedForDirect++;
        else addedForHalfTurns++;
      }
    }
    out.push(b);
  });
  return { keys: out, addedForDirect, addedForHalfTurns };
}

/** The inserted keys in words, for an export's summary; '' when none. */
export function describeAddedKeys({ addedForDirect, addedForHalfTurns }: ShortArcKeys): string {
  const parts: string[] = [];
  if (addedForDirect > 0) {
    parts.push(`The scene's SLERP takes the direct path: ${addedForDirect} key${addedForDirect === 1 ? ' was' : 's were'} added so players, which take the short arc, play it the same long way round.`);
  }
  if (addedForHalfTurns > 0) {
    parts.push(`${addedForHalfTurns} key${addedForHalfTurns === 1 ? ' was' : 's were'} added in turns of nearly 180°, which a player could otherwise take either way round.`);
  }
  return parts.join(' ');
}
