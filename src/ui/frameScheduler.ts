// One frame scheduler for the DOM panels. A change of the store marks every panel stale; one
// animation frame then draws the stale panels that are on screen, each at most once and with the
// state of that frame, so ten changes in a frame cost one draw. A panel that is not on screen (a
// hidden tab, a folded section, the lab hidden during the concept check) is not drawn at all: it
// draws the moment it is shown again, before anything can read it. While playing, a panel may ask
// to draw less often (typeset formulas). The 3D views have their own loop (views/renderHost.ts).
import type { AppState, Store } from '../model/store';

export interface PanelOptions {
  /** While playing, draw at most this often (ms); every frame when absent. */
  readonly playingIntervalMs?: number;
}

export interface FrameScheduler {
  /**
   * Draws `draw(state, drawn)` now if `element` is shown, and again after each change while it is
   * shown (`drawn` is the state it last drew, null the first time). Returns a function that removes it.
   */
  add(element: HTMLElement, draw: (state: AppState, drawn: AppState | null) => void, options?: PanelOptions): () => void;
}

interface Panel {
  readonly element: HTMLElement;
  readonly draw: (state: AppState, drawn: AppState | null) => void;
  readonly playingIntervalMs: number;
  drawn: AppState | null;
  drawnAt: number;
}

const schedulers = new WeakMap<Store, FrameScheduler>();

/** The scheduler of `store`'s panels (one per store). */
export function panelFrames(store: Store): FrameScheduler {
  let scheduler = schedulers.get(store);
  if (!scheduler) {
    scheduler = createFrameScheduler(store);
    schedulers.set(store, scheduler);
  }
  return scheduler;
}

/** Whether `element` is shown: connected, and neither it nor an ancestor `hidden` (no style or layout is read). */
function shown(element: HTMLElement): boolean {
  return element.isConnected && element.closest('[hidden]') === null;
}

export function createFrameScheduler(store: Store, raf: (callback: () => void) => number = requestAnimationFrame): FrameScheduler {
  const panels = new Set<Panel>();
  let frame: number | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;

  /** Draws the stale panels on screen; returns how long until a throttled one may draw (or null). */
  const drawStale = (): number | null => {
    const state = store.get();
    const now = performance.now();
    let wait: number | null = null;
    for (const panel of panels) {
      if (panel.drawn === state || !shown(panel.element)) continue;
      const since = now - panel.drawnAt;
      if (state.playing && panel.playingIntervalMs > 0 && since < panel.playingIntervalMs) {
        wait = Math.min(wait ?? Infinity, panel.playingIntervalMs - since);
        continue;
      }
      const drawn = panel.drawn;
      panel.drawn = state;
      panel.drawnAt = now;
      panel.draw(state, drawn);
    }
    return wait;
  };

  const runFrame = () => {
    frame = null;
    const wait = drawStale();
    if (wait !== null && timer === null) {
      timer = setTimeout(() => {
        timer = null;
        request();
      }, wait);
    }
  };

  function request(): void {
    if (frame === null && panels.size > 0) frame = raf(runFrame);
  }

  store.subscribe(() => request());
  // A panel shown again (a tab selected, a section unfolded) draws at once, in the same task as
  // the change that showed it, so nothing reads it stale.
  if (typeof MutationObserver === 'function' && typeof document !== 'undefined') {
    new MutationObserver(() => drawStale()).observe(document.documentElement, { attributes: true, attributeFilter: ['hidden'], subtree: true });
  }

  return {
    add(element, draw, options = {}) {
      const panel: Panel = { element, draw, playingIntervalMs: options.playingIntervalMs ?? 0, drawn: null, drawnAt: -Infinity };
      panels.add(panel);
      // Shown now: drawn now. Else when it is shown (or placed: the next frame looks again).
      if (shown(element)) drawStale();
      else request();
      return () => panels.delete(panel);
    },
  };
}
