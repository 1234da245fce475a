// Keys that a player's short-arc interpolation plays along the scene's own path.
//
// VRML, X3D and glTF players interpolate rotations the short way (they flip b when a·b < 0).
// The lab's 'direct' SLERP follows the stored signs and may go the long way round S³ (the
// double-cover lesson). Splitting each long segment into pieces shorter than a quarter of the
// great circle makes every piece's short arc the direct one, and since SLERP moves at constant
// speed along its circle, the pieces played one after another are the direct path exactly.
import { dot, slerp, type Quat } from '../math';
import type { SlerpPath } from '../model/scene';

/** Longest piece on S³ (rad): below π/2 by a margin, so a·b > 0.15 and the short arc is unambiguous. */
export const MAX_PIECE_RAD = 0.45 * Math.PI;

export interface TimedQuat {
  readonly time: number;
  readonly q: Quat;
}

/** The keys, with pieces inserted where 'direct' would take the long way; `added` counts them. */
export function shortArcKeys(keys: readonly TimedQuat[], path: SlerpPath): { keys: TimedQuat[]; added: number } {
  if (path === 'shortest') return { keys: [...keys], added: 0 };
  const out: TimedQuat[] = [];
  let added = 0;
  keys.forEach((b, i) => {
    const a = keys[i - 1];
    if (a && dot(a.q, b.q) < 0) {
      const arc = Math.acos(Math.max(-1, Math.min(1, dot(a.q, b.q))));
      const pieces = Math.ceil(arc / MAX_PIECE_RAD);
      for (let k = 1; k < pieces; k++) {
        const u = k / pieces;
        out.push({ time: a.time + u * (b.time - a.time), q: slerp(a.q, b.q, u, 'direct') });
        added++;
      }
    }
    out.push(b);
  });
  return { keys: out, added };
}
