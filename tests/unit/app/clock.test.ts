import { describe, expect, it } from 'vitest';
import { startClock } from '../../../src/app/clock';
import { initialState, Store } from '../../../src/model/store';
import { sceneOf } from '../scenes';

/** A hand-driven animation-frame queue: frames run when the test says so, at the times it says. */
function frames() {
  let queue: ((now: number) => void)[] = [];
  return {
    raf: (cb: (now: number) => void) => (queue.push(cb), queue.length),
    run(now: number) {
      const due = queue;
      queue = [];
      for (const cb of due) cb(now);
    },
    get pending() {
      return queue.length;
    },
  };
}

describe('the playback clock', () => {
  const scene = sceneOf([[0, [0, 0, 0]], [2, [90, 0, 0]]]);

  it('asks for frames only while playing, and advances by their timestamps', () => {
    const store = new Store(initialState(scene));
    const f = frames();
    startClock(store, f.raf);
    expect(f.pending).toBe(0);
    store.update({ playing: true });
    expect(f.pending).toBe(1);
    f.run(1000);
    f.run(1050);
    f.run(1100);
    expect(store.get().time).toBeCloseTo(0.1, 12);
    store.update({ playing: false });
    f.run(1150);
    expect(f.pending).toBe(0);
    expect(store.get().time).toBeCloseTo(0.1, 12);
  });

  it('stops on the last key without looping, and rewinds when played again there', () => {
    const store = new Store({ ...initialState(scene), loop: false, time: 1.95 });
    const f = frames();
    startClock(store, f.raf);
    store.update({ playing: true });
    f.run(0);
    f.run(100);
    expect(store.get()).toMatchObject({ time: 2, playing: false });
    expect(f.pending).toBe(0);
    store.update({ playing: true });
    expect(store.get().time).toBe(0);
  });
});
