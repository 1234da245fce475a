import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angleBetween, EULER_FRAMES, EULER_ORDERS, fromEuler, rotate, type Angles, type EulerFrame, type EulerOrder, type Vec3,
} from '../../../src/math';
import { ringAxesWorld, ringOrientations, ringSequence, unitAxis } from '../../../src/model/rigRings';

const PAIRS: [EulerOrder, EulerFrame][] = EULER_ORDERS.flatMap((order) => EULER_FRAMES.map((frame) => [order, frame] as [EulerOrder, EulerFrame]));
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const angles = fc.tuple(angle, angle, angle) as fc.Arbitrary<Angles>;
const dot = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;
const DEG = Math.PI / 180;

describe('the rig\'s rings', () => {
  it('give intrinsic XYZ the outer ring about x carrying a, the middle about y carrying b, the inner about z carrying c', () => {
    expect(ringSequence('XYZ', 'intrinsic').map((r) => [r.axis, r.angle])).toEqual([[0, 0], [1, 1], [2, 2]]);
  });

  it('give extrinsic XYZ the outer ring about the last world axis z, carrying c, and a innermost', () => {
    expect(ringSequence('XYZ', 'extrinsic').map((r) => [r.axis, r.angle])).toEqual([[2, 2], [1, 1], [0, 0]]);
  });

  it('make a Tait–Bryan rig\'s hoops mutually perpendicular at zero angles', () => {
    for (const order of ['XYZ', 'ZYX', 'YXZ'] as const) {
      const normals = ringSequence(order, 'intrinsic').map((r) => r.hoopNormal);
      expect(new Set(normals).size).toBe(3);
    }
  });

  it('make a proper Euler rig\'s outer and middle hoops coincide at zero angles, its lock pose', () => {
    const [outer, middle, inner] = ringSequence('ZXZ', 'intrinsic');
    expect(outer!.hoopNormal).toBe(middle!.hoopNormal);
    expect(inner!.hoopNormal).not.toBe(outer!.hoopNormal);
  });

  it('put each hoop\'s own axis in its plane', () => {
    for (const [order, frame] of PAIRS) {
      for (const ring of ringSequence(order, frame)) expect(ring.hoopNormal).not.toBe(ring.axis);
    }
  });

  for (const [order, frame] of PAIRS) {
    it(`orient the body, through the three ring transforms, as fromEuler does for ${frame} ${order}`, () => {
      fc.assert(
        fc.property(angles, (a) => {
          const body = ringOrientations(a, order, frame)[2];
          expect(angleBetween(body, fromEuler(a, order, frame))).toBeLessThan(1e-12);
        }),
        { numRuns: 200 },
      );
    });
  }

  it('turn about world axes that are the columns of the rate map: the middle axis is perpendicular to both others', () => {
    for (const [order, frame] of PAIRS) {
      fc.assert(
        fc.property(angles, (a) => {
          const [outer, middle, inner] = ringAxesWorld(a, order, frame);
          expect(Math.abs(dot(outer, middle))).toBeLessThan(1e-12);
          expect(Math.abs(dot(inner, middle))).toBeLessThan(1e-12);
        }),
        { numRuns: 50 },
      );
    }
  });

  it('carry the inner ring\'s axis with the body: it is the body axis of the inner rotation', () => {
    for (const [order, frame] of PAIRS) {
      const a: Angles = [20 * DEG, -35 * DEG, 70 * DEG];
      const rings = ringSequence(order, frame);
      const inner = ringAxesWorld(a, order, frame)[2];
      const bodyAxis = rotate(fromEuler(a, order, frame), unitAxis(rings[2].axis));
      expect(dot(inner, bodyAxis)).toBeCloseTo(1, 12);
    }
  });
});
