// Playback: advances the playhead while (and only while) the store says it is playing.
// Time comes from requestAnimationFrame timestamps, scaled by the speed; the loop flag
// wraps at the end of the key range, otherwise playback stops on the last key.
import { keyRange } from './scene';
import type { Store } from './store';

/** Frames further apart than this (a background tab, a breakpoint) count as this long. */
const MAX_STEP_S = 0.1;

export function startClock(store: Store, raf: (cb: (now: number) => void) => number = requestAnimationFrame): void {
  let running = false;
  let last: number | null = null;

  const tick = (now: number) => {
    const state = store.get();
    if (!state.playing) {
      running = false;
      last = null;
      return;
    }
    const dt = last === null ? 0 : Math.min(MAX_STEP_S, (now - last) / 1000) * state.speed;
    last = now;
    const { start, end } = keyRange(state.scene);
    let time = state.time + dt;
    if (time >= end) {
      if (state.loop && end > start) time = start + ((time - start) % (end - start));
      else {
        store.update({ time: end, playing: false });
        running = false;
        last = null;
        return;
      }
    }
    store.update({ time });
    raf(tick);
  };

  store.subscribe((state, previous) => {
    if (state.playing && !previous.playing) {
      const { start, end } = keyRange(state.scene);
      // Pressing play on the last key starts again from the first.
      if (state.time >= end && end > start) store.update({ time: start });
      if (!running) {
        running = true;
        last = null;
        raf(tick);
      }
    }
  });
}
