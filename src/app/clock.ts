// The playback clock: while (and only while) the store says it is playing, advances the
// playhead by animation-frame timestamps (model/playback.ts does the arithmetic).
import { advance, playFrom } from '../model/playback';
import type { Store } from '../model/store';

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
    const next = advance(state, last === null ? 0 : (now - last) / 1000);
    last = now;
    store.update(next);
    if (next.playing) raf(tick);
    else {
      running = false;
      last = null;
    }
  };

  store.subscribe((state, previous) => {
    if (!state.playing || previous.playing) return;
    const from = playFrom(state);
    if (from !== state.time) store.update({ time: from });
    if (!running) {
      running = true;
      last = null;
      raf(tick);
    }
  });
}
