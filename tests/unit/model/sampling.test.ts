// sampling.ts: the one place orientations come from, against an independent reference.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fromEuler, type Quat } from '../../../src/math';
import { eulerAnglesAt, eulerOf, gimbalAt, orientationAt, sampleAll } from '../../../src/model/sampling';
import { DEG, type Degrees3, type Scene } from '../../../src/model/scene';
import { referenceAngle, sceneOf } from '../scenes';

/**
 * The lecture's second form, q(u) = q0 (q0⁻¹ q1)^u, written out with an axis and an angle:
 * r = q0⁻¹ q1 = [cos φ, n sin φ], r^u = [cos uφ, n sin uφ]. (Its first form, with sin φ in
 * the denominator, loses digits near φ = π, where 'direct' keys can sit.)
 */
function referenceSlerp(q0: Quat, q1: Quat, u: number): Quat {
  // r = conj(q0) · q1, Hamilton product written out.
  const w = q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z;
  const x = q0.w * q1.x - q0.x * q1.w - q0.y * q1.z + q0.z * q1.y;
  const y = q0.w * q1.y + q0.x * q1.z - q0.y * q1.w - q0.z * q1.x;
  const z = q0.w * q1.z - q0.x * q1.y + q0.y * q1.x - q0.z * q1.w;
  const s = Math.hypot(x, y, z);
  if (s === 0) return q0;
  const phi = Math.atan2(s, w);
  const c = Math.cos(u * phi);
  const k = Math.sin(u * phi) / s;
  const rw = c, rx = x * k, ry = y * k, rz = z * k;
  return {
    w: q0.w * rw - q0.x * rx - q0.y * ry - q0.z * rz,
    x: q0.w * rx + q0.x * rw + q0.y * rz - q0.z * ry,
    y: q0.w * ry - q0.x * rz + q0.y * rw + q0.z * rx,
    z: q0.w * rz + q0.x * ry - q0.y * rx + q0.z * rw,
  };
}

/** Piecewise reference SLERP; for the shortest way each key is first made sign-consistent with the previous one. */
function referencePiecewise(scene: Scene, time: number, shortest: boolean): Quat {
  const keys = scene.keyframes;
  const chain: Quat[] = [keys[0]!.q];
  for (let i = 1; i < keys.length; i++) {
    const prev = chain[i - 1]!;
    const q = keys[i]!.q;
    const c = prev.w * q.w + prev.x * q.x + prev.y * q.y + prev.z * q.z;
    chain.push(shortest && c < 0 ? { w: -q.w, x: -q.x, y: -q.y, z: -q.z } : q);
  }
  if (time <= keys[0]!.time) return chain[0]!;
  if (time >= keys[keys.length - 1]!.time) return chain[chain.length - 1]!;
  let i = 0;
  while (keys[i + 1]!.time < time) i++;
  const u = (time - keys[i]!.time) / (keys[i + 1]!.time - keys[i]!.time);
  return referenceSlerp(chain[i]!, chain[i + 1]!, u);
}

describe('sampleAll against an independent SLERP reference', () => {
  const angle = fc.double({ min: -360, max: 360, noNaN: true });
  const keysArb = fc.array(fc.tuple(fc.double({ min: 0.05, max: 3, noNaN: true }), angle, angle, angle), { minLength: 2, maxLength: 6 });

  for (const slerpPath of ['shortest', 'direct'] as const) {
    it(`agrees to 1e-9 on random scenes and times (${slerpPath} path)`, () => {
      fc.assert(
        fc.property(keysArb, fc.double({ min: -0.5, max: 1.5, noNaN: true }), (raw, u) => {
          let t = 0;
          const keys = raw.map(([dt, a, b, c]) => [(t += dt), [a, b, c]] as [number, Degrees3]);
          const scene = sceneOf(keys, { slerpPath });
          const end = keys[keys.length - 1]![0];
          const start = keys[0]![0];
          const time = start + u * (end - start);
          const got = sampleAll(scene, time).slerp;
          expect(referenceAngle(got, referencePiecewise(scene, time, slerpPath === 'shortest'))).toBeLessThan(1e-9);
          if (slerpPath === 'direct') {
            const want = referencePiecewise(scene, time, false);
            expect(Math.hypot(got.w - want.w, got.x - want.x, got.y - want.y, got.z - want.z)).toBeLessThan(1e-9);
          }
        }),
        { numRuns: 1000 },
      );
    });
  }

  it('the Euler method is the entered angles interpolated linearly, then converted', () => {
    const scene = sceneOf([[0, [-175, 0, 0]], [2, [175, 40, 0]]]);
    const got = sampleAll(scene, 0.5).euler;
    expect(referenceAngle(got, fromEuler([-87.5 * DEG, 10 * DEG, 0], 'XYZ'))).toBeLessThan(1e-12);
  });
});


describe('the naive Euler method and the rig', () => {
  const scene: Scene = sceneOf([[0, [10, 20, 30]], [2, [50, -40, 170]], [3, [-170, 0, 0]]]);

  it('interpolates the entered degrees linearly per segment, and holds the end keys outside the range', () => {
    expect(eulerAnglesAt(scene, 1)).toEqual([30, -10, 100]);
    expect(eulerAnglesAt(scene, 2.5)).toEqual([-60, -20, 85]);
    expect(eulerAnglesAt(scene, -5)).toEqual([10, 20, 30]);
    expect(eulerAnglesAt(scene, 9)).toEqual([-170, 0, 0]);
  });

  it('turns the interpolated angles into the euler orientation in the scene’s order and frame', () => {
    const angles = eulerAnglesAt(scene, 0.7) as Degrees3;
    const want = fromEuler([angles[0] * DEG, angles[1] * DEG, angles[2] * DEG], 'XYZ', 'intrinsic');
    expect(referenceAngle(orientationAt(scene, 'euler', 0.7), want)).toBeLessThan(1e-12);
  });

  it('shows the euler method’s own angles on the rig, and the other methods’ orientation as angles', () => {
    expect(gimbalAt(scene, 1).angles).toEqual([30, -10, 100]);
    const slerp = eulerOf(scene, 'slerp', 1);
    const q = orientationAt(scene, 'slerp', 1);
    const back = fromEuler([slerp.angles[0] * DEG, slerp.angles[1] * DEG, slerp.angles[2] * DEG], 'XYZ', 'intrinsic');
    expect(referenceAngle(q, back)).toBeLessThan(1e-12);
    expect(gimbalAt({ ...scene, compare: ['slerp', 'euler'] }, 1)).toEqual(slerp);
  });

  it('reports the lock of the pose on show', () => {
    const locked = sceneOf([[0, [0, 0, 0]], [1, [40, 90, 30]]]);
    expect(gimbalAt(locked, 1).locked).toBe(true);
    expect(gimbalAt(locked, 0.5).locked).toBe(false);
  });

  it('holds every method at the first and last key outside the key range', () => {
    for (const method of ['euler', 'slerp', 'nlerp', 'squad'] as const) {
      expect(referenceAngle(orientationAt(scene, method, -1), scene.keyframes[0]!.q)).toBeLessThan(1e-12);
      expect(referenceAngle(orientationAt(scene, method, 10), scene.keyframes[2]!.q)).toBeLessThan(1e-12);
    }
  });
});
