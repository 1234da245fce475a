/**
 * Public API of the math module: pure TypeScript, no three.js, no DOM.
 * The conventions (Hamilton, scalar first; active v' = q v q⁻¹; row-major matrices acting on
 * column vectors; radians) are stated in `./types.ts`.
 */
export type { Angles, EulerFrame, EulerOrder, Mat3, Method, Quat, QuatMethod, SlerpPath, Vec3 } from './types';
export { IDENTITY, conjugate, dot, inverse, multiply, negate, norm, normalize, quat, sameHemisphere, signContinuous, vec3 } from './quat';
export { angleBetween, fromAxisAngle, rotate, toAxisAngle } from './rotation';
export { ROTATION_MATRIX_TOLERANCE, fromMatrix, toMatrix } from './matrix';
export {
  EULER_FRAMES, EULER_ORDERS, GIMBAL_LOCK_EPSILON, eulerAxes, fromEuler, isProperEuler,
  lockedCombination, singularMiddleAngles, toEuler,
} from './euler';
export type { Axis } from './euler';
export { exp, log, pow } from './logexp';
export { slerp } from './slerp';
export {
  angularVelocity, interpolate, interpolateAngles, interpolateAngleTrack, interpolateEuler, interpolateTrack, keySegment, prepareAngleKeys,
  prepareKeys,
} from './interpolate';
export type { AngleTrack, EulerKey, KeyTrack, QuatKey } from './interpolate';
