// On a phone the header's lessons fold into a menu, each lesson named by its title. A lesson
// opened there reads under its view, which stays pinned at the top; its task and, after Check,
// its verdict come into sight below the view. A tablet held sideways keeps the lesson beside
// its view.
import { test, expect } from './fixtures';
import { fillAnswer, SOLVERS } from './lessonSolvers';
import { scrollRest, swipe } from './touchInput';

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true });

test('the Lessons menu names each lesson by its title', async ({ app, page }) => {
  await app.open();
  await page.getByRole('button', { name: 'Lessons', exact: true }).click();
  const nav = page.getByRole('navigation', { name: 'Lessons' });
  const lock = nav.getByRole('button', { name: /— Gimbal lock$/ });
  await expect(lock).toBeVisible();
  await expect(lock).toContainText('Gimbal lock');
  await expect(nav.getByRole('button', { name: /— Quaternion algebra$/ })).toContainText('Quaternion algebra');
  await lock.click();
  expect((await app.state()).lesson).toBe('gimbal-lock');
});

test.describe(() => {
  // The link is the subject: a page of its own.
  test.use({ freshPage: true });
  test('a link that cannot be opened says why in a notice as wide as the phone allows, inside the window', async ({ app, page }) => {
    await app.open('v=1&keys=%%%');
    const notice = page.getByRole('alert').filter({ hasText: 'could not be opened' });
    await expect(notice).toBeVisible();
    const box = (await notice.boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(390);
    expect(box.width).toBeGreaterThan(300);
    expect(box.height).toBeLessThan(300);
  });
});

test('a figure held while a question asks folds to its note on a phone, and comes back after Check', async ({ app, page }) => {
  await app.open();
  await page.evaluate(() => window.gimbalLab.setScene({ lesson: 'slerp-vs-euler' }));
  const held = page.locator('#panel-lesson .lesson-widget.is-held').first();
  await expect(held).toBeVisible();
  await expect(held.locator('.widget-held-note')).toBeVisible();
  expect((await held.boundingBox())!.height).toBeLessThan(120);
  await fillAnswer(page, SOLVERS['slerp-vs-euler']!((await app.state()).task!.question));
  await page.getByRole('region', { name: 'Your task' }).getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('#panel-lesson .lesson-widget.is-held')).toHaveCount(0);
});

/** The part of `box` inside the window, as a fraction of its height (1: all of it). */
function shownFraction(box: { y: number; height: number }, top = 0, bottom = 844): number {
  return Math.max(0, Math.min(box.y + box.height, bottom) - Math.max(box.y, top)) / box.height;
}

test('a lesson opened on a phone shows its text under its view; the task and the verdict come into sight below the pinned view', async ({ app, page }) => {
  await app.open();
  await page.getByRole('button', { name: 'Lessons', exact: true }).tap();
  await page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: /— Gimbal lock$/ }).tap();
  const rig = page.getByTestId('view-gimbal');
  const title = page.getByRole('heading', { name: 'Gimbal lock', level: 2 });
  // Opened: the lesson's view and its title and first words on the first screen, no scrolling.
  await expect(rig).toBeVisible();
  await expect.poll(async () => shownFraction((await rig.boundingBox())!)).toBe(1);
  const heading = (await title.boundingBox())!;
  expect(heading.y + heading.height).toBeLessThan(844 - 60);
  expect(heading.y).toBeGreaterThan((await rig.boundingBox())!.y);

  // Read on: a swipe up on the view itself scrolls the page (the rig stays as it was), and the
  // text goes on under the view, which stays on screen at the top.
  const box = (await rig.boundingBox())!;
  const pose = (await app.state()).keyframes;
  const cdp = await page.context().newCDPSession(page);
  await swipe(cdp, { x: box.x + box.width * 0.6, y: box.y + box.height * 0.8 }, { x: box.x + box.width * 0.6, y: box.y + box.height * 0.2 });
  await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(100);
  expect((await app.state()).keyframes).toEqual(pose);
  // Then a swipe on the text below the view.
  await expect.poll(async () => shownFraction((await rig.boundingBox())!)).toBe(1);
  const after = await page.evaluate(() => scrollY);
  await swipe(cdp, { x: 200, y: 820 }, { x: 200, y: 470 });
  await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(after + 200);
  const pinned = (await rig.boundingBox())!;
  expect(pinned.y).toBeGreaterThanOrEqual(0);
  expect(pinned.height).toBeGreaterThan(300);
  const below = pinned.y + pinned.height;

  // The task: its question in sight below the view (tapped once the page has come to rest).
  await scrollRest(page);
  await page.getByRole('button', { name: 'Go to the task' }).tap();
  const task = page.getByRole('region', { name: 'Your task' });
  const question = task.locator('.task-question');
  await expect.poll(async () => shownFraction((await question.boundingBox())!, below)).toBeGreaterThan(0.99);

  // Answered (computed from the question's words), checked: the verdict in sight, and the view too.
  const text = (await question.innerText()).replace(/\s+/g, ' ');
  await fillAnswer(page, SOLVERS['gimbal-lock']!(text));
  await task.getByRole('button', { name: 'Check' }).tap();
  const verdict = task.locator('.task-feedback');
  await expect(verdict).toHaveText(/^Right\./);
  await expect.poll(async () => shownFraction((await verdict.boundingBox())!, below)).toBe(1);
  expect(shownFraction((await rig.boundingBox())!)).toBe(1);
  // The rig now shows what the question asked for.
  await expect(rig).toHaveAttribute('aria-label', /lock/i);
});

for (const viewport of [{ width: 1024, height: 768 }, { width: 1180, height: 820 }]) {
  test.describe(`a tablet held sideways (${viewport.width}×${viewport.height})`, () => {
    test.use({ viewport, hasTouch: true });

    test('keeps the lesson and its view on screen together', async ({ app, page }) => {
      await app.open();
      await page.evaluate(() => window.gimbalLab.setScene({ lesson: 'slerp-vs-euler' }));
      const inWindow = async (locator: ReturnType<typeof page.locator>) => {
        const box = (await locator.boundingBox())!;
        return box.x >= 0 && box.y >= 0 && box.x + box.width <= viewport.width + 0.5 && box.y + box.height <= viewport.height + 0.5;
      };
      await expect(page.getByRole('heading', { name: 'SLERP, derived', level: 2 })).toBeInViewport();
      expect(await inWindow(page.locator('#panel-lesson'))).toBe(true);
      const view = page.getByTestId('view-stage');
      await expect(view).toBeVisible();
      expect(await inWindow(view)).toBe(true);
      expect((await view.boundingBox())!.height).toBeGreaterThan(280);
      // The task is reached inside the panel: the view stays where it is.
      await page.getByRole('button', { name: 'Go to the task' }).click();
      await expect(page.getByRole('region', { name: 'Your task' }).locator('.task-question')).toBeInViewport();
      expect(await inWindow(view)).toBe(true);
      expect(await page.evaluate(() => scrollY)).toBe(0);
    });
  });
}
