import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  angleBetween, fromAxisAngle, multiply, negate, quat, rotate, toAxisAngle, toMatrix, vec3,
} from '../../../src/math/index';
import { RUNS, angle, anyQuat, nonZeroVector, unitQuat, vector } from './arbitraries';
import { apply, axisAngleMatrix, matMul, orientationError, quatMatrix, rotationAngle, transpose } from './reference';

const S = Math.SQRT1_2;

describe('axis–angle (the seed’s slide 22 examples)', () => {
  it.each([
    ['n = (0, 1, 0), θ = 0', vec3(0, 1, 0), 0, quat(1, 0, 0, 0)],
    ['n = (0, 0, 1), θ = −π/2', vec3(0, 0, 1), -Math.PI / 2, quat(S, 0, 0, -S)],
    ['n = (1, 0, 0), θ = π/2', vec3(1, 0, 0), Math.PI / 2, quat(S, S, 0, 0)],
  ])('fromAxisAngle gives [cos θ/2, n sin θ/2] for %s', (_name, axis, angleRad, expected) => {
    const q = fromAxisAngle(axis, angleRad);
    expect(Math.hypot(q.w - expected.w, q.x - expected.x, q.y - expected.y, q.z - expected.z)).toBeLessThan(1e-16 * 4);
  });

  it('fromAxisAngle accepts axes of any length', () => {
    expect(fromAxisAngle(vec3(0, 0, 5), Math.PI / 3)).toEqual(fromAxisAngle(vec3(0, 0, 1), Math.PI / 3));
  });

  it('fromAxisAngle matches Rodrigues’ formula of the reference', () => {
    fc.assert(fc.property(nonZeroVector, angle, (n, a) =>
      orientationError(fromAxisAngle(n, a), axisAngleMatrix([n.x, n.y, n.z], a)) < 1e-14), RUNS);
  });

  it('toAxisAngle inverts fromAxisAngle with an angle in [0, π]', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const { axis, angle: a } = toAxisAngle(q);
      const back = fromAxisAngle(axis, a);
      return a >= 0 && a <= Math.PI && Math.abs(Math.hypot(axis.x, axis.y, axis.z) - 1) < 1e-15 * 4
        && orientationError(back, quatMatrix(q)) < 1e-14;
    }), RUNS);
  });

  it.each([
    ['a half turn about x', quat(0, 1, 0, 0), { x: 1, y: 0, z: 0 }, Math.PI],
    ['a half turn written with w = −0', quat(-0, 0, -1, 0), { x: 0, y: -1, z: 0 }, Math.PI],
    ['the identity (axis x by convention)', quat(1, 0, 0, 0), { x: 1, y: 0, z: 0 }, 0],
    ['−identity, the same rotation', quat(-1, 0, 0, 0), { x: 1, y: 0, z: 0 }, 0],
    ['a 3π/2 turn, reported as π/2 the other way', fromAxisAngle(vec3(0, 0, 1), 1.5 * Math.PI), { x: 0, y: 0, z: -1 }, Math.PI / 2],
  ])('toAxisAngle handles %s', (_name, q, axis, expected) => {
    const r = toAxisAngle(q);
    expect(r.angle).toBeCloseTo(expected, 15);
    expect(r.axis.x).toBeCloseTo(axis.x, 15);
    expect(r.axis.y).toBeCloseTo(axis.y, 15);
    expect(r.axis.z).toBeCloseTo(axis.z, 15);
  });

  it('toAxisAngle is accurate for tiny angles (no acos)', () => {
    const q = fromAxisAngle(vec3(1, 2, 2), 1e-12);
    expect(Math.abs(toAxisAngle(q).angle - 1e-12)).toBeLessThan(1e-27);
  });

  it('fromAxisAngle throws a RangeError on a zero axis and on non-finite angles', () => {
    expect(() => fromAxisAngle(vec3(0, 0, 0), 1)).toThrow(/fromAxisAngle: axis is the zero vector/);
    expect(() => fromAxisAngle(vec3(1, 0, 0), Number.NaN)).toThrow(/fromAxisAngle: angleRad .*NaN/);
    expect(() => fromAxisAngle({ x: Infinity, y: 0, z: 0 }, 1)).toThrow(/fromAxisAngle: axis .*Infinity/);
    expect(() => toAxisAngle(quat(0, 0, 0, 0))).toThrow(/toAxisAngle: q is the zero quaternion/);
  });
});

describe('rotating vectors: v′ = q v q⁻¹', () => {
  it('rotates x to y by a quarter turn about z (right-handed, active)', () => {
    const v = rotate(fromAxisAngle(vec3(0, 0, 1), Math.PI / 2), vec3(1, 0, 0));
    expect(v.x).toBeCloseTo(0, 15); expect(v.y).toBeCloseTo(1, 15); expect(v.z).toBeCloseTo(0, 15);
  });

  it.each([
    ['i', quat(0, 1, 0, 0), [1, 0, 0]],
    ['j', quat(0, 0, 1, 0), [0, 1, 0]],
    ['k', quat(0, 0, 0, 1), [0, 0, 1]],
  ])('%s is a half turn about its own axis (slide 28)', (_name, q, axis) => {
    const m = axisAngleMatrix(axis, Math.PI);
    expect(orientationError(q, m)).toBeLessThan(1e-15);
    for (const v of [[1, 0, 0], [0, 1, 0], [0, 0, 1]]) {
      const r = rotate(q, vec3(v[0]!, v[1]!, v[2]!));
      const e = apply(m, v);
      expect(Math.hypot(r.x - e[0]!, r.y - e[1]!, r.z - e[2]!)).toBeLessThan(1e-15);
    }
  });

  it('agrees with the matrix of q (any norm) and with the reference sandwich product', () => {
    fc.assert(fc.property(anyQuat, vector, (q, v) => {
      const r = rotate(q, v);
      const m = toMatrix(q);
      const e = apply(quatMatrix(q), [v.x, v.y, v.z]);
      const viaM = [m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z];
      const scale = 1e-14 * (1 + Math.hypot(v.x, v.y, v.z));
      return Math.hypot(r.x - e[0]!, r.y - e[1]!, r.z - e[2]!) < scale && Math.hypot(r.x - viaM[0]!, r.y - viaM[1]!, r.z - viaM[2]!) < scale;
    }), RUNS);
  });

  it('preserves lengths and angles (dot products)', () => {
    fc.assert(fc.property(unitQuat, vector, vector, (q, u, v) => {
      const ru = rotate(q, u), rv = rotate(q, v);
      const d = u.x * v.x + u.y * v.y + u.z * v.z, rd = ru.x * rv.x + ru.y * rv.y + ru.z * rv.z;
      const lu = Math.hypot(u.x, u.y, u.z), lru = Math.hypot(ru.x, ru.y, ru.z);
      return Math.abs(lu - lru) <= 1e-14 * (1 + lu) && Math.abs(d - rd) <= 1e-13 * (1 + lu * Math.hypot(v.x, v.y, v.z));
    }), RUNS);
  });

  it('rotates the same with q and −q (the double cover)', () => {
    fc.assert(fc.property(unitQuat, vector, (q, v) => {
      const a = rotate(q, v), b = rotate(negate(q), v);
      return Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= 1e-15 * (1 + Math.hypot(v.x, v.y, v.z));
    }), RUNS);
  });

  it('composes: rotating by a·b is rotating by b, then by a', () => {
    fc.assert(fc.property(unitQuat, unitQuat, vector, (a, b, v) => {
      const x = rotate(multiply(a, b), v), y = rotate(a, rotate(b, v));
      return Math.hypot(x.x - y.x, x.y - y.y, x.z - y.z) <= 1e-14 * (1 + Math.hypot(v.x, v.y, v.z));
    }), RUNS);
  });

  it('throws a RangeError for a zero quaternion or a non-finite vector', () => {
    expect(() => rotate(quat(0, 0, 0, 0), vec3(1, 0, 0))).toThrow(/rotate: q is the zero quaternion/);
    expect(() => rotate(quat(1, 0, 0, 0), { x: Number.NaN, y: 0, z: 0 })).toThrow(/rotate: v .*NaN/);
  });
});

describe('angleBetween', () => {
  it('is the rotation angle of a⁻¹b, matching the reference matrices', () => {
    fc.assert(fc.property(anyQuat, anyQuat, (a, b) => {
      const ref = rotationAngle(matMul(transpose(quatMatrix(a)), quatMatrix(b)));
      return Math.abs(angleBetween(a, b) - ref) < 1e-13;
    }), RUNS);
  });

  it('is 0 between q and −q and lies in [0, π]', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
      const x = angleBetween(a, b);
      return angleBetween(a, negate(a)) <= 1e-15 && x >= 0 && x <= Math.PI && angleBetween(a, negate(b)) === x;
    }), RUNS);
  });

  it.each([1e-10, 1e-6, 0.05, 1, 3, Math.PI - 1e-9])('recovers a rotation of %s rad exactly enough', (angleRad) => {
    const a = fromAxisAngle(vec3(0.3, -1, 0.2), 0.7);
    const b = multiply(a, fromAxisAngle(vec3(1, 1, -2), angleRad));
    expect(Math.abs(angleBetween(a, b) - angleRad)).toBeLessThan(1e-15 * 4 * Math.max(1, angleRad));
  });

  it('throws a RangeError on a zero quaternion', () => {
    expect(() => angleBetween(quat(0, 0, 0, 0), quat(1, 0, 0, 0))).toThrow(/angleBetween: a is the zero quaternion/);
  });
});
