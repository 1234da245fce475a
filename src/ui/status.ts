// The status line: the store's latest notice, announced politely to screen readers.
import type { Store } from '../model/store';

export function mountStatus(element: HTMLElement, store: Store): void {
  store.subscribe((state, previous) => {
    if (state.notice !== previous.notice) element.textContent = state.notice;
  });
}
