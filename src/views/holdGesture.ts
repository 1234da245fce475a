// Press and hold, the one-finger way to turn a view where one finger scrolls the page: a
// finger that rests still for HOLD_MS is the view's from then on (its moves turn the camera, or
// the ring under it); a finger that moves before that is the page's (a swipe scrolls), and a
// second finger is the two-finger gesture's. This is the gesture's state alone, fed with
// positions and times: ./touchGestures.ts connects it to the pointer events and a timer.

/** How long a finger rests before it holds the view (ms): longer than a tap, shorter than the browser's long press. */
export const HOLD_MS = 450;
/** How far a resting finger may drift (px) and still be resting: a finger is never quite still. */
export const HOLD_SLOP_PX = 10;

/**
 * - `idle`: no finger, or one the gesture does not follow;
 * - `pressing`: one finger down, resting, not yet held;
 * - `held`: the finger holds the view, and its moves turn it;
 * - `page`: the finger moved (or a second finger came) before the hold: the touch is not the gesture's, until every finger is up.
 */
export type HoldPhase = 'idle' | 'pressing' | 'held' | 'page';

export interface HoldPoint { readonly x: number; readonly y: number }

export class HoldGesture {
  private phaseNow: HoldPhase = 'idle';
  private finger: number | null = null;
  private downAt = 0;
  private start: HoldPoint = { x: 0, y: 0 };
  private last: HoldPoint = { x: 0, y: 0 };
  /** Fingers on the view now (the gesture follows the first, alone). */
  private readonly down = new Set<number>();

  constructor(private readonly holdMs = HOLD_MS, private readonly slopPx = HOLD_SLOP_PX) {}

  get phase(): HoldPhase {
    return this.phaseNow;
  }

  /** The finger the gesture follows (pressing or held), if any. */
  get pointerId(): number | null {
    return this.phaseNow === 'pressing' || this.phaseNow === 'held' ? this.finger : null;
  }

  /** Where the followed finger was last seen. */
  get position(): HoldPoint {
    return this.last;
  }

  /** When the hold would begin for the finger now pressing (ms, on the clock `press` was given). */
  get holdsAt(): number {
    return this.downAt + this.holdMs;
  }

  /** A finger comes down at `at`, at time `t` (ms). */
  press(pointerId: number, at: HoldPoint, t: number): void {
    this.down.add(pointerId);
    if (this.down.size > 1) {
      // Two fingers are the two-finger gesture's, held or not.
      this.phaseNow = 'page';
      return;
    }
    this.phaseNow = 'pressing';
    this.finger = pointerId;
    this.downAt = t;
    this.start = at;
    this.last = at;
  }

  /**
   * The time is now `t`: true when this makes the resting finger hold the view (once per
   * press). Called by a timer at `holdsAt`, and on every move.
   */
  tick(t: number): boolean {
    if (this.phaseNow !== 'pressing' || t < this.holdsAt) return false;
    this.phaseNow = 'held';
    return true;
  }

  /**
   * A finger moves to `at` at time `t`: the move by which the view turns (px, since the last
   * move), when the finger holds it; else null.
   */
  move(pointerId: number, at: HoldPoint, t: number): HoldPoint | null {
    if (pointerId !== this.finger) return null;
    if (this.phaseNow === 'pressing') {
      // A finger that rested long enough holds, even if its timer has not run yet.
      if (!this.tick(t)) {
        if (Math.hypot(at.x - this.start.x, at.y - this.start.y) > this.slopPx) this.phaseNow = 'page';
        this.last = at;
        return null;
      }
    }
    if (this.phaseNow !== 'held') return null;
    const by = { x: at.x - this.last.x, y: at.y - this.last.y };
    this.last = at;
    return by;
  }

  /** A finger leaves (or the browser takes it): the gesture ends when no finger is left. */
  lift(pointerId: number): void {
    this.down.delete(pointerId);
    if (pointerId === this.finger && this.phaseNow !== 'page') this.phaseNow = this.down.size === 0 ? 'idle' : 'page';
    if (this.down.size === 0) {
      this.phaseNow = 'idle';
      this.finger = null;
    }
  }
}
