import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  type Quat, angleBetween, angularVelocity, dot, fromAxisAngle, fromEuler, interpolate, interpolateEuler,
  log, multiply, conjugate, negate, quat, slerp, toEuler, vec3,
} from '../../../src/math/index';
import { RUNS, unitQuat } from './arbitraries';
import { DEG, quatDistance } from './reference';

type Key = { time: number; q: Quat };

/** Keys with uneven times and large, non-coplanar turns between them. */
const keysArb: fc.Arbitrary<Key[]> = fc
  .tuple(fc.array(unitQuat, { minLength: 3, maxLength: 6 }), fc.array(fc.double({ min: 0.2, max: 3, noNaN: true }), { minLength: 6, maxLength: 6 }))
  .map(([qs, gaps]) => {
    let t = -1;
    return qs.map((q, i) => ({ time: (t += i === 0 ? 0 : gaps[i]!), q: i % 2 === 1 ? negate(q) : q }));
  });

/** Derivative q(t_k)⁻¹ q′ (a pure quaternion = half the body angular velocity) from one side. */
function oneSided(keys: Key[], t: number, side: 1 | -1, method: 'slerp' | 'squad'): number[] {
  // Small enough for the truncation error O(h²) even on half turns within 0.2 s.
  const h = 1e-6;
  const q0 = interpolate(keys, t, method);
  const f = (k: number) => {
    const q = interpolate(keys, t + side * k * h, method);
    const s = dot(q0, q) < 0 ? -1 : 1;
    const l = log(multiply(conjugate(q0), { w: s * q.w, x: s * q.x, y: s * q.y, z: s * q.z }));
    return [l.x, l.y, l.z];
  };
  const f1 = f(1), f2 = f(2);
  // Second-order one-sided difference: (4 f(h) − f(2h)) / (2h), with f(0) = 0.
  return [0, 1, 2].map((i) => side * (4 * f1[i]! - f2[i]!) / (2 * h));
}

/** Relative difference; velocities below 1e-2 rad/s (e.g. an exact stop) count as 1e-2. */
const relDiff = (a: number[], b: number[]) =>
  Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!) / Math.max(1e-2, Math.hypot(a[0]!, a[1]!, a[2]!), Math.hypot(b[0]!, b[1]!, b[2]!));

describe('interpolate', () => {
  const methods = ['slerp', 'nlerp', 'squad'] as const;

  it.each(methods)('%s passes through every key (as rotations)', (method) => {
    fc.assert(fc.property(keysArb, (keys) => keys.every((k) => angleBetween(interpolate(keys, k.time, method), k.q) < 1e-13)), RUNS);
  });

  it.each(methods)('%s holds the first and last key outside the key range (VRML/X3D)', (method) => {
    fc.assert(fc.property(keysArb, fc.double({ min: 0.01, max: 100, noNaN: true }), (keys, d) => {
      const first = keys[0]!, last = keys[keys.length - 1]!;
      return angleBetween(interpolate(keys, first.time - d, method), first.q) < 1e-15
        && angleBetween(interpolate(keys, last.time + d, method), last.q) < 1e-14;
    }), RUNS);
  });

  it.each(methods)('%s returns unit quaternions', (method) => {
    fc.assert(fc.property(keysArb, fc.double({ min: 0, max: 1, noNaN: true }), (keys, u) => {
      const t = keys[0]!.time + u * (keys[keys.length - 1]!.time - keys[0]!.time);
      const q = interpolate(keys, t, method);
      return Math.abs(Math.hypot(q.w, q.x, q.y, q.z) - 1) < 1e-14;
    }), RUNS);
  });

  it.each(methods)('%s works with a single key', (method) => {
    const q = fromAxisAngle(vec3(1, 0, 0), 1);
    for (const t of [-5, 0, 2]) expect(quatDistance(interpolate([{ time: 0, q }], t, method), q)).toBeLessThan(1e-16);
  });

  it('makes neighbours sign-consistent first, so −q keys take the short way', () => {
    const a = quat(1, 0, 0, 0), b = negate(fromAxisAngle(vec3(0, 0, 1), 60 * DEG));
    for (const method of methods) {
      const mid = interpolate([{ time: 0, q: a }, { time: 1, q: b }], 0.5, method);
      expect(angleBetween(mid, fromAxisAngle(vec3(0, 0, 1), 30 * DEG))).toBeLessThan(1e-15);
    }
  });

  it('slerp between two keys is slerp', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, u) =>
      angleBetween(interpolate([{ time: 2, q: a }, { time: 6, q: b }], 2 + 4 * u, 'slerp'), slerp(a, b, u)) < 1e-13), RUNS);
  });

  it('nlerp stays on the slerp path (same great circle, different speed)', () => {
    const a = quat(1, 0, 0, 0), b = fromAxisAngle(vec3(0, 1, 0), 2);
    const q = interpolate([{ time: 0, q: a }, { time: 1, q: b }], 0.3, 'nlerp');
    expect(Math.abs(q.x) + Math.abs(q.z)).toBeLessThan(1e-16);
    expect(toEuler(q, 'XYZ').angles[1]).toBeLessThan(0.3 * 2);
  });

  it('squad has continuous angular velocity (direction and magnitude) at interior keys with uneven times', () => {
    fc.assert(fc.property(keysArb, (keys) => {
      for (let k = 1; k < keys.length - 1; k++) {
        const t = keys[k]!.time;
        const left = oneSided(keys, t, -1, 'squad'), right = oneSided(keys, t, 1, 'squad');
        if (relDiff(left, right) > 1e-5) return false;
      }
      return true;
    }), { numRuns: 200 });
  });

  it('piecewise slerp keeps its kinks at interior keys (the lesson’s contrast)', () => {
    const keys = [
      { time: 0, q: quat(1, 0, 0, 0) },
      { time: 1, q: fromAxisAngle(vec3(1, 0, 0), 1) },
      { time: 3.5, q: multiply(fromAxisAngle(vec3(0, 1, 0), 1), fromAxisAngle(vec3(1, 0, 0), 1)) },
    ];
    const left = oneSided(keys, 1, -1, 'slerp'), right = oneSided(keys, 1, 1, 'slerp');
    expect(relDiff(left, right)).toBeGreaterThan(0.1);
    const sl = oneSided(keys, 1, -1, 'squad'), sr = oneSided(keys, 1, 1, 'squad');
    expect(relDiff(sl, sr)).toBeLessThan(1e-6);
  });

  it('squad reduces to Shoemake’s on evenly spaced keys (s_i = q_i exp(−(L⁺ + L⁻)/4))', () => {
    const q = [quat(1, 0, 0, 0), fromAxisAngle(vec3(1, 0, 0), 1), fromEuler([0.5, 1, -0.3], 'ZYX'), fromAxisAngle(vec3(0, 1, 1), 2)];
    const keys = q.map((v, i) => ({ time: i, q: v }));
    const lo = (a: Quat, b: Quat) => log(multiply(conjugate(a), b));
    const expq = (v: { x: number; y: number; z: number }) => {
      const n = Math.hypot(v.x, v.y, v.z), s = n === 0 ? 1 : Math.sin(n) / n;
      return quat(Math.cos(n), v.x * s, v.y * s, v.z * s);
    };
    const inner = (i: number) => {
      if (i === 0 || i === q.length - 1) return q[i]!;
      const lp = lo(q[i]!, q[i + 1]!), lm = lo(q[i]!, q[i - 1]!);
      return multiply(q[i]!, expq({ x: -(lp.x + lm.x) / 4, y: -(lp.y + lm.y) / 4, z: -(lp.z + lm.z) / 4 }));
    };
    const h = 0.37;
    const shoemake = slerp(slerp(q[1]!, q[2]!, h, 'direct'), slerp(inner(1), inner(2), h, 'direct'), 2 * h * (1 - h), 'direct');
    expect(angleBetween(interpolate(keys, 1 + h, 'squad'), shoemake)).toBeLessThan(1e-14);
  });

  it('allows keys at the same time (a jump): the later key holds from that time on', () => {
    const a = quat(1, 0, 0, 0), b = fromAxisAngle(vec3(0, 0, 1), 1), c = fromAxisAngle(vec3(0, 0, 1), 2);
    const keys = [{ time: 0, q: a }, { time: 1, q: b }, { time: 1, q: c }, { time: 2, q: a }];
    for (const method of methods) {
      expect(angleBetween(interpolate(keys, 1, method), c)).toBeLessThan(1e-15);
      expect(angleBetween(interpolate(keys, 1 - 1e-9, method), b)).toBeLessThan(1e-8);
    }
  });

  it('never mutates its inputs', () => {
    fc.assert(fc.property(keysArb, (keys) => {
      const copy = JSON.stringify(keys);
      const frozen = Object.freeze(keys.map((k) => Object.freeze({ time: k.time, q: Object.freeze({ ...k.q }) })));
      for (const method of methods) interpolate(frozen, (keys[0]!.time + keys[1]!.time) / 2, method);
      return JSON.stringify(keys) === copy;
    }), { numRuns: 50 });
  });

  it.each([
    ['an empty key list', () => interpolate([], 0, 'slerp'), RangeError, /interpolate: keys is empty/],
    ['unsorted times', () => interpolate([{ time: 1, q: quat(1, 0, 0, 0) }, { time: 0, q: quat(1, 0, 0, 0) }], 0, 'slerp'), RangeError, /keys\[1\]\.time = 0 < keys\[0\]\.time = 1/],
    ['a NaN key time', () => interpolate([{ time: Number.NaN, q: quat(1, 0, 0, 0) }], 0, 'slerp'), RangeError, /keys\[0\]\.time .*NaN/],
    ['a zero key', () => interpolate([{ time: 0, q: quat(0, 0, 0, 0) }], 0, 'slerp'), RangeError, /keys\[0\]\.q is the zero quaternion/],
    ['a NaN time', () => interpolate([{ time: 0, q: quat(1, 0, 0, 0) }], Number.NaN, 'slerp'), RangeError, /interpolate: time .*NaN/],
    ['an unknown method', () => interpolate([{ time: 0, q: quat(1, 0, 0, 0) }], 0, 'cubic' as 'slerp'), RangeError, /unknown method "cubic"/],
    ['keys that are not an array', () => interpolate(null as never, 0, 'slerp'), TypeError, /keys must be an array/],
  ])('throws for %s', (_name, call, type, message) => {
    expect(call).toThrow(type);
    expect(call).toThrow(message);
  });
});

describe('interpolateEuler', () => {
  it('interpolates each angle linearly, then converts', () => {
    const keys = [{ time: 0, angles: [0, 0, 0] as const }, { time: 2, angles: [0.4, -0.2, 1] as const }];
    const q = interpolateEuler(keys, 0.5, 'ZYX', 'extrinsic');
    expect(quatDistance(q, fromEuler([0.1, -0.05, 0.25], 'ZYX', 'extrinsic'))).toBeLessThan(1e-16 * 4);
  });

  it('goes the long way from −175° to 175° (through 0), unlike slerp', () => {
    const keys = [{ time: 0, angles: [-175 * DEG, 0, 0] as const }, { time: 1, angles: [175 * DEG, 0, 0] as const }];
    const mid = interpolateEuler(keys, 0.5, 'XYZ');
    expect(angleBetween(mid, quat(1, 0, 0, 0))).toBeLessThan(1e-15);
    const viaSlerp = interpolate(keys.map((k) => ({ time: k.time, q: fromEuler(k.angles, 'XYZ') })), 0.5, 'slerp');
    expect(angleBetween(viaSlerp, fromAxisAngle(vec3(1, 0, 0), Math.PI))).toBeLessThan(1e-14);
  });

  it('holds the end keys outside the range and uses the intrinsic frame by default', () => {
    const keys = [{ time: 1, angles: [0.1, 0.2, 0.3] as const }, { time: 2, angles: [1, 1, 1] as const }];
    expect(interpolateEuler(keys, 0, 'XYZ')).toEqual(fromEuler([0.1, 0.2, 0.3], 'XYZ', 'intrinsic'));
    expect(interpolateEuler(keys, 9, 'XYZ')).toEqual(fromEuler([1, 1, 1], 'XYZ'));
  });

  it('throws for bad keys, orders and frames', () => {
    const ok = [{ time: 0, angles: [0, 0, 0] as const }];
    expect(() => interpolateEuler([], 0, 'XYZ')).toThrow(/interpolateEuler: keys is empty/);
    expect(() => interpolateEuler([{ time: 0, angles: [0, Number.NaN, 0] as const }], 0, 'XYZ')).toThrow(/keys\[0\]\.angles/);
    expect(() => interpolateEuler(ok, 0, 'ABC' as 'XYZ')).toThrow(/unknown Euler order "ABC"/);
    expect(() => interpolateEuler(ok, 0, 'XYZ', 'body' as 'intrinsic')).toThrow(/unknown Euler frame "body"/);
  });
});

describe('angularVelocity', () => {
  it('is axis · angle / dt in the world frame, the shortest way', () => {
    const a = fromAxisAngle(vec3(1, 0, 0), 0.3);
    const b = multiply(fromAxisAngle(vec3(0, 0, 1), 0.5), a);
    const w = angularVelocity(a, negate(b), 2);
    expect(Math.hypot(w.x, w.y, w.z - 0.25)).toBeLessThan(1e-15);
  });

  it('throws for dt = 0 or a zero quaternion', () => {
    expect(() => angularVelocity(quat(1, 0, 0, 0), quat(1, 0, 0, 0), 0)).toThrow(/dt must not be 0/);
    expect(() => angularVelocity(quat(0, 0, 0, 0), quat(1, 0, 0, 0), 1)).toThrow(/a is the zero quaternion/);
  });
});
