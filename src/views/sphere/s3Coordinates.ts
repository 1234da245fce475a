// Coordinates of the S³ view. Pure (no three.js): tested on its own.
//
// Stereographic projection from −1: p = (x, y, z)/(1 + w). The identity goes to the origin,
// the 180° turns (w = 0) to the unit sphere, and orientations near −1 far away; −q lands at
// −(x, y, z)/(1 − w). The ball: the representative with w ≥ 0, drawn as (x, y, z) in the unit
// ball; a path jumps across the ball where w changes sign (q and −q are the same rotation).
import { signContinuous, type Quat } from '../../math';
import type { Scene } from '../../model/scene';
import type { SphereMode } from '../../model/store';

/** Projected points farther than this from the origin are not drawn (rotations beyond 4·atan 4 ≈ 304°). */
export const S3_CLIP_RADIUS = 4;

/**
 * The keys as the SLERP arcs join them: with the 'shortest' path each key takes the sign
 * nearer the previous one (as interpolate does); with 'direct' the stored signs.
 */
export function keyRepresentatives(scene: Scene): Quat[] {
  const stored = scene.keyframes.map((k) => k.q);
  return scene.slerpPath === 'direct' ? stored : signContinuous(stored, stored[0]!);
}

/**
 * Writes the S³-view point of q (or of −q when `antipode`) into out[offset..offset+2];
 * returns false when the point is beyond S3_CLIP_RADIUS (nothing sensible to draw).
 */
export function projectS3(q: Quat, mode: SphereMode, antipode: boolean, out: Float32Array | number[], offset = 0): boolean {
  const s = antipode ? -1 : 1;
  let x = s * q.x, y = s * q.y, z = s * q.z;
  if (mode === 'stereographic') {
    const d = 1 + s * q.w;
    if (!(d * S3_CLIP_RADIUS > Math.hypot(x, y, z))) return false;
    x /= d;
    y /= d;
    z /= d;
  } else if (q.w < 0 !== antipode) {
    // The hemisphere representative: w ≥ 0 for q, w ≤ 0 for its antipode.
    x = -x;
    y = -y;
    z = -z;
  }
  out[offset] = x;
  out[offset + 1] = y;
  out[offset + 2] = z;
  return true;
}

/**
 * A sign-continuous path as line segments (x,y,z pairs) in the S³ view. Segments are left
 * out where an end is clipped, and, in the ball, where w changes sign: the drawn curve
 * breaks there honestly instead of drawing a chord through the ball.
 */
export function s3Segments(quats: readonly Quat[], mode: SphereMode, antipode: boolean): Float32Array {
  const out: number[] = [];
  const a = [0, 0, 0];
  const b = [0, 0, 0];
  let previousOk = false;
  for (let i = 0; i < quats.length; i++) {
    const q = quats[i]!;
    const ok = projectS3(q, mode, antipode, b);
    const crosses = mode === 'ball' && i > 0 && quats[i - 1]!.w < 0 !== q.w < 0;
    if (ok && previousOk && !crosses) out.push(a[0]!, a[1]!, a[2]!, b[0]!, b[1]!, b[2]!);
    a[0] = b[0]!;
    a[1] = b[1]!;
    a[2] = b[2]!;
    previousOk = ok;
  }
  return new Float32Array(out);
}
