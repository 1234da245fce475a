// @vitest-environment happy-dom
// The address follows the scene, written a moment after each change; a link pasted into the tab
// in that moment is not written over before its hashchange opens it: a scene link (urlSync opens
// it) and a lesson link (the lessons open it, then the address follows the scene again). During a
// drag it is not written at all; it follows once the gesture ends or rests.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { mountUrlSync, HASH_UPDATE_MS } from '../../../src/app/urlSync';
import { lessonLinkKind } from '../../../src/lessons/lessonLink';
import { createCommands } from '../../../src/model/commands';
import { GESTURE_REST_MS, initialState, Store } from '../../../src/model/store';

const LESSON_LINK = '#lesson=1.0badc0de.AAAAAAAA';

function mount() {
  const store = new Store();
  const commands = createCommands(store);
  const notices: string[] = [];
  mountUrlSync(store, commands, { onNotice: (m) => notices.push(m), opensElsewhere: (hash) => lessonLinkKind(hash) !== null });
  return { store, commands, notices };
}

/** What a paste into the address bar does first: the address changes, its hashchange comes later. */
const paste = (hash: string) => history.replaceState(history.state, '', hash);
const hashchange = () => window.dispatchEvent(new HashChangeEvent('hashchange'));

// Every test runs on fake timers from an empty address.
beforeEach(() => {
  vi.useFakeTimers();
  history.replaceState(null, '', '#');
});
afterEach(() => vi.useRealTimers());

describe('the address and a pasted link', () => {
  it('a lesson link pasted while a write waits stays for the lessons to open; then the address follows the scene again', () => {
    const { commands } = mount();
    commands.setScene({ order: 'YXZ', keyframes: [{ time: 0, euler: [5, 6, 7] }, { time: 2, euler: [50, 60, 70] }] });
    paste(LESSON_LINK);
    vi.advanceTimersByTime(HASH_UPDATE_MS * 2);
    expect(location.hash).toBe(LESSON_LINK);
    // Its hashchange comes (the lessons open it, or refuse it with a notice): the next change is written.
    hashchange();
    expect(location.hash).toBe(LESSON_LINK);
    commands.setScene({ order: 'ZYX' });
    vi.advanceTimersByTime(HASH_UPDATE_MS * 2);
    expect(location.hash).toMatch(/^#v=1&.*order=ZYX/);
  });

  it('a lesson opened is written at once, with no wait: a reload right after comes back to it', () => {
    const { commands } = mount();
    commands.setScene({ order: 'YXZ' });
    vi.advanceTimersByTime(HASH_UPDATE_MS * 2);
    commands.setScene({ lesson: 'gimbal-lock' });
    expect(location.hash).toMatch(/lesson=gimbal-lock/);
  });

  it('a scene link pasted while a write waits is opened by its hashchange, not written over', () => {
    const { store, commands } = mount();
    commands.setScene({ order: 'YXZ' });
    vi.advanceTimersByTime(HASH_UPDATE_MS * 2);
    const link = location.hash;
    expect(link).toContain('order=YXZ');
    commands.setScene({ order: 'ZXY' });
    vi.advanceTimersByTime(HASH_UPDATE_MS * 2);
    expect(location.hash).toContain('order=ZXY');
    // A change whose write waits, and the first link pasted in that moment.
    commands.setScene({ order: 'XZY' });
    paste(link);
    vi.advanceTimersByTime(HASH_UPDATE_MS * 2);
    expect(location.hash).toBe(link);
    hashchange();
    expect(store.get().scene.order).toBe('YXZ');
  });
});

describe('the address during a drag', () => {
  it('is not written while a gesture is open, and follows the scene once it ends', () => {
    const store = new Store(initialState());
    const commands = createCommands(store);
    mountUrlSync(store, commands, { onNotice: () => undefined });
    vi.advanceTimersByTime(10 * HASH_UPDATE_MS);
    const before = location.hash;
    const gesture = commands.beginGesture();
    for (let step = 1; step <= 20; step++) {
      commands.setRigAngle(2, step * 2);
      vi.advanceTimersByTime(HASH_UPDATE_MS);
    }
    expect(location.hash).toBe(before);
    commands.endGesture(gesture);
    vi.advanceTimersByTime(3 * HASH_UPDATE_MS);
    expect(location.hash).not.toBe(before);
    // The hash written is the scene at the end of the drag: writing it again changes nothing.
    const after = location.hash;
    commands.setRigAngle(2, 40);
    vi.advanceTimersByTime(3 * HASH_UPDATE_MS);
    expect(location.hash).toBe(after);
  });

  it('is written once a gesture left open has rested (a press that moved nothing sends no end)', () => {
    const store = new Store(initialState());
    const commands = createCommands(store);
    mountUrlSync(store, commands, { onNotice: () => undefined });
    vi.advanceTimersByTime(10 * HASH_UPDATE_MS);
    const before = location.hash;
    commands.beginGesture();
    commands.setRigAngle(2, 30);
    vi.advanceTimersByTime(GESTURE_REST_MS / 2);
    expect(location.hash).toBe(before);
    vi.advanceTimersByTime(GESTURE_REST_MS + 2 * HASH_UPDATE_MS);
    expect(location.hash).not.toBe(before);
  });
});
