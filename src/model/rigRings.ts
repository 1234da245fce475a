// The gimbal rig as kinematics: which ring turns about which axis and carries which angle,
// and each ring's rotation. Pure (no three.js, no DOM), so the rig's geometry is tested
// against src/math's fromEuler for every order and frame. Angles in radians here.
//
// Intrinsic 'ABC' (a, b, c): the outer ring turns by a about A, the middle ring (carried by
// the outer) by b about the once-moved B, the inner ring by c about the twice-moved C, and
// the body rides on the inner ring: M = R_A(a)·R_B(b)·R_C(c).
// Extrinsic 'ABC' is M = R_C(c)·R_B(b)·R_A(a), which is intrinsic 'CBA' with the angles
// reversed: the outer ring turns about the LAST world axis C by c, the inner ring by a about
// A; the first rotation applied sits innermost, next to the body.
import { fromAxisAngle, multiply, rotate, type Angles, type Axis, type EulerFrame, type EulerOrder, type Quat, type Vec3 } from '../math';

export type AngleIndex = 0 | 1 | 2;

export interface RingSpec {
  /** The axis the ring turns about, in its parent's frame (x = 0, y = 1, z = 2). */
  readonly axis: Axis;
  /** Which of the order's angles [a, b, c] the ring carries. */
  readonly angle: AngleIndex;
  /**
   * The normal of the ring's hoop in its own frame. A hoop contains its own axis (its pivots
   * sit on it) and its child's axis (the child's pivots); the inner hoop, which carries the
   * body, contains its axis and the one axis that neither the middle nor the inner ring uses.
   * At zero angles a Tait–Bryan rig's three hoops are mutually perpendicular, and a proper
   * Euler rig's outer and middle hoops coincide: that pose is its lock.
   */
  readonly hoopNormal: Axis;
}

export const AXIS_NAMES = ['x', 'y', 'z'] as const;
export const ANGLE_NAMES = ['a', 'b', 'c'] as const;
export const RING_NAMES = ['outer', 'middle', 'inner'] as const;

const AXIS_OF = { X: 0, Y: 1, Z: 2 } as const;

function other(i: Axis, j: Axis): Axis {
  return (3 - i - j) as Axis;
}

/** The three rings, outer to inner, for an order and frame. */
export function ringSequence(order: EulerOrder, frame: EulerFrame): readonly [RingSpec, RingSpec, RingSpec] {
  const letters = [...order].map((ch) => AXIS_OF[ch as 'X' | 'Y' | 'Z']) as [Axis, Axis, Axis];
  const axes: [Axis, Axis, Axis] = frame === 'extrinsic' ? [letters[2], letters[1], letters[0]] : letters;
  const angles: [AngleIndex, AngleIndex, AngleIndex] = frame === 'extrinsic' ? [2, 1, 0] : [0, 1, 2];
  const spare = other(axes[1], axes[2]);
  return [
    { axis: axes[0], angle: angles[0], hoopNormal: other(axes[0], axes[1]) },
    { axis: axes[1], angle: angles[1], hoopNormal: other(axes[1], axes[2]) },
    { axis: axes[2], angle: angles[2], hoopNormal: other(axes[2], spare) },
  ];
}

export function unitAxis(axis: Axis): Vec3 {
  return { x: axis === 0 ? 1 : 0, y: axis === 1 ? 1 : 0, z: axis === 2 ? 1 : 0 };
}

/** Each ring's rotation relative to its parent (the outer ring's parent is the world). */
export function ringRotations(anglesRad: Angles, order: EulerOrder, frame: EulerFrame): readonly [Quat, Quat, Quat] {
  const rings = ringSequence(order, frame);
  return [
    fromAxisAngle(unitAxis(rings[0].axis), anglesRad[rings[0].angle]),
    fromAxisAngle(unitAxis(rings[1].axis), anglesRad[rings[1].angle]),
    fromAxisAngle(unitAxis(rings[2].axis), anglesRad[rings[2].angle]),
  ];
}

/** Each ring's orientation in the world; the inner one is the body's orientation. */
export function ringOrientations(anglesRad: Angles, order: EulerOrder, frame: EulerFrame): readonly [Quat, Quat, Quat] {
  const [outer, middle, inner] = ringRotations(anglesRad, order, frame);
  const middleWorld = multiply(outer, middle);
  return [outer, middleWorld, multiply(middleWorld, inner)];
}

/**
 * The world direction of each ring's axis: turning ring k at rate θ̇_k spins the body at
 * θ̇_k·u_k, so these are the columns of the map from angle rates to angular velocity.
 */
export function ringAxesWorld(anglesRad: Angles, order: EulerOrder, frame: EulerFrame): readonly [Vec3, Vec3, Vec3] {
  const rings = ringSequence(order, frame);
  const [outer, middleWorld] = ringOrientations(anglesRad, order, frame);
  return [unitAxis(rings[0].axis), rotate(outer, unitAxis(rings[1].axis)), rotate(middleWorld, unitAxis(rings[2].axis))];
}
