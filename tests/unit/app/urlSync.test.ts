// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { HASH_UPDATE_MS, mountUrlSync } from '../../../src/app/urlSync';
import { createCommands } from '../../../src/model/commands';
import { GESTURE_REST_MS, initialState, Store } from '../../../src/model/store';

describe('the address during a drag', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    history.replaceState(null, '', '#');
  });
  afterEach(() => vi.useRealTimers());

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
