import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fromEuler, type EulerOrder, type Method, type Quat } from '../../../src/math';
import {
  angularSpeed, eulerSeries, geodesicTotal, keyRepresentatives, largestSeparation, noseTrace, pathLength, projectS3,
  S3_CLIP_RADIUS, s3Segments, samplePath, samplesPerSegmentOf, sampleTimes, signContinuous,
} from '../../../src/model/paths';
import { sampleAll } from '../../../src/model/sampling';
import { DEG, keyFromEuler, type Degrees3, type Scene, type SlerpPath } from '../../../src/model/scene';

function sceneOf(keys: [number, Degrees3][], options: { order?: EulerOrder; slerpPath?: SlerpPath; compare?: [Method, Method] } = {}): Scene {
  const order = options.order ?? 'XYZ';
  return {
    order,
    frame: 'intrinsic',
    keyframes: keys.map(([time, euler]) => keyFromEuler(time, euler, order, 'intrinsic')),
    compare: options.compare ?? ['euler', 'slerp'],
    slerpPath: options.slerpPath ?? 'shortest',
    lesson: '',
    seed: 0,
  };
}

/** Orientation distance without the code under test: min(|a−b|, |a+b|) = 2 sin(θ/4). */
function referenceAngle(a: Quat, b: Quat): number {
  const minus = Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
  const plus = Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
  return 4 * Math.asin(Math.min(1, Math.min(minus, plus) / 2));
}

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

const deg = (rad: number) => rad / DEG;

describe('sampleTimes', () => {
  it('splits every segment into equal steps and contains every key time', () => {
    const scene = sceneOf([[0, [0, 0, 0]], [1, [90, 0, 0]], [4, [0, 90, 0]]]);
    const times = sampleTimes(scene, 4);
    expect(Array.from(times)).toEqual([0, 0.25, 0.5, 0.75, 1, 1.75, 2.5, 3.25, 4]);
  });

  it('uses 64 samples per segment for a few keys and fewer for many, never under 16', () => {
    const keys = (n: number) => Array.from({ length: n }, (_, i) => [i, [i * 10, 0, 0]] as [number, Degrees3]);
    expect(sampleTimes(sceneOf(keys(3))).length).toBe(2 * 64 + 1);
    expect(samplesPerSegmentOf(sceneOf(keys(9)))).toBe(64);
    expect(samplesPerSegmentOf(sceneOf(keys(17)))).toBe(32);
    expect(samplesPerSegmentOf(sceneOf(keys(32)))).toBe(16);
    expect(samplePath(sceneOf(keys(32)), 'slerp').times.length).toBe(31 * 16 + 1);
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
