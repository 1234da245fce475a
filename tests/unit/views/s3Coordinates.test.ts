import { describe, expect, it } from 'vitest';
import { signContinuous } from '../../../src/math';
import { samplePath } from '../../../src/model/paths';
import { keyRepresentatives, projectS3, S3_CLIP_RADIUS, s3Segments } from '../../../src/views/sphere/s3Coordinates';
import { sceneOf } from '../scenes';

describe('S³ view coordinates', () => {
  const q90x = { w: Math.SQRT1_2, x: Math.SQRT1_2, y: 0, z: 0 };

  it('stereographic from −1: identity at the origin, 180° turns on the unit sphere, 90° at tan(22.5°)', () => {
    const out = [0, 0, 0];
    expect(projectS3({ w: 1, x: 0, y: 0, z: 0 }, 'stereographic', false, out)).toBe(true);
    expect(out).toEqual([0, 0, 0]);
    projectS3({ w: 0, x: 0, y: 1, z: 0 }, 'stereographic', false, out);
    expect(out).toEqual([0, 1, 0]);
    projectS3(q90x, 'stereographic', false, out);
    expect(out[0]).toBeCloseTo(Math.tan(Math.PI / 8), 12);
  });

  it('−q maps to −(x, y, z)/(1 − w), and −1 cannot be drawn', () => {
    const out = [0, 0, 0];
    projectS3(q90x, 'stereographic', true, out);
    expect(out[0]).toBeCloseTo(-Math.SQRT1_2 / (1 - Math.SQRT1_2), 12);
    expect(projectS3({ w: 1, x: 0, y: 0, z: 0 }, 'stereographic', true, out)).toBe(false);
  });

  it('the ball draws the w ≥ 0 representative, so q and −q land on the same point', () => {
    const a = [0, 0, 0];
    const b = [0, 0, 0];
    const q = { w: -0.6, x: 0, y: 0.8, z: 0 };
    projectS3(q, 'ball', false, a);
    projectS3({ w: 0.6, x: 0, y: -0.8, z: 0 }, 'ball', false, b);
    expect(a.map((v) => v + 0)).toEqual([0, -0.8, 0]);
    expect(b.map((v) => v + 0)).toEqual([0, -0.8, 0]);
  });

  it('signContinuous removes sign flips and keeps a continuous path as it is', () => {
    const path = [q90x, { w: -Math.SQRT1_2, x: -Math.SQRT1_2, y: 0, z: 0 }, { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }];
    const lifted = signContinuous(path, { w: 1, x: 0, y: 0, z: 0 });
    expect([lifted[1]!.w, lifted[1]!.x, lifted[1]!.y + 0, lifted[1]!.z + 0]).toEqual([Math.SQRT1_2, Math.SQRT1_2, 0, 0]);
    expect(lifted[2]).toBe(path[2]);
  });

  it('keyRepresentatives chains signs for the shortest path and keeps stored signs for the direct one', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [200, 0, 0]]]);
    expect(scene.keyframes[1]!.q.w).toBeLessThan(0);
    expect(keyRepresentatives(scene)[1]!.w).toBeGreaterThan(0);
    expect(keyRepresentatives({ ...scene, slerpPath: 'direct' })[1]).toBe(scene.keyframes[1]!.q);
  });

  it('a SLERP segment projects onto one circle (a projected great circle), and a full turn is clipped, not drawn to infinity', () => {
    const scene = sceneOf([[0, [20, 30, 40]], [1, [-60, 10, 120]]]);
    const segs = s3Segments(signContinuous(samplePath(scene, 'slerp', 16).quats, scene.keyframes[0]!.q), 'stereographic', false);
    expect(segs.length).toBe(16 * 6);
    // Three points fix a circle; every other point lies on it (its plane and its sphere).
    const p = (i: number) => [segs[6 * i]!, segs[6 * i + 1]!, segs[6 * i + 2]!] as const;
    const [a, b, c] = [p(0), p(7), p(15)];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
    for (let i = 0; i < 16; i++) {
      const d = p(i);
      expect(Math.abs(n[0]! * (d[0] - a[0]) + n[1]! * (d[1] - a[1]) + n[2]! * (d[2] - a[2]))).toBeLessThan(1e-6);
    }
    const full = sceneOf([[0, [0, 0, 0]], [1, [359, 0, 0]]], { slerpPath: 'direct' });
    const clipped = s3Segments(samplePath(full, 'slerp', 64).quats, 'stereographic', false);
    expect(clipped.length).toBeLessThan(64 * 6);
    for (const value of clipped) expect(Math.abs(value)).toBeLessThanOrEqual(S3_CLIP_RADIUS + 1e-6);
  });

  it('the ball breaks a path where w changes sign instead of drawing a chord', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [300, 0, 0]]], { slerpPath: 'direct' });
    const path = samplePath(scene, 'slerp', 60).quats;
    const segs = s3Segments(path, 'ball', false);
    expect(segs.length).toBe(59 * 6);
    for (let i = 0; i < segs.length; i += 6) expect(Math.abs(segs[i]! - segs[i + 3]!)).toBeLessThan(0.1);
  });
});
