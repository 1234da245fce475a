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

/** The short words over a view: how to turn it, or that a held finger holds it. */
class TouchHint {
  private readonly note = el('p', 'view-touch-hint');
  private timer = 0;

  constructor(element: HTMLElement) {
    this.note.hidden = true;
    this.note.setAttribute('aria-hidden', 'true');
    element.append(this.note);
  }

  /** Shows `text`, for `ms` or (null) until hidden. */
  show(text: string, ms: number | null): void {
    window.clearTimeout(this.timer);
    this.note.textContent = text;
    this.note.hidden = false;
    if (ms !== null) this.timer = window.setTimeout(() => (this.note.hidden = true), ms);
  }

  hide(): void {
    window.clearTimeout(this.timer);
    this.note.hidden = true;
  }
}

/** Press and hold on one view: the gesture's states (./holdGesture.ts) fed by its pointers, a timer, and what the held finger turns. */
class HoldToTurn {
  private readonly hold = new HoldGesture();
  private timer = 0;
  /** The finger holds the view: a ring took it (its moves are the ring's), or it orbits the camera. */
  private heldBy: 'ring' | 'camera' | null = null;

  constructor(
    private readonly element: HTMLElement,
    private readonly controls: OrbitControls,
    private readonly hint: TouchHint,
    private readonly target: HoldTarget,
  ) {}

  /** A finger rests (not yet held) or holds the view: its press is not the browser's long press. */
  get engaged(): boolean {
    return this.hold.phase === 'pressing' || this.hold.phase === 'held';
  }

  get held(): boolean {
    return this.hold.phase === 'held';
  }

  down(event: PointerEvent): void {
    const wasHeld = this.held;
    this.hold.press(event.pointerId, { x: event.clientX, y: event.clientY }, event.timeStamp);
    const phase: HoldPhase = this.hold.phase;
    // A second finger: the two-finger gesture takes over from the hold.
    if (wasHeld && phase === 'page') this.release();
    window.clearTimeout(this.timer);
    if (phase !== 'pressing') return;
    this.timer = window.setTimeout(() => {
      if (this.hold.tick(this.hold.holdsAt)) this.begin();
    }, this.hold.holdsAt - event.timeStamp);
  }

  move(event: PointerEvent): void {
    const wasPressing = this.hold.phase === 'pressing';
    const by = this.hold.move(event.pointerId, { x: event.clientX, y: event.clientY }, event.timeStamp);
    if (wasPressing && this.held) this.begin();
    if (!by || this.heldBy !== 'camera' || !this.controls.enabled) return;
    // As OrbitControls turns under one finger: a full turn per view height.
    const turn = (2 * Math.PI * this.controls.rotateSpeed) / this.element.clientHeight;
    this.controls.rotateLeft(by.x * turn);
    this.controls.rotateUp(by.y * turn);
  }

  up(pointerId: number): void {
    const wasHeld = this.held && this.hold.pointerId === pointerId;
    this.hold.lift(pointerId);
    if (this.hold.phase === 'idle') window.clearTimeout(this.timer);
    if (wasHeld) this.release();
  }

  private begin(): void {
    const id = this.hold.pointerId;
    if (id === null || !this.controls.enabled) return;
    const at = { clientX: this.hold.position.x, clientY: this.hold.position.y };
    this.heldBy = this.target.grab?.(id, at) ? 'ring' : 'camera';
    this.element.classList.add('is-held');
    this.hint.show(this.heldBy === 'ring' ? t('touch.held.ring') : t('touch.held.camera'), null);
  }

  private release(): void {
    this.heldBy = null;
    this.element.classList.remove('is-held');
    this.hint.hide();
  }
}

/**
 * Gives a view's orbit controls the touch policy its layout asks for, shows the hint on a
 * one-finger touch, and turns the view under a held finger. `hint` names what the view lets a
 * student turn.
 */
export function cooperativeTouch(element: HTMLElement, controls: OrbitControls, hint: 'camera' | 'rig' = 'camera', target: HoldTarget = {}): void {
  // OrbitControls sets touch-action: none on its element; the stylesheet decides instead.
  element.style.touchAction = '';
  const words = hint === 'rig' ? t('touch.hint.rig') : t('touch.hint.camera');
  const note = new TouchHint(element);
  const hold = new HoldToTurn(element, controls, note, target);
  // Captured, so the policy is set before OrbitControls sees the press.
  element.addEventListener('pointerdown', (event) => {
    if (event.pointerType !== 'touch') return;
    const scrolls = fingerScrolls(element);
    controls.touches = scrolls ? { ONE: null, TWO: TOUCH.DOLLY_ROTATE } : { ONE: TOUCH.ROTATE, TWO: TOUCH.DOLLY_PAN };
    if (scrolls && !(event.target as Element).closest(NOT_THE_VIEW)) hold.down(event);
  }, { capture: true });
  element.addEventListener('pointermove', (event) => {
    if (event.pointerType === 'touch') hold.move(event);
  });
  for (const type of ['pointerup', 'pointercancel'] as const) {
    element.addEventListener(type, (event) => {
      if (event.pointerType === 'touch') hold.up(event.pointerId);
    });
  }
  // A held finger's press is not the browser's long press (no menu, no text selected).
  element.addEventListener('contextmenu', (event) => {
    if (hold.engaged) event.preventDefault();
  });

  // Two fingers, and a held finger, are the view's: the browser neither scrolls nor zooms the page for them.
  const onTouch = (event: TouchEvent) => {
    if (!fingerScrolls(element)) return;
    if (event.touches.length >= 2) {
      if (event.cancelable) event.preventDefault();
      note.hide();
    } else if (hold.held) {
      if (event.cancelable) event.preventDefault();
    } else if (event.type === 'touchstart' && !(event.target as Element).closest(NOT_THE_VIEW)) {
      note.show(words, HINT_MS);
    }
  };
  element.addEventListener('touchstart', onTouch, { passive: false });
  element.addEventListener('touchmove', onTouch, { passive: false });
}
