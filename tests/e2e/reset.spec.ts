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

test('reset() also puts back what the panels and views keep of their own', async ({ app, page }) => {
  await app.open();
  const freshHash = await page.evaluate(() => location.hash);
  // The key editor in quaternion mode, the stage overlaid, a view's words open, the import field typed in.
  await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 3, euler: [10, 20, 30] }] }));
  await page.getByRole('tab', { name: 'Keyframes' }).click();
  await page.getByRole('listbox', { name: 'Keyframes' }).getByRole('option').nth(1).click();
  await page.getByRole('radio', { name: 'Quaternion' }).check();
  const overlay = page.getByTestId('view-stage').getByRole('button', { name: 'Overlay the two bodies (solid and ghost)' });
  await overlay.click();
  await expect(overlay).toHaveAttribute('aria-pressed', 'true');
  const describe = page.getByRole('button', { name: 'Describe the plots in words' });
  await describe.click();
  await expect(describe).toHaveAttribute('aria-expanded', 'true');
  await page.getByRole('tab', { name: 'Share' }).click();
  await expect.poll(() => page.evaluate(() => location.hash)).not.toBe(freshHash);

  await page.evaluate(() => window.gimbalLab.reset());

  await expect.poll(() => page.evaluate(() => location.hash)).toBe(freshHash);
  await expect(overlay).toHaveAttribute('aria-pressed', 'false');
  await expect(describe).toHaveAttribute('aria-expanded', 'false');
  await expect(page.getByRole('region', { name: 'Plots in words' })).toBeHidden();
  expect(await page.evaluate(() => document.activeElement === document.body)).toBe(true);
  // The editor is built anew when shown: no key selected, and a key opens in Euler angles again.
  await page.getByRole('tab', { name: 'Keyframes' }).click();
  await expect(page.getByRole('listbox', { name: 'Keyframes' }).getByRole('option', { selected: true })).toHaveCount(0);
  await page.getByRole('listbox', { name: 'Keyframes' }).getByRole('option').nth(1).click();
  await expect(page.getByRole('radio', { name: /^Euler/ })).toBeChecked();
  await expect(page.getByRole('radio', { name: 'Quaternion' })).not.toBeChecked();
});
