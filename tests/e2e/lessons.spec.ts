import type { Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { test, expect } from './fixtures';

const LESSONS = [
  { id: 'tweening', title: 'Keyframes and tweening', keys: [0, 1] },
  { id: 'euler-order', title: 'Euler angles, and why order matters', keys: [0, 2] },
  { id: 'gimbal-lock', title: 'Gimbal lock', keys: [0, 2] },
  { id: 'axis-angle', title: "Euler's theorem and axis-angle", keys: [0, 2] },
  { id: 'quaternion-algebra', title: 'Quaternion algebra', keys: [0, 1, 2, 3] },
  { id: 'quaternion-rotation', title: 'Rotating with quaternions', keys: [0, 2] },
  { id: 'quaternion-matrix', title: 'Quaternion ↔ matrix', keys: [0, 1, 2] },
  { id: 'sphere', title: 'The 4D sphere and geodesics', keys: [0, 2, 4] },
  { id: 'slerp-vs-euler', title: 'SLERP against Euler interpolation', keys: [0, 2, 4] },
  { id: 'several-keys', title: 'Several keyframes: SLERP against SQUAD', keys: [0, 1, 3, 4] },
] as const;

const escape = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const nav = (page: Page) => page.getByRole('navigation', { name: /Lessons/ });
const lessonButton = (page: Page, title: string) => nav(page).getByRole('button', { name: new RegExp(`— ${escape(title)}`) });
const panel = (page: Page) => page.getByRole('tabpanel', { name: 'Lesson' });

const HALF = Math.SQRT1_2;
const third = (2 * Math.PI) / 3;
const s = Math.sin(third / 2) / Math.sqrt(3);

/** How a student completes each task: through the lesson's own controls, or the scene (the Rig, Keyframes and timeline UI set the same). */
const SOLVE: Record<string, (page: Page) => Promise<void>> = {
  tweening: (page) => page.evaluate(() => window.gimbalLab.seek(0.5)),
  'euler-order': (page) => page.evaluate(() => window.gimbalLab.setScene({ order: 'ZYX', frame: 'extrinsic' })),
  'gimbal-lock': (page) =>
    page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [40, 90, 30] }], time: 2 })),
  'axis-angle': (page) =>
    page.evaluate(
      ([w, v]) => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w, x: v, y: v, z: v } }] }),
      [Math.cos(third / 2), s] as const,
    ),
  'quaternion-algebra': async (page) => {
    await page.getByLabel('q₂ w').fill('2');
    await page.getByLabel('q₂ x').fill('3');
    await page.getByLabel('q₂ y').fill('0');
  },
  'quaternion-rotation': (page) =>
    page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w: -0.7071, x: 0, y: 0, z: -0.7071 } }] })),
  'quaternion-matrix': (page) =>
    page.evaluate(
      (h) => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, q: { w: h, x: 0, y: 0, z: -h } }, { time: 2, euler: [180, 0, 0] }], time: 2 }),
      HALF,
    ),
  sphere: (page) => page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [0, 0, 270] }] })),
  'slerp-vs-euler': (page) => panel(page).getByRole('radio', { name: /direct/ }).check(),
  'several-keys': (page) =>
    page.evaluate(() => window.gimbalLab.setScene({ keyframes: [0, 1, 3, 4].map((t) => ({ time: t, euler: [30 * t, 0, 0] as [number, number, number] })) })),
};

test.describe('lessons', () => {
  test('the Lessons navigation has the ten lessons in order, one button each, named with the title', async ({ app, page }) => {
    await app.open();
    const buttons = nav(page).getByRole('button');
    await expect(buttons).toHaveCount(10);
    for (const [i, lesson] of LESSONS.entries()) {
      await expect(buttons.nth(i)).toHaveAccessibleName(new RegExp(`^${i + 1} .* — ${escape(lesson.title)}$`));
    }
    // Ten fit in the header at 1280×720: the navigation does not scroll.
    const overflow = await nav(page).evaluate((n) => n.scrollWidth - n.clientWidth);
    expect(overflow).toBeLessThanOrEqual(1);
  });

  test('walks every lesson: its preset is applied, its task starts open, and completing it is checked and remembered', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    for (const [i, lesson] of LESSONS.entries()) {
      await lessonButton(page, lesson.title).click();
      await expect(lessonButton(page, lesson.title)).toHaveAttribute('aria-current', 'true');
      await expect(panel(page).getByRole('heading', { name: lesson.title, level: 2 })).toBeVisible();
      await expect(panel(page).getByText(`Lesson ${i + 1} of 10`)).toBeVisible();
      const state = await app.state();
      expect(state.lesson).toBe(lesson.id);
      expect(state.keyframes.map((k) => k.time)).toEqual(lesson.keys);
      await expect(panel(page).locator('.task-status')).toHaveText('Not done yet');
      await SOLVE[lesson.id]!(page);
      await expect(panel(page).locator('.task-status')).toHaveText('✓ Done');
      await expect(panel(page).locator('.task-feedback')).not.toBeEmpty();
      await expect(lessonButton(page, lesson.title)).toHaveAccessibleName(/\(done\)$/);
    }
    await expect(panel(page).getByText('10 of 10 lessons done')).toBeVisible();
  });

  test('tasks can be completed through the other panels too: the Rig panel order and the timeline path', async ({ app, page }) => {
    await app.open();
    await lessonButton(page, 'Euler angles, and why order matters').click();
    await page.getByRole('tab', { name: 'Rig' }).click();
    const rig = page.getByRole('tabpanel', { name: 'Rig' });
    // A label that wraps its select is named with the selected option too; the ids are stable.
    await rig.locator('#rig-order').selectOption('ZYX');
    await rig.locator('#rig-frame').selectOption('extrinsic');
    await page.getByRole('tab', { name: 'Lesson' }).click();
    await expect(panel(page).locator('.task-status')).toHaveText('✓ Done');

    await lessonButton(page, 'SLERP against Euler interpolation').click();
    await expect(panel(page).locator('.task-status')).toHaveText('Not done yet');
    await page.getByRole('region', { name: 'Timeline' }).getByLabel('SLERP path').selectOption('direct');
    await expect(panel(page).locator('.task-status')).toHaveText('✓ Done');
    await expect(panel(page).getByRole('radio', { name: /direct/ })).toBeChecked();
  });

  test('each preset is the lesson scene: keys, methods and playhead as the lesson sets them', async ({ app, page }) => {
    await app.open();
    await lessonButton(page, 'Several keyframes: SLERP against SQUAD').click();
    let state = await app.state();
    expect(state.compare).toEqual(['slerp', 'squad']);
    expect(state.keyframes.map((k) => k.time)).toEqual([0, 1, 3, 4]);
    await lessonButton(page, 'Keyframes and tweening').click();
    state = await app.state();
    expect(state.order).toBe('YXZ');
    expect(state.keyframes.map((k) => k.euler)).toEqual([[0, 0, 0], [-90, 0, 0]]);
    expect(state.time).toBe(0);
  });

  test('a preset never loses my scene: "Back to my scene" and Undo both bring it back', async ({ app, page }) => {
    await app.open();
    const mine = { keyframes: [{ time: 0, euler: [10, 20, 30] as [number, number, number] }, { time: 3, euler: [40, 50, 60] as [number, number, number] }] };
    await page.evaluate((scene) => window.gimbalLab.setScene(scene), mine);
    await lessonButton(page, 'Gimbal lock').click();
    expect((await app.state()).keyframes[1]!.euler).toEqual([40, 75, 30]);
    await panel(page).getByRole('button', { name: 'Back to my scene' }).click();
    let state = await app.state();
    expect(state.keyframes.map((k) => k.euler)).toEqual([[10, 20, 30], [40, 50, 60]]);
    expect(state.lesson).toBe('gimbal-lock');
    await expect(panel(page).getByRole('button', { name: 'Back to my scene' })).toBeHidden();

    await lessonButton(page, 'Quaternion algebra').click();
    expect((await app.state()).keyframes).toHaveLength(4);
    await page.keyboard.press('Control+z');
    state = await app.state();
    expect(state.keyframes.map((k) => k.euler)).toEqual([[10, 20, 30], [40, 50, 60]]);
  });

  test('progress survives a reload and can be reset', async ({ app, page }) => {
    await app.open();
    await lessonButton(page, 'Keyframes and tweening').click();
    await page.evaluate(() => window.gimbalLab.seek(0.5));
    await expect(panel(page).locator('.task-status')).toHaveText('✓ Done');
    await page.reload();
    await page.evaluate(() => window.gimbalLab.ready);
    await expect(lessonButton(page, 'Keyframes and tweening')).toHaveAccessibleName(/\(done\)$/);
    await expect(panel(page).getByText('1 of 10 lessons done')).toBeVisible();
    await panel(page).getByRole('button', { name: 'Reset progress' }).click();
    await expect(panel(page).getByText('0 of 10 lessons done')).toBeVisible();
    await expect(lessonButton(page, 'Keyframes and tweening')).not.toHaveAccessibleName(/\(done\)/);
  });

  test('corrupt progress in storage counts as fresh progress', async ({ app, page }) => {
    await page.addInitScript(() => localStorage.setItem('gimbal-lab.progress.v1', '{"version":1,"done":[1,2,'));
    await app.open();
    await expect(panel(page).getByText('0 of 10 lessons done')).toBeVisible();
  });

  test('the quaternion calculator computes i·j = k, j·i = −k, and flags a bad field beside it', async ({ app, page }) => {
    await app.open();
    await lessonButton(page, 'Quaternion algebra').click();
    const calculator = page.getByRole('form', { name: 'Quaternion calculator' });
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
    await expect(calculator.locator('#calc-q1-error')).toBeEmpty();
  });

  test('step buttons move the playhead to each step of the lesson', async ({ app, page }) => {
    await app.open();
    await lessonButton(page, 'Gimbal lock').click();
    const steps = panel(page).getByRole('list').last().getByRole('button');
    await expect(steps).toHaveCount(3);
    await steps.nth(2).click();
    expect((await app.state()).time).toBe(2);
    await expect(steps.nth(2)).toHaveAttribute('aria-current', 'step');
  });

  test('the lessons navigation and panel pass an axe check', async ({ app, page }) => {
    test.setTimeout(180_000);
    const axe = async () =>
      (await new AxeBuilder({ page }).include('#lessons-nav').include('#panel-lesson').withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze())
        .violations.map((v) => ({ id: v.id, targets: v.nodes.map((n) => n.target) }));
    await app.open();
    for (const title of ['Quaternion algebra', 'SLERP against Euler interpolation', 'Keyframes and tweening']) {
      await lessonButton(page, title).click();
      expect(await axe()).toEqual([]);
    }
  });
});
