// The prediction figures' geometry, against src/math: where the guess arrow's sandwich really
// points, and the slice of S³ through q₀ and q₁ in which SLERP walks its arc.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { conjugate, dot, fromAxisAngle, multiply, negate, quat, rotate, slerp, vec3 } from '../../../src/math';
import { directionGap, GUESS_EXAMPLES, sandwichDirection } from '../../../src/lessons/figures/guessArrow';
import { slice } from '../../../src/lessons/figures/arcSlice';

const DEG = Math.PI / 180;

describe('the guess arrow', () => {
  it('q v q̄ about z turns v by +θ in the page, the lecture\'s q̄ v q by −θ (checked with the product rule)', () => {
    for (const example of GUESS_EXAMPLES) {
      const q = fromAxisAngle(vec3(0, 0, 1), example.theta * DEG);
      const v = quat(0, Math.cos(example.from * DEG), Math.sin(example.from * DEG), 0);
      const r = example.form === 'active' ? multiply(multiply(q, v), conjugate(q)) : multiply(multiply(conjugate(q), v), q);
      const angle = ((Math.atan2(r.y, r.x) / DEG) + 360) % 360;
      expect(directionGap(sandwichDirection(example), angle)).toBeLessThan(1e-9);
      const expected = example.from + (example.form === 'active' ? example.theta : -example.theta);
      expect(directionGap(sandwichDirection(example), expected)).toBeLessThan(1e-9);
    }
  });
  it('asks none of the lesson\'s questions: its angles and directions are not the task\'s', () => {
    for (const example of GUESS_EXAMPLES) {
      expect([60, 90, 120, 180, -90]).not.toContain(example.theta);
      expect(example.from % 90).not.toBe(0);
    }
  });
  it('measures the gap the short way round', () => {
    expect(directionGap(350, 10)).toBeCloseTo(20, 12);
    expect(directionGap(10, 190)).toBeCloseTo(180, 12);
    expect(directionGap(-30, 30)).toBeCloseTo(60, 12);
  });
});

describe('the slice through q₀ and q₁', () => {
  const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
    .filter((c) => Math.hypot(...c) > 0.2)
    .map(([w, x, y, z]) => { const n = Math.hypot(w, x, y, z); return quat(w / n, x / n, y / n, z / n); });
  it('puts SLERP (as written) at angle uφ on the circle, the same point as src/math\'s direct slerp', () => {
    fc.assert(fc.property(unit, unit, fc.double({ min: 0, max: 1, noNaN: true }), (q0, q1, u) => {
      const s = slice(q0, q1, u);
      if (!s) return true;
      // The slice's coordinates of a point p: (p·q₀, p·e₂) with e₂ the unit part of q₁ across q₀.
      const d = dot(q0, q1);
      const across = quat(q1.w - d * q0.w, q1.x - d * q0.x, q1.y - d * q0.y, q1.z - d * q0.z);
      const n = Math.hypot(across.w, across.x, across.y, across.z);
      if (n < 1e-3) return true;
      const e2 = quat(across.w / n, across.x / n, across.y / n, across.z / n);
      const p = slerp(q0, q1, u, 'direct');
      return Math.abs(dot(p, q0) - s.slerp[0]) < 1e-6 && Math.abs(dot(p, e2) - s.slerp[1]) < 1e-6;
    }));
  });
  it('takes the long arc when q₀·q₁ < 0, and −q₁ gives the short one', () => {
    const q0 = fromAxisAngle(vec3(0, 0, 1), 20 * DEG);
    const q1 = negate(fromAxisAngle(vec3(0, 1, 0), 60 * DEG));
    expect(dot(q0, q1)).toBeLessThan(0);
    expect(slice(q0, q1, 0.5)!.phi).toBeGreaterThan(Math.PI / 2);
    expect(slice(q0, negate(q1), 0.5)!.phi).toBeLessThan(Math.PI / 2);
    expect(slice(q0, q0, 0.5)).toBeNull();
    // The chord's point is inside the circle (off the sphere) between the keys.
    const { lerp } = slice(q0, negate(q1), 0.5)!;
    expect(Math.hypot(...lerp)).toBeLessThan(1);
    expect(rotate(q0, vec3(1, 0, 0)).x).toBeCloseTo(Math.cos(20 * DEG), 12);
  });
});
