import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { type Mat3, fromAxisAngle, fromMatrix, negate, quat, toMatrix, vec3 } from '../../../src/math/index';
import { RUNS, anyQuat, nonZeroVector, unitQuat } from './arbitraries';
import { type Matrix, axisAngleMatrix, orientationError, quatMatrix } from './reference';

const S = Math.SQRT1_2;
const rows = (m: Mat3): Matrix => [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
const flat = (m: Matrix): Mat3 => [...m[0]!, ...m[1]!, ...m[2]!] as unknown as Mat3;
const maxDiff = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i]!)));

describe('quaternion → matrix (the seed’s slide 27 examples, column vectors)', () => {
  it.each([
    ['identity', quat(1, 0, 0, 0), [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['z by −π/2', quat(S, 0, 0, -S), [0, 1, 0, -1, 0, 0, 0, 0, 1]],
    ['x by π/2', quat(S, S, 0, 0), [1, 0, 0, 0, 0, -1, 0, 1, 0]],
  ])('toMatrix(%s) is the slide’s matrix', (_name, q, expected) => {
    expect(maxDiff(toMatrix(q), expected)).toBeLessThan(1e-15);
  });

  it.each([
    ['identity', [1, 0, 0, 0, 1, 0, 0, 0, 1], quat(1, 0, 0, 0)],
    ['z by −π/2', [0, 1, 0, -1, 0, 0, 0, 0, 1], quat(S, 0, 0, -S)],
    ['x by π/2', [1, 0, 0, 0, 0, -1, 0, 1, 0], quat(S, S, 0, 0)],
  ])('fromMatrix(%s) gives the slide’s quaternion', (_name, m, q) => {
    const r = fromMatrix(m as unknown as Mat3);
    expect(maxDiff([r.w, r.x, r.y, r.z], [q.w, q.x, q.y, q.z])).toBeLessThan(1e-15);
  });

  it('agrees with the reference sandwich-product matrix for any norm', () => {
    fc.assert(fc.property(anyQuat, (q) => maxDiff(toMatrix(q), flat(quatMatrix(q))) < 1e-14), RUNS);
  });

  it('gives the same matrix for q and −q', () => {
    fc.assert(fc.property(unitQuat, (q) => maxDiff(toMatrix(q), toMatrix(negate(q))) === 0), RUNS);
  });
});

describe('matrix → quaternion (Shepperd)', () => {
  it('round-trips: fromMatrix(toMatrix(q)) = ±q, with w ≥ 0', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const r = fromMatrix(toMatrix(q));
      const s = r.w * q.w + r.x * q.x + r.y * q.y + r.z * q.z < 0 ? -1 : 1;
      return r.w >= 0 && maxDiff([r.w, r.x, r.y, r.z], [s * q.w, s * q.x, s * q.y, s * q.z]) < 1e-15 * 8;
    }), RUNS);
  });

  it.each([
    ['x', [1, 0, 0]], ['y', [0, 1, 0]], ['z', [0, 0, 1]],
    ['(1, 1, 0)', [1, 1, 0]], ['(1, −2, 3)', [1, -2, 3]], ['(−0.3, 0.1, −0.9)', [-0.3, 0.1, -0.9]],
  ])('is exact for a half turn about %s', (_name, axis) => {
    const m = axisAngleMatrix(axis, Math.PI);
    const q = fromMatrix(flat(m));
    const n = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
    expect(Math.abs(q.w)).toBeLessThan(1e-16);
    const s = Math.sign(q.x * axis[0]! + q.y * axis[1]! + q.z * axis[2]!);
    expect(maxDiff([q.x, q.y, q.z], axis.map((a) => (s * a) / n))).toBeLessThan(1e-15 * 2);
    expect(orientationError(q, m)).toBeLessThan(1e-15 * 4);
  });

  it('is exact for half turns given as integer matrices (i, j, k of slide 28)', () => {
    expect(fromMatrix([1, 0, 0, 0, -1, 0, 0, 0, -1])).toEqual({ w: 0, x: 1, y: 0, z: 0 });
    expect(fromMatrix([-1, 0, 0, 0, 1, 0, 0, 0, -1])).toEqual({ w: 0, x: 0, y: 1, z: 0 });
    expect(fromMatrix([-1, 0, 0, 0, -1, 0, 0, 0, 1])).toEqual({ w: 0, x: 0, y: 0, z: 1 });
  });

  it('matches the reference on near-half turns about random axes', () => {
    fc.assert(fc.property(nonZeroVector, fc.double({ min: -1e-6, max: 1e-6, noNaN: true }), (n, d) => {
      const m = axisAngleMatrix([n.x, n.y, n.z], Math.PI - d);
      return orientationError(fromMatrix(flat(m)), m) < 1e-14;
    }), RUNS);
  });

  it('accepts float32-rounded matrices, as three.js stores them', () => {
    const q = fromAxisAngle(vec3(1, 2, 3), 1);
    const m = toMatrix(q).map((v) => Math.fround(v)) as unknown as Mat3;
    expect(orientationError(fromMatrix(m), rows(toMatrix(q)))).toBeLessThan(1e-6);
  });

  it.each([
    ['a scaling', [2, 0, 0, 0, 2, 0, 0, 0, 2], /not a rotation matrix/],
    ['a reflection', [-1, 0, 0, 0, 1, 0, 0, 0, 1], /not a rotation matrix .*det = -1/],
    ['the zero matrix', [0, 0, 0, 0, 0, 0, 0, 0, 0], /not a rotation matrix/],
    ['a NaN entry', [1, 0, 0, 0, Number.NaN, 0, 0, 0, 1], /m\[4\] is not finite/],
  ])('throws a RangeError for %s', (_name, m, message) => {
    expect(() => fromMatrix(m as unknown as Mat3)).toThrow(RangeError);
    expect(() => fromMatrix(m as unknown as Mat3)).toThrow(message);
  });

  it('throws a TypeError for something that is not 9 numbers', () => {
    expect(() => fromMatrix([1, 0, 0] as unknown as Mat3)).toThrow(TypeError);
  });

  it('throws a RangeError for the zero quaternion in toMatrix', () => {
    expect(() => toMatrix(quat(0, 0, 0, 0))).toThrow(/toMatrix: q is the zero quaternion/);
  });

  it('never mutates its inputs', () => {
    const m = Object.freeze([0, 1, 0, -1, 0, 0, 0, 0, 1]) as unknown as Mat3;
    fromMatrix(m);
    expect(m).toEqual([0, 1, 0, -1, 0, 0, 0, 0, 1]);
  });
});
