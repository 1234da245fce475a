// The scene is data: keyframes, the Euler order and frame, the two compared methods and the
// SLERP path (the open lesson and its question seed are the lesson session's, ./lessonSession.ts). Angles in the scene are DEGREES (as the user entered them); src/math works in
// radians, so conversion happens where the model calls the math (see sampling.ts).
import { fromEuler, toEuler, type EulerFrame, type EulerOrder, type Method, type Quat, type SlerpPath } from '../math';

export type Degrees3 = readonly [number, number, number];
export type { SlerpPath };

export interface Keyframe {
  /** Seconds on the scene's timeline. */
  readonly time: number;
  /** Unit quaternion, w ≥ 0 not required (the sign matters for 'direct' slerp). */
  readonly q: Quat;
  /** Euler angles in degrees, in the scene's order and frame, kept as entered. */
  readonly euler: Degrees3;
  /**
   * True when the angles were computed from the quaternion (a new order or frame, a key given
   * as a quaternion or axis-angle) rather than entered: a lesson asking for them holds them back.
   */
  readonly derived?: true;
}

export interface Scene {
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  readonly keyframes: readonly Keyframe[];
  readonly compare: readonly [Method, Method];
  readonly slerpPath: SlerpPath;
}

export const MIN_KEYS = 2;
/** Most keys a scene holds: enough for a reduced motion-capture track, few enough that every view stays quick. */
export const MAX_KEYS = 256;
/** Largest |time| accepted: beyond it the timeline's display loses meaning, not precision. */
export const MAX_ABS_TIME = 1e6;
/** Largest |angle| in degrees accepted as input; entered angles beyond are surely typos. */
export const MAX_ABS_DEGREES = 1e6;
/** Largest |component| of an axis or quaternion accepted: its squares (the norm) stay finite. */
export const MAX_ABS_COMPONENT = 1e150;
/** |q|² this close to 1 counts as unit: a few ulps, what normalising leaves behind. */
export const UNIT_NORM_TOLERANCE = 8 * Number.EPSILON;

/** True when q is unit to rounding (a quaternion given so is kept bit for bit, not normalised). */
export function isUnitLength(q: Quat): boolean {
  return Math.abs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1) <= UNIT_NORM_TOLERANCE;
}

/** Lesson seeds are unsigned 32-bit integers. */
export const MAX_SEED = 0xffffffff;

export const METHODS: readonly Method[] = ['euler', 'slerp', 'nlerp', 'squad'];
export const DEG = Math.PI / 180;

export function toRadians(deg: Degrees3): [number, number, number] {
  return [deg[0] * DEG, deg[1] * DEG, deg[2] * DEG];
}

export function toDegrees(rad: readonly [number, number, number]): [number, number, number] {
  return [rad[0] / DEG, rad[1] / DEG, rad[2] / DEG];
}

export function keyFromEuler(time: number, euler: Degrees3, order: EulerOrder, frame: EulerFrame): Keyframe {
  return Object.freeze({ time, euler: Object.freeze([...euler]) as Degrees3, q: fromEuler(toRadians(euler), order, frame) });
}

export function keyFromQuat(time: number, q: Quat, order: EulerOrder, frame: EulerFrame): Keyframe {
  const euler = toDegrees(toEuler(q, order, frame).angles as [number, number, number]);
  return Object.freeze({ time, q, euler: Object.freeze(euler) as Degrees3, derived: true as const });
}

/** The lecture's opening example: a turn of 90° about −y (slide 10), with a detour for Euler. */
export function defaultScene(): Scene {
  const order: EulerOrder = 'XYZ';
  const frame: EulerFrame = 'intrinsic';
  return Object.freeze({
    order,
    frame,
    keyframes: Object.freeze([
      keyFromEuler(0, [0, 0, 0], order, frame),
      keyFromEuler(2, [90, 60, 0], order, frame),
      keyFromEuler(4, [-30, 10, 170], order, frame),
    ]),
    compare: Object.freeze(['euler', 'slerp'] as const),
    slerpPath: 'shortest',
  });
}

export function keyRange(scene: Scene): { start: number; end: number } {
  const keys = scene.keyframes;
  return { start: keys[0]?.time ?? 0, end: keys[keys.length - 1]?.time ?? 0 };
}
