// Markup typed, pasted or linked anywhere is shown as text or refused, never run or parsed
// as HTML; the scene is left as it was.
import { test, expect } from './fixtures';
import type { Page } from '@playwright/test';

const PAYLOAD = '<img src=x onerror="window.__pwned=1"><b id="injected">bold</b>';

async function expectNothingInjected(page: Page): Promise<void> {
  await expect(page.locator('img[src="x"]')).toHaveCount(0);
  await expect(page.locator('#injected')).toHaveCount(0);
  expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
}

test('markup typed into every text field of every panel is refused or shown as text', async ({ app, page }) => {
  test.slow(); // a dozen fields, each validated and re-rendered
  await app.open();
  await page.getByRole('tab', { name: 'Keyframes' }).click();
  await page.getByRole('listbox', { name: 'Keyframes' }).getByRole('option').nth(1).click();
  const before = await app.state();
  const tabs = page.getByRole('tablist', { name: 'Panels' }).getByRole('tab');
  let fields = 0;
  for (let t = 0; t < (await tabs.count()); t++) {
    await tabs.nth(t).click();
    const panel = page.getByRole('tabpanel');
    const boxes = panel.getByRole('textbox');
    for (let i = 0; i < (await boxes.count()); i++) {
      const box = boxes.nth(i);
      if (!(await box.isVisible()) || !(await box.isEditable())) continue;
      await box.fill(PAYLOAD);
      await box.press('Enter');
      fields++;
    }
  }
  expect(fields).toBeGreaterThanOrEqual(8);
  await expectNothingInjected(page);
  const after = await app.state();
  expect(after.keyframes).toEqual(before.keyframes);
  expect(after.order).toBe(before.order);
});

test('a field refusing markup says why beside it', async ({ app, page }) => {
  await app.open();
  await page.getByRole('tab', { name: 'Keyframes' }).click();
  await page.getByRole('listbox', { name: 'Keyframes' }).getByRole('option').nth(1).click();
  const time = page.getByRole('textbox', { name: /^Time of K2/ });
  await time.fill(PAYLOAD);
  await time.press('Enter');
  await expect(time).toHaveAttribute('aria-invalid', 'true');
  const described = await time.getAttribute('aria-describedby');
  expect(described).toBeTruthy();
  await expect(page.locator(`[id="${described!.split(' ')[0]}"]`)).not.toBeEmpty();
  await expectNothingInjected(page);
});

test('an import with markup fails with a line number and changes nothing', async ({ app, page }) => {
  await app.open();
  const before = await app.state();
  const result = await page.evaluate((text) => window.gimbalLab.importText(text), `OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ ${PAYLOAD} ]\n}`);
  expect(result.ok).toBe(false);
  if (!result.ok) expect(result.line).toBe(3);
  await page.getByRole('tab', { name: 'Share' }).click();
  await page.getByRole('textbox', { name: 'Interpolator text' }).fill(`DEF ${PAYLOAD} OrientationInterpolator { key [0 1] }`);
  await page.getByRole('button', { name: 'Import', exact: true }).click();
  await expectNothingInjected(page);
  expect((await app.state()).keyframes).toEqual(before.keyframes);
});

test('a hostile link opens the default scene with a notice in plain text', async ({ app, page }) => {
  await app.open(`v=1&lesson=${encodeURIComponent(PAYLOAD)}&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0`);
  await expectNothingInjected(page);
  await expect(page.getByText(/could not be opened/).first()).toBeVisible();
  const state = await app.state();
  expect(state.order).toBe('XYZ');
  expect(state.lesson).toBe('');
});
