// window.gimbalLab.reset(): back to a fresh page's state without a reload — scene, history,
// lesson session and progress, panels, presenter mode and the storage the app owns.
import { test, expect } from './fixtures';
import { answerRight } from './lessonSolvers';

test('reset() returns the page to a fresh start without a reload', async ({ app, page }) => {
  await app.open();
  const fresh = await app.state();
  // Change everything a session can change: a lesson answered, keys edited, presenter mode, a tab.
  await page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: /— Keyframes and tweening$/ }).click();
  await answerRight(page, 'tweening');
  await page.evaluate(() => window.gimbalLab.setScene({ order: 'ZYX', keyframes: [{ time: 0, euler: [1, 2, 3] }, { time: 5, euler: [4, 5, 6] }] }));
  await page.getByRole('tab', { name: 'Readouts' }).click();
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  const before = await app.state();
  expect(before.progress).toEqual(['tweening']);
  await page.evaluate(() => window.localStorage.setItem('unrelated', 'kept'));
  const marker = await page.evaluate(() => ((window as unknown as { marker: number }).marker = 42));

  await page.evaluate(() => window.gimbalLab.reset());

  const after = await app.state();
  expect(after).toEqual(fresh);
  expect(after.task).toBeNull();
  expect(after.progress).toEqual([]);
  // No reload happened, and the history is empty.
  expect(await page.evaluate(() => (window as unknown as { marker: number }).marker)).toBe(marker);
  await expect(page.getByRole('button', { name: /^Undo/ })).toBeDisabled();
  await expect(page.locator('html')).not.toHaveClass(/presenter/);
  await expect(page.getByRole('tab', { name: 'Lesson' })).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByRole('navigation', { name: 'Lessons' }).getByRole('button', { name: /\(done\)$/ })).toHaveCount(0);
  // The app's own storage is forgotten; other keys stay.
  const stored = await page.evaluate(() => Object.keys(window.localStorage).sort());
  expect(stored).toEqual(['unrelated']);
});
