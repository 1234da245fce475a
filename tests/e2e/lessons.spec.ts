// The lessons through the UI: every lesson completed the way a student who understood it would
// (reading the question's numbers off the page, computing the answer, typing it into the
// labelled fields), the cheap moves that complete nothing, and getState().task and progress.
// Each test starts from the worker's shared page, reset (see fixtures.ts).
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { LESSONS as CATALOGUE } from './catalogue';
import { answerRight, fillAnswer, nextQuestion, SOLVERS, submit, taskRegion } from './lessonSolvers';

// The run's last long file (about 30 s of tests; the panels project's files run after the views'
// and in name order): its tests go to whichever worker is free, not all to one, so the two
// workers end together instead of one waiting for the other (a 5-minute run ended 18 s apart).
// They share nothing but the worker's page, reset between tests.
test.describe.configure({ mode: 'parallel' });

/** Every lesson of the documents folder, in teaching order (id and title from its header). */
const LESSONS = CATALOGUE.map(({ id, title }) => ({ id, title }));

const escape = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const nav = (page: Page) => page.getByRole('navigation', { name: 'Lessons' });
const lessonButton = (page: Page, title: string) => nav(page).getByRole('button', { name: new RegExp(`— ${escape(title)}( \\(done\\))?$`) });
const panel = (page: Page) => page.getByRole('tabpanel', { name: 'Lesson' });
const state = (page: Page) => page.evaluate(() => window.gimbalLab.getState());
const task = async (page: Page) => (await state(page)).task!;

/** Opens a lesson from the header and fixes its seed, so the run is repeatable. */
async function openLesson(page: Page, title: string, seed: number): Promise<void> {
  await lessonButton(page, title).click();
  await expect(lessonButton(page, title)).toHaveAttribute('aria-current', 'true');
  await page.evaluate((s) => window.gimbalLab.setScene({ seed: s }), seed);
  await expect.poll(async () => (await state(page)).seed).toBe(seed);
}


test.describe('every lesson', () => {
  test.beforeEach(async ({ app }) => app.open());
  test('the Lessons navigation has the fourteen lessons in order, named with their titles, and fits the header at 1280 px', async ({ page }) => {
    const buttons = nav(page).getByRole('button');
    await expect(buttons).toHaveCount(LESSONS.length);
    for (const [i, lesson] of LESSONS.entries()) {
      await expect(buttons.nth(i)).toHaveAccessibleName(new RegExp(`^${i + 1} .* — ${escape(lesson.title)}$`));
    }
    const fit = await page.evaluate(() => {
      const navigation = document.getElementById('lessons-nav')!;
      const header = document.querySelector('.app-header')!;
      const last = navigation.lastElementChild!.getBoundingClientRect();
      const actions = document.getElementById('header-actions')!.getBoundingClientRect();
      return { overflow: header.scrollWidth - header.clientWidth, navOverflow: navigation.scrollWidth - navigation.clientWidth, gap: actions.left - last.right };
    });
    expect(fit.overflow).toBeLessThanOrEqual(0);
    expect(fit.navOverflow).toBeLessThanOrEqual(1);
    expect(fit.gap).toBeGreaterThanOrEqual(0);
  });

  for (const [i, lesson] of LESSONS.entries()) {
    test(`lesson ${i + 1}, ${lesson.title}: the idea first, then its task, completed by predicting right`, async ({ page }) => {
      await openLesson(page, lesson.title, 4200 + i);
      await expect(panel(page).getByRole('heading', { name: lesson.title, level: 2 })).toBeVisible();
      await expect(panel(page).getByText(`Lesson ${i + 1} of ${LESSONS.length}`)).toBeVisible();
      // Teaching order: the text and its figures come before the task.
      const ideaFirst = await panel(page).evaluate((root) => {
        const idea = root.querySelector('.lesson-text-title');
        const card = root.querySelector('.lesson-task');
        return idea !== null && card !== null && (idea.compareDocumentPosition(card) & Node.DOCUMENT_POSITION_FOLLOWING) !== 0;
      });
      expect(ideaFirst).toBe(true);
      // "Go to the task" brings the question and its Check button on screen.
      await panel(page).getByRole('button', { name: 'Go to the task' }).click();
      await expect(taskRegion(page).getByRole('button', { name: 'Check' })).toBeInViewport();
      let current = await task(page);
      expect(current).toMatchObject({ lesson: lesson.id, done: false, attempt: 1, streak: 0, phase: 'asking' });
      expect(current.question.length).toBeGreaterThan(20);
      for (let round = 1; round <= current.rounds; round++) {
        const before = await state(page);
        await answerRight(page, lesson.id);
        const after = await state(page);
        expect(after.task).toMatchObject({ streak: round, phase: 'answered' });
        // The reveal: the scene now shows the result (all but the algebra lesson, which has no pose to
        // show, and the lock lesson, whose question is already asked on the rig in its pose).
        if (lesson.id !== 'quaternion-algebra' && lesson.id !== 'gimbal-lock') expect([after.keyframes, after.time]).not.toEqual([before.keyframes, before.time]);
        if (round < current.rounds) {
          expect(after.task!.done).toBe(false);
          await nextQuestion(page);
          current = await task(page);
          expect(current.attempt).toBe(round + 1);
        }
      }
      const done = await state(page);
      expect(done.task!.done).toBe(true);
      expect(done.progress).toContain(lesson.id);
      await expect(taskRegion(page).locator('.task-status')).toHaveText('✓ Done');
      await expect(lessonButton(page, lesson.title)).toHaveAccessibleName(/\(done\)$/);
    });
  }

  test('the cheap moves complete no task: playing, scrubbing, menu changes, identical keys, two keys, empty and guessed answers', async ({ page }) => {
    test.setTimeout(90_000);
    await panel(page).getByRole('button', { name: 'Reset progress' }).click();
    for (const [i, lesson] of LESSONS.entries()) {
      await openLesson(page, lesson.title, 900 + i);
      await page.evaluate(async () => {
        const lab = window.gimbalLab;
        const start = lab.getState().time;
        lab.play();
        // Playback runs on animation frames: wait for it to move the playhead, then scrub across the keys.
        while (lab.getState().time === start) await new Promise(requestAnimationFrame);
        lab.pause();
        for (const key of lab.getState().keyframes) lab.seek(key.time);
        lab.setScene({ order: 'ZXZ' });
        lab.setScene({ order: 'ZYX', frame: 'extrinsic' });
        lab.setScene({ slerpPath: 'direct' });
        lab.setScene({ compare: ['slerp', 'nlerp'] });
        lab.setScene({ keyframes: [{ time: 0, euler: [10, 20, 30] }, { time: 1, euler: [10, 20, 30] }, { time: 2, euler: [10, 20, 30] }] });
        lab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [0, 90, 0] }] });
        lab.seek(0.5);
      });
      expect(await task(page), lesson.id).toMatchObject({ done: false, phase: 'asking', attempt: 1 });
      if (i === 0) {
        // Check with nothing typed: every field says what it needs, and no attempt is spent.
        await submit(page);
        await expect(taskRegion(page).locator('.field-error:not(:empty)').first()).toBeVisible();
        expect((await task(page)).phase).toBe('asking');
      }
      // A guess: zero in every number field, the first option of every choice.
      const fields = taskRegion(page).locator('.task-input');
      for (let f = 0; f < (await fields.count()); f++) await fields.nth(f).fill('0');
      const selects = taskRegion(page).locator('select');
      for (let f = 0; f < (await selects.count()); f++) await selects.nth(f).selectOption({ index: 1 });
      const groups = taskRegion(page).locator('fieldset.task-choice');
      for (let f = 0; f < (await groups.count()); f++) await groups.nth(f).getByRole('radio').first().check();
      await submit(page);
      // A wrong first guess gets a second try; the same guess again ends the question.
      if ((await task(page)).phase === 'asking') await submit(page);
      const t = await task(page);
      expect(t.phase).toBe('answered');
      expect(t.done, `${lesson.id}: a guess completed the task`).toBe(false);
    }
    expect((await state(page)).progress).toEqual([]);
  });

  test('trying every option in turn does not complete a choice task: a right second try does not count', async ({ page }) => {
    await openLesson(page, 'No order escapes the lock', 77);
    for (let option = 1; option <= 9; option++) {
      const selects = taskRegion(page).locator('select');
      for (let f = 0; f < (await selects.count()); f++) await selects.nth(f).selectOption({ index: option });
      await submit(page);
      expect((await task(page)).done).toBe(false);
      if ((await task(page)).phase === 'asking') {
        for (let f = 0; f < (await selects.count()); f++) await selects.nth(f).selectOption({ index: (option % 6) + 1 });
        await submit(page);
        expect((await task(page)).done).toBe(false);
      }
      await nextQuestion(page);
    }
    // And the lock's combination, right but paired with a wrong value, is not right.
    await openLesson(page, 'Gimbal lock', 78);
    const fills = SOLVERS['gimbal-lock']!((await task(page)).question);
    await fillAnswer(page, [fills[0]!, { label: 'Its value', value: (fills[1] as { value: number }).value + 20 }]);
    await submit(page);
    await expect(taskRegion(page).locator('.task-feedback')).toHaveText(/^Not quite/);
    expect((await task(page)).streak).toBe(0);
  });

  test('getState().task follows a lesson through the API: answers, hints, fresh numbers, and the seed repeats a question', async ({ page }) => {
    await page.evaluate(() => window.gimbalLab.setScene({ lesson: 'tweening', seed: 11 }));
    const first = await task(page);
    expect(first).toMatchObject({ lesson: 'tweening', attempt: 1, phase: 'asking', rounds: 1 });
    await taskRegion(page).getByLabel('Ball height y').fill('0.123');
    await taskRegion(page).getByLabel('Body turned').fill('1');
    await submit(page);
    // A first wrong answer: the same question again, with the first hint, and no value given away.
    const retry = await task(page);
    expect(retry).toMatchObject({ phase: 'asking', verdict: 'retry', tries: 1, done: false, streak: 0, solution: '' });
    expect(retry.feedback).toMatch(/^Not quite.*Try this question once more/);
    await expect(taskRegion(page).getByRole('list', { name: 'Hints' }).getByRole('listitem')).toHaveCount(1);
    await expect(taskRegion(page).getByRole('button', { name: 'Check again' })).toBeVisible();
    // The second wrong answer: the worked solution of this question, then fresh numbers.
    await submit(page);
    const wrong = await task(page);
    expect(wrong).toMatchObject({ phase: 'answered', verdict: 'wrong', tries: 2, done: false });
    expect(wrong.solution).toMatch(/^Worked solution\./);
    await expect(taskRegion(page).getByLabel('Worked solution')).toContainText('Worked solution');
    await expect(taskRegion(page).getByRole('list', { name: 'Hints' }).getByRole('listitem')).toHaveCount(2);
    await nextQuestion(page);
    const second = await task(page);
    expect(second.attempt).toBe(2);
    expect(second.question).not.toBe(first.question);
    await taskRegion(page).getByRole('button', { name: 'Hint' }).click();
    await expect(taskRegion(page).getByRole('list', { name: 'Hints' }).getByRole('listitem')).toHaveCount(3);
    // The same seed asks the same first question again, through setScene and through the link;
    // it was answered in this browser, so now it is practice and cannot be farmed for the ✓.
    await page.evaluate(() => window.gimbalLab.setScene({ seed: 12 }));
    await page.evaluate(() => window.gimbalLab.setScene({ seed: 11 }));
    expect(await task(page)).toMatchObject({ question: first.question, practice: true });
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('seed=11');
    const hash = await page.evaluate(() => location.hash);
    await page.evaluate(() => window.gimbalLab.setScene({ seed: 99 }));
    // The address bar follows the scene a moment later (writes are throttled): wait for it,
    // or assigning the old link would be no change and fire no hashchange.
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('seed=99');
    await page.evaluate((h) => (location.hash = h), hash);
    await expect.poll(async () => (await task(page)).question).toBe(first.question);
  });

  test('leaving a lesson and coming back asks its open question again; Restart asks a fresh one', async ({ page }) => {
    await openLesson(page, 'Gimbal lock', 61);
    const open = (await task(page)).question;
    await lessonButton(page, 'Quaternion algebra').click();
    expect((await task(page)).lesson).toBe('quaternion-algebra');
    await lessonButton(page, 'Gimbal lock').click();
    expect(await task(page)).toMatchObject({ lesson: 'gimbal-lock', question: open, phase: 'asking' });
    await panel(page).getByRole('button', { name: 'Restart this lesson' }).click();
    expect((await task(page)).question).not.toBe(open);
  });

  test('neither a reload nor an undo brings an answered question back', async ({ page }) => {
    await openLesson(page, 'Quaternion ↔ matrix', 55);
    const answered = (await task(page)).question;
    await taskRegion(page).getByLabel('q w', { exact: true }).fill('1');
    for (const c of ['x', 'y', 'z']) await taskRegion(page).getByLabel(`q ${c}`, { exact: true }).fill('0');
    await submit(page);
    if ((await task(page)).phase === 'asking') await submit(page);
    expect((await state(page)).seed).not.toBe(55);
    // Undo takes the scene back, but the next question is still a fresh one.
    await page.keyboard.press('Control+z');
    await nextQuestion(page);
    const next = await state(page);
    expect(next.task!.question).not.toBe(answered);
    // Answer again and reload: the page opens on the question after, not on the answered one.
    const second = next.task!.question;
    await taskRegion(page).getByLabel('q w', { exact: true }).fill('1');
    for (const c of ['x', 'y', 'z']) await taskRegion(page).getByLabel(`q ${c}`, { exact: true }).fill('0');
    await submit(page);
    if ((await task(page)).phase === 'asking') await submit(page);
    await expect.poll(async () => (await state(page)).task!.phase).toBe('answered');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain(`seed=${(await state(page)).seed}`);
    await page.reload();
    await page.evaluate(() => window.gimbalLab.ready);
    const after = (await task(page)).question;
    expect([answered, second]).not.toContain(after);
  });

  test('a typed expression counts as a number; a broken one is flagged beside its field and spends no attempt', async ({ page }) => {
    await openLesson(page, 'Keyframes and tweening', 31);
    const height = taskRegion(page).getByLabel('Ball height y');
    await height.fill('sqrt(2');
    await taskRegion(page).getByLabel('Body turned').fill('45');
    await submit(page);
    await expect(height).toHaveAttribute('aria-invalid', 'true');
    await expect(taskRegion(page).getByText('“)” expected')).toBeVisible();
    expect((await task(page)).phase).toBe('asking');
    const fills = SOLVERS.tweening!((await task(page)).question);
    const y = (fills[0] as { value: number }).value;
    // The same value as an expression: y/2 written twice over.
    await height.fill(`2*(${y}/2)`);
    await expect(height).toHaveAttribute('aria-invalid', 'false');
    await taskRegion(page).getByLabel('Body turned').fill(String((fills[1] as { value: number }).value));
    await submit(page);
    await expect(taskRegion(page).locator('.task-feedback')).toHaveText(/^Right\./);
  });

  test('display formulas fit the panel, or scroll behind a visible edge', async ({ page }) => {
    for (const lesson of LESSONS) {
      await lessonButton(page, lesson.title).click();
      await expect(panel(page).locator('[aria-busy="true"]')).toHaveCount(0);
      const wide = await panel(page).evaluate((root) =>
        [...root.querySelectorAll<HTMLElement>('.lesson-math')]
          .filter((box) => box.offsetParent !== null && box.scrollWidth > box.clientWidth + 1 && !box.classList.contains('is-wide'))
          .map((box) => box.textContent?.slice(0, 40)),
      );
      expect(wide, lesson.id).toEqual([]);
    }
  });

  test('the quaternion calculator waits while its question is open, then computes i·j = k, j·i = −k, and flags a bad field beside it', async ({ page }) => {
    await lessonButton(page, 'Quaternion algebra').click();
    // While the question is open the calculator, which would answer it, is held back.
    await expect(panel(page).getByText(/This figure works out what the question asks/)).toBeVisible();
    await expect(page.getByLabel('q₁ w')).toBeHidden();
    await answerRight(page, 'quaternion-algebra');
    const calculator = page.getByRole('form', { name: 'Quaternion calculator' });
    await expect(calculator).toBeVisible();
    // KaTeX keeps each formula's TeX source in its MathML annotation.
    const tex = calculator.locator('annotation[encoding="application/x-tex"]');
    await expect(tex.nth(0)).toHaveText('q_1 q_2 = [0.000,\\ (0.000,\\ 0.000,\\ 1.000)]');
    await expect(tex.nth(1)).toHaveText('q_2 q_1 = [0.000,\\ (0.000,\\ 0.000,\\ -1.000)]');
    const w = page.getByLabel('q₁ w');
    await w.fill('abc');
    await expect(w).toHaveAttribute('aria-invalid', 'true');
    await expect(calculator.locator('#calc-q1-error')).toContainText('w must be a number');
    await w.fill('0');
    await expect(w).toHaveAttribute('aria-invalid', 'false');
  });

  test('step buttons move the playhead to each step of the lesson', async ({ page }) => {
    await lessonButton(page, 'Gimbal lock').click();
    const steps = panel(page).getByRole('region', { name: 'Steps' }).getByRole('button');
    await expect(steps).toHaveCount(3);
    await steps.nth(2).click();
    await expect.poll(async () => (await state(page)).time).toBe(2);
    await expect(steps.nth(2)).toHaveAttribute('aria-current', 'step');
  });

  test('a preset never loses my scene: "Back to my scene" and Undo both bring it back, and the question stays', async ({ page }) => {
    const mine = { lesson: '', keyframes: [{ time: 0, euler: [10, 20, 30] as [number, number, number] }, { time: 3, euler: [40, 50, 60] as [number, number, number] }] };
    await page.evaluate((scene) => window.gimbalLab.setScene(scene), mine);
    await lessonButton(page, 'Gimbal lock').click();
    // The lesson's scene: its question's pose on the rig.
    expect((await state(page)).keyframes.map((k) => k.euler)).not.toEqual([[10, 20, 30], [40, 50, 60]]);
    const question = (await task(page)).question;
    await panel(page).getByRole('button', { name: 'Back to my scene' }).click();
    const back = await state(page);
    expect(back.keyframes.map((k) => k.euler)).toEqual([[10, 20, 30], [40, 50, 60]]);
    expect(back.lesson).toBe('gimbal-lock');
    expect(back.task!.question).toBe(question);
    await expect(panel(page).getByRole('button', { name: 'Back to my scene' })).toBeHidden();
    await lessonButton(page, 'Quaternion algebra').click();
    expect((await state(page)).keyframes).toHaveLength(4);
    await page.keyboard.press('Control+z');
    expect((await state(page)).keyframes.map((k) => k.euler)).toEqual([[10, 20, 30], [40, 50, 60]]);
  });
});

test.describe('lesson progress', () => {
  test('survives a reload and can be reset', async ({ app, page }) => {
    await app.open();
    await lessonButton(page, 'Keyframes and tweening').click();
    await answerRight(page, 'tweening');
    await page.reload();
    await page.evaluate(() => window.gimbalLab.ready);
    await expect(lessonButton(page, 'Keyframes and tweening')).toHaveAccessibleName(/\(done\)$/);
    await expect(panel(page).getByText(`1 of ${LESSONS.length} lessons done`)).toBeVisible();
    expect((await app.state()).progress).toEqual(['tweening']);
    await panel(page).getByRole('button', { name: 'Reset progress' }).click();
    await expect(panel(page).getByText(`0 of ${LESSONS.length} lessons done`)).toBeVisible();
    await expect(lessonButton(page, 'Keyframes and tweening')).not.toHaveAccessibleName(/\(done\)/);
  });

  test.describe('at start-up', () => {
    // What start-up makes of stored progress is the subject: a page of its own, storage set before it loads.
    test.use({ freshPage: true });
    test('corrupt progress in storage counts as fresh progress', async ({ app, page }) => {
      await page.addInitScript(() => localStorage.setItem('gimbal-lab.progress.v1', '{"version":1,"done":[1,2,'));
      await app.open();
      await expect(panel(page).getByText(`0 of ${LESSONS.length} lessons done`)).toBeVisible();
      expect((await app.state()).progress).toEqual([]);
    });
  });
});
