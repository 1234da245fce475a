// Validation of scenes that come from outside: window.gimbalLab.setScene, the URL hash,
// local storage, imports. Every problem throws a RangeError or TypeError that names the
// offending input; nothing is changed until the whole input has been checked.
import { angleBetween, EULER_ORDERS, normalize, quat, type EulerFrame, type EulerOrder, type Method, type Quat } from '../math';
import {
  isUnitLength, keyFromEuler, keyFromQuat, keyRange, MAX_ABS_COMPONENT, MAX_ABS_DEGREES, MAX_ABS_TIME, MAX_KEYS, MAX_SEED, METHODS, MIN_KEYS,
  type Degrees3, type Keyframe, type Scene, type SlerpPath,
} from './scene';
import { inputError } from './inputProblem';

export interface SceneInput {
  order?: EulerOrder;
  frame?: EulerFrame;
  keyframes?: { time: number; euler?: [number, number, number]; q?: { w: number; x: number; y: number; z: number } }[];
  compare?: [Method, Method];
  time?: number;
  slerpPath?: SlerpPath;
  /** Opens this lesson ('' closes it); goes to the lesson session, not the scene. */
  lesson?: string;
  /** The lessons' question seed, an integer in [0, 2³² − 1]; goes to the lesson session. */
  seed?: number;
}

/** What a scene input says of the lesson session: only the fields it gives. */
export interface SessionInput {
  readonly lesson?: string;
  readonly seed?: number;
}

/** Euler angles and a quaternion given together must agree this well (rad): text round trips lose ~1e-15. */
export const SAME_ROTATION_RAD = 1e-6;
const FRAMES: readonly EulerFrame[] = ['intrinsic', 'extrinsic'];
const PATHS: readonly SlerpPath[] = ['shortest', 'direct'];
/** Lesson ids are short slugs; anything longer or stranger is not one of ours. */
const LESSON_ID = /^[a-z0-9-]{0,40}$/;

function describe(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? value.slice(0, 40) + '…' : value);
  if (typeof value === 'number' || typeof value === 'boolean' || value == null) return String(value);
  if (Array.isArray(value)) return `an array of ${value.length}`;
  return typeof value;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

export function checkNumber(value: unknown, what: string, maxAbs: number): number {
  if (typeof value !== 'number') throw inputError(TypeError, 'problem.number', { subject: what, got: describe(value) });
  if (!Number.isFinite(value)) throw inputError(RangeError, 'problem.finite', { subject: what, got: String(value) });
  if (Math.abs(value) > maxAbs) throw inputError(RangeError, 'problem.within', { subject: what, max: String(maxAbs), got: String(value) });
  return value;
}

export function checkOrder(value: unknown): EulerOrder {
  if (typeof value !== 'string') throw inputError(TypeError, 'problem.orderType', { got: describe(value) });
  if (!(EULER_ORDERS as readonly string[]).includes(value)) {
    throw inputError(RangeError, 'problem.order', { got: describe(value), orders: EULER_ORDERS.join(' ') });
  }
  return value as EulerOrder;
}

export function checkFrame(value: unknown): EulerFrame {
  if (!FRAMES.includes(value as EulerFrame)) {
    const err = typeof value === 'string' ? RangeError : TypeError;
    throw inputError(err, 'problem.frame', { got: describe(value) });
  }
  return value as EulerFrame;
}

export function checkMethod(value: unknown, what = 'method'): Method {
  if (!METHODS.includes(value as Method)) {
    const err = typeof value === 'string' ? RangeError : TypeError;
    throw inputError(err, 'problem.method', { what, got: describe(value), methods: METHODS.join(', ') });
  }
  return value as Method;
}

export function checkQuat(value: unknown, what: string): Quat {
  if (!isRecord(value)) throw inputError(TypeError, 'problem.quatType', { subject: what, got: describe(value) });
  const [w, x, y, z] = (['w', 'x', 'y', 'z'] as const).map((c) => checkNumber(value[c], `${what}.${c}`, MAX_ABS_COMPONENT));
  if (w === 0 && x === 0 && y === 0 && z === 0) throw inputError(RangeError, 'problem.zeroQuat', { subject: what });
  const q = quat(w!, x!, y!, z!);
  // Already unit to rounding: keep the exact numbers, so saved scenes and links round-trip bit for bit.
  return isUnitLength(q) ? q : normalize(q);
}

/** Three angles in degrees; `names` name each in messages (default `${what}[i]`). */
export function checkDegrees3(value: unknown, what: string, names?: readonly [string, string, string]): Degrees3 {
  if (!Array.isArray(value) || value.length !== 3) {
    throw inputError(TypeError, 'problem.degrees3', { subject: what, got: describe(value) });
  }
  return value.map((v, i) => checkNumber(v, names?.[i] ?? `${what}[${i}]`, MAX_ABS_DEGREES)) as unknown as Degrees3;
}

export function checkKeyTimes(times: readonly number[]): void {
  if (times.length < MIN_KEYS) throw inputError(RangeError, 'problem.tooFewKeys', { min: MIN_KEYS, count: times.length });
  if (times.length > MAX_KEYS) throw inputError(RangeError, 'problem.tooManyKeys', { max: MAX_KEYS, count: times.length });
  for (let i = 1; i < times.length; i++) {
    if (!(times[i]! > times[i - 1]!)) {
      throw inputError(RangeError, 'problem.keyOrder', { i, previous: i - 1, time: String(times[i]), before: String(times[i - 1]) });
    }
  }
}

function checkKeyframes(value: unknown, order: EulerOrder, frame: EulerFrame): Keyframe[] {
  if (!Array.isArray(value)) throw inputError(TypeError, 'problem.keyframes', { got: describe(value) });
  if (value.length > MAX_KEYS) throw inputError(RangeError, 'problem.tooManyKeys', { max: MAX_KEYS, count: value.length });
  const keys = value.map((raw: unknown, i) => {
    const what = `keyframes[${i}]`;
    if (!isRecord(raw)) throw inputError(TypeError, 'problem.keyType', { subject: what, got: describe(raw) });
    const time = checkNumber(raw.time, `${what}.time`, MAX_ABS_TIME);
    if (raw.euler !== undefined && raw.q !== undefined) {
      // Both given (a saved scene or a link): keep both exactly, the sign of q included,
      // provided they are the same rotation.
      const fromAngles = keyFromEuler(time, checkDegrees3(raw.euler, `${what}.euler`), order, frame);
      const q = checkQuat(raw.q, `${what}.q`);
      if (angleBetween(q, fromAngles.q) > SAME_ROTATION_RAD) {
        throw inputError(RangeError, 'problem.keyDiffers', { subject: what });
      }
      return Object.freeze({ ...fromAngles, q });
    }
    if (raw.euler !== undefined) return keyFromEuler(time, checkDegrees3(raw.euler, `${what}.euler`), order, frame);
    if (raw.q !== undefined) return keyFromQuat(time, checkQuat(raw.q, `${what}.q`), order, frame);
    throw inputError(TypeError, 'problem.keyOrientation', { subject: what });
  });
  checkKeyTimes(keys.map((k) => k.time));
  return keys;
}

/**
 * Applies `input` on top of `current`, returning the new scene and playhead time, or throws
 * without side effects. Keyframes given as Euler angles are read in the (new) order and frame.
 */
export function applySceneInput(
  input: unknown,
  current: Scene,
  currentTime: number,
): { scene: Scene; time: number; session: SessionInput } {
  if (!isRecord(input)) throw inputError(TypeError, 'problem.sceneType', { got: describe(input) });
  const known = new Set(['order', 'frame', 'keyframes', 'compare', 'time', 'slerpPath', 'lesson', 'seed']);
  for (const key of Object.keys(input)) {
    if (!known.has(key)) throw inputError(TypeError, 'problem.sceneField', { got: describe(key) });
  }
  const order = input.order === undefined ? current.order : checkOrder(input.order);
  const frame = input.frame === undefined ? current.frame : checkFrame(input.frame);
  let compare = current.compare;
  if (input.compare !== undefined) {
    if (!Array.isArray(input.compare) || input.compare.length !== 2) {
      throw inputError(TypeError, 'problem.compare', { got: describe(input.compare) });
    }
    compare = Object.freeze([checkMethod(input.compare[0], 'compare[0] method'), checkMethod(input.compare[1], 'compare[1] method')] as const);
  }
  let slerpPath = current.slerpPath;
  if (input.slerpPath !== undefined) {
    if (!PATHS.includes(input.slerpPath as SlerpPath)) {
      throw inputError(RangeError, 'problem.slerpPath', { got: describe(input.slerpPath) });
    }
    slerpPath = input.slerpPath as SlerpPath;
  }
  const session: { lesson?: string; seed?: number } = {};
  if (input.lesson !== undefined) {
    if (typeof input.lesson !== 'string' || !LESSON_ID.test(input.lesson)) {
      throw inputError(RangeError, 'problem.lesson', { got: describe(input.lesson) });
    }
    session.lesson = input.lesson;
  }
  if (input.seed !== undefined) {
    const seed = checkNumber(input.seed, 'seed', MAX_SEED);
    if (!Number.isInteger(seed) || seed < 0) throw inputError(RangeError, 'problem.seed', { max: String(MAX_SEED), got: String(seed) });
    session.seed = seed;
  }
  let keyframes: readonly Keyframe[];
  if (input.keyframes !== undefined) {
    keyframes = Object.freeze(checkKeyframes(input.keyframes, order, frame));
  } else if (order !== current.order || frame !== current.frame) {
    // Same orientations, re-expressed in the new order and frame.
    keyframes = Object.freeze(current.keyframes.map((k) => keyFromQuat(k.time, k.q, order, frame)));
  } else {
    keyframes = current.keyframes;
  }
  const time = input.time === undefined ? currentTime : checkNumber(input.time, 'time', MAX_ABS_TIME);
  const scene: Scene = Object.freeze({ order, frame, keyframes, compare, slerpPath });
  return { scene, time, session: Object.freeze(session) };
}

/** The scene as plain data accepted by setScene (euler and q both kept, so nothing is lost). */
export function sceneToInput(scene: Scene, time: number): Required<Omit<SceneInput, 'lesson' | 'seed'>> {
  return {
    order: scene.order,
    frame: scene.frame,
    compare: [scene.compare[0], scene.compare[1]],
    slerpPath: scene.slerpPath,
    time,
    keyframes: scene.keyframes.map((k) => ({
      time: k.time,
      euler: [k.euler[0], k.euler[1], k.euler[2]],
      q: { w: k.q.w, x: k.q.x, y: k.q.y, z: k.q.z },
    })),
  };
}

/** Throws the RangeError/TypeError that setScene would for this scene; a valid scene passes unchanged. */
export function checkScene(scene: Scene): void {
  applySceneInput(sceneToInput(scene, keyRange(scene).start), scene, keyRange(scene).start);
}

