import { test, expect } from './fixtures';
import { LESSONS } from './catalogue';

const isPresenter = (page: import('@playwright/test').Page) => page.evaluate(() => document.documentElement.classList.contains('presenter'));

test.describe('presenter mode', () => {
  test('P switches to the projector layout and Escape leaves it', async ({ app, page }) => {
    await app.open();
    const toggle = page.getByRole('button', { name: 'Presenter mode' });
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    await page.keyboard.press('p');
    expect(await isPresenter(page)).toBe(true);
    await expect(page.locator('#side')).toBeHidden();
    await expect(page.getByRole('group', { name: 'Presenter controls' })).toBeVisible();
    await expect(page.getByRole('button', { name: 'Next ▶' })).toBeFocused();
    await page.keyboard.press('Escape');
    expect(await isPresenter(page)).toBe(false);
    await expect(page.locator('#side')).toBeVisible();
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    await expect(toggle).toBeFocused();
  });

  test('the header button switches it on, and Leave switches it off', async ({ app, page }) => {
    await app.open();
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    expect(await isPresenter(page)).toBe(true);
    await page.getByRole('button', { name: 'Leave presenter mode' }).click();
    expect(await isPresenter(page)).toBe(false);
  });

  test('a clicker walks the steps and lessons: PageDown/PageUp and the arrow keys', async ({ app, page }) => {
    await app.open();
    await page.keyboard.press('p');
    const where = page.locator('.presenter-where');
    const caption = page.locator('.presenter-caption');
    await expect(where).toHaveText('No lesson open');

    await page.keyboard.press('PageDown');
    await expect(where).toHaveText(`1/${LESSONS.length} Keyframes and tweening`);
    await expect(caption).toHaveText(/^Step 1 of 3: /);
    expect((await app.state()).lesson).toBe('tweening');
    await page.keyboard.press('PageDown');
    await expect(caption).toHaveText(/^Step 2 of 3: Half way through the cycle/);
    // A step glides the playhead there (reduced motion: it jumps).
    await expect.poll(async () => (await app.state()).time).toBe(0.5);
    await page.keyboard.press('ArrowRight');
    await expect(caption).toHaveText(/^Step 3 of 3: /);
    await page.keyboard.press('PageDown');
    await expect(where).toHaveText(`2/${LESSONS.length} Euler angles, and why order matters`);
    await expect(caption).toHaveText(/^Step 1 of 3: /);
    expect((await app.state()).lesson).toBe('euler-order');

    await page.keyboard.press('PageUp');
    await expect(where).toHaveText(`1/${LESSONS.length} Keyframes and tweening`);
    await expect(caption).toHaveText(/^Step 3 of 3: /);
    await expect.poll(async () => (await app.state()).time).toBe(1);
    await page.keyboard.press('ArrowLeft');
    await expect(caption).toHaveText(/^Step 2 of 3: /);
    await page.getByRole('button', { name: '◀ Previous' }).click();
    await expect(caption).toHaveText(/^Step 1 of 3: /);
    await expect(page.getByRole('button', { name: '◀ Previous' })).toBeDisabled();
  });

  test('steps reach what their captions say: the lock lesson ends locked, the ZYX step shows a ZYX rig; a step glides there', async ({ app, page }) => {
    await app.open();
    const lock = LESSONS.findIndex((l) => l.id === 'gimbal-lock');
    await page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: /— Gimbal lock$/ }).click();
    await page.keyboard.press('p');
    await expect(page.getByRole('button', { name: 'Next ▶' })).toBeFocused();
    for (let s = 1; s < LESSONS[lock]!.steps.length; s++) await page.keyboard.press('PageDown');
    // The move is animated: the playhead passes through the times between.
    const seen = new Set<number>();
    await expect.poll(async () => {
      const t = (await app.state()).time;
      seen.add(t);
      return t;
    }, { intervals: [20] }).toBe(2);
    expect([...seen].some((t) => t > 1.5 && t < 2)).toBe(true);
    expect((await app.state()).gimbal.locked).toBe(true);
    // No order escapes the lock: its last step turns the rig to ZYX, where key 3 is locked.
    await page.keyboard.press('PageDown');
    const everywhere = LESSONS.findIndex((l) => l.id === 'lock-everywhere');
    for (let s = 1; s < LESSONS[everywhere]!.steps.length; s++) await page.keyboard.press('PageDown');
    await expect.poll(async () => (await app.state()).time).toBe(4);
    const state = await app.state();
    expect(state.order).toBe('ZYX');
    expect(state.gimbal.locked).toBe(true);
  });

  test('with reduced motion a step jumps straight to its time', async ({ app, page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await app.open();
    await page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: /— Gimbal lock$/ }).click();
    await page.getByRole('region', { name: 'Steps' }).getByRole('button').nth(2).click();
    expect((await app.state()).time).toBe(2);
  });

  test('a clicker walks every step of all the lessons, in order, to the end', async ({ app, page }) => {
    test.setTimeout(120_000);
    // The walk's order is the subject: each step jumps to its time, as with reduced motion (the
    // glide between steps, drawn frame by frame, is the test above's).
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await app.open();
    await page.keyboard.press('p');
    const where = page.locator('.presenter-where');
    const caption = page.locator('.presenter-caption');
    for (const [i, lesson] of LESSONS.entries()) {
      for (const [s, step] of lesson.steps.entries()) {
        await page.keyboard.press('PageDown');
        await expect(where).toHaveText(`${i + 1}/${LESSONS.length} ${lesson.title}`);
        await expect(caption).toHaveText(`Step ${s + 1} of ${lesson.steps.length}: ${step.caption}`);
      }
      expect((await app.state()).lesson).toBe(lesson.id);
      await expect.poll(async () => (await app.state()).time).toBe(lesson.steps[lesson.steps.length - 1]!.time);
    }
    await expect(page.getByRole('button', { name: 'Next ▶' })).toBeDisabled();
  });

  test('shows only the current lesson’s views, large, and everything fits at 1280×720', async ({ app, page }) => {
    await app.open();
    await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— Gimbal lock/ }).click();
    await page.keyboard.press('p');
    await expect(page.getByTestId('view-gimbal')).toBeVisible();
    await expect(page.getByTestId('view-stage')).toBeVisible();
    await expect(page.getByTestId('view-sphere')).toBeHidden();
    await expect(page.getByTestId('view-plots')).toBeHidden();
    const gimbal = await page.getByTestId('view-gimbal').boundingBox();
    expect(gimbal!.width).toBeGreaterThan(560);
    expect(gimbal!.height).toBeGreaterThan(400);
    const sizes = await page.evaluate(() => ({
      caption: parseFloat(getComputedStyle(document.querySelector('.presenter-caption')!).fontSize),
      body: parseFloat(getComputedStyle(document.documentElement).fontSize),
      headerOverflow: document.querySelector('.app-header')!.scrollWidth - document.querySelector('.app-header')!.clientWidth,
      pageOverflow: document.documentElement.scrollHeight - window.innerHeight,
    }));
    expect(sizes.caption).toBeGreaterThanOrEqual(26);
    expect(sizes.body).toBeGreaterThanOrEqual(20);
    expect(sizes.headerOverflow).toBeLessThanOrEqual(0);
    expect(sizes.pageOverflow).toBeLessThanOrEqual(0);
  });

  test.describe('on a projector at 1920×1080', () => {
    test.use({ viewport: { width: 1920, height: 1080 } });

    test('the lesson\'s task stands beside the views, legible, and "Task" hides and shows it', async ({ app, page }) => {
      await app.open();
      await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— Gimbal lock/ }).click();
      await page.keyboard.press('p');
      const task = page.getByRole('region', { name: 'Your task' });
      const toggle = page.getByRole('button', { name: 'Show the lesson\'s task beside the views' });
      await expect(toggle).toHaveAttribute('aria-pressed', 'true');
      await expect(task.getByRole('button', { name: 'Check' })).toBeInViewport();
      await expect(page.getByRole('tablist', { name: 'Panels' })).toBeHidden();
      const smallest = await task.evaluate((root) =>
        Math.min(...[...root.querySelectorAll<HTMLElement>('p, label, legend, h3, button, li')].filter((e) => e.offsetParent !== null).map((e) => parseFloat(getComputedStyle(e).fontSize))),
      );
      expect(smallest).toBeGreaterThanOrEqual(19);
      const gimbal = await page.getByTestId('view-gimbal').boundingBox();
      expect(gimbal!.width).toBeGreaterThan(600);
      await toggle.click();
      await expect(task).toBeHidden();
      await expect(toggle).toHaveAttribute('aria-pressed', 'false');
      await toggle.click();
      await expect(task).toBeVisible();
    });
  });

  test('P typed into a field is text, not a shortcut', async ({ app, page }) => {
    await app.open();
    await page.getByRole('tab', { name: 'Share' }).click();
    const field = page.getByLabel('Interpolator text');
    await field.click();
    await page.keyboard.type('PP');
    await expect(field).toHaveValue('PP');
    expect(await isPresenter(page)).toBe(false);
  });

  test('Full screen is asked for politely: granted or refused, no error', async ({ app, page }) => {
    await app.open();
    await page.keyboard.press('p');
    const button = page.getByRole('button', { name: /Full screen/ });
    await button.click();
    // Headless Chromium may grant or refuse; either way the page stays healthy (the fixture fails on errors).
    await expect(page.getByRole('group', { name: 'Presenter controls' })).toBeVisible();
    await page.getByRole('button', { name: 'Leave presenter mode' }).click();
    expect(await isPresenter(page)).toBe(false);
    // Leaving presenter mode leaves full screen (the browser's exit takes a moment when it had granted it).
    await expect.poll(() => page.evaluate(() => document.fullscreenElement === null)).toBe(true);
  });

  test('passes an axe check in presenter mode', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    await page.keyboard.press('p');
    await page.keyboard.press('PageDown');
    expect((await app.axe(['.app-header', '.presenter-caption'])).map((v) => v.id)).toEqual([]);
  });
});
