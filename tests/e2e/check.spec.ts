// The concept check (issue 18): a student takes the before-check, opens two lessons, takes the
// after-check and sees per-concept results and the gain; a teacher merges three result files
// into the class view. Nothing shows an answer while a check runs; axe finds no violations.
import { test, expect, type AppPage } from './fixtures';
import type { Page } from '@playwright/test';
import { ITEMS, ITEM_COUNT, type CheckItem, type Form } from '../../src/check/items';
import { recordCode, recordJson } from '../../src/check/record';
import type { ResultRecord } from '../../src/check/scoring';

const wrongOption = (item: CheckItem) => item.options.find((o) => o.id !== item.key)!;
const keyOption = (item: CheckItem) => item.options.find((o) => o.id === item.key)!;

async function openCheck(page: Page): Promise<void> {
  await page.getByRole('tablist', { name: 'Panels' }).getByRole('tab', { name: 'Check' }).click();
  await expect(page.getByRole('heading', { name: 'Concept check' })).toBeVisible();
}

/** Answers every item: the first `right` by the key, the rest by a wrong option; checks nothing gives the answer away. */
async function takeCheck(app: AppPage, right: number): Promise<Form> {
  const { page } = app;
  const panel = page.locator('#panel-check');
  const form = (await app.state()).check!.form!;
  for (let slot = 0; slot < ITEM_COUNT; slot++) {
    const item = ITEMS[form][slot]!;
    await expect.poll(async () => (await app.state()).check!.item).toBe(slot);
    const group = panel.getByRole('group', { name: item.prompt });
    await expect(group).toBeVisible();
    await expect(group.getByRole('radio')).toHaveCount(item.options.length);
    // Predict, then see: no verdict, no explanation, no marked key while the check runs.
    await expect(panel).not.toContainText(item.explanation.slice(0, 40));
    await expect(panel.getByText(/\b(Right|Not right|Correct)\b/)).toHaveCount(0);
    const choice = slot < right ? keyOption(item) : wrongOption(item);
    await group.getByRole('radio', { name: choice.text }).check();
    if (slot < ITEM_COUNT - 1) await panel.getByRole('button', { name: 'Next item' }).click();
  }
  expect((await app.state()).check!.answered).toBe(ITEM_COUNT);
  await panel.getByRole('button', { name: 'Finish the check' }).click();
  return form;
}

test('a student takes the before-check, does two lessons, takes the after-check and sees the gain', async ({ app, page }) => {
  test.setTimeout(120_000);
  await app.open();
  expect((await app.state()).check).toMatchObject({ phase: 'idle', pre: null, post: null, total: ITEM_COUNT });
  // The Lesson panel offers the check before the first lesson.
  await page.getByRole('tabpanel', { name: 'Lesson' }).getByRole('button', { name: 'Take the concept check first' }).click();
  const panel = page.locator('#panel-check');
  await panel.getByRole('button', { name: 'Take the before-check' }).click();
  expect((await app.state()).check).toMatchObject({ phase: 'before', item: 0, answered: 0 });
  // While it runs the lab waits: no view, timeline or other panel can be set up to answer an item.
  await expect(page.getByTestId('view-gimbal')).toBeHidden();
  await expect(page.getByRole('button', { name: 'Play' })).toBeHidden();
  await expect(page.getByRole('tab', { name: 'Readouts' })).toBeHidden();
  // Keyboard: the item's heading has focus; Tab reaches the radio group, arrows choose.
  await expect(panel.getByRole('heading', { name: `Item 1 of ${ITEM_COUNT}` })).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(panel.getByRole('radio').first()).toBeFocused();
  await page.keyboard.press('Space');
  await expect.poll(async () => (await app.state()).check!.answered).toBe(1);
  expect(await app.axe(['#panel-check'])).toEqual([]);
  const before = await takeCheck(app, 4);
  expect((await app.state()).check).toMatchObject({ phase: 'idle', pre: 0.25, post: null, gain: null });
  await expect(panel.getByText('Before-check: 25 %')).toBeVisible();
  // The before-check's keys wait for the after-check (its items are their twins).
  for (const item of ITEMS[before]) await expect(panel).not.toContainText(item.explanation.slice(0, 40));

  // Two lessons, opened from the header's nav.
  const nav = page.getByRole('navigation', { name: /Lessons/ });
  await nav.getByRole('button').nth(0).click();
  await expect.poll(async () => (await app.state()).lesson).not.toBe('');
  const first = (await app.state()).lesson;
  await nav.getByRole('button').nth(2).click();
  await expect.poll(async () => (await app.state()).lesson).not.toBe(first);

  await openCheck(page);
  await panel.getByRole('button', { name: 'Take the after-check' }).click();
  expect((await app.state()).check!.form).not.toBe(before);
  const after = await takeCheck(app, ITEM_COUNT - 1);
  const state = (await app.state()).check!;
  expect(state).toMatchObject({ phase: 'done', pre: 0.25, post: 15 / 16 });
  expect(state.gain).toBeCloseTo((15 / 16 - 0.25) / 0.75);
  expect(state.perConcept['vrml-keys']).toEqual({ pre: 0, post: 0 });
  expect(state.perConcept['euler-order']).toEqual({ pre: 1, post: 1 });

  const results = panel.getByRole('region', { name: 'Your results' });
  await expect(results.getByText('Before-check: 25 % · After-check: 94 %')).toBeVisible();
  await expect(results.getByText(/Normalised gain g = .* = 0\.92/)).toBeVisible();
  const table = results.getByRole('table', { name: 'Your result per concept' });
  await expect(table.getByRole('row')).toHaveCount(11);
  await expect(table.getByRole('row', { name: /VRML keys/ })).toContainText('0 %');
  await expect(results.getByRole('button', { name: /Open lesson 1: Keyframes and tweening/ })).toBeVisible();
  const review = results.locator('details', { hasText: 'After-check, item by item' });
  await review.getByText('After-check, item by item, with explanations').click();
  await expect(review.getByText(/^Not right\. Your answer:/)).toHaveCount(1);
  await expect(review.getByText(/^Not right\. Your answer:/)).toBeVisible();
  await expect(review.getByText(ITEMS[after][ITEM_COUNT - 1]!.explanation)).toBeVisible();
  const code = results.getByRole('textbox', { name: /Short code/ });
  await expect(code).toHaveValue(/^GLC1\./);
  await expect(results.getByRole('link', { name: 'E-mail the code' })).toHaveAttribute('href', new RegExp(encodeURIComponent(await code.inputValue())));
  expect(await app.axe(['#panel-check'])).toEqual([]);
  await page.emulateMedia({ colorScheme: 'light' });
  expect(await app.axe(['#panel-check']), 'light scheme').toEqual([]);

  // Kept in this browser: a reload shows the same results.
  await page.reload();
  await page.evaluate(() => window.gimbalLab.ready);
  expect((await app.state()).check).toMatchObject({ phase: 'done', pre: 0.25, post: 15 / 16 });
});

function record(name: string, beforeRight: number | null, afterRight: number | null): ResultRecord {
  const attempt = (form: Form, right: number) => ({ form, answers: ITEMS[form].map((item, slot) => (slot < right ? item.key : wrongOption(item).id)) });
  return { name, before: beforeRight === null ? null : attempt('A', beforeRight), after: afterRight === null ? null : attempt('B', afterRight) };
}

test('a teacher merges three result files into the class view and exports CSV', async ({ app, page }) => {
  await app.open();
  await openCheck(page);
  const panel = page.locator('#panel-check');
  await panel.getByText('Class view (for teachers)').click();
  const files = [record('Ada', 4, 12), record('Ben', 8, 16), record('Cy', 0, null)].map((r, i) => ({
    name: `student-${i + 1}.json`, mimeType: 'application/json', buffer: Buffer.from(recordJson(r)),
  }));
  await panel.getByLabel(/Result files/).setInputFiles(files);
  await expect(panel.getByText(/3 students, 2 with both checks/)).toBeVisible();
  await expect(panel.getByText(/class gain ⟨g⟩ = 0\.80 over 2 matched/)).toBeVisible();
  const table = panel.getByRole('table', { name: 'The class per concept (mean)' });
  await expect(table.getByRole('row')).toHaveCount(11);
  await expect(panel.locator('.check-missed li')).toHaveCount(5);
  await expect(panel.locator('.check-missed li').first()).toContainText('missed 3 of 3');

  // A bad file: named beside the control with its reason, and the class is unchanged.
  await panel.getByLabel(/Result files/).setInputFiles([{ name: 'notes.json', mimeType: 'application/json', buffer: Buffer.from('{"app":"gimbal-lab-check","v":1,"name":"<img src=x onerror=alert(1)>","before":null,"after":null}') }]);
  await expect(panel.locator('#check-class-message')).toContainText('notes.json: the name may hold only');
  await expect(panel.getByText(/3 students, 2 with both checks/)).toBeVisible();
  await expect(panel.locator('img')).toHaveCount(0);

  // A file dropped onto the zone, and a pasted short code, join the class too.
  const dropped = recordJson(record('Dee', 16, 16));
  await panel.locator('.check-drop').evaluate((zone, text) => {
    const data = new DataTransfer();
    data.items.add(new File([text], 'dee.json', { type: 'application/json' }));
    zone.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, dropped);
  await expect(panel.getByText(/4 students, 3 with both checks/)).toBeVisible();
  await panel.getByLabel('Or paste result codes, one per line').fill(recordCode(record('Eve', null, 8)));
  await panel.getByRole('button', { name: 'Add codes' }).click();
  await expect(panel.getByText(/5 students, 3 with both checks/)).toBeVisible();
  await panel.getByRole('button', { name: 'Clear the class view' }).click();
  await panel.getByLabel(/Result files/).setInputFiles(files);
  await expect(panel.getByText(/3 students, 2 with both checks/)).toBeVisible();

  const download = page.waitForEvent('download');
  await panel.getByRole('button', { name: 'Download class CSV' }).click();
  const csv = await (await (await download).createReadStream()).toArray();
  const lines = Buffer.concat(csv).toString('utf8').trim().split('\r\n');
  expect(lines).toHaveLength(4);
  expect(lines[1]).toMatch(/^"Ada","A","B","25","75","0.67"/);
  expect(await app.axe(['#panel-check'])).toEqual([]);
});

test('the Check tab fits beside the other five, and its panel is axe-clean in both colour schemes', async ({ app, page }) => {
  await app.open();
  const fits = await page.getByRole('tablist', { name: 'Panels' }).evaluate((list) => list.scrollWidth <= list.clientWidth);
  expect(fits, 'all six tabs are visible without scrolling at 1280×720').toBe(true);
  for (const colorScheme of ['light', 'dark'] as const) {
    await page.emulateMedia({ colorScheme });
    await openCheck(page);
    await page.locator('#panel-check').getByText('Class view (for teachers)').click();
    expect(await app.axe(), colorScheme).toEqual([]);
    await page.locator('#panel-check').getByText('Class view (for teachers)').click();
  }
  // Skipping the before-check leaves the after-check on offer, with no gain to show.
  await page.locator('#panel-check').getByRole('button', { name: 'Skip the before-check' }).click();
  await expect(page.locator('#panel-check').getByRole('button', { name: 'Take the after-check' })).toBeVisible();
  expect((await app.state()).check).toMatchObject({ phase: 'idle', pre: null, post: null });
});
