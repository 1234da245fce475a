// Named commands: the only way the UI changes the store. Each validates its input and
// throws a RangeError/TypeError naming the problem, leaving the state as it was; a field
// shows that message as it is (the UI only parses text into numbers).
import { t } from '../i18n';
import { fromAxisAngle, normalize, toEuler, vec3, type EulerFrame, type EulerOrder, type Method, type Quat, type Vec3 } from '../math';
import { angleRange, fitAngle } from './angleRange';
import { rigEditTarget } from './rigEditing';
import {
  DEG, keyFromEuler, keyFromQuat, MAX_ABS_COMPONENT, MAX_ABS_DEGREES, MAX_ABS_TIME, MAX_KEYS, MIN_KEYS, type Degrees3,
  type Keyframe, type Scene, type SlerpPath,
} from './scene';
import type { LessonRules, LessonSession } from './lessonSession';
import { inputError } from './inputProblem';
import { applySceneInput, type SessionInput, checkDegrees3, checkKeyTimes, checkMethod, checkNumber, checkQuat, checkScene } from './sceneInput';
import { gimbalAt, orientationAt } from './sampling';
import { MAX_SPEED, MIN_SPEED, type AppState, type GestureId, type Store, type ViewOptions } from './store';

function withKeys(scene: Scene, keyframes: readonly Keyframe[]): Scene {
  checkKeyTimes(keyframes.map((k) => k.time));
  return Object.freeze({ ...scene, keyframes: Object.freeze([...keyframes]) });
}

function keyAt(scene: Scene, index: number): Keyframe {
  const key = scene.keyframes[index];
  if (!Number.isInteger(index) || key === undefined) {
    throw inputError(RangeError, 'problem.noKey', { n: String(index + 1), count: scene.keyframes.length });
  }
  return key;
}

function replaceKey(scene: Scene, index: number, key: Keyframe): Scene {
  const keys = [...scene.keyframes];
  keys[index] = key;
  return withKeys(scene, keys);
}

/** Why `time` cannot be key `index`'s time, in the names the key list uses (K1, K2, …). */
function checkKeyTime(scene: Scene, index: number, time: number): void {
  checkNumber(time, 'time', MAX_ABS_TIME);
  const before = scene.keyframes[index - 1];
  const after = scene.keyframes[index + 1];
  if (before && !(time > before.time)) {
    throw inputError(RangeError, 'problem.keyAfter', { n: index + 1, other: index, time: String(before.time) });
  }
  if (after && !(time < after.time)) {
    throw inputError(RangeError, 'problem.keyBefore', { n: index + 1, other: index + 2, time: String(after.time) });
  }
}

export function createCommands(store: Store) {
  const scene = () => store.get().scene;
  let rules: LessonRules | null = null;
  /** Lesson fields that came before the lessons were loaded: applied when they are. */
  let pending: SessionInput | null = null;

  /** The session after `input`'s lesson fields (none given: unchanged). */
  const sessionAfter = (input: SessionInput): LessonSession => {
    const session = store.get().session;
    if (input.lesson === undefined && input.seed === undefined) return session;
    if (rules) return rules.apply(session, input);
    pending = { ...pending, ...input };
    return Object.freeze({ ...session, lesson: input.lesson ?? session.lesson });
  };

  const commands = {
    /**
     * window.gimbalLab.setScene and imports: validated as a whole, one undo step. Its lesson
     * and seed go to the lesson session (not undoable). `session`, from the lessons, replaces
     * the session in the same change, given the new scene.
     */
    setScene(input: unknown, label = t('command.setScene'), session?: (scene: Scene) => LessonSession): void {
      const applied = applySceneInput(input, scene(), store.get().time);
      let { scene: next, time } = applied;
      const before = store.get().session;
      const nextSession = session ? session(next) : sessionAfter(applied.session);
      // A question asked anew by this input is set in its own scene (the rig in the question's pose).
      const situation = !session && rules && nextSession !== before ? rules.situation(before, nextSession) : undefined;
      if (situation !== undefined) ({ scene: next, time } = applySceneInput(situation, next, time));
      store.commitScene(next, { label }, { time, playing: false, session: nextSession });
    },

    /** A whole scene made by the app (a link, "back to my scene"): validated like setScene. */
    replaceScene(next: Scene, label: string, extra: Partial<Omit<AppState, 'scene'>> = {}, lessonInput: SessionInput = {}): void {
      checkScene(next);
      store.commitScene(next, { label }, { ...extra, session: extra.session ?? sessionAfter(lessonInput) });
    },

    /** The lessons say how lesson fields change the session; input that waited for them applies now. */
    useLessonRules(lessonRules: LessonRules): void {
      rules = lessonRules;
      const waiting = pending;
      pending = null;
      if (waiting) store.update({ session: lessonRules.apply(store.get().session, waiting) });
    },

    /** The lesson session changes (opening, answering, steps): not undoable. */
    setSession(session: LessonSession): void {
      store.update({ session });
    },

    setOrder(order: EulerOrder, frame: EulerFrame = scene().frame): void {
      const { scene: next } = applySceneInput({ order, frame }, scene(), store.get().time);
      store.commitScene(next, { label: t('command.order', { frame, order }) });
    },

    setCompare(first: Method, second: Method): void {
      const compare = Object.freeze([checkMethod(first), checkMethod(second)] as const);
      store.commitScene(Object.freeze({ ...scene(), compare }), { label: t('command.compare', { first, second }) });
    },

    setSlerpPath(slerpPath: SlerpPath): void {
      if (slerpPath !== 'shortest' && slerpPath !== 'direct') throw inputError(RangeError, 'problem.slerpPathName', { got: String(slerpPath) });
      store.commitScene(Object.freeze({ ...scene(), slerpPath }), { label: t('command.slerpPath', { path: slerpPath }) });
    },

    /** Opens the lesson `lesson` ('' closes it) without its preset, as setScene({ lesson }) does. */
    setLesson(lesson: string): void {
      commands.setLessonInput({ lesson });
    },

    /** A lesson and seed from outside (the saved scene, a link): validated, not undoable. */
    setLessonInput(input: SessionInput): void {
      const { session } = applySceneInput(input, scene(), store.get().time);
      store.update({ session: sessionAfter(session) });
    },

    /** Adds a key at `time` (default: the playhead) holding the first method's orientation there. */
    addKeyframe(time: number = store.get().time): number {
      const s = scene();
      if (s.keyframes.length >= MAX_KEYS) throw inputError(RangeError, 'command.tooManyKeys', { max: MAX_KEYS });
      checkNumber(time, 'time', MAX_ABS_TIME);
      let at = time;
      if (s.keyframes.some((k) => k.time === at)) {
        // On an existing key: put the new one halfway to the next (or one second after the last).
        const i = s.keyframes.findIndex((k) => k.time === at);
        const next = s.keyframes[i + 1];
        at = next ? (at + next.time) / 2 : at + 1;
      }
      const q = orientationAt(s, s.compare[0], time);
      const key = keyFromQuat(at, q, s.order, s.frame);
      const keys = [...s.keyframes, key].sort((a, b) => a.time - b.time);
      const index = keys.indexOf(key);
      store.commitScene(withKeys(s, keys), { label: t('command.addKey', { n: index + 1 }) }, { selected: index, time: at });
      return index;
    },

    deleteKeyframe(index: number): void {
      const s = scene();
      keyAt(s, index);
      if (s.keyframes.length <= MIN_KEYS) throw inputError(RangeError, 'command.tooFewKeys', { min: MIN_KEYS });
      const keys = s.keyframes.filter((_, i) => i !== index);
      store.commitScene(withKeys(s, keys), { label: t('command.deleteKey', { n: index + 1 }) }, { selected: null });
    },

    setKeyTime(index: number, time: number): void {
      const s = scene();
      const key = keyAt(s, index);
      checkKeyTime(s, index, time);
      store.commitScene(replaceKey(s, index, { ...key, time }), { label: t('command.keyTime', { n: index + 1 }) });
    },

    /** Euler angles in degrees, in the scene's order and frame; kept as entered. */
    setKeyEuler(index: number, euler: Degrees3): void {
      const s = scene();
      const key = keyAt(s, index);
      const angles = checkDegrees3(euler, 'Euler angles', ['angle a', 'angle b', 'angle c']);
      store.commitScene(replaceKey(s, index, keyFromEuler(key.time, angles, s.order, s.frame)), {
        label: t('command.keyEuler', { n: index + 1 }),
      });
    },

    /** Any non-zero quaternion; it is normalised (the caller shows a notice if it was not unit). */
    setKeyQuat(index: number, q: Quat): void {
      const s = scene();
      const key = keyAt(s, index);
      const unit = checkQuat(q, 'quaternion');
      store.commitScene(replaceKey(s, index, keyFromQuat(key.time, unit, s.order, s.frame)), {
        label: t('command.keyQuat', { n: index + 1 }),
      });
    },

    setKeyAxisAngle(index: number, axis: Vec3, angleDeg: number): void {
      const s = scene();
      const key = keyAt(s, index);
      const [x, y, z] = (['x', 'y', 'z'] as const).map((c) => checkNumber(axis[c], `axis ${c}`, MAX_ABS_COMPONENT));
      checkNumber(angleDeg, 'angle', MAX_ABS_DEGREES);
      if (x === 0 && y === 0 && z === 0) throw inputError(RangeError, 'command.zeroAxis');
      const q = fromAxisAngle(vec3(x!, y!, z!), angleDeg * DEG);
      store.commitScene(replaceKey(s, index, keyFromQuat(key.time, normalize(q), s.order, s.frame)), {
        label: t('command.keyAxisAngle', { n: index + 1 }),
      });
    },

    /**
     * Sets one of the rig's angles (degrees, index into [a, b, c]) on the key the rig edits
     * (model/rigEditing.ts), keeping the other two as the rig shows them; the value is fitted
     * into the angle's range. First the playhead moves onto that key and selects it (pausing
     * playback), so the edited pose is the one on show. Returns the angle as stored.
     */
    setRigAngle(angleIndex: 0 | 1 | 2, degrees: number): number {
      const value = fitAngle(checkNumber(degrees, 'angle', MAX_ABS_DEGREES), angleRange(scene().order, angleIndex)).value;
      const index = commands.focusRigKey();
      const angles = [...gimbalAt(scene(), store.get().time).angles] as [number, number, number];
      angles[angleIndex] = value;
      commands.setKeyEuler(index, angles);
      return value;
    },

    /** Pauses and moves the playhead onto the key the rig edits, selecting it; returns its index. */
    focusRigKey(): number {
      const state = store.get();
      const index = rigEditTarget(state);
      const key = state.scene.keyframes[index]!;
      if (state.playing || state.selected !== index || state.time !== key.time) {
        store.update({ playing: false, selected: index, time: key.time });
      }
      return index;
    },

    /** Opens a gesture (a drag, a held key): the scene changes until endGesture are one undo step. */
    beginGesture(): GestureId {
      return store.beginGesture();
    },

    endGesture(id: GestureId): void {
      store.endGesture(id);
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
      checkNumber(speed, 'speed', MAX_SPEED);
      if (speed <= 0) throw inputError(RangeError, 'problem.speed', { got: String(speed) });
      store.update({ speed: Math.max(MIN_SPEED, speed) });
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
  return commands;
}

export type Commands = ReturnType<typeof createCommands>;

/** True when the key's stored angles put the rig in gimbal lock. */
export function keyIsLocked(scene: Scene, key: Keyframe): boolean {
  return toEuler(key.q, scene.order, scene.frame).gimbalLock;
}
