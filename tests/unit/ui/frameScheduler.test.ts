// The panels' frame scheduler: a frame draws each stale, shown panel once with that frame's state;
// a hidden panel waits until it is shown; while playing a slow panel draws at its own pace.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { initialState, Store, type AppState } from '../../../src/model/store';
import { createFrameScheduler } from '../../../src/ui/frameScheduler';

/** A stand-in for an element: connected, and hidden while `hidden` is set. */
function panel(): HTMLElement & { hiddenNow: boolean } {
  const element = { isConnected: true, hiddenNow: false, closest: () => (element.hiddenNow ? element : null) };
  return element as unknown as HTMLElement & { hiddenNow: boolean };
}

describe('the frame scheduler', () => {
  let frames: (() => void)[];
  const raf = (callback: () => void) => frames.push(callback);
  const runFrames = () => {
    const now = frames;
    frames = [];
    for (const f of now) f();
  };
  beforeEach(() => {
    frames = [];
    vi.useFakeTimers();
  });
  afterEach(() => vi.useRealTimers());

  it('draws a shown panel at once, then once per frame however many changes came', () => {
    const store = new Store();
    const scheduler = createFrameScheduler(store, raf);
    const draws: AppState[] = [];
    scheduler.add(panel(), (state) => draws.push(state));
    expect(draws).toHaveLength(1);
    for (const time of [0.5, 1, 1.5]) store.update({ time });
    expect(draws).toHaveLength(1);
    runFrames();
    expect(draws.map((s) => s.time)).toEqual([0, 1.5]);
    runFrames();
    expect(draws).toHaveLength(2);
  });

  it('does not draw a hidden panel, and passes the state it last drew', () => {
    const store = new Store();
    const scheduler = createFrameScheduler(store, raf);
    const element = panel();
    const drawn: (number | null)[] = [];
    scheduler.add(element, (_state, before) => drawn.push(before?.time ?? null));
    element.hiddenNow = true;
    store.update({ time: 2 });
    runFrames();
    expect(drawn).toEqual([null]);
    element.hiddenNow = false;
    store.update({ time: 3 });
    runFrames();
    expect(drawn).toEqual([null, 0]);
  });

  it('draws a throttled panel at most every interval while playing, and the last state at the end', () => {
    const store = new Store({ ...initialState(), playing: true });
    const scheduler = createFrameScheduler(store, raf);
    const times: number[] = [];
    scheduler.add(panel(), (state) => times.push(state.time), { playingIntervalMs: 100 });
    for (let i = 1; i <= 5; i++) {
      vi.advanceTimersByTime(16);
      store.update({ time: i / 10 });
      runFrames();
    }
    expect(times).toEqual([0]);
    vi.advanceTimersByTime(100);
    runFrames();
    expect(times).toEqual([0, 0.5]);
  });
});
