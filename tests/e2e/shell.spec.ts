import { test, expect } from './fixtures';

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
