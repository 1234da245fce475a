// Touch on a phone, where the page scrolls: one finger on a view scrolls the page (and says
// how to turn it), two fingers or one finger pressed and held turn a ring of the rig or orbit
// a view's camera, and one finger scrubs the timeline (the scrubber and the plots). Touches go
// in through the browser's own input pipeline (./touchInput.ts).
import type { Page } from '@playwright/test';
import { outerRingPoint, rigBand } from './rigScreen';
import { drag, holdAndDrag, swipe, twoFingers } from './touchInput';
import { test, expect, THREE_KEYS } from './fixtures';

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, colorScheme: 'dark' });

async function setScene(page: Page, scene: object): Promise<void> {
  await page.evaluate((s) => window.gimbalLab.setScene(s as Parameters<typeof window.gimbalLab.setScene>[0]), scene);
}

async function showView(page: Page, name: string, testId: string) {
  await page.getByRole('group', { name: 'Views' }).getByRole('button', { name }).click();
  const view = page.getByTestId(testId);
  await expect(view).toBeVisible();
  await view.scrollIntoViewIfNeeded();
  return view;
}

/** What the page's pointer listeners saw on an element: the types of pointer that pressed it. */
async function recordPointerTypes(page: Page, selector: string): Promise<void> {
  await page.evaluate((s) => {
    const seen: string[] = [];
    (window as unknown as { pointerTypes: string[] }).pointerTypes = seen;
    document.querySelector(s)!.addEventListener('pointerdown', (event) => seen.push((event as PointerEvent).pointerType), { capture: true });
  }, selector);
}
const pointerTypes = (page: Page) => page.evaluate(() => (window as unknown as { pointerTypes: string[] }).pointerTypes);

test.describe('touch on a phone', () => {
  test('two fingers on a ring turn it (one undo step), and the camera stays', async ({ app, page }) => {
    await app.open();
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }], time: 0 }));
    const view = await showView(page, 'Rig', 'view-gimbal');
    await view.getByRole('button', { name: 'Reset view' }).click();
    await recordPointerTypes(page, '#view-gimbal');
    const box = (await view.boundingBox())!;
    const at = outerRingPoint(box, await rigBand(view));
    const cdp = await page.context().newCDPSession(page);
    const scrolled = await page.evaluate(() => scrollY);
    // Two fingers along the hoop, the first on it.
    await drag(cdp, [at, { x: at.x + 30, y: at.y }], { x: 0, y: 50 });
    expect(await pointerTypes(page)).toEqual(['touch', 'touch']);
    expect(await page.evaluate(() => scrollY)).toBe(scrolled);
    await expect.poll(async () => (await app.state()).keyframes[0]!.euler[0]).toBeGreaterThan(5);
    const [a, b, c] = (await app.state()).keyframes[0]!.euler;
    expect([b, c]).toEqual([0, 0]);
    await expect(view).toHaveAttribute('aria-label', new RegExp(`a = ${a.toFixed(1)}° about x`));
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    expect((await app.state()).keyframes[0]!.euler).toEqual([0, 0, 0]);
  });

  test('two fingers on the stage orbit its camera and change nothing in the scene', async ({ app, page }) => {
    await app.open();
    await setScene(page, THREE_KEYS);
    const view = await showView(page, 'Stage', 'view-stage');
    const before = await app.state();
    const box = (await view.boundingBox())!;
    await view.getByRole('button', { name: 'Reset the stage camera' }).click();
    // Let the reset's own frame be drawn first.
    await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
    const still = await view.screenshot();
    const frames = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
    await recordPointerTypes(page, '#view-stage');
    const cdp = await page.context().newCDPSession(page);
    const scrolled = await page.evaluate(() => scrollY);
    // Across the middle of the view, clear of its toolbar and legend.
    await twoFingers(cdp, { x: box.x + box.width * 0.3, y: box.y + box.height * 0.45 }, { x: box.width * 0.4, y: 0 });
    expect(await pointerTypes(page)).toEqual(['touch', 'touch']);
    expect(await page.evaluate(() => scrollY)).toBe(scrolled);
    // The camera moved: frames were drawn for it, and the view looks different.
    await expect.poll(() => page.evaluate(() => window.gimbalLab.stats().framesRendered)).toBeGreaterThan(frames);
    await expect.poll(async () => Buffer.compare(await view.screenshot(), still)).not.toBe(0);
    const after = await app.state();
    expect(after.keyframes).toEqual(before.keyframes);
    expect(after.time).toBe(before.time);
  });

  test('one finger on a view scrolls the page, turns nothing, and says how to turn it', async ({ app, page }) => {
    await app.open();
    await setScene(page, THREE_KEYS);
    const cdp = await page.context().newCDPSession(page);
    for (const [name, id, words] of [['Rig', 'view-gimbal', 'Two fingers turn a ring or the view, or hold one finger still, then drag'], ['Stage', 'view-stage', 'Two fingers turn the view, or hold one finger still, then drag']] as const) {
      const view = await showView(page, name, id);
      await page.evaluate(() => scrollTo(0, 0));
      const box = (await view.boundingBox())!;
      const before = await app.state();
      // Let the view's last frame be drawn: a camera turned by the swipe would draw more.
      await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
      const frames = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
      const hint = view.locator('.view-touch-hint');
      await expect(hint).toBeHidden();
      // Upwards from low in the view, through the rig's rings (or the stage's bodies).
      const at = id === 'view-gimbal' ? outerRingPoint(box, await rigBand(view)) : { x: box.x + box.width * 0.3, y: box.y + box.height * 0.45 };
      await swipe(cdp, at, { x: at.x, y: at.y - 150 });
      await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(60);
      await expect(hint).toHaveText(words);
      await expect(hint).toBeVisible();
      const after = await app.state();
      expect(after.keyframes).toEqual(before.keyframes);
      expect(after.time).toBe(before.time);
      // The camera did not move: nothing was drawn for it.
      await expect(hint).toBeHidden();
      expect(await page.evaluate(() => window.gimbalLab.stats().framesRendered)).toBe(frames);
    }
  });

  test('a finger held still on a ring, then moved, turns it (one undo step); the page does not scroll', async ({ app, page }) => {
    await app.open();
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }], time: 0 }));
    const view = await showView(page, 'Rig', 'view-gimbal');
    await view.getByRole('button', { name: 'Reset view' }).click();
    const box = (await view.boundingBox())!;
    const at = outerRingPoint(box, await rigBand(view));
    const cdp = await page.context().newCDPSession(page);
    const scrolled = await page.evaluate(() => scrollY);
    const hint = view.locator('.view-touch-hint');
    // Upwards along the hoop: a finger that the page had would scroll it down.
    await holdAndDrag(cdp, at, { x: 0, y: -60 }, async () => {
      // Resting, the finger is not yet a gesture: it turns nothing until the view says it holds.
      await expect(hint).toHaveText('Ready: drag to turn the ring');
      expect((await app.state()).keyframes[0]!.euler).toEqual([0, 0, 0]);
    });
    expect(await page.evaluate(() => scrollY)).toBe(scrolled);
    await expect.poll(async () => Math.abs((await app.state()).keyframes[0]!.euler[0])).toBeGreaterThan(5);
    const [a, b, c] = (await app.state()).keyframes[0]!.euler;
    expect([b, c]).toEqual([0, 0]);
    await expect(view).toHaveAttribute('aria-label', new RegExp(`a = ${a < 0 ? '[−-]' : ''}${Math.abs(a).toFixed(1)}° about x`));
    // The finger is up: the hold is over, and said no more.
    await expect(hint).toBeHidden();
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    expect((await app.state()).keyframes[0]!.euler).toEqual([0, 0, 0]);
  });

  test('a finger held still on the stage, then moved, orbits its camera; a swipe right after still scrolls', async ({ app, page }) => {
    await app.open();
    await setScene(page, THREE_KEYS);
    const view = await showView(page, 'Stage', 'view-stage');
    const before = await app.state();
    await view.getByRole('button', { name: 'Reset the stage camera' }).click();
    await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
    const still = await view.screenshot();
    const box = (await view.boundingBox())!;
    const cdp = await page.context().newCDPSession(page);
    const scrolled = await page.evaluate(() => scrollY);
    const hint = view.locator('.view-touch-hint');
    const centre = { x: box.x + box.width * 0.3, y: box.y + box.height * 0.45 };
    let frames = 0;
    // Up and across (more up than across, so the browser would not lock a scroll sideways):
    // a finger that the page had would scroll it down.
    await holdAndDrag(cdp, centre, { x: box.width * 0.2, y: -120 }, async () => {
      await expect(hint).toHaveText('Ready: drag to turn the view');
      await expect(view).toHaveClass(/\bis-held\b/);
      frames = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
    });
    expect(await page.evaluate(() => scrollY)).toBe(scrolled);
    await expect.poll(() => page.evaluate(() => window.gimbalLab.stats().framesRendered)).toBeGreaterThan(frames);
    await expect.poll(async () => Buffer.compare(await view.screenshot(), still)).not.toBe(0);
    await expect(view).not.toHaveClass(/\bis-held\b/);
    const after = await app.state();
    expect(after.keyframes).toEqual(before.keyframes);
    expect(after.time).toBe(before.time);
    // The next touch starts afresh: a plain swipe is the page's again.
    await swipe(cdp, { x: centre.x, y: centre.y + 100 }, { x: centre.x, y: centre.y - 50 });
    await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(scrolled + 60);
  });

  test('a finger scrubs the timeline, and seeks on the plots', async ({ app, page }) => {
    await app.open();
    await setScene(page, THREE_KEYS);
    const cdp = await page.context().newCDPSession(page);
    const slider = page.getByRole('slider', { name: 'Playhead time' });
    await slider.scrollIntoViewIfNeeded();
    const track = (await slider.boundingBox())!;
    const y = track.y + track.height / 2;
    // From the thumb at t = 0 to three quarters along the track.
    await swipe(cdp, { x: track.x + 8, y }, { x: track.x + 8 + (track.width - 16) * 0.75, y });
    await expect.poll(async () => (await app.state()).time).toBeGreaterThan(2.5);
    expect((await app.state()).time).toBeLessThan(3.5);

    const plots = await showView(page, 'Plots', 'view-plots');
    const over = plots.locator('.u-over').last();
    const area = (await over.boundingBox())!;
    const middle = area.y + area.height / 2;
    await swipe(cdp, { x: area.x + area.width * 0.5, y: middle }, { x: area.x + area.width * 0.25, y: middle });
    // A quarter of the way along the 4 s key range.
    await expect.poll(async () => (await app.state()).time).toBeCloseTo(1, 0);
  });
});
