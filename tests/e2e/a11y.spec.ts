// Accessibility across the app: axe on every lesson, in presenter mode, in both colour
// schemes, and at four screens (1280×720, presenter 1920×1080, a phone, a sideways tablet)
// with three lessons asking and answered; reduced motion; every panel's controls reachable by
// keyboard with visible focus. The lessons' trap questions and figures: a11y-figures.spec.ts.
import { test, expect, outsideTaskCard, TASK_CARD } from './fixtures';
import { LESSONS } from './catalogue';

const LESSON_COUNT = LESSONS.length;

test.describe('axe finds no violations', () => {
  test('in every lesson, asking and after an answer (with its verdict and hints)', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    const nav = page.getByRole('navigation', { name: /Lessons/ });
    const task = page.getByRole('region', { name: 'Your task' });
    for (const [i, lesson] of LESSONS.entries()) {
      await nav.getByRole('button').nth(i).click();
      await expect.poll(async () => (await app.state()).lesson).toBe(lesson.id);
      await expect(page.locator('#panel-lesson [aria-busy="true"]')).toHaveCount(0);
      expect(await app.axe(['#lessons-nav', '#panel-lesson']), lesson.id).toEqual([]);
    }
    // A question answered wrong twice: verdicts, hints, the worked solution, the locked fields and "Next question".
    const fields = task.locator('.task-input');
    for (let f = 0; f < (await fields.count()); f++) await fields.nth(f).fill('0');
    const groups = task.getByRole('group');
    for (let g = 0; g < (await groups.count()); g++) await groups.nth(g).getByRole('radio').first().check();
    await task.getByRole('button', { name: 'Check' }).click();
    // A first wrong answer: the same question again, with its verdict and a hint.
    await expect(task.getByRole('button', { name: 'Check again' })).toBeVisible();
    expect(await app.axe()).toEqual([]);
    // The second: the worked solution and "Next question".
    await task.getByRole('button', { name: 'Check again' }).click();
    await expect(task.getByRole('button', { name: 'Next question' })).toBeVisible();
    await expect(task.getByLabel('Worked solution')).toBeVisible();
    expect(await app.axe()).toEqual([]);
  });

  test('in presenter mode', async ({ app, page }) => {
    await app.open();
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    await expect(page.locator('html')).toHaveClass(/presenter/);
    expect(await app.axe()).toEqual([]);
  });

  for (const colorScheme of ['light', 'dark'] as const) {
    test(`in the ${colorScheme} colour scheme, with every panel tab`, async ({ app, page }) => {
      await page.emulateMedia({ colorScheme });
      await app.open();
      const tabs = page.getByRole('tablist', { name: 'Panels' }).getByRole('tab');
      const count = await tabs.count();
      for (let i = 0; i < count; i++) {
        await tabs.nth(i).click();
        expect(await app.axe(), `tab ${await tabs.nth(i).textContent()}`).toEqual([]);
      }
    });
  }
});

test('the axe check can fail: a planted button without a name and text too faint are found and named', async ({ app, page }) => {
  await app.open();
  await page.evaluate(() => {
    const fixture = document.createElement('div');
    fixture.id = 'axe-fixture';
    const button = document.createElement('button');
    button.id = 'axe-unnamed';
    const faint = Object.assign(document.createElement('p'), { id: 'axe-faint', textContent: 'words too faint to read' });
    faint.style.cssText = 'color: #777; background: #666;';
    fixture.append(button, faint);
    document.querySelector('.tab-panel:not([hidden])')!.prepend(fixture);
  });
  const found = await app.axe();
  expect(found.map((v) => v.id).sort()).toEqual(['button-name', 'color-contrast']);
  expect(JSON.stringify(found.map((v) => v.nodes.map((n) => n.target)))).toMatch(/#axe-unnamed.*#axe-faint|#axe-faint.*#axe-unnamed/);
  // The planted elements are the test's, not the app's: reset() does not know them.
  await page.evaluate(() => document.getElementById('axe-fixture')!.remove());
});

test('with reduced motion nothing plays by itself', async ({ app, page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await app.open();
  const nav = page.getByRole('navigation', { name: /Lessons/ });
  for (let n = 1; n <= LESSON_COUNT; n++) {
    await nav.getByRole('button').nth(n - 1).click();
    expect((await app.state()).playing).toBe(false);
  }
});

test('Tab reaches every control, each with an accessible name and a visible focus ring', async ({ app, page }) => {
  await app.open();
  const seen = new Set<string>();
  for (let i = 0; i < 80; i++) {
    await page.keyboard.press('Tab');
    const info = await page.evaluate(() => {
      const el = document.activeElement as HTMLElement | null;
      if (!el || el === document.body) return null;
      const style = getComputedStyle(el);
      const rect = el.getBoundingClientRect();
      return {
        key: `${el.tagName}#${el.id}.${el.className}:${el.textContent?.slice(0, 20)}`,
        visibleFocus: style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) >= 2,
        onScreen: rect.width > 0 && rect.height > 0,
      };
    });
    if (!info) continue;
    if (seen.has(info.key)) break;
    seen.add(info.key);
    expect(info.visibleFocus, `focus ring on ${info.key}`).toBe(true);
    expect(info.onScreen, `${info.key} is visible when focused`).toBe(true);
  }
  expect(seen.size).toBeGreaterThan(15);
});

/** The screens axe checks, each with three lessons asking and answered: a desktop, presenter mode, a phone and a tablet held sideways. */
const SCREENS = [
  { name: 'a desktop (1280×720)', viewport: { width: 1280, height: 720 }, touch: false, presenter: false },
  { name: 'presenter mode (1920×1080)', viewport: { width: 1920, height: 1080 }, touch: false, presenter: true },
  { name: 'a phone (390×844)', viewport: { width: 390, height: 844 }, touch: true, presenter: false },
  { name: 'a tablet held sideways (1024×768)', viewport: { width: 1024, height: 768 }, touch: true, presenter: false },
] as const;

for (const screen of SCREENS) {
  test.describe(`axe finds no violations on ${screen.name}`, () => {
    test.use({ viewport: screen.viewport, hasTouch: screen.touch });

    test('in three lessons, asking and after a wrong answer', async ({ app, page }) => {
      test.setTimeout(150_000);
      await app.open();
      if (screen.presenter) {
        await page.getByRole('button', { name: 'Presenter mode' }).click();
        await expect(page.locator('html')).toHaveClass(/presenter/);
      }
      for (const id of ['gimbal-lock', 'slerp-vs-euler', 'double-cover']) {
        await page.evaluate((lesson) => window.gimbalLab.setScene({ lesson }), id);
        if (screen.presenter) {
          const task = page.getByRole('button', { name: /task beside the views/ });
          if ((await task.getAttribute('aria-pressed')) !== 'true') await task.click();
        }
        const region = page.getByRole('region', { name: 'Your task' });
        await expect(region).toBeVisible();
        // The views have drawn the lesson's scene and said it (their words come once it settles).
        await page.evaluate(() => window.gimbalLab.settled({ wordsNow: true }));
        expect(await app.axe(), `${id}, asking`).toEqual([]);
        const rest = await outsideTaskCard(page);
        const fields = region.locator('.task-input');
        for (let f = 0; f < (await fields.count()); f++) await fields.nth(f).fill('0');
        const groups = region.getByRole('group');
        for (let g = 0; g < (await groups.count()); g++) await groups.nth(g).getByRole('radio').first().check();
        await region.getByRole('button', { name: 'Check' }).click();
        await expect(region.getByRole('button', { name: 'Check again' })).toBeVisible();
        // A first wrong answer changes the task card alone (the rest of the page was checked asking).
        expect(await outsideTaskCard(page), `${id}: a wrong answer changes only the task card`).toBe(rest);
        expect(await app.axe([TASK_CARD]), `${id}, after a wrong answer`).toEqual([]);
      }
    });
  });
}
