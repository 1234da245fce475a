// Touch in a view where the page scrolls (tablets held upright, phones): one finger is the
// page's, so a swipe over a view scrolls on past it, and turning needs two fingers (the
// camera; on the rig, a ring under a finger). The stylesheet decides which: a view whose
// `touch-action` is `none` (the desktop layout, where the page does not scroll) keeps one
// finger for turning, any other value gives one finger to the page. A one-finger touch says so
// in a short hint over the view; the words are in text/touchText.ts.
import { TOUCH } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { el } from '../dom/el';
import { TWO_FINGER_HINT } from '../text/touchText';

/** How long the hint stays after the finger leaves. */
const HINT_MS = 2200;

/** True when one finger on this element belongs to the page (the stylesheet lets it scroll). */
export function fingerScrolls(element: HTMLElement): boolean {
  return getComputedStyle(element).touchAction !== 'none';
}

/**
 * Gives a view's orbit controls the touch policy its layout asks for, and shows the two-finger
 * hint on a one-finger touch. `hint` names what two fingers turn in this view.
 */
export function cooperativeTouch(element: HTMLElement, controls: OrbitControls, hint: keyof typeof TWO_FINGER_HINT = 'camera'): void {
  // OrbitControls sets touch-action: none on its element; the stylesheet decides instead.
  element.style.touchAction = '';
  const note = el('p', 'view-touch-hint', TWO_FINGER_HINT[hint]);
  note.hidden = true;
  note.setAttribute('aria-hidden', 'true');
  element.append(note);
  let timer = 0;
  const show = () => {
    window.clearTimeout(timer);
    note.hidden = false;
    timer = window.setTimeout(() => (note.hidden = true), HINT_MS);
  };
  // Captured, so the policy is set before OrbitControls sees the press.
  element.addEventListener('pointerdown', (event) => {
    if (event.pointerType !== 'touch') return;
    const scrolls = fingerScrolls(element);
    controls.touches = scrolls ? { ONE: null, TWO: TOUCH.DOLLY_ROTATE } : { ONE: TOUCH.ROTATE, TWO: TOUCH.DOLLY_PAN };
  }, { capture: true });
  // Two fingers are the view's: the browser neither scrolls nor zooms the page for them.
  const twoFingers = (event: TouchEvent) => {
    if (!fingerScrolls(element)) return;
    if (event.touches.length >= 2) {
      if (event.cancelable) event.preventDefault();
      window.clearTimeout(timer);
      note.hidden = true;
    } else if (event.type === 'touchstart' && !(event.target as Element).closest('button, .view-toolbar, .rig-actions, [id^="view-description"]')) {
      show();
    }
  };
  element.addEventListener('touchstart', twoFingers, { passive: false });
  element.addEventListener('touchmove', twoFingers, { passive: false });
}
