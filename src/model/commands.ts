// Named commands: the only way the UI changes the store. Each validates its input and
// throws a RangeError/TypeError naming the problem, leaving the state as it was.
import { fromAxisAngle, normalize, toEuler, vec3, type EulerFrame, type EulerOrder, type Method, type Quat, type Vec3 } from '../math';
import {
  DEG, keyFromEuler, keyFromQuat, MAX_ABS_DEGREES, MAX_ABS_TIME, MAX_KEYS, MIN_KEYS, type Degrees3, type Keyframe,
  type Scene, type SlerpPath,
} from './scene';
import { applySceneInput, checkDegrees3, checkKeyTimes, checkMethod, checkNumber, checkQuat } from './sceneInput';
import { orientationAt } from './sampling';
import { type AppState, type Store, type ViewOptions } from './store';

function withKeys(scene: Scene, keyframes: readonly Keyframe[]): Scene {
  checkKeyTimes(keyframes.map((k) => k.time));
  return Object.freeze({ ...scene, keyframes: Object.freeze([...keyframes]) });
}

function keyAt(scene: Scene, index: number): Keyframe {
  const key = scene.keyframes[index];
  if (!Number.isInteger(index) || key === undefined) {
    throw new RangeError(`no keyframe ${index + 1}; the scene has ${scene.keyframes.length}`);
  }
  return key;
}

function replaceKey(scene: Scene, index: number, key: Keyframe): Scene {
  const keys = [...scene.keyframes];
  keys[index] = key;
  return withKeys(scene, keys);
}

export function createCommands(store: Store) {
  const scene = () => store.get().scene;

  return {
    /** window.gimbalLab.setScene and imports: validated as a whole, one undo step. */
    setScene(input: unknown, label = 'Set scene'): void {
      const { scene: next, time } = applySceneInput(input, scene(), store.get().time);
      store.commitScene(next, { label }, { time, playing: false });
    },

    replaceScene(next: Scene, label: string, extra: Partial<Omit<AppState, 'scene'>> = {}): void {
      store.commitScene(next, { label }, extra);
    },

    setOrder(order: EulerOrder, frame: EulerFrame = scene().frame): void {
      const { scene: next } = applySceneInput({ order, frame }, scene(), store.get().time);
      store.commitScene(next, { label: `Euler order ${frame} ${order}` });
    },

    setCompare(first: Method, second: Method): void {
      const compare = Object.freeze([checkMethod(first), checkMethod(second)] as const);
      store.commitScene(Object.freeze({ ...scene(), compare }), { label: `Compare ${first} with ${second}` });
    },

    setSlerpPath(slerpPath: SlerpPath): void {
      if (slerpPath !== 'shortest' && slerpPath !== 'direct') throw new RangeError(`unknown slerp path ${String(slerpPath)}`);
      store.commitScene(Object.freeze({ ...scene(), slerpPath }), { label: `SLERP path ${slerpPath}` });
    },

    setLesson(lesson: string): void {
      store.commitScene(Object.freeze({ ...scene(), lesson }), { label: `Lesson ${lesson}` });
    },

    /** Adds a key at `time` (default: the playhead) holding the first method's orientation there. */
    addKeyframe(time: number = store.get().time): number {
      const s = scene();
      if (s.keyframes.length >= MAX_KEYS) throw new RangeError(`a scene holds at most ${MAX_KEYS} keyframes`);
      checkNumber(time, 'time', MAX_ABS_TIME);
      let t = time;
      if (s.keyframes.some((k) => k.time === t)) {
        // On an existing key: put the new one halfway to the next (or one second after the last).
        const i = s.keyframes.findIndex((k) => k.time === t);
        const next = s.keyframes[i + 1];
        t = next ? (t + next.time) / 2 : t + 1;
      }
      const q = orientationAt(s, s.compare[0], time);
      const key = keyFromQuat(t, q, s.order, s.frame);
      const keys = [...s.keyframes, key].sort((a, b) => a.time - b.time);
      const index = keys.indexOf(key);
      store.commitScene(withKeys(s, keys), { label: `Add keyframe ${index + 1}` }, { selected: index, time: t });
      return index;
    },

    deleteKeyframe(index: number): void {
      const s = scene();
      keyAt(s, index);
      if (s.keyframes.length <= MIN_KEYS) throw new RangeError(`a scene needs at least ${MIN_KEYS} keyframes`);
      const keys = s.keyframes.filter((_, i) => i !== index);
      store.commitScene(withKeys(s, keys), { label: `Delete keyframe ${index + 1}` }, { selected: null });
    },

    /** `mergeKey`: edits sharing it merge into one undo step (a drag); null never merges (a typed field). */
    setKeyTime(index: number, time: number, mergeKey: string | null = `time${index}`): void {
      const s = scene();
      const key = keyAt(s, index);
      checkNumber(time, 'time', MAX_ABS_TIME);
      store.commitScene(replaceKey(s, index, { ...key, time }), {
        label: `Time of keyframe ${index + 1}`,
        mergeKey: mergeKey ?? undefined,
      });
    },

    /** Euler angles in degrees, in the scene's order and frame; kept as entered. */
    setKeyEuler(index: number, euler: Degrees3, mergeKey: string | null = `euler${index}`): void {
      const s = scene();
      const key = keyAt(s, index);
      const angles = checkDegrees3(euler, 'euler');
      const next = keyFromEuler(key.time, angles, s.order, s.frame);
      store.commitScene(replaceKey(s, index, next), {
        label: `Euler angles of keyframe ${index + 1}`,
        mergeKey: mergeKey ?? undefined,
      });
    },

    /** Any non-zero quaternion; it is normalised (the caller shows a notice if it was not unit). */
    setKeyQuat(index: number, q: Quat, mergeKey: string | null = `quat${index}`): void {
      const s = scene();
      const key = keyAt(s, index);
      const unit = checkQuat(q, 'quaternion');
      store.commitScene(replaceKey(s, index, keyFromQuat(key.time, unit, s.order, s.frame)), {
        label: `Quaternion of keyframe ${index + 1}`,
        mergeKey: mergeKey ?? undefined,
      });
    },

    setKeyAxisAngle(index: number, axis: Vec3, angleDeg: number, mergeKey: string | null = `axis${index}`): void {
      const s = scene();
      const key = keyAt(s, index);
      const [x, y, z] = (['x', 'y', 'z'] as const).map((c) => checkNumber(axis[c], `axis ${c}`, 1e150));
      checkNumber(angleDeg, 'angle', MAX_ABS_DEGREES);
      if (x === 0 && y === 0 && z === 0) throw new RangeError('the axis is the zero vector, which has no direction');
      const q = fromAxisAngle(vec3(x!, y!, z!), angleDeg * DEG);
      store.commitScene(replaceKey(s, index, keyFromQuat(key.time, normalize(q), s.order, s.frame)), {
        label: `Axis-angle of keyframe ${index + 1}`,
        mergeKey: mergeKey ?? undefined,
      });
    },

    select(index: number | null): void {
      store.update({ selected: index });
    },

    seek(time: number): void {
      checkNumber(time, 'time', MAX_ABS_TIME);
      store.update({ time });
    },

    play(): void {
      store.update({ playing: true });
    },

    pause(): void {
      store.update({ playing: false });
    },

    setLoop(loop: boolean): void {
      store.update({ loop });
    },

    setSpeed(speed: number): void {
      checkNumber(speed, 'speed', 4);
      if (speed <= 0) throw new RangeError(`speed must be positive, got ${speed}`);
      store.update({ speed });
    },

    setView(patch: Partial<ViewOptions>): void {
      store.update({ view: Object.freeze({ ...store.get().view, ...patch }) });
    },

    notify(notice: string): void {
      store.update({ notice });
    },

    undo: () => store.undo(),
    redo: () => store.redo(),
  };
}

export type Commands = ReturnType<typeof createCommands>;

/** True when the key's stored angles put the rig in gimbal lock. */
export function keyIsLocked(scene: Scene, key: Keyframe): boolean {
  return toEuler(key.q, scene.order, scene.frame).gimbalLock;
}
