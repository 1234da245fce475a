// What the lessons read from the scene: the quaternion on show, and tolerance checks.
import type { Method, Quat, Vec3 } from '../math';
import { orientationAt } from '../model/sampling';
import type { AppState } from '../model/store';

/** The quaternion method on show: the first compared method that is not Euler angles, else SLERP. */
export function quaternionMethod(state: AppState): Exclude<Method, 'euler'> {
  const method = state.scene.compare.find((m): m is Exclude<Method, 'euler'> => m !== 'euler');
  return method ?? 'slerp';
}

export function currentQuat(state: AppState): Quat {
  return orientationAt(state.scene, quaternionMethod(state), state.time);
}

export function near(a: number, b: number, tolerance: number): boolean {
  return Math.abs(a - b) <= tolerance;
}

export function vecNear(a: Vec3, b: Vec3, tolerance: number): boolean {
  return near(a.x, b.x, tolerance) && near(a.y, b.y, tolerance) && near(a.z, b.z, tolerance);
}

export const DEGREE = Math.PI / 180;
