// The status line: the store's latest notice, in a strip of its own at the foot of the page
// (styles.css), so it never covers a control, a legend or a readout; announced politely to
// screen readers. One notice at a time: a new one replaces the last, and it dims after
// NOTICE_FRESH_MS. The same notice again (a second "Delete key") is not added twice: it is
// shown as new (a flash) and announced once more, unless it follows the last within
// REPEAT_QUIET_MS, as the steps of one drag do, which are said once.
import type { Store } from '../model/store';

const NOTICE_FRESH_MS = 6000;
const REPEAT_QUIET_MS = 1500;

export function mountStatus(element: HTMLElement, store: Store): void {
  let staleTimer: ReturnType<typeof setTimeout> | null = null;
  let pendingText: number | null = null;
  let lastSeen = -Infinity;

  const keepFresh = () => {
    // (Checked first: removing an absent class still writes the attribute, and a drag keeps the notice fresh every step.)
    if (element.classList.contains('stale')) element.classList.remove('stale');
    if (staleTimer !== null) clearTimeout(staleTimer);
    staleTimer = setTimeout(() => element.classList.add('stale'), NOTICE_FRESH_MS);
  };

  const show = (text: string, repeated: boolean) => {
    if (pendingText !== null) cancelAnimationFrame(pendingText);
    pendingText = null;
    // The strip is one line: the whole notice is in its title when it is cut short.
    element.title = text;
    element.classList.remove('repeated');
    keepFresh();
    if (!repeated) {
      element.textContent = text;
      return;
    }
    // A live region speaks a change: clear it, and set the same words again a frame later.
    element.textContent = '';
    pendingText = requestAnimationFrame(() => {
      pendingText = null;
      element.textContent = text;
      element.classList.add('repeated');
    });
  };

  store.subscribe((state, previous) => {
    const now = performance.now();
    if (state.notice !== previous.notice) {
      lastSeen = now;
      show(state.notice, false);
      return;
    }
    // The same words from a new change of the scene: a repeat.
    if (state.notice === '' || state.scene === previous.scene) return;
    const quiet = now - lastSeen > REPEAT_QUIET_MS;
    lastSeen = now;
    if (quiet) show(state.notice, true);
    else keepFresh();
  });
}
