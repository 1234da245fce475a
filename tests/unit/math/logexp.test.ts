import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { exp, fromAxisAngle, log, multiply, negate, norm, pow, quat, vec3 } from '../../../src/math/index';
import { RUNS, angle, nonZeroVector, unitQuat, vector } from './arbitraries';
import { axisAngleMatrix, orientationError, quatDistance } from './reference';

describe('log, exp and pow', () => {
  it('log of the rotation by θ about n is (θ/2)·n', () => {
    fc.assert(fc.property(nonZeroVector, fc.double({ min: 0, max: Math.PI, noNaN: true }), (n, th) => {
      const l = log(fromAxisAngle(n, th)), len = Math.hypot(n.x, n.y, n.z);
      return Math.hypot(l.x - (th / 2) * n.x / len, l.y - (th / 2) * n.y / len, l.z - (th / 2) * n.z / len) < 1e-15 * 4;
    }), RUNS);
  });

  it('exp inverts log', () => {
    fc.assert(fc.property(unitQuat, (q) => quatDistance(exp(log(q)), q) < 1e-15 * 4), RUNS);
  });

  it('exp(v) is the rotation by 2‖v‖ about v and is unit', () => {
    fc.assert(fc.property(nonZeroVector, (v) => {
      const q = exp(v), len = Math.hypot(v.x, v.y, v.z);
      return Math.abs(norm(q) - 1) < 1e-15 * 4 && orientationError(q, axisAngleMatrix([v.x, v.y, v.z], 2 * len)) < 1e-12;
    }), RUNS);
  });

  it.each([
    ['the identity', quat(1, 0, 0, 0), { x: 0, y: 0, z: 0 }],
    ['−1 (the x axis by convention)', quat(-1, 0, 0, 0), { x: Math.PI, y: 0, z: 0 }],
    ['k, a half turn about z', quat(0, 0, 0, 1), { x: 0, y: 0, z: Math.PI / 2 }],
  ])('log handles %s', (_name, q, expected) => {
    const l = log(q);
    expect(Math.hypot(l.x - expected.x, l.y - expected.y, l.z - expected.z)).toBeLessThan(1e-15);
  });

  it('log and exp are accurate for tiny angles', () => {
    const q = fromAxisAngle(vec3(0, 1, 0), 2e-12);
    expect(log(q).y).toBeCloseTo(1e-12, 26);
    expect(exp(vec3(1e-300, 0, 0))).toEqual({ w: 1, x: 1e-300, y: 0, z: 0 });
    expect(exp(vec3(0, 0, 0))).toEqual({ w: 1, x: 0, y: 0, z: 0 });
  });

  it('pow(q, t) turns t times as far about the same axis; pow(q, 1) = q, pow(q, 0) = 1', () => {
    fc.assert(fc.property(nonZeroVector, angle, fc.double({ min: -3, max: 3, noNaN: true }), (n, th, t) => {
      const q = fromAxisAngle(n, th);
      return quatDistance(pow(q, t), fromAxisAngle(n, t * th)) < 1e-14
        && quatDistance(pow(q, 1), q) < 1e-15 * 4 && quatDistance(pow(q, 0), quat(1, 0, 0, 0)) === 0;
    }), RUNS);
  });

  it('pow adds exponents: q^s q^t = q^(s+t)', () => {
    fc.assert(fc.property(unitQuat, fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }), (q, s, t) =>
      quatDistance(multiply(pow(q, s), pow(q, t)), pow(q, s + t)) < 1e-13), RUNS);
  });

  it('pow of a quaternion next to −1 with a subnormal vector part stays finite and exact', () => {
    const q = quat(-1, 0, 0, -4.94e-321);
    const p = pow(q, -2.8e-13);
    expect(quatDistance(p, multiply(pow(q, -2.8e-13), pow(q, 0)))).toBeLessThan(1e-13);
    expect(Number.isFinite(p.z)).toBe(true);
    expect(p.z).toBeCloseTo(-Math.sin(-2.8e-13 * Math.PI), 20); // the axis is −z
  });

  it('pow keeps the norm rule ‖q^t‖ = ‖q‖^t for non-unit q', () => {
    const q = quat(0, 2, 0, 0);
    expect(norm(pow(q, 2))).toBeCloseTo(4, 14);
    expect(quatDistance(pow(q, 2), quat(-4, 0, 0, 0))).toBeLessThan(1e-14);
  });

  it('log(q) and log(−q) differ: −q goes the other way round', () => {
    const q = fromAxisAngle(vec3(0, 0, 1), 1);
    expect(log(negate(q)).z).toBeCloseTo(-(Math.PI - 0.5), 14);
  });

  it('throws a RangeError on zero or non-finite input', () => {
    expect(() => log(quat(0, 0, 0, 0))).toThrow(/log: q is the zero quaternion/);
    expect(() => exp({ x: Number.NaN, y: 0, z: 0 })).toThrow(/exp: v .*NaN/);
    expect(() => pow(quat(1, 0, 0, 0), Infinity)).toThrow(/pow: t .*Infinity/);
    expect(() => pow(quat(0, 0, 0, 0), 2)).toThrow(/pow: q is the zero quaternion/);
  });

  it('never mutates its inputs', () => {
    fc.assert(fc.property(unitQuat, vector, (q, v) => {
      const fq = Object.freeze({ ...q }), fv = Object.freeze({ ...v });
      log(fq); exp(fv); pow(fq, 0.3);
      return quatDistance(fq, q) === 0 && fv.x === v.x && fv.y === v.y && fv.z === v.z;
    }), { numRuns: 50 });
  });
});
