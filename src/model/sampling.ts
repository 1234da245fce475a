// The orientation of every method at a time: the one function that views, readouts,
// plots and window.gimbalLab.sample all read, so what is drawn is what is reported.
import {
  fromEuler, interpolateAngleTrack, interpolateTrack, keySegment, prepareAngleKeys, prepareKeys, slerp, toEuler,
  type AngleTrack, type Angles, type EulerOrder, type KeyTrack, type Method, type Quat,
} from '../math';
import { DEG, toDegrees, type Degrees3, type Scene } from './scene';

/** The keys prepared for interpolateTrack (checked, unit, sign-consistent), made once per scene. */
const trackCache = new WeakMap<Scene, KeyTrack>();

function keyTrack(scene: Scene): KeyTrack {
  let track = trackCache.get(scene);
  if (!track) {
    track = prepareKeys(scene.keyframes);
    trackCache.set(scene, track);
  }
  return track;
}

/** The entered angles as interpolateAngleTrack reads them (degrees), made once per scene. */
const angleCache = new WeakMap<Scene, AngleTrack>();

/** The entered Euler angles (degrees) interpolated linearly, as the 'euler' method does. */
export function eulerAnglesAt(scene: Scene, time: number): Degrees3 {
  let track = angleCache.get(scene);
  if (!track) {
    track = prepareAngleKeys(scene.keyframes.map((k) => ({ time: k.time, angles: k.euler })));
    angleCache.set(scene, track);
  }
  return interpolateAngleTrack(track, time);
}

/** Piecewise slerp that keeps the sign of each stored key: the lecture's formula, literally. */
function directSlerpAt(scene: Scene, time: number): Quat {
  const keys = scene.keyframes;
  const segment = keySegment(keys, time);
  if (!segment) return (time <= keys[0]!.time ? keys[0]! : keys[keys.length - 1]!).q;
  return slerp(keys[segment.index]!.q, keys[segment.index + 1]!.q, segment.u, 'direct');
}

export function orientationAt(scene: Scene, method: Method, time: number): Quat {
  switch (method) {
    case 'euler': {
      const deg = eulerAnglesAt(scene, time);
      return fromEuler([deg[0] * DEG, deg[1] * DEG, deg[2] * DEG], scene.order, scene.frame);
    }
    case 'slerp':
      return scene.slerpPath === 'direct' ? directSlerpAt(scene, time) : interpolateTrack(keyTrack(scene), time, 'slerp');
    case 'nlerp':
    case 'squad':
      return interpolateTrack(keyTrack(scene), time, method);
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

/**
 * The last time asked about at the playhead, per scene. Every view, panel, description and the
 * test API read the orientations of one change at the playhead: worked out once here, not by
 * each of them. A new scene or time starts afresh (a scene is replaced, never changed).
 */
interface Playhead {
  readonly time: number;
  readonly quats: Partial<Record<Method, Quat>>;
  gimbal?: { readonly angles: Degrees3; readonly locked: boolean };
}
const playheads = new WeakMap<Scene, Playhead>();

function playheadOf(scene: Scene, time: number): Playhead {
  let playhead = playheads.get(scene);
  if (playhead?.time !== time) {
    playhead = { time, quats: {} };
    playheads.set(scene, playhead);
  }
  return playhead;
}

/** orientationAt for the playhead's time: the same value, computed once per change of scene or time. */
export function orientationAtPlayhead(scene: Scene, method: Method, time: number): Quat {
  const playhead = playheadOf(scene, time);
  return (playhead.quats[method] ??= orientationAt(scene, method, time));
}

/** What the gimbal rig shows: the first compared method at the playhead (computed once per change; frozen, shared). */
export function gimbalAt(scene: Scene, time: number): { readonly angles: Degrees3; readonly locked: boolean } {
  const playhead = playheadOf(scene, time);
  if (!playhead.gimbal) {
    const { angles, locked } = eulerOf(scene, scene.compare[0], time);
    playhead.gimbal = Object.freeze({ angles: Object.freeze([...angles] as [number, number, number]), locked });
  }
  return playhead.gimbal;
}
