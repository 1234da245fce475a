/** fast-check generators shared by the math tests. */
import fc from 'fast-check';
import type { EulerFrame, EulerOrder, Quat, Vec3 } from '../../../src/math/index';
import { FRAMES, ORDERS } from './reference';

const unitInterval = fc.double({ min: -1, max: 1, noNaN: true });

/** Uniform-ish unit quaternions (normalised points of the cube, away from 0). */
export const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(unitInterval, unitInterval, unitInterval, unitInterval)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => {
    const n = Math.hypot(w, x, y, z);
    return { w: w / n, x: x / n, y: y / n, z: z / n };
  });

/** Quaternions of any norm in [0.01, 100] (rotations that are not unit). */
export const anyQuat: fc.Arbitrary<Quat> = fc
  .tuple(unitQuat, fc.double({ min: 0.01, max: 100, noNaN: true }))
  .map(([q, s]) => ({ w: q.w * s, x: q.x * s, y: q.y * s, z: q.z * s }));

export const vector: fc.Arbitrary<Vec3> = fc
  .tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }))
  .map(([x, y, z]) => ({ x, y, z }));

export const nonZeroVector: fc.Arbitrary<Vec3> = vector.filter((v) => Math.hypot(v.x, v.y, v.z) > 1e-6);

export const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
export const wideAngle = fc.double({ min: -4 * Math.PI, max: 4 * Math.PI, noNaN: true });
export const fraction = fc.double({ min: 0, max: 1, noNaN: true });

export const order: fc.Arbitrary<EulerOrder> = fc.constantFrom(...ORDERS);
export const frame: fc.Arbitrary<EulerFrame> = fc.constantFrom(...FRAMES);

export const RUNS = { numRuns: 300 } as const;
