import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  type EulerFrame, type EulerOrder, EULER_FRAMES, EULER_ORDERS, GIMBAL_LOCK_EPSILON, angleBetween,
  eulerAxes, fromEuler, isProperEuler, lockedCombination, negate, quat, singularMiddleAngles, toEuler,
} from '../../../src/math/index';
import { RUNS, anyQuat, frame, order, unitQuat, wideAngle } from './arbitraries';
import { DEG, FRAMES, ORDERS, elementary, eulerMatrix, matMul, orientationError, quatMatrix, transpose } from './reference';

const PAIRS = ORDERS.flatMap((o) => FRAMES.map((f) => [o, f] as [EulerOrder, EulerFrame]));

describe('Euler orders', () => {
  it('lists the 12 orders, Tait–Bryan then proper Euler', () => {
    expect(EULER_ORDERS).toEqual(ORDERS);
    expect(EULER_ORDERS.filter(isProperEuler)).toEqual(['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']);
    expect(EULER_FRAMES).toEqual(['intrinsic', 'extrinsic']);
  });

  it.each([['XYZ', [0, 1, 2]], ['ZYX', [2, 1, 0]], ['YZY', [1, 2, 1]], ['ZXZ', [2, 0, 2]]] as const)(
    'eulerAxes(%s) gives the axis indices %j', (o, axes) => expect(eulerAxes(o)).toEqual(axes));

  it('puts the lock at ±π/2 (Tait–Bryan) or 0 and π (proper Euler)', () => {
    expect(singularMiddleAngles('XYZ')).toEqual([-Math.PI / 2, Math.PI / 2]);
    expect(singularMiddleAngles('ZXZ')).toEqual([0, Math.PI]);
  });

  it('sets the lock band to about 1e-7 rad', () => {
    expect(GIMBAL_LOCK_EPSILON).toBe(1e-7);
  });
});

describe('fromEuler', () => {
  it.each(PAIRS)('matches the reference matrix product for %s %s', (o, f) => {
    fc.assert(fc.property(wideAngle, wideAngle, wideAngle, (a, b, c) =>
      orientationError(fromEuler([a, b, c], o, f), eulerMatrix([a, b, c], o, f)) < 1e-14), { numRuns: 200 });
  });

  it('gives M = Rx(a)·Ry(b)·Rz(c) for intrinsic XYZ, the default frame, and M = Rz(c)·Ry(b)·Rx(a) for extrinsic', () => {
    const angles = [0.3, -0.5, 1.1] as const;
    expect(fromEuler(angles, 'XYZ')).toEqual(fromEuler(angles, 'XYZ', 'intrinsic'));
    expect(orientationError(fromEuler(angles, 'XYZ', 'extrinsic'), eulerMatrix([1.1, -0.5, 0.3], 'ZYX', 'intrinsic'))).toBeLessThan(1e-15);
  });

  it('returns unit quaternions', () => {
    fc.assert(fc.property(wideAngle, wideAngle, wideAngle, order, frame, (a, b, c, o, f) => {
      const q = fromEuler([a, b, c], o, f);
      return Math.abs(Math.hypot(q.w, q.x, q.y, q.z) - 1) < 1e-15 * 4;
    }), RUNS);
  });

  it('throws a RangeError naming an unknown order or frame, or a non-finite angle', () => {
    expect(() => fromEuler([0, 0, 0], 'XXY' as EulerOrder)).toThrow(/fromEuler: unknown Euler order "XXY"/);
    expect(() => fromEuler([0, 0, 0], 'toString' as EulerOrder)).toThrow(RangeError);
    expect(() => fromEuler([0, 0, 0], 'XYZ', 'world' as EulerFrame)).toThrow(/fromEuler: unknown Euler frame "world"/);
    expect(() => fromEuler([0, Number.NaN, 0], 'XYZ')).toThrow(/fromEuler: angles\[1\] .*NaN/);
    expect(() => fromEuler([Infinity, 0, 0], 'ZXZ', 'extrinsic')).toThrow(/fromEuler: angles\[0\] .*Infinity/);
  });
});

describe('toEuler', () => {
  it.each(PAIRS)('round-trips any rotation through %s %s (compared as rotations)', (o, f) => {
    fc.assert(fc.property(anyQuat, (q) => {
      const { angles, gimbalLock } = toEuler(q, o, f);
      const tol = gimbalLock ? 2 * GIMBAL_LOCK_EPSILON : 1e-14;
      return angleBetween(fromEuler(angles, o, f), q) < tol && orientationError(fromEuler(angles, o, f), quatMatrix(q)) < tol;
    }), { numRuns: 200 });
  });

  it('keeps first and third angles in (−π, π] and the middle in [−π/2, π/2] or [0, π]', () => {
    fc.assert(fc.property(unitQuat, order, frame, (q, o, f) => {
      const [a, b, c] = toEuler(q, o, f).angles;
      const [lo, hi] = isProperEuler(o) ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
      return a > -Math.PI && a <= Math.PI && c > -Math.PI && c <= Math.PI && b >= lo && b <= hi;
    }), RUNS);
  });

  it('recovers angles given inside the ranges', () => {
    fc.assert(fc.property(order, frame, fc.double({ min: -3.1, max: 3.1, noNaN: true }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), fc.double({ min: -3.1, max: 3.1, noNaN: true }), (o, f, a, u, c) => {
      const b = isProperEuler(o) ? u * Math.PI : (u - 0.5) * Math.PI;
      const r = toEuler(fromEuler([a, b, c], o, f), o, f).angles;
      return Math.abs(r[0] - a) < 1e-12 && Math.abs(r[1] - b) < 1e-12 && Math.abs(r[2] - c) < 1e-12;
    }), RUNS);
  });

  it('gives the same angles for q and −q', () => {
    fc.assert(fc.property(unitQuat, order, frame, (q, o, f) => {
      const a = toEuler(q, o, f), b = toEuler(negate(q), o, f);
      return a.angles.every((x, i) => Math.abs(Math.abs(x - b.angles[i]!) % (2 * Math.PI)) < 1e-14 || Math.abs(Math.abs(x - b.angles[i]!) - 2 * Math.PI) < 1e-14);
    }), RUNS);
  });

  it('throws on the zero quaternion, non-finite input and unknown orders or frames', () => {
    expect(() => toEuler(quat(0, 0, 0, 0), 'XYZ')).toThrow(/toEuler: q is the zero quaternion/);
    expect(() => toEuler({ w: Number.NaN, x: 0, y: 0, z: 0 }, 'XYZ')).toThrow(/toEuler: q .*NaN/);
    expect(() => toEuler(quat(1, 0, 0, 0), 'xyz' as EulerOrder)).toThrow(/unknown Euler order "xyz"/);
    expect(() => toEuler(quat(1, 0, 0, 0), 'XYZ', 'Intrinsic' as EulerFrame)).toThrow(/unknown Euler frame "Intrinsic"/);
  });

  it('handles extreme magnitudes (scale-invariant)', () => {
    const q = fromEuler([0.1, 0.2, 0.3], 'ZYX');
    for (const s of [1e-200, 1e200]) {
      const r = toEuler({ w: q.w * s, x: q.x * s, y: q.y * s, z: q.z * s }, 'ZYX').angles;
      expect(Math.max(Math.abs(r[0] - 0.1), Math.abs(r[1] - 0.2), Math.abs(r[2] - 0.3))).toBeLessThan(1e-15);
    }
  });
});

describe('gimbal lock (slide 14)', () => {
  it('intrinsic XYZ at b = 90°: (30°, 90°, 10°) comes back as (40°, 90°, 0) with gimbalLock', () => {
    const r = toEuler(fromEuler([30 * DEG, 90 * DEG, 10 * DEG], 'XYZ'), 'XYZ');
    expect(r.gimbalLock).toBe(true);
    expect(r.angles[0] / DEG).toBeCloseTo(40, 12);
    expect(r.angles[1] / DEG).toBeCloseTo(90, 12);
    expect(r.angles[2]).toBe(0);
  });

  it('only a + c is determined: (30, 90, 10) and (20, 90, 20) are the same rotation', () => {
    const a = fromEuler([30 * DEG, 90 * DEG, 10 * DEG], 'XYZ'), b = fromEuler([20 * DEG, 90 * DEG, 20 * DEG], 'XYZ');
    expect(angleBetween(a, b)).toBeLessThan(1e-15);
    expect(lockedCombination('XYZ', Math.PI / 2)).toBe('a+c');
    expect(lockedCombination('XYZ', -Math.PI / 2)).toBe('a-c');
    expect(lockedCombination('XYZ', 1)).toBeNull();
  });

  it('the seed’s slide-13 product Rz·Ry·Rx of row-vector matrices is intrinsic XYZ for column vectors', () => {
    // Slide 12's matrices are transposed (row vectors); v·Rz·Ry·Rx becomes Rx·Ry·Rz·vᵀ.
    const row = (axis: 'X' | 'Y' | 'Z', a: number) => transpose(elementary(axis, a));
    const [al, be, ga] = [0.3, Math.PI / 2, 0.2];
    const slide = matMul(matMul(row('Z', ga), row('Y', be)), row('X', al));
    expect(orientationError(fromEuler([al, be, ga], 'XYZ'), transpose(slide))).toBeLessThan(1e-15);
    const r = toEuler(fromEuler([al, be, ga], 'XYZ'), 'XYZ');
    expect(r.gimbalLock).toBe(true);
    expect(r.angles[0]).toBeCloseTo(al + ga, 14);
  });

  const singular = (o: EulerOrder) => singularMiddleAngles(o);
  const CASES = PAIRS.flatMap(([o, f]) => singular(o).map((s) => [o, f, s] as const));

  it.each(CASES)('%s %s at middle %s: third angle 0, first carries the combination lockedCombination names', (o, f, s) => {
    fc.assert(fc.property(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), (a, c) => {
      const q = fromEuler([a, s, c], o, f);
      const r = toEuler(q, o, f);
      const comb = lockedCombination(o, s, f);
      const expected = comb === 'a+c' ? a + c : a - c;
      const diff = Math.abs(((r.angles[0] - expected) % (2 * Math.PI) + 3 * Math.PI) % (2 * Math.PI) - Math.PI);
      return r.gimbalLock && r.angles[2] === 0 && Math.abs(r.angles[1] - s) < 1e-15 * 4
        && diff < 1e-13 && angleBetween(fromEuler(r.angles, o, f), q) < 1e-14;
    }), { numRuns: 200 });
  });

  const OFFSETS = [0, 1e-9, 1e-7, 1e-6];
  const NEAR = CASES.flatMap(([o, f, s]) => OFFSETS.map((d) => [o, f, s, d] as const));

  it.each(NEAR)('%s %s near middle %s, %s rad off, agrees with the reference matrix (lock band allowance inside)', (o, f, s, d) => {
    const middle = s > 0 ? s - d : s + d;
    fc.assert(fc.property(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), (a, c) => {
      const q = fromEuler([a, middle, c], o, f);
      const r = toEuler(q, o, f);
      const err = orientationError(fromEuler(r.angles, o, f), eulerMatrix([a, middle, c], o, f));
      const inBand = Math.abs(r.angles[1] - s) < GIMBAL_LOCK_EPSILON;
      return r.gimbalLock === inBand && err < (inBand ? 2 * GIMBAL_LOCK_EPSILON : 1e-13);
    }), { numRuns: 50 });
  });

  it('reports lock exactly when the middle angle is within the band', () => {
    fc.assert(fc.property(order, frame, fc.double({ min: -3e-7, max: 3e-7, noNaN: true }), (o, f, d) => {
      const s = isProperEuler(o) ? 0 : Math.PI / 2;
      const middle = isProperEuler(o) ? Math.abs(d) : s - Math.abs(d);
      const r = toEuler(fromEuler([0.4, middle, -0.9], o, f), o, f);
      const off = Math.abs(r.angles[1] - s);
      return r.gimbalLock === off < GIMBAL_LOCK_EPSILON && (!r.gimbalLock || r.angles[2] === 0);
    }), RUNS);
  });

  it('has no jump next to the band: the reconstructed rotation is continuous across it', () => {
    for (const [o, f] of PAIRS) {
      const s = isProperEuler(o) ? 0 : Math.PI / 2;
      for (const d of [0.9e-7, 1.1e-7, 2e-7, 1e-5]) {
        const middle = isProperEuler(o) ? d : s - d;
        const q = fromEuler([1.2, middle, -2.1], o, f);
        expect(angleBetween(fromEuler(toEuler(q, o, f).angles, o, f), q)).toBeLessThan(d < GIMBAL_LOCK_EPSILON ? 2 * GIMBAL_LOCK_EPSILON : 1e-13);
      }
    }
  });

  it('never mutates its inputs', () => {
    const angles = Object.freeze([0.1, 0.2, 0.3] as const);
    const q = Object.freeze(fromEuler(angles, 'ZXZ', 'extrinsic'));
    toEuler(q, 'ZXZ', 'extrinsic');
    expect(angles).toEqual([0.1, 0.2, 0.3]);
  });
});
