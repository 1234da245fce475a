// Accessibility of the lessons' questions and figures: axe on every trap question, asking and
// after a wrong answer, and on each kind of prediction figure (the guess arrow, the arc slice,
// the small rig, the small plots), each also used by keyboard. They live in the lesson panel,
// so this spec runs in the panels project, without the 3D views (playwright.config.ts);
// a11y.spec.ts checks the whole page, views included.
import { test, expect, outsideTaskCard, TASK_CARD } from './fixtures';
import { LESSONS } from './catalogue';
import { fillAnswer, nextQuestion, solve, submit } from './lessonSolvers';
import { TRAPS, trapFor } from './trapSolvers';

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
      await page.evaluate(() => window.gimbalLab.settled());
      expect(await app.axe(['#panel-lesson']), `${lesson.id}: asking`).toEqual([]);
      const rest = await outsideTaskCard(page, '#panel-lesson');
      // A wrong answer: zeros, and Line 1 (never the false line) or the first option.
      const fields = task.locator('.task-input');
      for (let f = 0; f < (await fields.count()); f++) await fields.nth(f).fill('0');
      const groups = task.getByRole('group');
      for (let g = 0; g < (await groups.count()); g++) await groups.nth(g).getByRole('radio').first().check();
      const lists = task.locator('select');
      for (let l = 0; l < (await lists.count()); l++) await lists.nth(l).selectOption({ index: 1 });
      await task.getByRole('button', { name: 'Check' }).click();
      await expect(task.getByRole('button', { name: 'Check again' })).toBeVisible();
      // A first wrong answer changes the task card alone (the rest of the panel was checked asking).
      expect(await outsideTaskCard(page, '#panel-lesson'), `${lesson.id}: a wrong answer changes only the task card`).toBe(rest);
      expect(await app.axe([TASK_CARD]), `${lesson.id}: after a wrong answer`).toEqual([]);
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
