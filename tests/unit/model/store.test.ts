// The store: undoable scene changes (a gesture is one step, labels, redo cleared by a new edit),
// transient updates, and the clamping of playhead, speed and selection.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { defaultScene, keyFromEuler, type Scene } from '../../../src/model/scene';
import { clampTime, initialState, MAX_SPEED, MIN_SPEED, Store } from '../../../src/model/store';

function withTimes(scene: Scene, times: number[]): Scene {
  return Object.freeze({
    ...scene,
    keyframes: Object.freeze(times.map((t, i) => keyFromEuler(t, [i * 10, 0, 0], scene.order, scene.frame))),
  });
}

describe('Store', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.setSystemTime(0);
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  it('starts on the first key, paused, looping, at 1×, with nothing selected', () => {
    const state = initialState(withTimes(defaultScene(), [1, 3]));
    expect(state).toMatchObject({ time: 1, playing: false, loop: true, speed: 1, selected: null });
  });

  it('undoes and redoes a scene change, naming it', () => {
    const store = new Store();
    const before = store.get().scene;
    const after = withTimes(before, [0, 5]);
    store.commitScene(after, { label: 'Move keys' });
    expect(store.canUndo()).toBe(true);
    expect(store.undoLabel()).toBe('Move keys');
    expect(store.undo()).toBe(true);
    expect(store.get().scene).toBe(before);
    expect(store.get().notice).toBe('Undone: Move keys');
    expect(store.redoLabel()).toBe('Move keys');
    expect(store.redo()).toBe(true);
    expect(store.get().scene).toBe(after);
    expect(store.canRedo()).toBe(false);
  });

  it('reports nothing to undo or redo on a fresh store', () => {
    const store = new Store();
    expect(store.canUndo()).toBe(false);
    expect(store.canRedo()).toBe(false);
    expect(store.undo()).toBe(false);
    expect(store.redo()).toBe(false);
    expect(store.undoLabel()).toBeUndefined();
  });

  it('merges the edits of one gesture into one step', () => {
    const store = new Store();
    const start = store.get().scene;
    const gesture = store.beginGesture();
    store.commitScene(withTimes(start, [0, 1]), { label: 'drag' });
    vi.advanceTimersByTime(5000);
    store.commitScene(withTimes(start, [0, 2]), { label: 'drag' });
    store.commitScene(withTimes(start, [0, 3]), { label: 'drag' });
    store.endGesture(gesture);
    expect(store.undoLabel()).toBe('drag');
    store.undo();
    expect(store.get().scene).toBe(start);
    expect(store.canUndo()).toBe(false);
  });

  it('keeps edits outside a gesture, and in different gestures, as separate steps, whatever the timing', () => {
    const store = new Store();
    const start = store.get().scene;
    const a = withTimes(start, [0, 1]);
    const b = withTimes(start, [0, 2]);
    const c = withTimes(start, [0, 3]);
    const d = withTimes(start, [0, 4]);
    let g = store.beginGesture();
    store.commitScene(a, { label: 'a' });
    store.endGesture(g);
    g = store.beginGesture();
    store.commitScene(b, { label: 'b' });
    store.endGesture(g);
    store.commitScene(c, { label: 'c' });
    store.commitScene(d, { label: 'd' });
    store.commitScene(withTimes(start, [0, 5]), { label: 'e' });
    const seen: Scene[] = [];
    while (store.undo()) seen.push(store.get().scene);
    expect(seen).toEqual([d, c, b, a, start]);
  });

  it('closes a gesture left open when a new one begins, and ignores the end of a replaced gesture', () => {
    const store = new Store();
    const start = store.get().scene;
    const first = store.beginGesture();
    store.commitScene(withTimes(start, [0, 1]), { label: 'one' });
    const second = store.beginGesture();
    store.commitScene(withTimes(start, [0, 2]), { label: 'two' });
    store.endGesture(first);
    store.commitScene(withTimes(start, [0, 3]), { label: 'two' });
    store.endGesture(second);
    store.commitScene(withTimes(start, [0, 4]), { label: 'three' });
    store.undo();
    store.undo();
    expect(store.get().scene.keyframes[1]!.time).toBe(1);
  });

  it('forgets the redo stack when a new edit is made', () => {
    const store = new Store();
    const start = store.get().scene;
    store.commitScene(withTimes(start, [0, 1]), { label: 'one' });
    store.undo();
    expect(store.canRedo()).toBe(true);
    store.commitScene(withTimes(start, [0, 2]), { label: 'two' });
    expect(store.canRedo()).toBe(false);
  });

  it('does not merge across an undo', () => {
    const store = new Store();
    const start = store.get().scene;
    const a = withTimes(start, [0, 1]);
    store.beginGesture();
    store.commitScene(a, { label: 'a' });
    store.undo();
    store.redo();
    store.commitScene(withTimes(start, [0, 2]), { label: 'b' });
    store.undo();
    expect(store.get().scene).toBe(a);
  });

  it('clamps the playhead into the key range, also when the keys move', () => {
    const store = new Store(initialState(withTimes(defaultScene(), [0, 4])));
    store.update({ time: 9 });
    expect(store.get().time).toBe(4);
    store.update({ time: -1 });
    expect(store.get().time).toBe(0);
    store.update({ time: 3 });
    store.commitScene(withTimes(store.get().scene, [0, 2]), { label: 'shorter' });
    expect(store.get().time).toBe(2);
    expect(clampTime(store.get().scene, 1.5)).toBe(1.5);
  });

  it('clamps the speed to 0.25×–4×', () => {
    const store = new Store();
    store.update({ speed: 10 });
    expect(store.get().speed).toBe(MAX_SPEED);
    store.update({ speed: 0.01 });
    expect(store.get().speed).toBe(MIN_SPEED);
  });

  it('drops a selection that no longer names a key', () => {
    const store = new Store(initialState(withTimes(defaultScene(), [0, 1, 2])));
    store.update({ selected: 2 });
    expect(store.get().selected).toBe(2);
    store.commitScene(withTimes(store.get().scene, [0, 1]), { label: 'fewer' });
    expect(store.get().selected).toBeNull();
    store.update({ selected: 7 });
    expect(store.get().selected).toBeNull();
    store.update({ selected: 0.5 });
    expect(store.get().selected).toBeNull();
  });

  it('tells listeners about each change, with the previous state, and not about no-ops', () => {
    const store = new Store();
    const calls: [number, number][] = [];
    store.subscribe((state, previous) => calls.push([state.time, previous.time]));
    store.update({ time: 1 });
    store.update({ time: 1 });
    expect(calls).toEqual([[1, 0]]);
  });

  it('keeps at most 200 undo steps', () => {
    const store = new Store();
    const start = store.get().scene;
    for (let i = 1; i <= 205; i++) store.commitScene(withTimes(start, [0, i]), { label: `step ${i}` });
    let steps = 0;
    while (store.undo()) steps++;
    expect(steps).toBe(200);
    expect(store.get().scene.keyframes[1]!.time).toBe(5);
  });

  it('queues a change made by a listener: every listener sees the states in the order they happened', () => {
    const store = new Store();
    const end = store.get().scene.keyframes.at(-1)!.time;
    store.update({ time: end });
    // The first listener answers "play at the end" by rewinding, as the playback clock does.
    store.subscribe((state, previous) => {
      if (state.playing && !previous.playing && state.time === end) store.update({ time: 0 });
    });
    const seen: [number, boolean][] = [];
    store.subscribe((state) => seen.push([state.time, state.playing]));
    store.update({ playing: true });
    expect(seen).toEqual([[end, true], [0, true]]);
    expect(store.get().time).toBe(0);
  });

  it('select calls its listener only when the selected value changes', () => {
    const store = new Store();
    const sessions: string[] = [];
    store.select((state) => state.session, (session) => sessions.push(session.lesson));
    store.update({ time: 1 });
    store.update({ session: { ...store.get().session, lesson: 'gimbal-lock' } });
    store.update({ time: 2 });
    expect(sessions).toEqual(['gimbal-lock']);
  });

  it('reset goes back to a fresh state with an empty history', () => {
    const store = new Store();
    const start = store.get().scene;
    store.commitScene(withTimes(start, [0, 9]), { label: 'edit' });
    store.update({ session: { ...store.get().session, lesson: 'sphere' } });
    store.reset(initialState());
    expect(store.get().scene.keyframes).toEqual(start.keyframes);
    expect(store.get().session.lesson).toBe('');
    expect(store.canUndo()).toBe(false);
    expect(store.canRedo()).toBe(false);
  });
});
