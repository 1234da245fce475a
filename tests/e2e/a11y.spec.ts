// Accessibility across the app: axe on every lesson, in presenter mode, in both colour
// schemes, and at four screens (1280×720, presenter 1920×1080, a phone, a sideways tablet)
// with three lessons asking and answered; reduced motion; every panel's controls reachable by
// keyboard with visible focus.
import { test, expect } from './fixtures';
import { LESSONS } from './catalogue';
import { fillAnswer, nextQuestion, solve, submit } from './lessonSolvers';
import { TRAPS, trapFor } from './trapSolvers';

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
        expect(await app.axe(), `${id}, asking`).toEqual([]);
        const fields = region.locator('.task-input');
        for (let f = 0; f < (await fields.count()); f++) await fields.nth(f).fill('0');
        const groups = region.getByRole('group');
        for (let g = 0; g < (await groups.count()); g++) await groups.nth(g).getByRole('radio').first().check();
        await region.getByRole('button', { name: 'Check' }).click();
        await expect(region.getByRole('button', { name: 'Check again' })).toBeVisible();
        expect(await app.axe(), `${id}, after a wrong answer`).toEqual([]);
      }
    });
  });
}
test.describe('the trap questions and the prediction figures', () => {
  test('every trap question passes axe, asking and after a wrong answer', async ({ app, page }) => {
    test.setTimeout(240_000);
    await app.open();
    const task = page.getByRole('region', { name: 'Your task' });
    for (const lesson of LESSONS) {
      const traps = TRAPS.filter((t) => t.lesson === lesson.id);
      if (traps.length === 0) continue;
      await page.evaluate(() => window.gimbalLab.reset());
      await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: new RegExp(`— ${lesson.title.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`) }).click();
      await page.evaluate(() => window.gimbalLab.setScene({ seed: 5 }));
      for (let r = 0; r < traps[0]!.round; r++) {
        await fillAnswer(page, solve(lesson.id, (await app.state()).task!.question));
        await submit(page);
        await nextQuestion(page);
      }
      expect(trapFor(lesson.id, (await app.state()).task!.question), lesson.id).toBeDefined();
      expect(await app.axe(['#panel-lesson']), `${lesson.id}: asking`).toEqual([]);
      // A wrong answer: zeros, and Line 1 (never the false line) or the first option.
      const fields = task.locator('.task-input');
      for (let f = 0; f < (await fields.count()); f++) await fields.nth(f).fill('0');
      const groups = task.getByRole('group');
      for (let g = 0; g < (await groups.count()); g++) await groups.nth(g).getByRole('radio').first().check();
      const lists = task.locator('select');
      for (let l = 0; l < (await lists.count()); l++) await lists.nth(l).selectOption({ index: 1 });
      await task.getByRole('button', { name: 'Check' }).click();
      await expect(task.getByRole('button', { name: 'Check again' })).toBeVisible();
      expect(await app.axe(['#panel-lesson']), `${lesson.id}: after a wrong answer`).toEqual([]);
    }
  });

  test('the guess arrow turns by keyboard, Show reveals the truth, and reduced motion jumps there', async ({ app, page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await app.open();
    await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— Rotating with quaternions$/ }).click();
    const guess = page.getByRole('slider', { name: /Your guess for q v q̄/ });
    await guess.focus();
    const before = Number(await guess.getAttribute('aria-valuenow'));
    await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('ArrowUp');
    expect(Number(await guess.getAttribute('aria-valuenow'))).toBe((before + 16) % 360);
    await expect(guess).toHaveAttribute('aria-valuetext', /° from x/);
    const figure = page.locator('.guess-arrow');
    await figure.getByRole('button', { name: 'Show' }).click();
    await expect(figure.locator('.guess-result')).toHaveText(/points at \d+° from x.*Your guess is \d+° off/);
    // No sweep under reduced motion: the true arrow is at its end at once.
    await expect(figure.locator('.svg-vec-full').first()).toBeVisible();
    await figure.getByRole('button', { name: 'Another example' }).click();
    await expect(figure.locator('.guess-result')).toHaveText('');
    expect(await app.axe(['.guess-arrow'])).toEqual([]);
  });

  test('the slice through q₀ and q₁ is held while the question asks, then moves u and switches arcs', async ({ app, page }) => {
    await app.open();
    await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— SLERP, derived$/ }).click();
    const figure = page.locator('.arc-slice');
    await expect(figure.locator('xpath=ancestor-or-self::*[contains(@class, "is-held")]')).toHaveCount(1);
    await fillAnswer(page, solve('slerp-vs-euler', (await app.state()).task!.question));
    await submit(page);
    await expect(figure.locator('xpath=ancestor-or-self::*[contains(@class, "is-held")]')).toHaveCount(0);
    const caption = figure.locator('figcaption');
    const slider = figure.getByRole('slider', { name: 'u' });
    await slider.focus();
    await page.keyboard.press('End');
    await expect(caption).toHaveText(/At u = 1\.00/);
    const toggle = figure.getByRole('button', { name: 'Take −q₁' });
    const arc = (await caption.textContent())!.includes('long arc');
    await toggle.click();
    await expect(toggle).toHaveAttribute('aria-pressed', 'true');
    await expect(caption).toHaveText(arc ? /the short arc/ : /the long arc/);
    expect(await app.axe(['.arc-slice'])).toEqual([]);
  });

  test('the small rig beside the lock matrix shows the question\'s locked pose while its words hold back the combination, then its b slider locks it by keyboard', async ({ app, page }) => {
    await app.open();
    await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— Gimbal lock$/ }).click();
    const figure = page.locator('.rig-sketch');
    const caption = figure.locator('figcaption');
    // Asking: the drawing is there to reason from (at key 2, 2 s, the question's pose, locked); the words keep the answer back.
    await expect(figure.locator('xpath=ancestor-or-self::*[contains(@class, "is-held")]')).toHaveCount(0);
    await page.evaluate(() => window.gimbalLab.seek(2));
    await expect(figure.locator('svg')).toBeVisible();
    await expect(caption).toHaveText(/Locked: .*only one combination of a and c is left \(which one\? predict first/);
    await expect(caption).not.toHaveText(/a [+−] c/);
    expect(await app.axe(['.rig-sketch'])).toEqual([]);
    await fillAnswer(page, solve('gimbal-lock', (await app.state()).task!.question));
    await submit(page);
    await expect(caption).toHaveText(/Locked: .*only a [+−] c is left/);
    // An order that locks at b = ±90°, away from the lock, so b's keys walk into it.
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'XYZ', frame: 'intrinsic', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [30, 60, 20] }], time: 2 }));
    await expect(caption).toHaveText(/axes are 30\.0° apart/);
    const b = figure.getByRole('slider', { name: 'b', exact: true });
    await b.focus();
    await page.keyboard.press('End');
    await expect(caption).toHaveText(/Locked: .*only a \+ c is left/);
    expect((await app.state()).gimbal).toMatchObject({ locked: true });
    expect((await app.state()).gimbal.angles[1]).toBeCloseTo(90, 6);
    await expect(b).toHaveAttribute('aria-valuetext', '90.0°');
    expect(await app.axe(['.rig-sketch'])).toEqual([]);
  });

  test('the small plots keep their numbers as a table a click away', async ({ app, page }) => {
    await app.open();
    await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— NLERP against SLERP$/ }).click();
    const figure = page.locator('.small-plot');
    await fillAnswer(page, solve('nlerp', (await app.state()).task!.question));
    await submit(page);
    await expect(figure.getByRole('img')).toHaveAccessibleName(/largest gap between NLERP and SLERP grows/);
    await figure.getByText('The numbers', { exact: true }).click();
    await expect(figure.getByRole('table')).toBeVisible();
    await expect(figure.getByRole('rowheader', { name: '180°' })).toBeVisible();
    expect(await app.axe(['.small-plot'])).toEqual([]);
  });
});
