import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween, EULER_ORDERS, EULER_FRAMES, fromEuler, toEuler } from '../../../src/math';
import { alternativeAngles, angleJumps, eulerFilter, unwrapNear } from '../../../src/model/eulerFilter';
import { lockDistanceDeg, nearLockSpans } from '../../../src/model/lockSpans';
import { DEG, toDegrees, type Degrees3 } from '../../../src/model/scene';

const rad = (d: Degrees3): [number, number, number] => [d[0] * DEG, d[1] * DEG, d[2] * DEG];
const angle = fc.double({ min: -400, max: 400, noNaN: true });

describe('the Euler filter', () => {
  it.each(EULER_ORDERS.flatMap((o) => EULER_FRAMES.map((f) => [o, f] as const)))('the other solution is the same orientation (%s %s)', (order, frame) => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        const q = fromEuler(rad([a, b, c]), order, frame);
        expect(angleBetween(q, fromEuler(rad(alternativeAngles([a, b, c], order)), order, frame))).toBeLessThan(1e-9);
      }),
      { numRuns: 50 },
    );
  });

  it('unwraps by whole turns towards a reference', () => {
    expect(unwrapNear(-179, 179)).toBe(181);
    expect(unwrapNear(720.5, 0)).toBe(0.5);
  });

  it('keeps every orientation and makes each step the smallest the equivalent angles allow', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(angle, angle, angle), { minLength: 2, maxLength: 30 }), (frames) => {
        const filtered = eulerFilter(frames, 'ZXY');
        filtered.forEach((f, i) => {
          expect(angleBetween(fromEuler(rad(f), 'ZXY'), fromEuler(rad(frames[i]!), 'ZXY'))).toBeLessThan(1e-9);
          if (i > 0) f.forEach((x, k) => expect(Math.abs(x - filtered[i - 1]![k]!)).toBeLessThanOrEqual(180 + 1e-9));
        });
      }),
      { numRuns: 200 },
    );
  });

  it('finds the wraps at ±180° and the flips through lock in toEuler’s angles of a smooth turn, and the filter removes them', () => {
    // A smooth turn that passes over the top (middle angle through 90°) and spins about z.
    const times = Array.from({ length: 200 }, (_, i) => i / 50);
    const frames = times.map((t) => toDegrees(toEuler(fromEuler([2 * t, 1.2 * t, 0.3], 'XYZ'), 'XYZ').angles as [number, number, number]) as Degrees3);
    const jumps = angleJumps(times, frames, 'XYZ');
    expect(jumps.some((j) => j.kind === 'wrap')).toBe(true);
    expect(jumps.some((j) => j.kind === 'flip')).toBe(true);
    expect(angleJumps(times, eulerFilter(frames, 'XYZ'), 'XYZ')).toEqual([]);
  });
});

describe('near-lock stretches', () => {
  it('measures the distance to the singular middle angle: ±90° for Tait–Bryan, 0° and 180° for proper Euler', () => {
    expect(lockDistanceDeg(85, 'XYZ')).toBeCloseTo(5, 12);
    expect(lockDistanceDeg(-95, 'ZXY')).toBeCloseTo(5, 12);
    expect(lockDistanceDeg(3, 'ZXZ')).toBeCloseTo(3, 12);
    expect(lockDistanceDeg(178, 'ZXZ')).toBeCloseTo(2, 12);
    expect(lockDistanceDeg(0, 'XYZ')).toBeCloseTo(90, 12);
  });

  it('lists each stretch within the threshold with its closest approach', () => {
    const times = [0, 1, 2, 3, 4, 5, 6];
    const middle = [0, 82, 88, 85, 40, -89.5, -60];
    const spans = nearLockSpans(times, middle.map((b) => [0, b, 0] as Degrees3), 'XYZ');
    expect(spans).toHaveLength(2);
    expect(spans[0]).toMatchObject({ start: 1, end: 3, at: 2 });
    expect(spans[0]!.closestDeg).toBeCloseTo(2, 9);
    expect(spans[1]).toMatchObject({ start: 5, end: 5, at: 5 });
  });
});
