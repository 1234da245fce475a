// The status line: the store's latest notice, announced politely to screen readers. It
// fades from view after NOTICE_VISIBLE_MS so it never hides the views for long.
import type { Store } from '../model/store';

const NOTICE_VISIBLE_MS = 6000;

export function mountStatus(element: HTMLElement, store: Store): void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  store.subscribe((state, previous) => {
    if (state.notice === previous.notice) return;
    element.textContent = state.notice;
    element.classList.remove('stale');
    if (timer !== null) clearTimeout(timer);
    timer = setTimeout(() => element.classList.add('stale'), NOTICE_VISIBLE_MS);
  });
}
