// The named commands: each valid edit is one undo step with a readable label; each invalid
// one throws a RangeError/TypeError naming the problem and leaves the state exactly as it was.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { angleBetween, fromAxisAngle, quat, vec3, type Quat } from '../../../src/math';
import { createCommands } from '../../../src/model/commands';
import { orientationAt } from '../../../src/model/sampling';
import { DEG, MAX_KEYS } from '../../../src/model/scene';
import { Store } from '../../../src/model/store';

function setup(keys: { time: number; euler: [number, number, number] }[] = [
  { time: 0, euler: [0, 0, 0] },
  { time: 2, euler: [90, 60, 0] },
  { time: 4, euler: [-30, 10, 170] },
]) {
  const store = new Store();
  const commands = createCommands(store);
  commands.setScene({ order: 'XYZ', frame: 'intrinsic', keyframes: keys, time: 0 });
  return { store, commands };
}

/** Runs `action`, expects it to throw `kind` matching `message`, and the state to be untouched. */
function expectRefused(store: Store, action: () => unknown, kind: typeof RangeError | typeof TypeError, message: RegExp): void {
  const before = store.get();
  const undoLabel = store.undoLabel();
  expect(action).toThrow(kind);
  expect(action).toThrow(message);
  expect(store.get()).toBe(before);
  expect(store.undoLabel()).toBe(undoLabel);
}

const sameRotation = (a: Quat, b: Quat) => expect(angleBetween(a, b)).toBeLessThan(1e-12);

describe('commands', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.setSystemTime(0);
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  describe('addKeyframe', () => {
    it('adds a key at the playhead holding the first method’s orientation there, selected', () => {
      const { store, commands } = setup();
      commands.seek(1);
      const expected = orientationAt(store.get().scene, 'euler', 1);
      const index = commands.addKeyframe();
      const { scene, selected, time } = store.get();
      expect(index).toBe(1);
      expect(selected).toBe(1);
      expect(time).toBe(1);
      expect(scene.keyframes.map((k) => k.time)).toEqual([0, 1, 2, 4]);
      sameRotation(scene.keyframes[1]!.q, expected);
      expect(store.undoLabel()).toBe('Add keyframe 2');
    });

    it('on an existing key, puts the new key halfway to the next one', () => {
      const { store, commands } = setup();
      commands.seek(2);
      commands.addKeyframe();
      expect(store.get().scene.keyframes.map((k) => k.time)).toEqual([0, 2, 3, 4]);
    });

    it('on the last key, puts the new key one second later', () => {
      const { store, commands } = setup();
      commands.addKeyframe(4);
      expect(store.get().scene.keyframes.map((k) => k.time)).toEqual([0, 2, 4, 5]);
    });

    it(`refuses key number ${MAX_KEYS + 1}`, () => {
      const keys = Array.from({ length: MAX_KEYS }, (_, i) => ({ time: i, euler: [i, 0, 0] as [number, number, number] }));
      const { store, commands } = setup(keys);
      expectRefused(store, () => commands.addKeyframe(0.5), RangeError, new RegExp(`at most ${MAX_KEYS} keyframes`));
    });

    it('refuses a time that is not a finite number', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.addKeyframe(Number.NaN), RangeError, /time must be finite/);
      expectRefused(store, () => commands.addKeyframe('1' as unknown as number), TypeError, /time must be a number/);
    });
  });

  describe('deleteKeyframe', () => {
    it('deletes a key as one undo step', () => {
      const { store, commands } = setup();
      commands.deleteKeyframe(1);
      expect(store.get().scene.keyframes.map((k) => k.time)).toEqual([0, 4]);
      expect(store.undoLabel()).toBe('Delete keyframe 2');
      commands.undo();
      expect(store.get().scene.keyframes).toHaveLength(3);
    });

    it('refuses to leave fewer than 2 keys', () => {
      const { store, commands } = setup([{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [0, 90, 0] }]);
      expectRefused(store, () => commands.deleteKeyframe(0), RangeError, /at least 2 keyframes/);
    });

    it('refuses a key that does not exist', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.deleteKeyframe(3), RangeError, /no keyframe 4; the scene has 3/);
      expectRefused(store, () => commands.deleteKeyframe(1.5), RangeError, /no keyframe/);
    });
  });

  describe('setKeyTime', () => {
    it('moves a key between its neighbours', () => {
      const { store, commands } = setup();
      commands.setKeyTime(1, 3.5);
      expect(store.get().scene.keyframes[1]!.time).toBe(3.5);
    });

    it('clamps the playhead when the last key moves in', () => {
      const { store, commands } = setup();
      commands.seek(4);
      commands.setKeyTime(2, 3);
      expect(store.get().time).toBe(3);
    });

    for (const [what, time] of [['onto the previous key', 0], ['before it', -1], ['onto the next key', 4], ['past it', 7]] as const) {
      it(`refuses moving a key ${what}`, () => {
        const { store, commands } = setup();
        expectRefused(store, () => commands.setKeyTime(1, time), RangeError, /times must increase strictly/);
      });
    }

    it('refuses Infinity, NaN and huge times', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setKeyTime(2, Infinity), RangeError, /finite/);
      expectRefused(store, () => commands.setKeyTime(2, Number.NaN), RangeError, /finite/);
      expectRefused(store, () => commands.setKeyTime(2, 2e6), RangeError, /within/);
    });

    it('merges the edits of one gesture into one undo step (a drag)', () => {
      const { store, commands } = setup();
      const gesture = commands.beginGesture();
      commands.setKeyTime(1, 2.5);
      commands.setKeyTime(1, 3);
      commands.endGesture(gesture);
      commands.undo();
      expect(store.get().scene.keyframes[1]!.time).toBe(2);
    });

    it('keeps edits outside a gesture apart (a typed field)', () => {
      const { store, commands } = setup();
      commands.setKeyTime(1, 2.5);
      commands.setKeyTime(1, 3);
      commands.undo();
      expect(store.get().scene.keyframes[1]!.time).toBe(2.5);
    });

    it('names the neighbouring key a time collides with', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setKeyTime(1, 0), RangeError, /K2 must come after K1 \(0 s\)/);
      expectRefused(store, () => commands.setKeyTime(1, 4), RangeError, /K2 must come before K3 \(4 s\)/);
    });
  });

  describe('setKeyEuler', () => {
    it('keeps the angles exactly as entered, even beyond ±180°', () => {
      const { store, commands } = setup();
      commands.setKeyEuler(1, [400, -95.5, 1e-9]);
      const key = store.get().scene.keyframes[1]!;
      expect(key.euler).toEqual([400, -95.5, 1e-9]);
      expect(store.undoLabel()).toBe('Euler angles of keyframe 2');
    });

    it('refuses non-numbers, non-finite and absurd angles', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setKeyEuler(1, [0, Number.NaN, 0]), RangeError, /angle b must be finite/);
      expectRefused(store, () => commands.setKeyEuler(1, [0, 0, Infinity]), RangeError, /angle c must be finite/);
      expectRefused(store, () => commands.setKeyEuler(1, ['1', 0, 0] as never), TypeError, /angle a must be a number/);
      expectRefused(store, () => commands.setKeyEuler(1, [2e6, 0, 0]), RangeError, /within/);
      expectRefused(store, () => commands.setKeyEuler(1, [0, 0] as never), TypeError, /three angles/);
    });

    it('merges within a gesture only', () => {
      const { store, commands } = setup();
      const gesture = commands.beginGesture();
      commands.setKeyEuler(1, [1, 2, 3]);
      commands.setKeyEuler(1, [4, 5, 6]);
      commands.endGesture(gesture);
      commands.setKeyEuler(1, [7, 8, 9]);
      commands.undo();
      expect(store.get().scene.keyframes[1]!.euler).toEqual([4, 5, 6]);
      commands.undo();
      expect(store.get().scene.keyframes[1]!.euler).toEqual([90, 60, 0]);
    });
  });

  describe('setKeyQuat', () => {
    it('normalises the quaternion and keeps its sign', () => {
      const { store, commands } = setup();
      commands.setKeyQuat(1, quat(-2, 0, 0, 0));
      expect(store.get().scene.keyframes[1]!.q).toEqual({ w: -1, x: 0, y: 0, z: 0 });
    });

    it('refuses the zero quaternion and non-finite components', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setKeyQuat(1, { w: 0, x: 0, y: 0, z: 0 }), RangeError, /zero quaternion/);
      expectRefused(store, () => commands.setKeyQuat(1, { w: 1, x: Infinity, y: 0, z: 0 }), RangeError, /quaternion\.x must be finite/);
      expectRefused(store, () => commands.setKeyQuat(1, { w: 1, x: 0, y: 'a', z: 0 } as never), TypeError, /quaternion\.y/);
    });
  });

  describe('setKeyAxisAngle', () => {
    it('sets the rotation by the angle (degrees) about the axis of any length', () => {
      const { store, commands } = setup();
      commands.setKeyAxisAngle(1, vec3(0, 0, 5), 90);
      sameRotation(store.get().scene.keyframes[1]!.q, fromAxisAngle(vec3(0, 0, 1), 90 * DEG));
    });

    it('refuses a zero axis and non-finite numbers', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setKeyAxisAngle(1, vec3(0, 0, 0), 90), RangeError, /zero vector/);
      expectRefused(store, () => commands.setKeyAxisAngle(1, { x: Number.NaN, y: 0, z: 1 }, 90), RangeError, /axis x must be finite/);
      expectRefused(store, () => commands.setKeyAxisAngle(1, vec3(0, 0, 1), Infinity), RangeError, /angle must be finite/);
    });
  });

  describe('playhead and playback', () => {
    it('seek clamps into the key range and refuses non-numbers', () => {
      const { store, commands } = setup();
      commands.seek(10);
      expect(store.get().time).toBe(4);
      commands.seek(-3);
      expect(store.get().time).toBe(0);
      expectRefused(store, () => commands.seek(Number.NaN), RangeError, /time must be finite/);
    });

    it('play, pause, loop and speed are not undo steps', () => {
      const { store, commands } = setup();
      const label = store.undoLabel();
      commands.play();
      commands.setLoop(false);
      commands.setSpeed(2);
      commands.pause();
      expect(store.get()).toMatchObject({ playing: false, loop: false, speed: 2 });
      expect(store.undoLabel()).toBe(label);
    });

    it('refuses a speed that is not positive or beyond 4×', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setSpeed(0), RangeError, /positive/);
      expectRefused(store, () => commands.setSpeed(-1), RangeError, /positive/);
      expectRefused(store, () => commands.setSpeed(5), RangeError, /within/);
    });

    it('select names a key or nothing', () => {
      const { store, commands } = setup();
      commands.select(2);
      expect(store.get().selected).toBe(2);
      commands.select(5);
      expect(store.get().selected).toBeNull();
    });
  });

  describe('methods', () => {
    it('compares any two methods, as an undo step', () => {
      const { store, commands } = setup();
      commands.setCompare('squad', 'nlerp');
      expect(store.get().scene.compare).toEqual(['squad', 'nlerp']);
      commands.undo();
      expect(store.get().scene.compare).toEqual(['euler', 'slerp']);
    });

    it('refuses unknown methods and paths', () => {
      const { store, commands } = setup();
      expectRefused(store, () => commands.setCompare('lerp' as never, 'slerp'), RangeError, /unknown method "lerp"/);
      expectRefused(store, () => commands.setSlerpPath('longest' as never), RangeError, /unknown slerp path/);
    });

    it('switches SLERP to the direct path', () => {
      const { store, commands } = setup();
      commands.setSlerpPath('direct');
      expect(store.get().scene.slerpPath).toBe('direct');
    });
  });
});
