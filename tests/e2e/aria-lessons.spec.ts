// A student who cannot see the screen does the gimbal-lock and SLERP lessons: the keyboard
// moves and types, and everything the test knows it reads from the accessibility tree
// (Playwright's aria snapshot: the focused control is the one marked [active]). No
// coordinates, no screenshots, no look into the app's state: the answer is computed from the
// question as the tree says it, with the project's math (./lessonSolvers.ts), and the verdict
// and what the views say afterwards are read from the tree too.
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { solve, type Fill } from './lessonSolvers';

/** The whole page as the accessibility tree has it. */
const tree = (page: Page) => page.locator('body').ariaSnapshot({ mode: 'ai' });

/**
 * The focused node's line in the tree ('' if none): the first line of the focused node's own
 * snapshot, the line the whole tree marks [active] (a tenth of the whole tree's cost; the Tab
 * walks read it after every key). The body stands in when nothing has focus, so the read never waits.
 */
async function focused(page: Page): Promise<string> {
  const line = (await page.locator(':focus, body:not(:has(:focus))').ariaSnapshot({ mode: 'ai' })).split('\n')[0] ?? '';
  return line.includes('[active]') ? line.trim() : '';
}

/** Presses Tab until the focused node's line matches `pattern`. */
async function tabTo(page: Page, pattern: RegExp, most = 160): Promise<void> {
  for (let i = 0; i < most; i++) {
    if (pattern.test(await focused(page))) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${pattern}; focus is on: ${await focused(page)}`);
}

const quoted = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** The task region's sentences, as the tree reads them (YAML quoting undone). */
async function taskWords(page: Page): Promise<string[]> {
  const yaml = await page.getByRole('region', { name: 'Your task' }).ariaSnapshot();
  return yaml
    .split('\n')
    .map((l) => l.trim().match(/^- paragraph: (.*)$/)?.[1])
    .filter((t): t is string => t !== undefined)
    .map((t) => (t.startsWith('"') ? (JSON.parse(t) as string) : t));
}

/** Puts each fill in with the keyboard: Tab to its control, arrows for a radio, typing for a number. */
async function answerByKeyboard(page: Page, fills: readonly Fill[]): Promise<void> {
  for (const fill of fills) {
    if ('label' in fill) {
      await tabTo(page, new RegExp(`textbox "${quoted(fill.label)}"`));
      await page.keyboard.type(String(fill.value));
    } else if ('group' in fill) {
      await tabTo(page, /radio "/);
      const wanted = new RegExp(`radio "${quoted(fill.option)}"`);
      for (let i = 0; i < 6 && !wanted.test(await focused(page)); i++) await page.keyboard.press('ArrowRight');
      expect(await focused(page)).toMatch(wanted);
      // Arrows move the choice with the focus; Space makes sure the focused one is chosen.
      await page.keyboard.press('Space');
      expect(await focused(page)).toContain('[checked]');
    } else {
      throw new Error('no lesson here asks for a list box');
    }
  }
}

/** Opens a lesson from the header's Lessons navigation, by keyboard, and goes to its task. */
async function openByKeyboard(page: Page, name: RegExp): Promise<void> {
  await tabTo(page, name);
  await page.keyboard.press('Enter');
  await tabTo(page, /button "Go to the task"/);
  await page.keyboard.press('Enter');
  // Focus is now on the task's first field.
  await expect.poll(() => focused(page)).toMatch(/textbox|radio/);
}

/** Answers questions until the task says it is done; returns how many it took. */
async function completeTask(page: Page, id: string): Promise<number> {
  for (let round = 1; round <= 6; round++) {
    const words = await taskWords(page);
    // Each round's question as read; a trap round (the headline comparison) has its own reasoner.
    const fills = solve(id, words.join(' '));
    await answerByKeyboard(page, fills);
    await tabTo(page, /button "Check"/);
    await page.keyboard.press('Enter');
    // The verdict is in the tree, and focus has moved on to the next question.
    await expect.poll(async () => (await taskWords(page)).join(' ')).toMatch(/Right\./);
    await expect.poll(() => focused(page)).toMatch(/button "(Next question|Another question)"/);
    if ((await taskWords(page)).some((w) => w.startsWith('✓ Done'))) return round;
    await page.keyboard.press('Enter');
    await expect.poll(() => focused(page)).toMatch(/textbox|radio/);
  }
  throw new Error(`${id}: not done after six right answers`);
}

test.describe('with the keyboard and the accessibility tree only', () => {
  test('the gimbal-lock lesson: three locks predicted in a row, and the rig says the lock', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await openByKeyboard(page, /button "3 Lock — Gimbal lock"/);
    const words = (await taskWords(page)).join(' ');
    expect(words).toMatch(/Which combination of a and c is all that is left/);
    expect(await completeTask(page, 'gimbal-lock')).toBe(3);
    // Answered, the rig's region says what the question held back: the lock and what is left.
    await expect.poll(() => tree(page)).toMatch(/region "Gimbal rig[^"]*lock[^"]*"/i);
    expect(await tree(page)).toMatch(/Gimbal lock: only a [+−] c counts/);
  });

  test('the SLERP lesson: weights and angle, then the Euler detour, computed from the questions as read, and the plots say the lengths', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    await openByKeyboard(page, /button "12 SLERP — SLERP, derived"/);
    const words = (await taskWords(page)).join(' ');
    expect(words).toMatch(/q₀ = \(.*\) and q₁ = \(.*\)/);
    expect(await completeTask(page, 'slerp-vs-euler')).toBe(2);
    // With the question answered, the plots' numbers are no longer held back.
    await expect.poll(() => tree(page)).toMatch(/term[^:\n]*: SLERP turns\s*\n\s*- definition[^:\n]*: [\d.]+°/);
  });
});
