import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  IDENTITY, conjugate, dot, inverse, multiply, negate, norm, normalize, quat, vec3,
} from '../../../src/math/index';
import { RUNS, anyQuat, unitQuat } from './arbitraries';
import { quatProduct } from './reference';

const close = (a: { w: number; x: number; y: number; z: number }, b: typeof a, tol = 1e-12) =>
  Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z) <= tol;

describe('quaternion construction', () => {
  it('quat and vec3 build plain objects with the given components', () => {
    expect(quat(1, 2, 3, 4)).toEqual({ w: 1, x: 2, y: 3, z: 4 });
    expect(vec3(1, 2, 3)).toEqual({ x: 1, y: 2, z: 3 });
  });

  it.each([
    ['NaN w', () => quat(Number.NaN, 0, 0, 0), /quat: w .*NaN/],
    ['Infinity z', () => quat(1, 0, 0, Infinity), /quat: z .*Infinity/],
    ['NaN y in vec3', () => vec3(0, Number.NaN, 0), /vec3: y .*NaN/],
  ])('quat and vec3 throw a RangeError naming the bad component (%s)', (_name, call, message) => {
    expect(call).toThrow(RangeError);
    expect(call).toThrow(message);
  });
});

describe('Hamilton product', () => {
  const i = quat(0, 1, 0, 0), j = quat(0, 0, 1, 0), k = quat(0, 0, 0, 1), minusOne = quat(-1, 0, 0, 0);

  it.each([
    ['i·i', i, i, minusOne], ['j·j', j, j, minusOne], ['k·k', k, k, minusOne],
    ['i·j', i, j, k], ['j·k', j, k, i], ['k·i', k, i, j],
    ['j·i', j, i, quat(0, 0, 0, -1)], ['k·j', k, j, quat(0, -1, 0, 0)], ['i·k', i, k, quat(0, 0, -1, 0)],
  ])('follows Hamilton’s rules: %s', (_name, a, b, expected) => {
    expect(multiply(a, b)).toEqual(expected);
  });

  it('treats the identity as neutral on both sides', () => {
    fc.assert(fc.property(anyQuat, (q) => close(multiply(IDENTITY, q), q, 0) && close(multiply(q, IDENTITY), q, 0)), RUNS);
  });

  it('agrees with the 4×4 left-multiplication matrix of the reference', () => {
    fc.assert(fc.property(anyQuat, anyQuat, (a, b) => close(multiply(a, b), quatProduct(a, b), 1e-11 * norm(a) * norm(b))), RUNS);
  });

  it('is associative', () => {
    fc.assert(fc.property(unitQuat, unitQuat, unitQuat, (a, b, c) =>
      close(multiply(multiply(a, b), c), multiply(a, multiply(b, c)), 1e-15 * 8)), RUNS);
  });

  it('multiplies norms: |q1 q2| = |q1| |q2|', () => {
    fc.assert(fc.property(anyQuat, anyQuat, (a, b) =>
      Math.abs(norm(multiply(a, b)) - norm(a) * norm(b)) <= 1e-14 * norm(a) * norm(b)), RUNS);
  });

  it('keeps unit quaternions unit', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => Math.abs(norm(multiply(a, b)) - 1) < 1e-15 * 4), RUNS);
  });

  it('reverses under conjugation: conj(ab) = conj(b) conj(a)', () => {
    fc.assert(fc.property(anyQuat, anyQuat, (a, b) =>
      close(conjugate(multiply(a, b)), multiply(conjugate(b), conjugate(a)), 1e-13 * norm(a) * norm(b))), RUNS);
  });

  it('does not commute in general (ij = k but ji = −k)', () => {
    expect(multiply(i, j)).not.toEqual(multiply(j, i));
  });

  it('throws a RangeError naming the operand that is not finite', () => {
    expect(() => multiply(quat(1, 0, 0, 0), { w: Number.NaN, x: 0, y: 0, z: 0 })).toThrow(/multiply: b .*NaN/);
    expect(() => multiply({ w: 1, x: Infinity, y: 0, z: 0 }, quat(1, 0, 0, 0))).toThrow(/multiply: a .*Infinity/);
  });

  it('throws a RangeError when finite operands overflow', () => {
    expect(() => multiply(quat(1e200, 0, 0, 0), quat(1e200, 0, 0, 0))).toThrow(RangeError);
  });
});

describe('conjugate, inverse, norm, normalize, dot', () => {
  it('inverse gives q q⁻¹ = q⁻¹ q = 1 for any non-zero q', () => {
    fc.assert(fc.property(anyQuat, (q) =>
      close(multiply(q, inverse(q)), IDENTITY, 1e-14) && close(multiply(inverse(q), q), IDENTITY, 1e-14)), RUNS);
  });

  it('inverse of a unit quaternion is its conjugate', () => {
    fc.assert(fc.property(unitQuat, (q) => close(inverse(q), conjugate(q), 1e-15)), RUNS);
  });

  it('norm squared is q q̄ (the seed’s definition)', () => {
    fc.assert(fc.property(anyQuat, (q) => {
      const p = multiply(q, conjugate(q));
      return Math.abs(p.w - norm(q) ** 2) <= 1e-13 * p.w && Math.hypot(p.x, p.y, p.z) <= 1e-15 * p.w;
    }), RUNS);
  });

  it('normalize gives unit length and keeps the direction', () => {
    fc.assert(fc.property(anyQuat, (q) => {
      const u = normalize(q);
      return Math.abs(norm(u) - 1) < 1e-15 * 4 && dot(u, q) > 0 && close(u, { w: q.w / norm(q), x: q.x / norm(q), y: q.y / norm(q), z: q.z / norm(q) }, 1e-15 * 4);
    }), RUNS);
  });

  it('normalize and norm cope with tiny and huge components', () => {
    expect(normalize(quat(0, 3e-200, 0, 4e-200))).toEqual({ w: 0, x: 0.6, y: 0, z: 0.8 });
    expect(norm(quat(3e200, 4e200, 0, 0))).toBeCloseTo(5e200, -190);
    expect(inverse(quat(1e-200, 0, 0, 0)).w).toBeCloseTo(1e200, -190);
  });

  it.each([
    ['inverse', () => inverse(quat(0, 0, 0, 0))],
    ['normalize', () => normalize(quat(0, 0, 0, 0))],
  ])('%s throws a RangeError on the zero quaternion', (name, call) => {
    expect(call).toThrow(RangeError);
    expect(call).toThrow(new RegExp(`${name}: q is the zero quaternion`));
  });

  it('normalize throws a RangeError on non-finite input', () => {
    expect(() => normalize({ w: Number.NaN, x: 1, y: 0, z: 0 })).toThrow(/normalize: q .*NaN/);
  });

  it('dot is the 4D inner product and flips sign with −q', () => {
    expect(dot(quat(1, 2, 3, 4), quat(5, 6, 7, 8))).toBe(70);
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => dot(a, negate(b)) === -dot(a, b)), RUNS);
  });

  it('throws a TypeError for a missing quaternion', () => {
    expect(() => conjugate(undefined as never)).toThrow(TypeError);
  });

  it('never mutates its inputs', () => {
    fc.assert(fc.property(anyQuat, anyQuat, (a, b) => {
      const fa = Object.freeze({ ...a }), fb = Object.freeze({ ...b });
      multiply(fa, fb); conjugate(fa); inverse(fa); normalize(fa); negate(fa); dot(fa, fb); norm(fa);
      return close(fa, a, 0) && close(fb, b, 0);
    }), { numRuns: 50 });
  });
});
