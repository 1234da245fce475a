// Fingers on the page through the browser's own input pipeline (CDP Input.dispatchTouchEvent),
// so the page sees what fingers make: touch events, pointer events of pointerType "touch",
// and the browser's own scrolling where touch-action lets it scroll. Swipes, two fingers, and
// a press and hold.
import type { CDPSession, Page } from '@playwright/test';

export interface Point { readonly x: number; readonly y: number }

/** Moves in a drag: enough for the browser to see a drag, not a tap. */
const DRAG_STEPS = 8;

/** Fingers down at `from` (one point per finger), all moved by `by` in steps, and up. */
export async function drag(cdp: CDPSession, from: readonly Point[], by: Point): Promise<void> {
  const at = (f: number) => from.map((p, id) => ({ x: p.x + by.x * f, y: p.y + by.y * f, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let i = 1; i <= DRAG_STEPS; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(i / DRAG_STEPS) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** One finger from `from` to `to`. */
export const swipe = (cdp: CDPSession, from: Point, to: Point) => drag(cdp, [from], { x: to.x - from.x, y: to.y - from.y });

/**
 * Until a swipe's fling has stopped scrolling the page (two frames without moving), as a reader
 * lets it come to rest before tapping what it brought into sight. A touch during the fling only
 * stops it; the browser makes that touch uncancelable and says so in the console.
 */
export async function scrollRest(page: Page): Promise<void> {
  await page.evaluate(async () => {
    for (let i = 0, y = Number.NaN; i < 120 && y !== window.scrollY; i++) {
      y = window.scrollY;
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    }
  });
}

/** Two fingers side by side (`gap` px apart, across) around `centre`, moved together by `by`. */
export const twoFingers = (cdp: CDPSession, centre: Point, by: Point, gap = 24) =>
  drag(cdp, [{ x: centre.x - gap / 2, y: centre.y }, { x: centre.x + gap / 2, y: centre.y }], by);

/**
 * Press and hold: one finger down at `from`, left still until `held()` resolves (the page says
 * that the finger holds the view), then moved by `by` in steps, and up.
 */
export async function holdAndDrag(cdp: CDPSession, from: Point, by: Point, held: () => Promise<void>): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ ...from, id: 0 }] });
  await held();
  for (let i = 1; i <= DRAG_STEPS; i++) {
    const f = i / DRAG_STEPS;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + by.x * f, y: from.y + by.y * f, id: 0 }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}
