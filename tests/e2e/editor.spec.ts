// The keyframe editor: listing, selecting, adding and deleting keys, editing a key's time and
// orientation in all three forms, every invalid input (named beside its field, the scene
// unchanged), undo/redo, keyboard-only use and an axe check.
import { test, expect, THREE_KEYS } from './fixtures';
import type { Locator, Page } from '@playwright/test';

async function openEditor(app: { open(): Promise<void>; page: Page }, scene: object = THREE_KEYS): Promise<void> {
  await app.open();
  await app.page.evaluate((s) => window.gimbalLab.setScene(s as Parameters<typeof window.gimbalLab.setScene>[0]), scene);
  await app.page.getByRole('tab', { name: 'Keyframes' }).click();
}

const keyList = (page: Page) => page.getByRole('listbox', { name: 'Keyframes' });
const keyOption = (page: Page, n: number) => keyList(page).getByRole('option', { name: new RegExp(`^K${n},`) });

/** Activates a button from the keyboard: an aria-disabled button still answers, saying why not. */
async function press(button: Locator): Promise<void> {
  await button.focus();
  await button.press('Enter');
}

async function selectKey(page: Page, n: number): Promise<void> {
  await keyOption(page, n).click();
  await expect(keyOption(page, n)).toHaveAttribute('aria-selected', 'true');
}

/** Types `text` into `field` and presses Enter. */
async function enter(field: Locator, text: string): Promise<void> {
  await field.fill(text);
  await field.press('Enter');
}

async function expectError(field: Locator, message: RegExp): Promise<void> {
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  await expect(field).toHaveAccessibleDescription(message);
}

async function expectNoError(field: Locator): Promise<void> {
  await expect(field).not.toHaveAttribute('aria-invalid', 'true');
  await expect(field).toHaveAccessibleDescription('');
}

test.describe('the keyframe list', () => {
  test('lists every key with its time and Euler angles as entered', async ({ app, page }) => {
    await openEditor(app);
    await expect(keyList(page).getByRole('option')).toHaveCount(3);
    await expect(keyOption(page, 2)).toHaveAccessibleName('K2, 2.00 s, a 90.0°, b 60.0°, c 0.0°');
    await expect(keyOption(page, 3)).toContainText('170');
  });

  test('selecting a key highlights it and moves the playhead to it', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 3);
    expect((await app.state()).time).toBe(4);
    await selectKey(page, 2);
    await expect(keyOption(page, 3)).toHaveAttribute('aria-selected', 'false');
    expect((await app.state()).time).toBe(2);
    await expect(page.getByRole('heading', { name: 'K2 at 2 s' })).toBeVisible();
  });

  test('adds a key at the playhead holding the first method’s orientation there', async ({ app, page }) => {
    await openEditor(app);
    await page.evaluate(() => window.gimbalLab.seek(1));
    const expected = await page.evaluate(() => window.gimbalLab.sample(1).euler);
    await page.getByRole('button', { name: /Add at playhead/ }).click();
    const state = await app.state();
    expect(state.keyframes.map((k) => k.time)).toEqual([0, 1, 2, 4]);
    const q = state.keyframes[1]!.q;
    const dot = Math.abs(q.w * expected.w + q.x * expected.x + q.y * expected.y + q.z * expected.z);
    expect(dot).toBeCloseTo(1, 12);
    await expect(keyOption(page, 2)).toHaveAttribute('aria-selected', 'true');
    await expect(keyList(page).getByRole('option')).toHaveCount(4);
  });

  test('deletes the selected key and selects its neighbour', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('button', { name: 'Delete K2' }).click();
    const state = await app.state();
    expect(state.keyframes.map((k) => k.time)).toEqual([0, 4]);
    await expect(keyList(page).getByRole('option')).toHaveCount(2);
    await expect(keyOption(page, 2)).toHaveAttribute('aria-selected', 'true');
  });

  test('refuses to go below 2 keys, saying why, and leaves the scene unchanged', async ({ app, page }) => {
    await openEditor(app, { ...THREE_KEYS, keyframes: THREE_KEYS.keyframes.slice(0, 2) });
    await selectKey(page, 1);
    const deleteButton = page.getByRole('button', { name: 'Delete K1' });
    await expect(deleteButton).toHaveAttribute('aria-disabled', 'true');
    await expect(deleteButton).toHaveAccessibleDescription(/at least 2 keys/);
    const before = await app.state();
    await press(deleteButton);
    await expect(deleteButton).toHaveAccessibleDescription(/A scene needs at least 2 keyframes/);
    expect(await app.state()).toEqual(before);
  });

  test('refuses a 257th key, saying why, and leaves the scene unchanged', async ({ app, page }) => {
    const keyframes = Array.from({ length: 256 }, (_, i) => ({ time: i * 0.5, euler: [i * 5, 0, 0] }));
    await openEditor(app, { ...THREE_KEYS, keyframes, time: 3.25 });
    await expect(keyList(page).getByRole('option')).toHaveCount(256);
    const add = page.getByRole('button', { name: /Add at playhead/ });
    await expect(add).toHaveAttribute('aria-disabled', 'true');
    await expect(add).toHaveAccessibleDescription(/at most 256 keys/);
    const before = await app.state();
    await press(add);
    await expect(add).toHaveAccessibleDescription(/at most 256 keyframes/);
    expect(await app.state()).toEqual(before);
  });

  test('asks for a selection before deleting', async ({ app, page }) => {
    await openEditor(app);
    const deleteButton = page.getByRole('button', { name: 'Delete key' });
    await expect(deleteButton).toHaveAttribute('aria-disabled', 'true');
    const before = await app.state();
    await press(deleteButton);
    await expect(deleteButton).toHaveAccessibleDescription(/Select a key first/);
    expect(await app.state()).toEqual(before);
  });
});

test.describe('editing the selected key', () => {
  test('a new time is applied on Enter', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    const time = page.getByLabel('Time of K2');
    await enter(time, '2.5');
    expect((await app.state()).keyframes[1]!.time).toBe(2.5);
    await expectNoError(time);
    await expect(keyOption(page, 2)).toContainText('2.50');
  });

  const badTimes: [string, string, RegExp][] = [
    ['a word', 'soon', /“soon” is not a number/],
    ['an empty field', '', /Enter a number/],
    ['Infinity', 'Infinity', /not a finite number/],
    ['an overflowing number', '1e400', /not a finite number/],
    ['the previous key’s time', '0', /must come after K1/],
    ['a time before the previous key', '-1', /must come after K1/],
    ['the next key’s time', '4', /must come before K3/],
    ['a time after the next key', '9', /must come before K3/],
  ];
  for (const [what, text, message] of badTimes) {
    test(`a time of ${what} is refused beside the field and changes nothing`, async ({ app, page }) => {
      await openEditor(app);
      await selectKey(page, 2);
      const before = await app.state();
      const time = page.getByLabel('Time of K2');
      await enter(time, text);
      await expectError(time, message);
      expect(await app.state()).toEqual(before);
      // Escape brings the field back to the key's time.
      await time.press('Escape');
      await expect(time).toHaveValue('2');
      await expectNoError(time);
    });
  }

  test('Euler angles are kept exactly as entered', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await enter(page.getByLabel('a about X', { exact: true }), '-200.25');
    await enter(page.getByLabel('c about Z', { exact: true }), '33.3333333');
    const key = (await app.state()).keyframes[1]!;
    expect(key.euler).toEqual([-200.25, 60, 33.3333333]);
    await expect(keyOption(page, 2)).toContainText('-200.3');
  });

  for (const [what, text, message] of [
    ['a word', 'ninety', /“ninety” is not a number/],
    ['an empty field', '  ', /Enter a number/],
    ['Infinity', '-Infinity', /not a finite number/],
    ['an absurd angle', '5e7', /Angle b must lie within ±1000000/],
  ] as [string, string, RegExp][]) {
    test(`an Euler angle of ${what} is refused beside the field and changes nothing`, async ({ app, page }) => {
      await openEditor(app);
      await selectKey(page, 2);
      const before = await app.state();
      const beta = page.getByLabel('b about Y', { exact: true });
      await enter(beta, text);
      await expectError(beta, message);
      await expectNoError(page.getByLabel('a about X', { exact: true }));
      expect(await app.state()).toEqual(before);
    });
  }

  test('the Euler fields name the scene’s order and follow a change of order', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'ZXZ' }));
    await expect(page.getByLabel('a about Z', { exact: true })).toBeVisible();
    await expect(page.getByLabel('b about X', { exact: true })).toBeVisible();
    await expect(page.getByLabel('c about Z', { exact: true })).toBeVisible();
    const euler = (await app.state()).keyframes[1]!.euler;
    await expect(page.getByLabel('b about X', { exact: true })).toHaveValue(String(Number(euler[1].toFixed(4))));
    await expect(page.getByRole('radio', { name: 'Euler ZXZ' })).toBeChecked();
  });

  test('an axis-angle entry sets the key’s rotation', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('radio', { name: 'Axis-angle' }).check();
    await page.getByLabel('axis x').fill('0');
    await page.getByLabel('axis y').fill('0');
    await page.getByLabel('axis z').fill('2');
    await enter(page.getByLabel('angle θ'), '90');
    const q = (await app.state()).keyframes[1]!.q;
    expect(q.w).toBeCloseTo(Math.SQRT1_2, 12);
    expect(q.z).toBeCloseTo(Math.SQRT1_2, 12);
    expect(q.x).toBeCloseTo(0, 12);
    // The axis is shown at unit length, with a word about it.
    await expect(page.getByLabel('axis z')).toHaveValue('1.0000');
    await expect(page.getByText(/same rotation with a unit axis/)).toBeVisible();
  });

  test('a zero axis is refused beside the field and changes nothing', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('radio', { name: 'Axis-angle' }).check();
    const before = await app.state();
    await page.getByLabel('axis x').fill('0');
    await page.getByLabel('axis y').fill('0');
    const z = page.getByLabel('axis z');
    await enter(z, '0');
    await expectError(z, /zero vector has no direction/);
    expect(await app.state()).toEqual(before);
  });

  test('a non-number axis-angle entry is refused beside its field', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('radio', { name: 'Axis-angle' }).check();
    const before = await app.state();
    const angle = page.getByLabel('angle θ');
    await enter(angle, '90 degrees');
    await expectError(angle, /“90 degrees” is not a number/);
    await enter(angle, 'Infinity');
    await expectError(angle, /not a finite number/);
    expect(await app.state()).toEqual(before);
  });

  test('a quaternion is normalised, with a visible notice', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('radio', { name: 'Quaternion' }).check();
    for (const [c, v] of [['x', '0'], ['y', '0'], ['z', '0']]) await page.getByLabel(`quaternion ${c}`).fill(v!);
    await enter(page.getByLabel('quaternion w'), '2');
    await expect(page.getByText('Normalised: |q| was 2.000')).toBeVisible();
    const key = (await app.state()).keyframes[1]!;
    expect(key.q).toEqual({ w: 1, x: 0, y: 0, z: 0 });
    await expect(page.getByLabel('quaternion w')).toHaveValue('1.0000');
    // Switching to Euler shows the same key's angles.
    await page.getByRole('radio', { name: 'Euler XYZ' }).check();
    await expect(page.getByLabel('a about X', { exact: true })).toHaveValue('0');
  });

  test('the zero quaternion is refused beside the field and changes nothing', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 1);
    await page.getByRole('radio', { name: 'Quaternion' }).check();
    const before = await app.state();
    const w = page.getByLabel('quaternion w');
    await enter(w, '0');
    await expectError(w, /zero quaternion is no rotation/);
    expect(await app.state()).toEqual(before);
    await expect(page.getByText(/Normalised/)).toHaveCount(0);
  });

  test('a non-number quaternion component is refused beside its field', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('radio', { name: 'Quaternion' }).check();
    const before = await app.state();
    const y = page.getByLabel('quaternion y');
    await enter(y, 'i');
    await expectError(y, /“i” is not a number/);
    await enter(y, '');
    await expectError(y, /Enter a number/);
    await enter(y, 'Infinity');
    await expectError(y, /not a finite number/);
    expect(await app.state()).toEqual(before);
  });

  test('fields follow the scene, but not while a bad value is being corrected', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    const alpha = page.getByLabel('a about X', { exact: true });
    const beta = page.getByLabel('b about Y', { exact: true });
    await enter(alpha, 'x');
    await expectError(alpha, /not a number/);
    await page.evaluate(() =>
      window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 3, euler: [10, 20, 30] }, { time: 5, euler: [0, 0, 0] }] }),
    );
    await expect(beta).toHaveValue('20');
    await expect(page.getByLabel('Time of K2')).toHaveValue('3');
    await expect(alpha).toHaveValue('x');
    await expectError(alpha, /not a number/);
    // Correcting it commits the whole row.
    await enter(alpha, '15');
    expect((await app.state()).keyframes[1]!.euler).toEqual([15, 20, 30]);
    await expectNoError(alpha);
  });
});

test.describe('undo and redo', () => {
  test('the buttons undo and redo each edit, their titles naming it', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    const original = (await app.state()).keyframes;
    await enter(page.getByLabel('Time of K2'), '1.5');
    await enter(page.getByLabel('a about X', { exact: true }), '45');
    const undo = page.getByRole('button', { name: 'Undo', exact: true });
    const redo = page.getByRole('button', { name: 'Redo', exact: true });
    await expect(undo).toHaveAttribute('title', /Undo: Euler angles of keyframe 2/);
    await undo.click();
    expect((await app.state()).keyframes[1]!.euler[0]).toBe(90);
    expect((await app.state()).keyframes[1]!.time).toBe(1.5);
    await expect(page.getByLabel('a about X', { exact: true })).toHaveValue('90');
    await expect(undo).toHaveAttribute('title', /Undo: Time of keyframe 2/);
    await undo.click();
    expect((await app.state()).keyframes).toEqual(original);
    await expect(redo).toHaveAttribute('title', /Redo: Time of keyframe 2/);
    await redo.click();
    await redo.click();
    expect((await app.state()).keyframes[1]!.euler[0]).toBe(45);
    await expect(redo).toHaveAttribute('aria-disabled', 'true');
  });

  test('Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y undo and redo outside text fields', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('button', { name: 'Delete K2' }).click();
    expect((await app.state()).keyframes).toHaveLength(2);
    await page.getByRole('listbox', { name: 'Keyframes' }).focus();
    await page.keyboard.press('Control+z');
    expect((await app.state()).keyframes).toHaveLength(3);
    await page.keyboard.press('Control+Shift+z');
    expect((await app.state()).keyframes).toHaveLength(2);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+y');
    expect((await app.state()).keyframes).toHaveLength(2);
    await page.keyboard.press('Meta+z');
    expect((await app.state()).keyframes).toHaveLength(3);
  });

  test('Ctrl+Z inside a text field is the field’s own undo, not the scene’s', async ({ app, page }) => {
    await openEditor(app);
    await selectKey(page, 2);
    await page.getByRole('button', { name: 'Delete K2' }).click();
    await selectKey(page, 2);
    const time = page.getByLabel('Time of K2');
    await time.focus();
    await page.keyboard.press('Control+z');
    expect((await app.state()).keyframes).toHaveLength(2);
  });
});

test.describe('keyboard-only use', () => {
  test('select, edit, add and delete keys without a mouse', async ({ app, page }) => {
    await openEditor(app);
    const list = keyList(page);
    await list.focus();
    await page.keyboard.press('ArrowDown');
    await expect(keyOption(page, 1)).toHaveAttribute('aria-selected', 'true');
    await page.keyboard.press('ArrowDown');
    await expect(keyOption(page, 2)).toHaveAttribute('aria-selected', 'true');
    expect((await app.state()).time).toBe(2);
    await page.keyboard.press('End');
    await expect(keyOption(page, 3)).toHaveAttribute('aria-selected', 'true');
    await page.keyboard.press('Home');
    await page.keyboard.press('ArrowDown');

    // Tab reaches the buttons, then the time field, then the mode radios and the angles.
    await page.keyboard.press('Tab');
    await expect(page.getByRole('button', { name: /Add at playhead/ })).toBeFocused();
    await page.keyboard.press('Tab');
    await expect(page.getByRole('button', { name: 'Delete K2' })).toBeFocused();
    await page.keyboard.press('Tab');
    await expect(page.getByLabel('Time of K2')).toBeFocused();
    await page.keyboard.press('Control+a');
    await page.keyboard.type('1.25');
    await page.keyboard.press('Enter');
    expect((await app.state()).keyframes[1]!.time).toBe(1.25);
    await page.keyboard.press('Tab');
    await expect(page.getByRole('radio', { name: 'Euler XYZ' })).toBeFocused();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await expect(page.getByRole('radio', { name: 'Quaternion' })).toBeChecked();
    await page.keyboard.press('Tab');
    await expect(page.getByLabel('quaternion w')).toBeFocused();

    // Delete in the list deletes the selected key.
    await list.focus();
    await page.keyboard.press('Delete');
    expect((await app.state()).keyframes.map((k) => k.time)).toEqual([0, 4]);
    await page.keyboard.press('Delete');
    expect((await app.state()).keyframes).toHaveLength(2);
    await expect(page.getByRole('button', { name: /^Delete/ })).toHaveAccessibleDescription(/at least 2 keyframes/);
  });
});

test('the keyframes panel passes an axe check with an error and a notice showing', async ({ app, page }) => {
  await openEditor(app);
  await selectKey(page, 2);
  await enter(page.getByLabel('a about X', { exact: true }), 'oops');
  await page.getByRole('radio', { name: 'Quaternion' }).check();
  await enter(page.getByLabel('quaternion w'), '3');
  await enter(page.getByLabel('quaternion x'), 'three');
  await expect(page.getByText(/Normalised: \|q\| was/)).toBeVisible();
  expect(await app.axe()).toEqual([]);
});
