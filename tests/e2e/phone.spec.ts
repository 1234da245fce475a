// On a phone the header's lessons fold into a menu: each lesson is named by its title there.
import { test, expect } from './fixtures';

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true });

test('the Lessons menu names each lesson by its title', async ({ app, page }) => {
  await app.open();
  await page.getByRole('button', { name: 'Lessons' }).click();
  const nav = page.getByRole('navigation', { name: 'Lessons' });
  const lock = nav.getByRole('button', { name: /— Gimbal lock$/ });
  await expect(lock).toBeVisible();
  await expect(lock).toContainText('Gimbal lock');
  await expect(nav.getByRole('button', { name: /— Quaternion algebra$/ })).toContainText('Quaternion algebra');
  await lock.click();
  expect((await app.state()).lesson).toBe('gimbal-lock');
});
