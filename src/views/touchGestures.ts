// Touch in a view where the page scrolls (tablets held upright, phones): one finger is the
// page's, so a swipe over a view scrolls on past it, and turning needs a deliberate gesture:
// two fingers (the camera; on the rig, a ring under a finger), or one finger held still for a
// moment and then moved (./holdGesture.ts: the camera, or on the rig the ring it rests on). The
// stylesheet decides where: a view whose `touch-action` is `none` (the desktop layout, where the
// page does not scroll) keeps one finger for turning, any other value gives one finger to the
// page. A one-finger touch says how to turn in a short hint over the view, and a hold says
// that it holds.
import { TOUCH } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { el } from '../dom/el';
import { t } from '../i18n';
import { HoldGesture, type HoldPhase } from './holdGesture';

/** How long the hint stays after the finger leaves. */
const HINT_MS = 2200;

/** True when one finger on this element belongs to the page (the stylesheet lets it scroll). */
export function fingerScrolls(element: HTMLElement): boolean {
  return getComputedStyle(element).touchAction !== 'none';
}

/** Where a finger is on the screen. */
export interface FingerAt { readonly clientX: number; readonly clientY: number }

/**
 * What a held finger turns: `grab` is asked first (the rig: a ring under the finger; true when
 * it took the finger, whose moves are then its own), else the finger orbits the camera.
 */
export interface HoldTarget {
  readonly grab?: (pointerId: number, at: FingerAt) => boolean;
}

/** Presses on these are the view's buttons' and panels', never a gesture on the view. */
const NOT_THE_VIEW = 'button, .view-toolbar, .rig-actions, [id^="view-description"]';

/**
 * Gives a view's orbit controls the touch policy its layout asks for, shows the hint on a
 * one-finger touch, and turns the view under a held finger. `hint` names what the view lets a
 * student turn.
 */
export function cooperativeTouch(element: HTMLElement, controls: OrbitControls, hint: 'camera' | 'rig' = 'camera', target: HoldTarget = {}): void {
  // OrbitControls sets touch-action: none on its element; the stylesheet decides instead.
  element.style.touchAction = '';
  const words = hint === 'rig' ? t('touch.hint.rig') : t('touch.hint.camera');
  const note = el('p', 'view-touch-hint', words);
  note.hidden = true;
  note.setAttribute('aria-hidden', 'true');
  element.append(note);
  let timer = 0;
  const show = (text: string, ms: number | null) => {
    window.clearTimeout(timer);
    note.textContent = text;
    note.hidden = false;
    if (ms !== null) timer = window.setTimeout(() => (note.hidden = true), ms);
  };
  const hide = () => {
    window.clearTimeout(timer);
    note.hidden = true;
  };

  const hold = new HoldGesture();
  let holdTimer = 0;
  /** The finger holds the view: a ring took it (its moves are the ring's), or it orbits the camera. */
  let heldBy: 'ring' | 'camera' | null = null;
  const begin = () => {
    const id = hold.pointerId;
    if (id === null || !controls.enabled) return;
    const at = { clientX: hold.position.x, clientY: hold.position.y };
    heldBy = target.grab?.(id, at) ? 'ring' : 'camera';
    element.classList.add('is-held');
    show(heldBy === 'ring' ? t('touch.held.ring') : t('touch.held.camera'), null);
  };
  const end = (pointerId: number) => {
    const wasHeld = hold.phase === 'held' && hold.pointerId === pointerId;
    hold.lift(pointerId);
    if (hold.phase === 'idle') window.clearTimeout(holdTimer);
    if (wasHeld) {
      heldBy = null;
      element.classList.remove('is-held');
      hide();
    }
  };

  // Captured, so the policy is set before OrbitControls sees the press.
  element.addEventListener('pointerdown', (event) => {
    if (event.pointerType !== 'touch') return;
    const scrolls = fingerScrolls(element);
    controls.touches = scrolls ? { ONE: null, TWO: TOUCH.DOLLY_ROTATE } : { ONE: TOUCH.ROTATE, TWO: TOUCH.DOLLY_PAN };
    if (!scrolls || (event.target as Element).closest(NOT_THE_VIEW)) return;
    const wasHeld = hold.phase === 'held';
    hold.press(event.pointerId, { x: event.clientX, y: event.clientY }, event.timeStamp);
    const phase: HoldPhase = hold.phase;
    if (wasHeld && phase === 'page') {
      // A second finger: the two-finger gesture takes over from the hold.
      heldBy = null;
      element.classList.remove('is-held');
      hide();
    }
    window.clearTimeout(holdTimer);
    if (phase === 'pressing') {
      holdTimer = window.setTimeout(() => {
        if (hold.tick(hold.holdsAt)) begin();
      }, hold.holdsAt - event.timeStamp);
    }
  }, { capture: true });
  element.addEventListener('pointermove', (event) => {
    if (event.pointerType !== 'touch') return;
    const wasPressing = hold.phase === 'pressing';
    const by = hold.move(event.pointerId, { x: event.clientX, y: event.clientY }, event.timeStamp);
    const phase: HoldPhase = hold.phase;
    if (wasPressing && phase === 'held') begin();
    if (!by || heldBy !== 'camera' || !controls.enabled) return;
    // As OrbitControls turns under one finger: a full turn per view height.
    const turn = (2 * Math.PI * controls.rotateSpeed) / element.clientHeight;
    controls.rotateLeft(by.x * turn);
    controls.rotateUp(by.y * turn);
  });
  for (const type of ['pointerup', 'pointercancel'] as const) {
    element.addEventListener(type, (event) => {
      if (event.pointerType === 'touch') end(event.pointerId);
    });
  }
  // A held finger's press is not the browser's long press (no menu, no text selected).
  element.addEventListener('contextmenu', (event) => {
    if (hold.phase === 'pressing' || hold.phase === 'held') event.preventDefault();
  });

  // Two fingers, and a held finger, are the view's: the browser neither scrolls nor zooms the page for them.
  const onTouch = (event: TouchEvent) => {
    if (!fingerScrolls(element)) return;
    if (event.touches.length >= 2) {
      if (event.cancelable) event.preventDefault();
      hide();
    } else if (hold.phase === 'held') {
      if (event.cancelable) event.preventDefault();
    } else if (event.type === 'touchstart' && !(event.target as Element).closest(NOT_THE_VIEW)) {
      show(words, HINT_MS);
    }
  };
  element.addEventListener('touchstart', onTouch, { passive: false });
  element.addEventListener('touchmove', onTouch, { passive: false });
}
