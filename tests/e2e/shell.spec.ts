import { test, expect, appReady } from './fixtures';

// The page as it starts is the subject here (no frames while idle): every test has a page of its own.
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

  test('the views look the same in their first frame as once the chunks loaded after start-up are in', async ({ page }) => {
    // Every script and stylesheet but the first screen's is held back until the first frame is drawn:
    // what the views show then must not change when the rest arrives (a sheet that came with a
    // side panel's chunk once left the rig's overlay unstyled, and its size changed after start-up).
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
        return [...document.querySelectorAll('#views *')].map((e) => {
          const style = getComputedStyle(e);
          return `${e.tagName.toLowerCase()}.${[...e.classList].join('.')} ${shown.map((k) => style.getPropertyValue(k)).join(' ')}`;
        });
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
    const before = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
    expect(before).toBeGreaterThan(0);
    // Two animation frames' worth of idle time, measured by the page itself, not a sleep.
    const after = await page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          let n = 0;
          const tick = () => (++n < 30 ? requestAnimationFrame(tick) : resolve(window.gimbalLab.stats().framesRendered));
          requestAnimationFrame(tick);
        }),
    );
    expect(after).toBe(before);
  });
});
