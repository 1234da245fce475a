// The orientation of every method at a time: the one function that views, readouts,
// plots and window.gimbalLab.sample all read, so what is drawn is what is reported.
import {
  fromEuler, interpolate, slerp, toEuler,
  type Angles, type EulerOrder, type Method, type Quat,
} from '../math';
import { DEG, toDegrees, type Degrees3, type Keyframe, type Scene } from './scene';

/**
 * The keys around `time` and the fraction u between them; null outside the key range,
 * where the first or last key holds (the VRML rule).
 */
function segmentAt(scene: Scene, time: number): { a: Keyframe; b: Keyframe; u: number } | null {
  const keys = scene.keyframes;
  if (time <= keys[0]!.time || time >= keys[keys.length - 1]!.time) return null;
  let i = 1;
  while (keys[i]!.time < time) i++;
  const a = keys[i - 1]!;
  const b = keys[i]!;
  return { a, b, u: (time - a.time) / (b.time - a.time) };
}

function heldKey(scene: Scene, time: number): Keyframe {
  const keys = scene.keyframes;
  return time <= keys[0]!.time ? keys[0]! : keys[keys.length - 1]!;
}

/** The entered Euler angles (degrees) interpolated linearly, as the 'euler' method does. */
export function eulerAnglesAt(scene: Scene, time: number): Degrees3 {
  const segment = segmentAt(scene, time);
  if (!segment) return heldKey(scene, time).euler;
  const { a, b, u } = segment;
  return [
    a.euler[0] + (b.euler[0] - a.euler[0]) * u,
    a.euler[1] + (b.euler[1] - a.euler[1]) * u,
    a.euler[2] + (b.euler[2] - a.euler[2]) * u,
  ];
}

/** Piecewise slerp that keeps the sign of each stored key: the lecture's formula, literally. */
function directSlerpAt(scene: Scene, time: number): Quat {
  const segment = segmentAt(scene, time);
  return segment ? slerp(segment.a.q, segment.b.q, segment.u, 'direct') : heldKey(scene, time).q;
}

export function orientationAt(scene: Scene, method: Method, time: number): Quat {
  switch (method) {
    case 'euler': {
      const deg = eulerAnglesAt(scene, time);
      return fromEuler([deg[0] * DEG, deg[1] * DEG, deg[2] * DEG], scene.order, scene.frame);
    }
    case 'slerp':
      return scene.slerpPath === 'direct' ? directSlerpAt(scene, time) : interpolate(scene.keyframes, time, 'slerp');
    case 'nlerp':
    case 'squad':
      return interpolate(scene.keyframes, time, method);
  }
}

export function sampleAll(scene: Scene, time: number): Record<Method, Quat> {
  return {
    euler: orientationAt(scene, 'euler', time),
    slerp: orientationAt(scene, 'slerp', time),
    nlerp: orientationAt(scene, 'nlerp', time),
    squad: orientationAt(scene, 'squad', time),
  };
}

/** Euler angles (degrees) of a method's orientation, for the rig and readouts. */
export function eulerOf(scene: Scene, method: Method, time: number, order: EulerOrder = scene.order): {
  angles: Degrees3;
  locked: boolean;
} {
  if (method === 'euler' && order === scene.order) {
    const angles = eulerAnglesAt(scene, time);
    const locked = toEuler(orientationAt(scene, 'euler', time), scene.order, scene.frame).gimbalLock;
    return { angles, locked };
  }
  const { angles, gimbalLock } = toEuler(orientationAt(scene, method, time), order, scene.frame);
  return { angles: toDegrees(angles as Angles), locked: gimbalLock };
}

/** What the gimbal rig shows: the first compared method at the playhead. */
export function gimbalAt(scene: Scene, time: number): { angles: Degrees3; locked: boolean } {
  return eulerOf(scene, scene.compare[0], time);
}
