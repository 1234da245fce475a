import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  type Quat, angleBetween, dot, fromAxisAngle, inverse, multiply, negate, norm, pow, quat, slerp, vec3,
} from '../../../src/math/index';
import { RUNS, anyQuat, fraction, unitQuat } from './arbitraries';
import { DEG, nudge, orientationError, quatDistance, quatMatrix, slerpDD, slerpMatrix, unit } from './reference';

const TS = [0, 1e-9, 0.1, 0.25, 1 / 3, 0.5, 0.7, 0.9, 1 - 1e-9, 1];

describe('slerp against the references', () => {
  it('matches the matrix reference R_a · Rot(axis, t·angle) on random inputs', () => {
    // Not at half turns between a and b (a·b ≈ 0): there the two shortest ways tie.
    fc.assert(fc.property(anyQuat, anyQuat, fraction, (a, b, t) => {
      fc.pre(Math.abs(dot(unit(a), unit(b))) > 1e-6);
      return orientationError(slerp(a, b, t), slerpMatrix(quatMatrix(a), quatMatrix(b), t)) < 1e-12;
    }), RUNS);
  });

  it('matches the double-double reference on random inputs, both paths', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fraction, fc.constantFrom('shortest' as const, 'direct' as const), (a, b, t, path) =>
      quatDistance(slerp(a, b, t, path), slerpDD(a, b, t, path)) < 1e-14), RUNS);
  });

  // Pairs (a, b) that break the usual formulas: nearly equal (acos loses digits), nearly
  // opposite (sin φ → 0), sign-flipped, and around the ~3° where three.js and gl-matrix
  // switch to linear interpolation.
  const HARD: [string, number][] = [
    ['1e-10 rad apart', 1e-10], ['1e-9 rad apart', 1e-9], ['1e-6 rad apart', 1e-6], ['1e-3 rad apart', 1e-3],
    ['2.9° apart', 2.9 * DEG], ['3° apart', 3 * DEG], ['3.1° apart', 3.1 * DEG], ['10° apart', 10 * DEG],
  ];
  const bases = fc.sample(unitQuat, { numRuns: 20, seed: 42 });

  it.each(HARD)('is accurate to 1e-12 for quaternions %s, for every t', (_name, angle) => {
    for (const a of bases) {
      const b = nudge(a, angle);
      for (const t of TS) {
        const ref = slerpDD(a, b, t);
        expect(quatDistance(slerp(a, b, t), ref)).toBeLessThan(1e-15 * 2);
        expect(orientationError(slerp(a, b, t), slerpMatrix(quatMatrix(a), quatMatrix(b), t))).toBeLessThan(1e-12);
        // The sign-flipped pair is the same rotation: 'shortest' gives the same orientations.
        expect(angleBetween(slerp(a, negate(b), t), ref)).toBeLessThan(1e-12);
      }
    }
  });

  it.each([1e-6, 1e-8, 1e-10])('is accurate with path "direct" for b within %s of −a (nearly opposite)', (eps) => {
    for (const a of bases) {
      const b = negate(nudge(a, 2 * eps));
      for (const t of TS) {
        const r = slerp(a, b, t, 'direct');
        expect(quatDistance(r, slerpDD(a, b, t, 'direct'))).toBeLessThan(1e-12);
        expect(Math.abs(norm(r) - 1)).toBeLessThan(1e-15 * 4);
      }
    }
  });

  it('is accurate with path "shortest" for nearly opposite b (flipped, so nearly equal)', () => {
    for (const a of bases) {
      const b = negate(nudge(a, 2e-6));
      for (const t of TS) expect(quatDistance(slerp(a, b, t), slerpDD(a, b, t))).toBeLessThan(1e-15 * 2);
    }
  });
});

describe('slerp laws', () => {
  it('equals q0 (q0⁻¹ q1)^u (slide 32)', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fraction, (a, b, u) =>
      quatDistance(slerp(a, b, u, 'direct'), multiply(a, pow(multiply(inverse(a), b), u))) < 1e-13), RUNS);
  });

  it('equals the seed’s sin((1−u)φ)/sin φ · q0 + sin(uφ)/sin φ · q1 away from the singular cases', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fraction, (a, b, u) => {
      const phi = Math.acos(Math.max(-1, Math.min(1, dot(a, b))));
      fc.pre(Math.sin(phi) > 0.1);
      const al = Math.sin((1 - u) * phi) / Math.sin(phi), be = Math.sin(u * phi) / Math.sin(phi);
      const seed = { w: al * a.w + be * b.w, x: al * a.x + be * b.x, y: al * a.y + be * b.y, z: al * a.z + be * b.z };
      return quatDistance(slerp(a, b, u, 'direct'), seed) < 1e-13;
    }), RUNS);
  });

  it('starts at a and ends at b (or −b when the shortest path flipped it)', () => {
    fc.assert(fc.property(anyQuat, anyQuat, (a, b) => {
      const ua = unit(a), ub = unit(b), s = dot(a, b) < 0 ? -1 : 1;
      return quatDistance(slerp(a, b, 0), ua) < 1e-15 * 4
        && quatDistance(slerp(a, b, 1), { w: s * ub.w, x: s * ub.x, y: s * ub.y, z: s * ub.z }) < 1e-15 * 4
        && quatDistance(slerp(a, b, 1, 'direct'), ub) < 1e-15 * 4;
    }), RUNS);
  });

  it('returns unit quaternions', () => {
    fc.assert(fc.property(anyQuat, anyQuat, fraction, (a, b, t) => Math.abs(norm(slerp(a, b, t)) - 1) < 1e-15 * 4), RUNS);
  });

  it('moves at constant angular speed along the segment', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fraction, fraction, (a, b, t1, t2) => {
      const total = angleBetween(a, b);
      const step = angleBetween(slerp(a, b, t1), slerp(a, b, t2));
      return Math.abs(step - Math.abs(t2 - t1) * total) < 1e-13;
    }), RUNS);
  });

  it('takes the shortest way by default and may go the long way with "direct"', () => {
    const a = quat(1, 0, 0, 0);
    const b = negate(fromAxisAngle(vec3(0, 0, 1), 90 * DEG)); // same rotation as +90°, long way round
    const mid = slerp(a, b, 0.5), midDirect = slerp(a, b, 0.5, 'direct');
    expect(angleBetween(mid, fromAxisAngle(vec3(0, 0, 1), 45 * DEG))).toBeLessThan(1e-15);
    expect(angleBetween(midDirect, fromAxisAngle(vec3(0, 0, 1), -135 * DEG))).toBeLessThan(1e-15);
  });

  it('for exactly opposite quaternions with "direct" turns a full turn about a’s body x axis', () => {
    const a = fromAxisAngle(vec3(1, 2, 3), 0.8);
    for (const t of [0, 0.25, 0.5, 1]) {
      const expected = multiply(a, quat(Math.cos(Math.PI * t), Math.sin(Math.PI * t), 0, 0));
      expect(quatDistance(slerp(a, negate(a), t, 'direct'), expected)).toBeLessThan(1e-15 * 4);
    }
    expect(slerp(a, negate(a), 0.5)).toEqual(unit(a));
  });

  it('for equal quaternions stays put', () => {
    const a = fromAxisAngle(vec3(1, -1, 0), 2);
    expect(quatDistance(slerp(a, a, 0.3), a)).toBeLessThan(1e-16 * 4);
  });

  it('never mutates its inputs', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fraction, (a, b, t) => {
      const fa: Quat = Object.freeze({ ...a }), fb: Quat = Object.freeze({ ...b });
      slerp(fa, fb, t); slerp(fa, fb, t, 'direct');
      return quatDistance(fa, a) === 0 && quatDistance(fb, b) === 0;
    }), { numRuns: 50 });
  });

  it.each([
    ['a zero a', () => slerp(quat(0, 0, 0, 0), quat(1, 0, 0, 0), 0.5), /slerp: a is the zero quaternion/],
    ['a zero b', () => slerp(quat(1, 0, 0, 0), quat(0, 0, 0, 0), 0.5), /slerp: b is the zero quaternion/],
    ['a NaN t', () => slerp(quat(1, 0, 0, 0), quat(0, 1, 0, 0), Number.NaN), /slerp: t .*NaN/],
    ['an infinite component', () => slerp(quat(1, 0, 0, 0), { w: 0, x: Infinity, y: 0, z: 0 }, 0.5), /slerp: b .*Infinity/],
    ['an unknown path', () => slerp(quat(1, 0, 0, 0), quat(0, 1, 0, 0), 0.5, 'long' as 'direct'), /slerp: unknown path "long"/],
  ])('throws a RangeError for %s', (_name, call, message) => {
    expect(call).toThrow(RangeError);
    expect(call).toThrow(message);
  });
});
