// Predict, then see: while a question is open nothing on the page answers it, even after the
// student has put the question's numbers into the lab. For every lesson, a copier sets the lab
// up as the old hints said (labSetups.ts), reads everything the page says on every tab, finds no
// number that answers the question, types the closest it could read, and does not get it right;
// once the question is answered the same displays show the value again (so the check can fail).
// Reasoning from the question text alone completes every task: lessons.spec.ts.
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { LESSONS } from '../../src/lessons/catalogue';
import { harvest, LAB_SETUPS } from './labSetups';
import { fillAnswer, numbers, SOLVERS, submit, taskRegion, type Fill } from './lessonSolvers';

/** Lessons whose answer a display states once the question is answered (the held values come back). */
const REVEAL_SHOWS = new Set(['euler-order', 'gimbal-lock', 'axis-angle', 'composition', 'double-cover', 'quaternion-rotation']);
const SEEDS = [7, 1234];
/** Answers in a unit of their own: only a number shown in that unit gives them away (an angle is not a speed). */
const UNITS: Record<string, string> = { 'several-keys': '°/s' };
const TABS = ['Rig', 'Keyframes', 'Readouts', 'Lesson'] as const;

/** How close a number on the page must be to an answer to give it away (the panels round to these). */
const giveaway = (answer: number) => (Math.abs(answer) < 2 ? 0.0011 : 0.051);

/**
 * The answers the page gives away, each with the words around it. Numbers in the question and
 * in the lesson's prose (`allowed`: its worked examples) are not the app answering.
 */
/**
 * The numbers the page shows that are values (numbers followed by × are the speed picker's
 * factors, and K6 is a key's name), in `unit` when one is given, each with the words around it.
 */
function shownNumbers(text: string, unit = ''): { value: number; context: string }[] {
  const plain = text.replace(/−/g, '-');
  return [...plain.matchAll(/(?<![A-Za-z\d.])-?\d+(?:\.\d+)?(?!\d|\.\d|×)/g)]
    .filter((m) => !unit || plain.startsWith(unit, m.index! + m[0].length))
    .map((m) => ({ value: Number(m[0]), context: plain.slice(Math.max(0, m.index! - 50), m.index! + 20).replace(/\s+/g, ' ') }));
}

function leaks(text: string, allowed: string, fills: readonly Fill[], unit = ''): string[] {
  const inQuestion = new Set(numbers(allowed));
  const shown = shownNumbers(text, unit).filter((n) => !inQuestion.has(n.value));
  const found: string[] = [];
  for (const fill of fills) {
    if (!('value' in fill) || Math.abs(fill.value) < 0.01) continue;
    const hit = shown.find((n) => Math.abs(n.value - fill.value) <= giveaway(fill.value));
    if (hit) found.push(`${fill.label} = ${fill.value} shown in "${hit.context}"`);
  }
  return found;
}

/** Everything on every tab, after the lab has been set up; the key editor with key 2 selected. */
async function readEverything(page: Page): Promise<string> {
  // The views draw (and label) the new scene on their next frames: wait for two of them.
  await page.evaluate(async () => {
    const start = window.gimbalLab.stats().framesRendered;
    const deadline = performance.now() + 3000;
    while (window.gimbalLab.stats().framesRendered < start + 2 && performance.now() < deadline) await new Promise(requestAnimationFrame);
  });
  const parts: string[] = [];
  for (const tab of TABS) {
    await page.getByRole('tab', { name: tab, exact: true }).click();
    if (tab === 'Keyframes') await page.locator('#ke-key-1').click();
    // Readouts typeset on the next animation frames (and KaTeX may still be loading).
    if (tab === 'Readouts') await expect(page.locator('.readout-formula').first()).not.toBeEmpty();
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    parts.push(await harvest(page));
  }
  return parts.join('\n');
}

test.describe('while a question is open, nothing on screen answers it', () => {
  test.beforeEach(async ({ app }) => app.open());

  for (const lesson of LESSONS) {
    test(`${lesson.id}: a copier who sets the question up in the lab reads no answer, and does not get it right`, async ({ page }) => {
      test.setTimeout(120_000);
      for (const seed of SEEDS) {
        await page.evaluate(() => window.gimbalLab.reset());
        await page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: new RegExp(`— ${lesson.title.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`) }).click();
        await page.evaluate((s) => window.gimbalLab.setScene({ seed: s }), seed);
        const { question } = (await page.evaluate(() => window.gimbalLab.getState().task))!;
        const fills = SOLVERS[lesson.id]!(question);
        for (const scene of LAB_SETUPS[lesson.id]!(question)) await page.evaluate((s) => window.gimbalLab.setScene(s), scene);
        const text = await readEverything(page);
        const prose = await page.locator('.lesson-body').evaluate((body) =>
          [...body.children].filter((e) => !e.classList.contains('lesson-widget')).map((e) => `${(e as HTMLElement).innerText} ${[...e.querySelectorAll('annotation')].map((a) => a.textContent).join(' ')}`).join('\n'),
        );
        // The times the copier gave its own keys and playhead are its numbers, not the app's.
        const times = LAB_SETUPS[lesson.id]!(question).flatMap((scene) => [scene.time ?? 0, ...(scene.keyframes ?? []).map((k) => k.time)]);
        const allowed = `${question}\n${prose}\n${times.join(' ')}`;
        expect(leaks(text, allowed, fills, UNITS[lesson.id]), `${lesson.id}, seed ${seed}`).toEqual([]);

        // The copier types the closest numbers the app showed (not the question's own, which it
        // did not need the app for), and the right choices, as a lucky guess would.
        const given = new Set(numbers(allowed));
        const shown = shownNumbers(text, UNITS[lesson.id]).map((n) => n.value).filter((n) => !given.has(n));
        const copied = fills.map((f) => ('value' in f ? { label: f.label, value: shown.reduce((a, b) => (Math.abs(b - f.value) < Math.abs(a - f.value) ? b : a), 0) } : f));
        const numeric = fills.some((f) => 'value' in f && Math.abs(f.value) >= 0.01);
        // (A task of choices only gives a copier no number to copy: the leak check above is its test.)
        if (!numeric) continue;
        await page.getByRole('tab', { name: 'Lesson', exact: true }).click();
        await fillAnswer(page, copied);
        await submit(page);
        expect((await page.evaluate(() => window.gimbalLab.getState().task))!.verdict, `${lesson.id}, seed ${seed}`).not.toBe('right');
        await submit(page);
        expect((await page.evaluate(() => window.gimbalLab.getState().task))!).toMatchObject({ phase: 'answered', done: false });

        // Answered: the held displays give their values again (this check could fail).
        // (Only where the answer has a number of its own: some answers are the question's numbers rearranged.)
        const own = fills.some((f) => 'value' in f && Math.abs(f.value) >= 0.01 && ![...given].some((n) => Math.abs(n - f.value) <= giveaway(f.value)));
        if (REVEAL_SHOWS.has(lesson.id) && own) {
          for (const scene of LAB_SETUPS[lesson.id]!(question)) await page.evaluate((s) => window.gimbalLab.setScene(s), scene);
          expect(leaks(await readEverything(page), allowed, fills).length, `${lesson.id}: after the answer`).toBeGreaterThan(0);
        }
      }
      await expect(taskRegion(page)).toBeVisible();
    });
  }
});
