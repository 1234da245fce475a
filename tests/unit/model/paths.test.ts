import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fromEuler, type Quat } from '../../../src/math';
import {
  angularSpeed, eulerSeries, geodesicTotal, largestSeparation, nearestSampleIndex, noseTrace, pathLength, samplePath,
  samplesPerSegmentOf, sampleTimes,
} from '../../../src/model/paths';
import { DEG, type Degrees3 } from '../../../src/model/scene';
import { referenceAngle, sceneOf } from '../scenes';

const deg = (rad: number) => rad / DEG;

describe('sampleTimes', () => {
  it('splits every segment into equal steps and contains every key time', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [90, 0, 0]], [4, [0, 90, 0]]]);
    const times = sampleTimes(scene, 4);
    expect(Array.from(times)).toEqual([0, 0.25, 0.5, 0.75, 1, 1.75, 2.5, 3.25, 4]);
  });

  it('uses 64 samples per segment for a few keys and fewer for many (about 1024 in all), never under 4', () => {
    const keys = (n: number) => Array.from({ length: n }, (_, i) => [i, [i * 10, 0, 0]] as [number, Degrees3]);
    expect(sampleTimes(sceneOf(keys(3))).length).toBe(2 * 64 + 1);
    expect(samplesPerSegmentOf(sceneOf(keys(17)))).toBe(64);
    expect(samplesPerSegmentOf(sceneOf(keys(33)))).toBe(32);
    expect(samplesPerSegmentOf(sceneOf(keys(256)))).toBe(4);
    expect(samplePath(sceneOf(keys(33)), 'slerp').times.length).toBe(32 * 32 + 1);
  });

  it('rejects a sample count that is not a positive integer', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [90, 0, 0]]]);
    expect(() => sampleTimes(scene, 0)).toThrow(RangeError);
    expect(() => sampleTimes(scene, 2.5)).toThrow(RangeError);
  });
});

describe('samplePath', () => {
  it('is cached per scene object and rebuilt for a new scene', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [2, [90, 60, 0]]]);
    expect(samplePath(scene, 'slerp')).toBe(samplePath(scene, 'slerp'));
    const copy = { ...scene };
    expect(samplePath(copy, 'slerp')).not.toBe(samplePath(scene, 'slerp'));
  });

  it('passes through every key for every method', () => {
    const scene = sceneOf([[0, [10, 20, 30]], [1, [90, 60, 0]], [3, [-30, 10, 170]]]);
    for (const method of ['euler', 'slerp', 'nlerp', 'squad'] as const) {
      const path = samplePath(scene, method, 8);
      scene.keyframes.forEach((key, k) => expect(referenceAngle(path.quats[k * 8]!, key.q)).toBeLessThan(1e-9));
    }
  });
});

describe('angular speed', () => {
  it('is constant over each SLERP segment, with a jump at the key where the speed changes', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [90, 0, 0]], [3, [90, 80, 0]]]);
    const { radPerSecond } = angularSpeed(samplePath(scene, 'slerp', 32));
    const first = Array.from(radPerSecond.slice(0, 32));
    const second = Array.from(radPerSecond.slice(32));
    for (const v of first) expect(v).toBeCloseTo(90 * DEG, 9);
    const secondSpeed = geodesicTotal(sceneOf([[1, [90, 0, 0]], [3, [90, 80, 0]]])) / 2;
    for (const v of second) expect(v).toBeCloseTo(secondSpeed, 9);
  });

  it('is not constant along an Euler-angle segment that turns all three angles at once', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [2, [90, 80, 90]]]);
    const { radPerSecond } = angularSpeed(samplePath(scene, 'euler', 32));
    expect(Math.max(...radPerSecond) - Math.min(...radPerSecond)).toBeGreaterThan(0.05);
  });

  it('is continuous for SQUAD at interior keys (also unevenly spaced) while SLERP jumps there', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [90, 0, 0]], [4, [90, 80, 30]], [5, [0, 40, 90]]]);
    const n = 256;
    const squad = angularSpeed(samplePath(scene, 'squad', n)).radPerSecond;
    const slerp = angularSpeed(samplePath(scene, 'slerp', n)).radPerSecond;
    for (const key of [1, 2]) {
      const squadJump = Math.abs(squad[key * n]! - squad[key * n - 1]!);
      const slerpJump = Math.abs(slerp[key * n]! - slerp[key * n - 1]!);
      expect(squadJump).toBeLessThan(0.02);
      expect(slerpJump).toBeGreaterThan(0.3);
    }
  });
});

describe('path length and geodesic total', () => {
  it('(−175°, 0, 0) → (175°, 0, 0): Euler angles travel 350°, the geodesic is 10°', () => {
    const scene = sceneOf([[0, [-175, 0, 0]], [1, [175, 0, 0]]]);
    expect(deg(pathLength(samplePath(scene, 'euler')))).toBeCloseTo(350, 9);
    expect(deg(pathLength(samplePath(scene, 'slerp')))).toBeCloseTo(10, 9);
    expect(deg(geodesicTotal(scene))).toBeCloseTo(10, 9);
  });

  it('the lecture-style gimbal example: the Euler path is longer than the geodesic, SLERP equals it', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [2, [90, 60, 0]], [4, [-30, 10, 170]]]);
    const geodesic = geodesicTotal(scene);
    expect(pathLength(samplePath(scene, 'euler'))).toBeGreaterThan(geodesic + 10 * DEG);
    expect(pathLength(samplePath(scene, 'slerp'))).toBeCloseTo(geodesic, 9);
  });

  it('SLERP the direct way is longer than the geodesic when a stored key sits on the far side', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [350, 0, 0]]], { slerpPath: 'direct' });
    expect(deg(pathLength(samplePath(scene, 'slerp')))).toBeCloseTo(350, 6);
    expect(deg(geodesicTotal(scene))).toBeCloseTo(10, 9);
  });

  it('SLERP path length equals the geodesic total on random scenes', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.double({ min: -180, max: 180, noNaN: true }), fc.double({ min: -89, max: 89, noNaN: true }), fc.double({ min: -180, max: 180, noNaN: true })), { minLength: 2, maxLength: 5 }), (angles) => {
        const scene = sceneOf(angles.map((a, i) => [i, a] as [number, Degrees3]));
        expect(Math.abs(pathLength(samplePath(scene, 'slerp')) - geodesicTotal(scene))).toBeLessThan(1e-9);
      }),
      { numRuns: 40 },
    );
  });
});

describe('largestSeparation', () => {
  it('finds the middle of the (−175°, 0, 0) → (175°, 0, 0) turn, where the bodies are 180° apart', () => {
    const scene = sceneOf([[0, [-175, 0, 0]], [2, [175, 0, 0]]]);
    const { angle, time } = largestSeparation(samplePath(scene, 'euler'), samplePath(scene, 'slerp'));
    expect(deg(angle)).toBeCloseTo(180, 6);
    expect(time).toBeCloseTo(1, 9);
  });

  it('is zero when a method is compared with itself, and refuses paths of different grids', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [90, 60, 0]]]);
    expect(largestSeparation(samplePath(scene, 'slerp'), samplePath(scene, 'slerp')).angle).toBeCloseTo(0, 12);
    expect(() => largestSeparation(samplePath(scene, 'slerp', 8), samplePath(scene, 'euler', 16))).toThrow(RangeError);
  });
});

describe('noseTrace', () => {
  it('rotates the nose by every sample and stays on the sphere of the nose length', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [0, 0, 90]]]);
    const trace = noseTrace(samplePath(scene, 'slerp', 2), { x: 2, y: 0, z: 0 });
    expect(trace.length).toBe(9);
    expect(Array.from(trace.slice(6))).toEqual([expect.closeTo(0, 6), expect.closeTo(2, 6), expect.closeTo(0, 6)]);
    for (let i = 0; i < 3; i++) expect(Math.hypot(trace[3 * i]!, trace[3 * i + 1]!, trace[3 * i + 2]!)).toBeCloseTo(2, 6);
  });
});

describe('eulerSeries', () => {
  it('gives the entered angles, linearly, for the Euler method', () => {
    const scene = sceneOf([[0, [0, 10, 20]], [1, [90, 30, 20]]]);
    const [a, b, c] = eulerSeries(scene, 'euler', 2);
    expect(a).toEqual([0, 45, 90]);
    expect(b).toEqual([10, 20, 30]);
    expect(c).toEqual([20, 20, 20]);
  });

  it('breaks the line (null) where an angle of the SLERP path wraps past ±180°', () => {
    const scene = sceneOf([[0, [170, 0, 0]], [1, [-170, 0, 0]]]);
    const [a] = eulerSeries(scene, 'slerp', 8);
    expect(a.filter((v) => v === null)).toHaveLength(1);
    for (const v of a) if (v !== null) expect(Math.abs(v)).toBeGreaterThanOrEqual(170 - 1e-9);
  });
});


describe('nearestSampleIndex', () => {
  it('finds the grid sample nearest a time, on uneven segments and at both ends', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [10, 0, 0]], [4, [20, 0, 0]]]);
    const times = sampleTimes(scene, 8);
    for (const t of [-1, 0, 0.06, 0.07, 0.5, 1, 1.2, 2.9, 3.99, 4, 7]) {
      const want = times.reduce((best, v, i) => (Math.abs(v - t) < Math.abs(times[best]! - t) ? i : best), 0);
      expect(Math.abs(times[nearestSampleIndex(scene, t, 8)]! - t)).toBeCloseTo(Math.abs(times[want]! - t), 12);
    }
  });
});
