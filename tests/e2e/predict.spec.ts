// Predict, then see: while a question is open nothing on the page answers it, even after the
// student has put the question's numbers into the lab. For every lesson, a copier sets the lab
// up as the old hints said (labSetups.ts), reads everything the page says on every tab, finds no
// number that answers the question, types the closest it could read, and does not get it right;
// once the question is answered the same displays show the value again (so the check can fail).
// Reasoning from the question text alone completes every task: lessons.spec.ts.
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { LESSONS } from './catalogue';
import { labSetup, readTabs, type Read } from './labSetups';
import { fillAnswer, nextQuestion, numbers, solve, submit, taskRegion, type Fill } from './lessonSolvers';
import { TRAPS } from './trapSolvers';

/** Lessons whose answer a display states once the question is answered (the held values come back). */
const REVEAL_SHOWS = new Set(['euler-order', 'gimbal-lock', 'axis-angle', 'composition', 'double-cover', 'quaternion-rotation']);
const SEEDS = [7, 1234];
/** Trap questions whose answer the plots state once it is answered (the path lengths are the reveal). */
const TRAP_REVEAL_SHOWS = new Set(['the Euler detour']);
const TABS = ['Rig', 'Keyframes', 'Readouts', 'Lesson'] as const;

/**
 * Answers that are rates. The copier reads every number the page shows, in any unit (a table
 * cell without one, °/s, an angle), so a display that says the answer in another form is caught;
 * but beside the answer the page shows angles, and one of them may equal it by chance (b = 70°
 * beside a change of 70°/s). A number that gives a rate away is one that follows the rate: so the
 * copier also sets up the same question with every duration doubled, and a number counts only
 * when, in that lab, the page also shows the halved answer. An angle stays where it was.
 */
const RATE_TWINS: Record<string, (question: string) => string> = {
  'several-keys': (question) => question.replace(/ in ([\d.]+) s\b/g, (_, seconds: string) => ` in ${Number(seconds) * 2} s`),
};

/** How close a number on the page must be to an answer to give it away (the panels round to these). */
const giveaway = (answer: number) => (Math.abs(answer) < 2 ? 0.0011 : 0.051);

/**
 * The answers the page gives away, each with the words around it. Numbers in the question and
 * in the lesson's prose (`allowed`: its worked examples) are not the app answering.
 */
/**
 * The numbers the page shows that are values (numbers followed by × are the speed picker's
 * factors, and K6 is a key's name), in any unit or none, each with the words around it.
 */
function shownNumbers(text: string): { value: number; decimals: number; context: string }[] {
  const plain = text.replace(/−/g, '-');
  return [...plain.matchAll(/(?<![A-Za-z\d.])-?\d+(?:\.\d+)?(?!\d|\.\d|×)/g)]
    .map((m) => ({ value: Number(m[0]), decimals: m[0].split('.')[1]?.length ?? 0, context: plain.slice(Math.max(0, m.index! - 50), m.index! + 20).replace(/\s+/g, ' ') }));
}

/** The numbers of the question and prose, with either sign: typeset, a minus sign is a glyph of its own. */
const givenNumbers = (allowed: string) => new Set(numbers(allowed).flatMap((n) => [n, -n]));

function leaks(text: string, allowed: string, fills: readonly Fill[], counts: (shown: number) => boolean = () => true): string[] {
  const inQuestion = givenNumbers(allowed);
  const shown = shownNumbers(text).filter((n) => !inQuestion.has(n.value) && counts(n.value));
  const found: string[] = [];
  for (const fill of fills) {
    if (!('value' in fill) || Math.abs(fill.value) < 0.01) continue;
    // A whole number of degrees (or more) rounds the answer to its last digit: 194° gives 194.4° away.
    const hits = shown.filter((n) => Math.abs(n.value - fill.value) <= Math.max(giveaway(fill.value), n.decimals === 0 && Math.abs(fill.value) >= 20 ? 0.5 : 0));
    if (hits.length > 0) found.push(`${fill.label} = ${fill.value} shown in ${hits.slice(0, 3).map((hit) => `"${hit.context}"`).join(', ')}`);
  }
  return found;
}

/**
 * The right choices the page states outside the task card: an option's words said by a
 * readout, a figure or a view (not by the question or the lesson's prose).
 */
function choiceLeaks(text: string, allowed: string, fills: readonly Fill[]): string[] {
  const flat = (t: string) => t.replace(/\s+/g, ' ').toLowerCase();
  const page = flat(text);
  const given = flat(allowed);
  return fills.flatMap((fill) => {
    if ('value' in fill) return [];
    const words = flat(fill.option);
    // Short options (a key's name, "+x", "a + c") are everywhere; only phrases can give a choice away.
    if (words.length < 12 || given.includes(words)) return [];
    return page.includes(words) ? [`${'group' in fill ? fill.group : fill.select}: "${fill.option}" shown`] : [];
  });
}

/** Everything on every tab, after the lab has been set up (and without the task card); the key editor with key 2 selected. */
async function readEverything(page: Page): Promise<Read> {
  // The views draw (and label) the new scene, and say it in words (written at once, as they are once it settles): wait for all of it.
  await page.evaluate(() => window.gimbalLab.settled({ wordsNow: true }));
  return readTabs(page, TABS);
}

/** Opens `lesson` on `seed`, and answers its first `round` questions right (as lessons.spec does). */
async function openAt(page: Page, lesson: (typeof LESSONS)[number], seed: number, round: number): Promise<string> {
  await page.evaluate(() => window.gimbalLab.reset());
  await page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: new RegExp(`— ${lesson.title.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`) }).click();
  await page.evaluate((s) => window.gimbalLab.setScene({ seed: s }), seed);
  for (let r = 0; r < round; r++) {
    const { question } = (await page.evaluate(() => window.gimbalLab.getState().task))!;
    await page.getByRole('tab', { name: 'Lesson', exact: true }).click();
    await fillAnswer(page, solve(lesson.id, question));
    await submit(page);
    await expect(taskRegion(page).locator('.task-feedback')).toHaveText(/^Right\./);
    await nextQuestion(page);
  }
  return (await page.evaluate(() => window.gimbalLab.getState().task))!.question;
}

/**
 * The copier on the open question: sets it up in the lab, reads everything, finds no answer,
 * types the closest numbers it read and is not right (twice); then, where `revealShows`, the
 * same read finds the answer once the question is answered.
 */
async function copyCheck(page: Page, id: string, question: string, what: string, revealShows: boolean): Promise<void> {
  const fills = solve(id, question);
  const setups = labSetup(id, question);
  for (const scene of setups) await page.evaluate((s) => window.gimbalLab.setScene(s), scene);
  const { text, withoutTask } = await readEverything(page);
  const prose = await page.locator('article.lesson > .lesson-body').evaluate((body) =>
    [...body.children].filter((e) => !e.classList.contains('lesson-widget')).map((e) => `${(e as HTMLElement).innerText} ${[...e.querySelectorAll('annotation')].map((a) => a.textContent).join(' ')}`).join('\n'),
  );
  // The times the copier gave its own keys and playhead are its numbers, not the app's.
  const times = setups.flatMap((scene) => [scene.time ?? 0, ...(scene.keyframes ?? []).map((k) => k.time)]);
  const allowed = `${question}\n${prose}\n${times.join(' ')}`;
  // The right choices, in words, outside the task card.
  expect(choiceLeaks(withoutTask, allowed, fills), what).toEqual([]);
  const given = givenNumbers(allowed);
  let shown = shownNumbers(text).map((n) => n.value).filter((n) => !given.has(n));
  const twin = RATE_TWINS[id] && !TRAPS.some((t) => t.lesson === id && t.matches(question)) ? RATE_TWINS[id](question) : null;
  if (twin === null) {
    expect(leaks(text, allowed, fills), what).toEqual([]);
  } else {
    // The same question with its durations doubled: every rate halves, nothing else moves.
    expect(twin, `${what}: the twin question`).not.toBe(question);
    const twinFills = solve(id, twin);
    const twinSetups = labSetup(id, twin);
    for (const scene of twinSetups) await page.evaluate((s) => window.gimbalLab.setScene(s), scene);
    const twinText = (await readEverything(page)).text;
    const twinTimes = twinSetups.flatMap((scene) => [scene.time ?? 0, ...(scene.keyframes ?? []).map((k) => k.time)]);
    const twinAllowed = `${twin}\n${prose}\n${twinTimes.join(' ')}`;
    const twinShown = shownNumbers(twinText).map((n) => n.value).filter((n) => !givenNumbers(twinAllowed).has(n));
    // The twin's answers are the rates halved; a number read in the first lab is a rate if its half is read in the twin's.
    fills.forEach((fill, i) => {
      const other = twinFills[i]!;
      if ('value' in fill && 'value' in other) expect(other.value, `${what}: the twin's ${fill.label}`).toBeCloseTo(fill.value / 2, 2);
    });
    const isRate = (n: number) => twinShown.some((m) => Math.abs(m - n / 2) <= Math.max(giveaway(n / 2), Number.isInteger(n) ? 0.5 : 0));
    expect(leaks(text, allowed, fills, isRate), what).toEqual([]);
    shown = shown.filter(isRate);
  }

  // The copier types the closest numbers the app showed (not the question's own, which it
  // did not need the app for), and the right choices, as a lucky guess would.
  const copied = fills.map((f) => ('value' in f ? { label: f.label, value: shown.reduce((a, b) => (Math.abs(b - f.value) < Math.abs(a - f.value) ? b : a), 0) } : f));
  const numeric = fills.some((f) => 'value' in f && Math.abs(f.value) >= 0.01);
  // (A task of choices only gives a copier no number to copy: the two leak checks above are its test.)
  if (!numeric) return;
  await page.getByRole('tab', { name: 'Lesson', exact: true }).click();
  await fillAnswer(page, copied);
  await submit(page);
  expect((await page.evaluate(() => window.gimbalLab.getState().task))!.verdict, what).not.toBe('right');
  await submit(page);
  expect((await page.evaluate(() => window.gimbalLab.getState().task))!).toMatchObject({ phase: 'answered', done: false });

  // Answered: the held displays give their values again (this check could fail).
  // (Only where the answer has a number of its own: some answers are the question's numbers rearranged.)
  const own = fills.some((f) => 'value' in f && Math.abs(f.value) >= 0.01 && ![...given].some((n) => Math.abs(n - f.value) <= giveaway(f.value)));
  if (revealShows && own) {
    for (const scene of setups) await page.evaluate((s) => window.gimbalLab.setScene(s), scene);
    expect(leaks((await readEverything(page)).text, allowed, fills).length, `${what}: after the answer`).toBeGreaterThan(0);
  }
}

test.describe('while a question is open, nothing on screen answers it', () => {
  test.beforeEach(async ({ app }) => app.open());

  for (const lesson of LESSONS) {
    test(`${lesson.id}: a copier who sets the question up in the lab reads no answer, and does not get it right`, async ({ page }) => {
      test.setTimeout(120_000);
      for (const seed of SEEDS) {
        const question = await openAt(page, lesson, seed, 0);
        await copyCheck(page, lesson.id, question, `${lesson.id}, seed ${seed}`, REVEAL_SHOWS.has(lesson.id));
      }
      await expect(taskRegion(page)).toBeVisible();
    });
  }

  // The trap questions come in later rounds: reach each by answering the rounds before it, on
  // seeds until every kind of that round has been met.
  for (const lesson of LESSONS) {
    const traps = TRAPS.filter((t) => t.lesson === lesson.id);
    if (traps.length === 0) continue;
    test(`${lesson.id}: its trap questions (${traps.map((t) => t.name).join('; ')}) are not copied either`, async ({ page }) => {
      test.setTimeout(240_000);
      const met = new Set<string>();
      for (let seed = 11; met.size < traps.length && seed < 11 + 40; seed++) {
        const question = await openAt(page, lesson, seed, traps[0]!.round);
        const trap = traps.find((t) => t.matches(question));
        expect(trap, `${lesson.id}, seed ${seed}: round ${traps[0]!.round} asks a trap: ${question}`).toBeDefined();
        if (met.has(trap!.name)) continue;
        met.add(trap!.name);
        await copyCheck(page, lesson.id, question, `${trap!.name}, seed ${seed}`, TRAP_REVEAL_SHOWS.has(trap!.name));
      }
      expect([...met].sort()).toEqual(traps.map((t) => t.name).sort());
    });
  }
});
