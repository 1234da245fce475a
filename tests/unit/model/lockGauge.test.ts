import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angleBetween, EULER_FRAMES, EULER_ORDERS, fromAxisAngle, fromEuler, isProperEuler, lockedCombination, multiply,
  singularMiddleAngles, type Angles, type EulerFrame, type EulerOrder, type Vec3,
} from '../../../src/math';
import { LOST_AXIS_TURN_DEG, lockMeasure, turnPath } from '../../../src/model/lockGauge';
import { ringAxesWorld } from '../../../src/model/rigRings';

const PAIRS: [EulerOrder, EulerFrame][] = EULER_ORDERS.flatMap((order) => EULER_FRAMES.map((frame) => [order, frame] as [EulerOrder, EulerFrame]));
const DEG = Math.PI / 180;
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const angles = fc.tuple(angle, angle, angle) as fc.Arbitrary<Angles>;
const dot = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;

/** |Jᵀ n|: how much of the direction n the three ring axes reach. */
function reach(axes: readonly Vec3[], n: Vec3): number {
  return Math.hypot(...axes.map((u) => dot(u, n)));
}

/** Smallest singular value of J = [u0 u1 u2] by brute force over the sphere (Fibonacci points). */
function bruteSmallestSingular(axes: readonly Vec3[]): number {
  let best = Infinity;
  const N = 20000;
  for (let i = 0; i < N; i++) {
    const z = 1 - (2 * (i + 0.5)) / N;
    const r = Math.sqrt(1 - z * z);
    const phi = i * Math.PI * (3 - Math.sqrt(5));
    best = Math.min(best, reach(axes, { x: r * Math.cos(phi), y: r * Math.sin(phi), z }));
  }
  return best;
}

/** The middle angle of a Tait–Bryan order's lock at +90°, or a proper order's at 0°. */
function lockedAngles(order: EulerOrder, a: number, c: number, which: 0 | 1): Angles {
  return [a, singularMiddleAngles(order)[which], c];
}

describe('the lock gauge', () => {
  it('reads 1 when the Tait–Bryan rings are mutually perpendicular (all angles zero)', () => {
    expect(lockMeasure([0, 0, 0], 'XYZ', 'intrinsic').span).toBeCloseTo(1, 12);
  });

  it('reads 0 at a proper Euler order\'s zero pose, which is its lock', () => {
    expect(lockMeasure([0, 0, 0], 'ZXZ', 'intrinsic').span).toBe(0);
  });

  it('degrades continuously from 60° through 89° to 0 at 90° for intrinsic XYZ', () => {
    const at = (b: number) => lockMeasure([30 * DEG, b * DEG, 10 * DEG], 'XYZ', 'intrinsic').span;
    const readings = [0, 30, 60, 80, 89, 89.9, 90].map(at);
    for (let i = 1; i < readings.length; i++) expect(readings[i]!).toBeLessThan(readings[i - 1]!);
    expect(at(60)).toBeCloseTo(Math.sqrt(1 - Math.sin(60 * DEG)), 12);
    expect(at(89)).toBeGreaterThan(0.01);
    expect(at(90)).toBeLessThan(1e-7);
  });

  it('equals the smallest singular value of the rate map, checked by brute force', () => {
    for (const [order, frame] of PAIRS.filter((_, i) => i % 5 === 0)) {
      const a: Angles = [40 * DEG, 65 * DEG, -20 * DEG];
      const axes = ringAxesWorld(a, order, frame);
      expect(lockMeasure(a, order, frame).span).toBeCloseTo(bruteSmallestSingular(axes), 3);
    }
  });

  it('names a weak axis that the rings reach only as much as the gauge says, for any angles', () => {
    for (const [order, frame] of PAIRS) {
      fc.assert(
        fc.property(angles, (a) => {
          const m = lockMeasure(a, order, frame);
          expect(Math.hypot(m.weakAxis.x, m.weakAxis.y, m.weakAxis.z)).toBeCloseTo(1, 12);
          expect(reach(ringAxesWorld(a, order, frame), m.weakAxis)).toBeCloseTo(m.span, 9);
        }),
        { numRuns: 40 },
      );
    }
  });

  for (const [order, frame] of PAIRS) {
    it(`finds the lost axis perpendicular to every ring axis in lock, ${frame} ${order}`, () => {
      for (const which of [0, 1] as const) {
        const a = lockedAngles(order, 25 * DEG, -40 * DEG, which);
        const m = lockMeasure(a, order, frame);
        expect(m.span).toBeLessThan(1e-7);
        for (const u of ringAxesWorld(a, order, frame)) expect(Math.abs(dot(u, m.weakAxis))).toBeLessThan(1e-9);
        expect(m.rateGain).toBeGreaterThan(1e7);
      }
    });

    it(`says which combination survives the lock as the math module does, and it is so, ${frame} ${order}`, () => {
      for (const which of [0, 1] as const) {
        const b = singularMiddleAngles(order)[which];
        const a = lockedAngles(order, 25 * DEG, -40 * DEG, which);
        const m = lockMeasure(a, order, frame);
        expect(m.combination).toBe(lockedCombination(order, b, frame));
        // Shifting a and c so that the surviving combination is unchanged leaves the orientation alone.
        const d = 33 * DEG;
        const shifted: Angles = m.combination === 'a+c' ? [a[0] + d, b, a[2] - d] : [a[0] + d, b, a[2] + d];
        expect(angleBetween(fromEuler(shifted, order, frame), fromEuler(a, order, frame))).toBeLessThan(1e-12);
      }
    });
  }

  it('says only a + c survives for intrinsic XYZ at +90°, the lecture\'s example', () => {
    expect(lockMeasure([0, 90 * DEG, 0], 'XYZ', 'intrinsic').combination).toBe('a+c');
  });
});

describe('turning about the lost axis', () => {
  const step = (path: Angles[], i: number) => Math.max(...[0, 1, 2].map((k) => Math.abs(path[i + 1]![k]! - path[i]![k]!)));

  it('follows the turned orientation at every step, in every order and frame', () => {
    for (const [order, frame] of PAIRS) {
      const start: Angles = [30 * DEG, (isProperEuler(order) ? 80 : 50) * DEG, 10 * DEG];
      const axis = lockMeasure(start, order, frame).weakAxis;
      const total = LOST_AXIS_TURN_DEG * DEG;
      const path = turnPath(start, order, frame, axis, total, 20);
      expect(path).toHaveLength(21);
      path.forEach((p, k) => {
        const expected = multiply(fromAxisAngle(axis, (total * k) / 20), fromEuler(start, order, frame));
        expect(angleBetween(fromEuler(p, order, frame), expected)).toBeLessThan(1e-9);
      });
    }
  });

  it('moves the rings about as much as the body turns far from lock', () => {
    const start: Angles = [30 * DEG, 10 * DEG, 10 * DEG];
    const axis = lockMeasure(start, 'XYZ', 'intrinsic').weakAxis;
    const path = turnPath(start, 'XYZ', 'intrinsic', axis, 1 * DEG, 10);
    for (let i = 0; i < 10; i++) expect(step(path, i)).toBeLessThan(0.2 * DEG);
  });

  it('makes the rings jump when the rig is locked: a tiny turn swings the outer and inner rings by tens of degrees', () => {
    const start: Angles = [30 * DEG, 90 * DEG, 10 * DEG];
    const axis = lockMeasure(start, 'XYZ', 'intrinsic').weakAxis;
    const path = turnPath(start, 'XYZ', 'intrinsic', axis, LOST_AXIS_TURN_DEG * DEG, 50);
    const first = step(path, 0);
    expect(first).toBeGreaterThan(45 * DEG);
    expect(first / ((LOST_AXIS_TURN_DEG * DEG) / 50)).toBeGreaterThan(100);
  });

  it('refuses a step count that is not a positive integer', () => {
    expect(() => turnPath([0, 0, 0], 'XYZ', 'intrinsic', { x: 1, y: 0, z: 0 }, 0.1, 0)).toThrow(RangeError);
  });
});
