import type { Page } from '@playwright/test';
import { test, expect, appReady } from './fixtures';

// The page as it starts is the subject here (how its first frame looks, no frames once ready and
// idle): every test has a page of its own.
test.use({ freshPage: true });

test.describe('the page shell', () => {
  test('loads with every view region labelled and the test API ready', async ({ app, page }) => {
    await app.open();
    for (const id of ['view-gimbal', 'view-sphere', 'view-stage', 'view-plots']) {
      await expect(page.getByTestId(id)).toBeVisible();
      await expect(page.getByTestId(id)).toHaveAttribute('aria-label', /\w+/);
    }
    await expect(page.getByRole('navigation', { name: /Lessons/ })).toBeVisible();
    const state = await app.state();
    expect(state.order).toBe('XYZ');
    expect(state.frame).toBe('intrinsic');
    expect(state.compare).toEqual(['euler', 'slerp']);
    expect(state.keyframes.length).toBeGreaterThanOrEqual(2);
  });

  test('passes an axe check', async ({ app }) => {
    await app.open();
    expect(await app.axe()).toEqual([]);
  });
});

const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true };

for (const [screen, options] of [['at 1280×720', {}], ['on a phone', PHONE]] as const) {
  test.describe(`start-up ${screen}`, () => {
    test.use(options);

    test('the views look the same in their first frame as once the chunks loaded after start-up are in', async ({ page }) => {
      // Every script and stylesheet but the first screen's is held back until the first frame is
      // drawn: what the views show then must not change when the rest arrives (a sheet that came
      // with a side panel's chunk once left the rig's overlay unstyled; the phone's view switcher,
      // with the lessons' chunk, once showed all four views stacked until it came), and the header
      // and the views stay where they were (the Presenter mode button, once built with that chunk,
      // wrapped a phone's header onto another row and moved the page down).
      const held: (() => void)[] = [];
      let holding = true;
      await page.route(/\/assets\/(?!index-)/, async (route) => {
        if (holding) await new Promise<void>((release) => held.push(release));
        await route.continue();
      });
      await page.goto('./');
      await page.waitForFunction(() => (window.gimbalLab?.stats().framesRendered ?? 0) > 0);
      const looks = () =>
        page.evaluate(() => {
          const shown = ['position', 'display', 'font-size', 'font-weight', 'color', 'background-color', 'padding-top', 'padding-left', 'border-top-left-radius', 'flex-direction', 'white-space', 'z-index'];
          const box = (selector: string) => {
            const { top, height } = document.querySelector(selector)!.getBoundingClientRect();
            return `${selector} at ${Math.round(top)}, ${Math.round(height)} px high`;
          };
          return [box('.app-header'), box('#views'), ...[...document.querySelectorAll('.view-switcher, #views, #views *')].map((e) => {
            const style = getComputedStyle(e);
            return `${e.tagName.toLowerCase()}.${[...e.classList].join('.')} ${shown.map((k) => style.getPropertyValue(k)).join(' ')}`;
          })];
        });
      const first = await looks();
      await expect.poll(() => held.length, { message: 'chunks were held back' }).toBeGreaterThan(0);
      holding = false;
      for (const release of held.splice(0)) release();
      await appReady(page);
      expect(await looks()).toEqual(first);
    });

    test('renders no frames while paused and untouched', async ({ app, page }) => {
      await app.open();
      await expectNoFramesWhileIdle(page);
    });
  });
}

test.describe('start-up on a phone', () => {
  test.use(PHONE);

  test('a lesson link renders no frames once ready, its lesson open', async ({ app, page }) => {
    // The lesson comes with the lessons' chunk, the last part of start-up in, and moves the views.
    await app.open();
    await page.evaluate(() => window.gimbalLab.setScene({ lesson: 'gimbal-lock' }));
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('lesson=gimbal-lock');
    const link = await page.evaluate(() => location.hash.slice(1));
    await page.evaluate(() => window.gimbalLab.setScene({ lesson: '' }));
    await app.open(link);
    expect((await app.state()).lesson).toBe('gimbal-lock');
    await expectNoFramesWhileIdle(page);
  });
});

/** No frame is drawn over thirty animation frames (counted by the page itself, not a sleep). */
async function expectNoFramesWhileIdle(page: Page): Promise<void> {
  const before = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
  expect(before).toBeGreaterThan(0);
  const after = await page.evaluate(
    () =>
      new Promise<number>((resolve) => {
        let n = 0;
        const tick = () => (++n < 30 ? requestAnimationFrame(tick) : resolve(window.gimbalLab.stats().framesRendered));
        requestAnimationFrame(tick);
      }),
  );
  expect(after, 'frames drawn while idle').toBe(before);
}
