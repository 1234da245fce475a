// Keys that every player's short-arc interpolation plays along the lab's own path.
//
// VRML, X3D and glTF players interpolate rotations the short way (they flip b when a·b < 0),
// in single precision. The lab's path between two keys is decided by the sampler: 'shortest'
// slerps between the keys as prepareKeys makes them (each flipped onto its predecessor's side
// of S³, src/math/interpolate.ts); 'direct' slerps between the stored signs and may go the long
// way round (the double-cover lesson). A segment of nearly 180° (a·b near 0) is one a player may
// take either way round, as rounding to single precision tips a·b's sign. Splitting every
// segment longer than MAX_PIECE_RAD on S³ into equal pieces along the lab's arc makes each
// piece's short arc the lab's, whatever the rounding; since SLERP moves at constant speed along
// its circle, the pieces played one after another are the lab's path exactly.
import { dot, prepareKeys, slerp, type Quat } from '../math';
import type { SlerpPath } from '../model/scene';

/** Longest piece on S³ (rad): below π/2 by a margin (a·b > 0.15, a turn under 162°), so its short arc is unambiguous in single precision. */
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

/** The arc on S³ (rad) from a to b along the direct great circle: acos(a·b) for unit a, b. */
function arcLength(a: Quat, b: Quat): number {
  return Math.acos(Math.max(-1, Math.min(1, dot(a, b))));
}

/**
 * `written` as they are, with keys inserted where the lab's path (slerp from path[i − 1] to
 * path[i], the direct great circle) is longer than MAX_PIECE_RAD. `path[i]` is ±written[i]:
 * the sign the lab interpolates from. Segments of no duration (a jump) are left alone. `onAdded`
 * hears of each inserted key, and whether its segment is the long way round (a·b < 0).
 */
function splitLongArcs(written: readonly TimedQuat[], path: readonly Quat[], onAdded: (obtuse: boolean) => void): TimedQuat[] {
  const out: TimedQuat[] = [];
  written.forEach((b, i) => {
    const a = written[i - 1];
    if (a && b.time > a.time) {
      const pa = path[i - 1]!, pb = path[i]!;
      const arc = arcLength(pa, pb);
      const pieces = Math.ceil(arc / MAX_PIECE_RAD);
      for (let k = 1; k < pieces; k++) {
        const u = k / pieces;
        out.push({ time: a.time + u * (b.time - a.time), q: slerp(pa, pb, u, 'direct') });
        onAdded(dot(pa, pb) < 0);
      }
    }
    out.push(b);
  });
  return out;
}

/**
 * The scene's keys (stored signs kept) and the keys that make every written segment a short,
 * unambiguous arc along the path the lab's SLERP draws, for `path` 'shortest' or 'direct'.
 */
export function shortArcKeys(keys: readonly TimedQuat[], path: SlerpPath): ShortArcKeys {
  let addedForDirect = 0;
  let addedForHalfTurns = 0;
  // The very sequence the sampler slerps between (orientationAt in src/model/sampling.ts): the
  // stored keys for 'direct' (bit for bit: between opposite keys the arc rests on rounding).
  const lab = path === 'direct' ? keys.map((k) => k.q) : prepareKeys(keys).q;
  const out = splitLongArcs(keys, lab, (obtuse) => {
    if (obtuse) addedForDirect++;
    else addedForHalfTurns++;
  });
  return { keys: out, addedForDirect, addedForHalfTurns };
}

/**
 * A baked track (each value the short way from the one before, as bake.ts makes it) with keys
 * inserted in every segment too close to a half turn for single precision to settle its
 * direction; `added` counts them.
 */
export function unambiguousTrack(times: readonly number[], values: readonly Quat[]): { times: number[]; values: Quat[]; added: number } {
  let added = 0;
  const keys = splitLongArcs(times.map((time, i) => ({ time, q: values[i]! })), values, () => added++);
  return { times: keys.map((k) => k.time), values: keys.map((k) => k.q), added };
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
