import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Angles, Quat } from '../../../src/math/index';
import { fromEuler, toEuler } from '../../../src/math/index';
import { FROM_EULER, TO_EULER } from '../../../src/math/eulerKernels';
import {
  EULER_FRAMES, EULER_ORDERS, GIMBAL_LOCK_EPSILON, evaluatedSequence, fromEulerSequence, lockBand, toEulerSequence,
} from '../../../src/math/eulerMethod';
import { anyQuat, wideAngle } from './arbitraries';
import { type Q4, quatProduct } from './reference';

/** Every (order, frame) slot of the kernel tables, with the sequence the method evaluates. */
const SLOTS = EULER_ORDERS.flatMap((order, o) => EULER_FRAMES.map((frame, f) => ({
  order, frame, slot: o * 2 + f, seq: evaluatedSequence(order, frame),
})));

/**
 * Uniform on [min, max] (a 2³²-point grid): fc.double favours tiny and extreme values, and
 * rounding differences between two formulae show up on ordinary ones.
 */
const uniform = (min: number, max: number) => fc.integer({ min: 0, max: 2 ** 32 - 1 }).map((n) => min + ((max - min) * n) / (2 ** 32 - 1));
const someAngle = fc.oneof(wideAngle, uniform(-4 * Math.PI, 4 * Math.PI));
const someQuat = fc.oneof(anyQuat, fc.tuple(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(0.01, 100))
  .filter(([w, x, y, z]) => w !== 0 || x !== 0 || y !== 0 || z !== 0)
  .map(([w, x, y, z, s]) => ({ w: w * s, x: x * s, y: y * s, z: z * s })));

const H = Math.PI / 2;
/** Offsets from the singular middle angles, in and out of the lock band. */
const NEAR = [0, 1e-9, -1e-9, 1e-7, -1e-7, 1e-6, -1e-6];
/** Angles that exercise the edges: zeros, the singular values and their neighbours, half and whole turns, extremes. */
const HARD_ANGLES = [
  0, -0, Math.PI, -Math.PI, 2 * Math.PI, 1e6, -1e-300, 5e-324, 0.3, -2.1,
  ...NEAR.flatMap((d) => [H + d, -H + d, d, Math.PI + d, Math.PI - d]),
];

/** Quaternions of every sign pattern and zero pattern (180° turns, exact locks, sign flips), and their scalings. */
const PATTERN_COMPONENTS = [0, -0, 1, -1, 0.5, -0.3];
// ±1e74 keep the squared norm inside the bounds where the kernels compute directly, ±1e76 just outside.
const SCALES = [1, -1, 1e-74, 1e74, 1e-76, 1e76, 1e-200, 1e200, 1e-300, 1e300, 1.5e308];
const HARD_QUATS: Quat[] = [];
for (const w of PATTERN_COMPONENTS) {
  for (const x of PATTERN_COMPONENTS) {
    for (const y of PATTERN_COMPONENTS) {
      for (const z of PATTERN_COMPONENTS) {
        if (w === 0 && x === 0 && y === 0 && z === 0) continue;
        for (const s of SCALES) HARD_QUATS.push({ w: w * s, x: x * s, y: y * s, z: z * s });
      }
    }
  }
}
HARD_QUATS.push({ w: 5e-324, x: 0, y: 0, z: 0 }, { w: 5e-324, x: -5e-324, y: 5e-324, z: 0 }, { w: 1.7e308, x: 1.7e308, y: -1.7e308, z: 1e308 });

const show = (v: number) => (Object.is(v, -0) ? '-0' : String(v));
/** A quaternion's components as exact strings: equal strings mean equal bits (−0 included). */
const quatBits = (q: Quat) => [q.w, q.x, q.y, q.z].map(show).join(' ');
const resultBits = (r: { angles: Angles; gimbalLock: boolean }) => `${r.angles.map(show).join(' ')} lock=${String(r.gimbalLock)}`;

/**
 * The cases where the kernel and the method disagree: how many, and the first few (a short
 * report keeps a failure readable and its diff quick).
 */
function disagreements<T>(cases: Iterable<T>, label: (c: T) => string, kernel: (c: T) => string, method: (c: T) => string) {
  const first: string[] = [];
  let count = 0;
  for (const c of cases) {
    const k = kernel(c), m = method(c);
    if (k === m) continue;
    count++;
    if (first.length < 3) first.push(`${label(c)}: kernel ${k}, method ${m}`);
  }
  return { count, first };
}
const NONE = { count: 0, first: [] };

/** The thrown error's type and message, or the bits of the result. */
function outcome(run: () => { angles: Angles; gimbalLock: boolean }): string {
  try {
    return resultBits(run());
  } catch (error) {
    return `${(error as Error).name}: ${(error as Error).message}`;
  }
}

describe.each(SLOTS.map((s) => [`${s.order} ${s.frame}`, s] as const))('the %s kernel', (_, { order, frame, slot, seq }) => {
  const fromKernel = FROM_EULER[slot]!, toKernel = TO_EULER[slot]!;

  it('returns the method’s quaternion bit for bit on random angles', () => {
    fc.assert(fc.property(someAngle, someAngle, someAngle, (a, b, c) =>
      quatBits(fromKernel(a, b, c)) === quatBits(fromEulerSequence(seq, a, b, c))), { numRuns: 300 });
  });

  it('returns the method’s quaternion bit for bit at and near the lock, half turns and extreme angles', () => {
    const cases = HARD_ANGLES.flatMap((a) => HARD_ANGLES.flatMap((b) => [0, -0, Math.PI, -H + 1e-7, 1e6, 0.3].map((c) => [a, b, c] as const)));
    expect(disagreements(cases, (c) => `angles ${c.map(show).join(', ')}`,
      (c) => quatBits(fromKernel(...c)), (c) => quatBits(fromEulerSequence(seq, ...c)))).toEqual(NONE);
  });

  it('returns the method’s angles and lock flag bit for bit on random quaternions of any norm', () => {
    fc.assert(fc.property(someQuat, (q) => resultBits(toKernel(q)) === resultBits(toEulerSequence(seq, q))), { numRuns: 300 });
  });

  it('returns the method’s angles bit for bit exactly at, 1e-9, 1e-7 and 1e-6 rad from the lock, and for half turns', () => {
    const [lo, hi] = seq.proper ? [0, Math.PI] : [-H, H];
    const cases = [lo, hi].flatMap((middle) => NEAR.flatMap((d) => [0, 0.7, -2.9, Math.PI].flatMap((outer) => {
      const q = fromEulerSequence(seq, outer, middle + d, -0.4);
      return [q, { w: -q.w, x: -q.x, y: -q.y, z: -q.z }];
    })));
    expect(disagreements(cases, (q) => `q ${quatBits(q)}`,
      (q) => outcome(() => toKernel(q)), (q) => outcome(() => toEulerSequence(seq, q)))).toEqual(NONE);
  });

  it('returns the method’s angles bit for bit for every sign and zero pattern, tiny and huge norms', () => {
    expect(disagreements(HARD_QUATS, (q) => `q ${quatBits(q)}`,
      (q) => outcome(() => toKernel(q)), (q) => outcome(() => toEulerSequence(seq, q)))).toEqual(NONE);
  });

  it('throws the method’s RangeError for the zero quaternion and non-finite components', () => {
    for (const q of [{ w: 0, x: 0, y: 0, z: -0 }, { w: Number.NaN, x: 0, y: 0, z: 0 }, { w: 1, x: Infinity, y: 0, z: 0 }, { w: 1, x: 0, y: 0, z: -Infinity }]) {
      const expected = outcome(() => toEulerSequence(seq, q));
      expect(expected).toMatch(/^RangeError: toEuler: q /);
      expect(outcome(() => toKernel(q))).toBe(expected);
    }
  });

  it('reports gimbal lock exactly when the middle angle is inside the band of GIMBAL_LOCK_EPSILON', () => {
    const [lo, hi] = seq.proper ? [0, Math.PI] : [-H, H];
    const offsets = [0, 0.5, 0.999, 1.001, 2, 10].flatMap((k) => [k * GIMBAL_LOCK_EPSILON, -k * GIMBAL_LOCK_EPSILON]);
    for (const middle of [lo, hi]) {
      for (const d of offsets) {
        const { angles, gimbalLock } = toKernel(fromEulerSequence(seq, 0.7, middle + d, -0.4));
        expect(gimbalLock, `middle ${show(angles[1])}`).toBe(lockBand(seq.proper, angles[1]) !== 0);
      }
    }
  });

  it(`is what fromEuler and toEuler run for ${order} ${frame}`, () => {
    const angles = [0.3, -1.2, 2.5] as const;
    expect(quatBits(fromEuler(angles, order, frame))).toBe(quatBits(fromEulerSequence(seq, ...angles)));
    const q = { w: 0.1, x: -0.7, y: 0.4, z: 0.2 };
    expect(resultBits(toEuler(q, order, frame))).toBe(resultBits(toEulerSequence(seq, q)));
  });
});

describe('the sequence the method evaluates', () => {
  it('reverses Tait–Bryan orders for the extrinsic frame and keeps proper ones, with K the unused axis', () => {
    expect(evaluatedSequence('XYZ', 'intrinsic')).toMatchObject({ i: 0, j: 1, k: 2, parity: 1, proper: false, extrinsic: false });
    expect(evaluatedSequence('XYZ', 'extrinsic')).toMatchObject({ i: 2, j: 1, k: 0, parity: -1, proper: false, extrinsic: true });
    expect(evaluatedSequence('ZXZ', 'extrinsic')).toMatchObject({ i: 2, j: 0, k: 1, parity: 1, proper: true, extrinsic: true });
    expect(evaluatedSequence('XZX', 'intrinsic')).toMatchObject({ i: 0, j: 2, k: 1, parity: -1, proper: true, extrinsic: false });
  });

  it('has three distinct axes and e_I e_J = parity · e_K in every slot', () => {
    const unit = (axis: number): Q4 => ({ w: 0, x: axis === 0 ? 1 : 0, y: axis === 1 ? 1 : 0, z: axis === 2 ? 1 : 0 });
    for (const { seq } of SLOTS) {
      expect(new Set([seq.i, seq.j, seq.k]).size).toBe(3);
      const product = quatProduct(unit(seq.i), unit(seq.j)), k = unit(seq.k);
      expect([product.x, product.y, product.z]).toEqual([seq.parity * k.x, seq.parity * k.y, seq.parity * k.z].map((v) => v + 0));
    }
  });
});
