import {
  EULER_FRAMES, EULER_ORDERS, lockedCombination, singularMiddleAngles, type EulerFrame, type EulerOrder,
} from '../../src/math';
import { outerRingPoint, rigBand } from './rigScreen';
import { test, expect } from './fixtures';
import type { Page } from '@playwright/test';

const LOCKED_XYZ = { order: 'XYZ', keyframes: [{ time: 0, euler: [30, 90, 10] }, { time: 1, euler: [0, 0, 0] }] } as const;

async function setScene(page: Page, scene: unknown, time = 0): Promise<void> {
  await page.evaluate(
    ([s, t]) => {
      window.gimbalLab.setScene(s as Parameters<typeof window.gimbalLab.setScene>[0]);
      window.gimbalLab.seek(t as number);
    },
    [scene, time] as const,
  );
}

async function openRigPanel(page: Page): Promise<void> {
  await page.getByRole('tab', { name: 'Rig' }).click();
  await expect(page.getByRole('tabpanel', { name: 'Rig' })).toBeVisible();
}

test.describe('the gimbal rig', () => {
  test('locks on the setScene example and gives the entered angles back exactly', async ({ app, page }) => {
    await app.open();
    await setScene(page, LOCKED_XYZ);
    const { gimbal } = await app.state();
    expect(gimbal.locked).toBe(true);
    expect(gimbal.angles).toEqual([30, 90, 10]);
    await openRigPanel(page);
    await expect(page.getByRole('status').filter({ hasText: 'Gimbal lock' })).toHaveText(
      'Gimbal lock: only a + c is determined — 3 degrees of freedom became 2.',
    );
    await expect(page.getByTestId('view-gimbal')).toContainText('Gimbal lock: only a + c counts');
  });

  test('shows the lock appear and clear as the middle slider reaches 90° and leaves it', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', keyframes: [{ time: 0, euler: [30, 85, 10] }, { time: 1, euler: [0, 0, 0] }] });
    await openRigPanel(page);
    const middle = page.getByRole('slider', { name: /^b about y/ });
    const gauge = page.getByRole('meter');
    const message = page.locator('.rig-lock-message');
    const gaugeAt = async () => Number(await gauge.getAttribute('value'));

    await expect(message).toHaveText('');
    const at85 = await gaugeAt();
    await middle.focus();
    for (let i = 0; i < 4; i++) await middle.press('ArrowRight');
    await expect.poll(async () => (await app.state()).gimbal.angles[1]).toBe(89);
    const at89 = await gaugeAt();
    expect(at89).toBeLessThan(at85);
    expect(at89).toBeGreaterThan(0);
    expect((await app.state()).gimbal.locked).toBe(false);

    await middle.press('ArrowRight');
    await expect.poll(async () => (await app.state()).gimbal.locked).toBe(true);
    await expect(message).toHaveText(/only a \+ c is determined/);
    expect(await gaugeAt()).toBeLessThan(1e-7);
    await expect(page.getByTestId('view-gimbal')).toHaveAttribute('aria-label', /gimbal locked: only a \+ c is determined/);

    await middle.press('ArrowRight');
    expect((await app.state()).gimbal.angles[1]).toBe(90);
    await middle.press('ArrowLeft');
    await expect.poll(async () => (await app.state()).gimbal.locked).toBe(false);
    await expect(message).toHaveText('');
    await expect(page.getByTestId('view-gimbal')).toHaveAttribute('aria-label', /not locked/);
    expect((await app.state()).gimbal.angles).toEqual([30, 89, 10]);

    await middle.fill('-90');
    await expect(message).toHaveText(/only a − c is determined/);
  });

  test('works from the keyboard alone: tabs, order, sliders, typed angles, the lost-axis turn', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }] });
    await page.getByRole('tab', { name: 'Lesson' }).focus();
    await page.keyboard.press('ArrowRight');
    await expect(page.getByRole('tab', { name: 'Rig' })).toHaveAttribute('aria-selected', 'true');

    const tabTo = async (name: RegExp | string) => {
      const target = typeof name === 'string' ? page.getByRole('combobox', { name }) : page.getByRole('textbox', { name });
      for (let i = 0; i < 12; i++) {
        if (await target.evaluate((el) => el === document.activeElement)) return;
        await page.keyboard.press('Tab');
      }
      await expect(target).toBeFocused();
    };

    await tabTo('Euler order');
    await page.keyboard.press('ArrowDown');
    await expect.poll(async () => (await app.state()).order).toBe('XZY');
    await page.keyboard.press('ArrowUp');
    await expect.poll(async () => (await app.state()).order).toBe('XYZ');

    await page.keyboard.press('Tab'); // frame
    await page.keyboard.press('Tab'); // slider a
    await expect(page.getByRole('slider', { name: /^a about x/ })).toBeFocused();
    await page.keyboard.press('PageUp');
    await page.keyboard.press('ArrowUp');
    await expect.poll(async () => (await app.state()).keyframes[0]!.euler).toEqual([16, 0, 0]);
    await page.keyboard.press('PageDown');
    await expect.poll(async () => (await app.state()).keyframes[0]!.euler).toEqual([1, 0, 0]);

    await page.keyboard.press('Tab');
    const field = page.getByRole('textbox', { name: /^a about x/ });
    await expect(field).toBeFocused();
    await page.keyboard.press('Control+A');
    await page.keyboard.type('200');
    await page.keyboard.press('Enter');
    await expect.poll(async () => (await app.state()).keyframes[0]!.euler).toEqual([-160, 0, 0]);
    await expect(field).toHaveValue('-160');
    await expect(field).toHaveAccessibleDescription(/Wrapped to -160°/);

    for (const [typed, error] of [['abc', /is not a number/], ['', /Enter an angle/], ['1e999', /too large/]] as const) {
      await page.keyboard.press('Control+A');
      await page.keyboard.press('Backspace');
      if (typed) await page.keyboard.type(typed);
      await page.keyboard.press('Enter');
      await expect(field).toHaveAttribute('aria-invalid', 'true');
      await expect(field).toHaveAccessibleDescription(error);
    }
    expect((await app.state()).keyframes[0]!.euler).toEqual([-160, 0, 0]);
    await page.keyboard.press('Escape');
    await expect(field).toHaveValue('-160');

    await page.keyboard.press('Tab'); // slider b
    await expect(page.getByRole('slider', { name: /^b about y/ })).toBeFocused();
    await page.keyboard.press('End');
    await expect.poll(async () => (await app.state()).gimbal.locked).toBe(true);

    const turn = page.getByRole('button', { name: 'Try to turn about the lost axis' });
    for (let i = 0; i < 12 && !(await turn.evaluate((el) => el === document.activeElement)); i++) await page.keyboard.press('Tab');
    await expect(turn).toBeFocused();
    await page.keyboard.press('Enter');
    await expect(page.locator('.rig-turn-result')).toContainText('the Euler rates blow up, the rings jump');
  });

  test('reports lock, its combination and the exact angles in every order and frame', async ({ app, page }) => {
    test.setTimeout(240_000);
    await app.open();
    const cases: { order: EulerOrder; frame: EulerFrame; middle: number; combination: string }[] = [];
    for (const order of EULER_ORDERS) {
      for (const frame of EULER_FRAMES) {
        for (const singular of singularMiddleAngles(order)) {
          const c = lockedCombination(order, singular, frame);
          cases.push({ order, frame, middle: Math.round((singular * 180) / Math.PI), combination: c === 'a+c' ? 'a + c' : 'a − c' });
        }
      }
    }
    for (const { order, frame, middle, combination } of cases) {
      await setScene(page, { order, frame, compare: ['euler', 'slerp'], keyframes: [{ time: 0, euler: [20, middle, -35] }, { time: 1, euler: [5, 45, 5] }] });
      const { gimbal } = await app.state();
      expect(gimbal, `${frame} ${order} at b = ${middle}`).toEqual({ angles: [20, middle, -35], locked: true });
      await expect(page.getByTestId('view-gimbal')).toHaveAttribute(
        'aria-label',
        `Gimbal rig, ${frame} ${order}: ${ariaAngles(order, frame, [20, middle, -35])}; gimbal locked: only ${combination} is determined, 3 degrees of freedom became 2.`,
      );
      await setScene(page, { keyframes: [{ time: 0, euler: [20, 45, -35] }, { time: 1, euler: [5, 45, 5] }] });
      expect((await app.state()).gimbal).toEqual({ angles: [20, 45, -35], locked: false });
      await expect(page.getByTestId('view-gimbal')).toHaveAttribute('aria-label', /; not locked, lock gauge \d+%\.$/);
    }
  });

  test('switching the order keeps the pose and says when that crosses a lock', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }] });
    await openRigPanel(page);
    const before = (await app.state()).keyframes[0]!.q;
    await page.getByRole('combobox', { name: 'Euler order' }).selectOption('ZXZ');
    const after = await app.state();
    expect(after.order).toBe('ZXZ');
    expect(after.keyframes[0]!.q).toEqual(before);
    expect(after.gimbal.locked).toBe(true);
    await expect(page.locator('.rig-order-notice')).toContainText('This crosses a lock: the rig is now locked: only a + c is determined');
    await page.getByRole('combobox', { name: 'Frame' }).selectOption('extrinsic');
    expect((await app.state()).frame).toBe('extrinsic');
    await expect(page.getByTestId('view-gimbal')).toHaveAttribute('aria-label', /^Gimbal rig, extrinsic ZXZ: c = .* about z \(outer ring\)/);
    await expect(page.getByText('Outer ring: c about world z, the last rotation applied.')).toBeVisible();
  });

  test('turns a ring when it is dragged, as one undo step', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }] });
    const view = page.getByTestId('view-gimbal');
    await view.getByRole('button', { name: 'Reset view' }).click();
    const box = (await view.boundingBox())!;
    const { x, y } = outerRingPoint(box, await rigBand(view));
    await page.mouse.move(x, y);
    await page.mouse.down();
    // The moves arrive in one task, as a quick drag would: a busy test machine can space real
    // input events more than the store's merge window (1 s) apart.
    await view.evaluate((element, [x0, y0]) => {
      for (let i = 1; i <= 5; i++) {
        element.dispatchEvent(new PointerEvent('pointermove', { pointerId: 1, pointerType: 'mouse', clientX: x0!, clientY: y0! + 8 * i, buttons: 1, bubbles: true }));
      }
    }, [x, y]);
    await page.mouse.up();
    const dragged = (await app.state()).keyframes[0]!.euler;
    expect(dragged[0]).toBeGreaterThan(5);
    expect([dragged[1], dragged[2]]).toEqual([0, 0]);
    await expect(view).toHaveAttribute('aria-label', new RegExp(`a = ${dragged[0].toFixed(1)}° about x`));
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    expect((await app.state()).keyframes[0]!.euler).toEqual([0, 0, 0]);
  });

  test('a ring dragged by the pointer is drawn as the pointer moves, at most once a frame, and ends where the pointer is', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }] });
    const view = page.getByTestId('view-gimbal');
    await view.getByRole('button', { name: 'Reset view' }).click();
    const { x, y } = outerRingPoint((await view.boundingBox())!, await rigBand(view));
    const nextFrames = (n: number) => page.evaluate((n) => new Promise<void>((done) => {
      const tick = (k: number) => (k === 0 ? done() : requestAnimationFrame(() => tick(k - 1)));
      tick(n);
    }), n);
    // Each raw move (pointerrawupdate, heard at the window before the view and after it): the
    // frames drawn and the ring's angle, before the view handled it and after; and the animation
    // frames begun meanwhile.
    await page.evaluate(() => {
      const probe = { moves: [] as { before: number; after: number; angleBefore: number; angleAfter: number }[], begun: 0 };
      const frames = () => window.gimbalLab.stats().framesRendered;
      const angle = () => window.gimbalLab.getState().keyframes[0]!.euler[0];
      let heard: { before: number; angleBefore: number } | null = null;
      window.addEventListener('pointerrawupdate', () => (heard = { before: frames(), angleBefore: angle() }), true);
      window.addEventListener('pointerrawupdate', () => heard && probe.moves.push({ ...heard, after: frames(), angleAfter: angle() }));
      const count = () => {
        probe.begun++;
        requestAnimationFrame(count);
      };
      requestAnimationFrame(count);
      (window as unknown as { rawProbe: typeof probe }).rawProbe = probe;
    });
    const probe = () => page.evaluate(() => (window as unknown as { rawProbe: { moves: { before: number; after: number; angleBefore: number; angleAfter: number }[]; begun: number } }).rawProbe);
    await page.mouse.move(x, y);
    await page.mouse.down();
    // Slow moves, a frame apart: each is turned and drawn as it comes, not at the next frame.
    for (let i = 1; i <= 4; i++) {
      await page.mouse.move(x, y + 6 * i);
      await nextFrames(2);
    }
    const slow = (await probe()).moves.slice(-4);
    expect(slow).toHaveLength(4);
    for (const move of slow) {
      expect(move.after, 'a raw move is drawn at once').toBe(move.before + 1);
      expect(move.angleAfter).not.toBe(move.angleBefore);
    }
    const atSlowEnd = (await app.state()).keyframes[0]!.euler[0];
    // Back to the press, then a burst of moves in one go (a fast mouse): at most one drawing a
    // frame, and the ring ends at the angle the last position gives, as the slow moves did.
    await page.mouse.move(x, y);
    await nextFrames(3);
    const { begun, moves } = await probe();
    const framesBefore = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
    const cdp = await page.context().newCDPSession(page);
    await Promise.all([1, 2, 3, 4].map((i) => cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x, y: y + 6 * i, button: 'left', buttons: 1 })));
    await nextFrames(3);
    const after = await probe();
    const drawn = (await page.evaluate(() => window.gimbalLab.stats().framesRendered)) - framesBefore;
    // (The browser may merge raw moves that come faster than the page takes them.)
    expect(after.moves.length - moves.length, 'the moves were heard raw').toBeGreaterThan(0);
    expect(drawn).toBeGreaterThan(0);
    expect(drawn, 'at most one drawing for each frame begun, and the first move').toBeLessThanOrEqual(after.begun - begun + 1);
    expect((await app.state()).keyframes[0]!.euler[0]).toBe(atSlowEnd);
    await page.mouse.up();
    expect((await app.state()).keyframes[0]!.euler[0]).toBe(atSlowEnd);
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    expect((await app.state()).keyframes[0]!.euler).toEqual([0, 0, 0]);
    await cdp.detach();
  });

  test('a ring turned by an arrow key is drawn as the key comes, once between two frames', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [10, 20, 30] }] });
    const slider = page.getByRole('slider', { name: /^Outer ring/ });
    await slider.focus();
    // Two presses in one task (between two frames): the first is drawn in its handler, the second by the next frame.
    const drawn = await slider.evaluate(async (element) => {
      const frames = () => window.gimbalLab.stats().framesRendered;
      const press = () => {
        const before = frames();
        element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true, cancelable: true }));
        return frames() - before;
      };
      await new Promise((resolve) => requestAnimationFrame(resolve));
      const inHandler = [press(), press()];
      const before = frames();
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      element.dispatchEvent(new KeyboardEvent('keyup', { key: 'ArrowRight', bubbles: true }));
      return { inHandler, byTheFrames: frames() - before };
    });
    expect(drawn.inHandler).toEqual([1, 0]);
    expect(drawn.byTheFrames).toBeGreaterThanOrEqual(1);
    expect((await app.state()).keyframes[0]!.euler).toEqual([2, 0, 0]);
  });

  test('plays the turn about the lost axis on the rig', async ({ app, page }) => {
    await app.open();
    await setScene(page, LOCKED_XYZ);
    await openRigPanel(page);
    const before = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
    await page.getByRole('button', { name: 'Try to turn about the lost axis' }).click();
    await expect(page.locator('.rig-turn-result')).toContainText(/moved the angles by a [+−]\d/);
    await expect.poll(() => page.evaluate(() => window.gimbalLab.stats().framesRendered)).toBeGreaterThan(before + 5);
    // The store is untouched: the turn is a demonstration, not an edit.
    expect((await app.state()).gimbal).toEqual({ angles: [30, 90, 10], locked: true });
  });

  test('shows both methods in typeset readouts', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', compare: ['euler', 'slerp'], keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [0, 90, 0] }] });
    await page.getByRole('tab', { name: 'Readouts' }).click();
    const panel = page.getByRole('tabpanel', { name: 'Readouts' });
    await expect(panel.getByRole('heading', { name: 'First method: Euler angles' })).toBeVisible();
    await expect(panel.getByRole('heading', { name: 'Second method: SLERP' })).toBeVisible();
    await expect(panel.locator('.katex')).toHaveCount(8);
    await expect(panel.locator('annotation').nth(1)).toHaveText(/^q = 1\.0000 \+ 0\.0000\\,i/);
    await page.evaluate(() => window.gimbalLab.seek(1));
    await expect(panel.locator('annotation').nth(0)).toHaveText('(a, b, c) = (0.0^\\circ,\\ 90.0^\\circ,\\ 0.0^\\circ)');
    await expect(panel.getByText('(gimbal lock: only a + c is determined)').first()).toBeVisible();
  });

  test('passes an axe check of the page with the rig locked, the rig panel and then the readouts open', async ({ page, app }) => {
    test.setTimeout(180_000);
    await app.open();
    await setScene(page, LOCKED_XYZ);
    await openRigPanel(page);
    await expect(page.locator('#panel-rig .katex').first()).toBeVisible();
    expect(await app.axe()).toEqual([]);
    await page.getByRole('tab', { name: 'Readouts' }).click();
    await expect(page.locator('#panel-readouts .katex').first()).toBeVisible();
    expect(await app.axe()).toEqual([]);
  });

  test('draws the locked rig clearly (screenshot kept as a test artefact)', async ({ app, page }, testInfo) => {
    await app.open();
    await setScene(page, LOCKED_XYZ);
    const view = page.getByTestId('view-gimbal');
    await expect(view).toHaveAttribute('aria-label', /gimbal locked/);
    await expect(view.getByText('lost axis')).toBeVisible();
    await expect(view.getByText('a = 30.0° (x)')).toBeVisible();
    await expect(view.getByText('b = 90.0° (y)')).toBeVisible();
    await expect(view.getByText('c = 10.0° (z)')).toBeVisible();
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    const path = testInfo.outputPath('rig-locked.png');
    await view.screenshot({ path });
    await testInfo.attach('locked rig', { path, contentType: 'image/png' });
  });
});

function ariaAngles(order: EulerOrder, frame: EulerFrame, angles: [number, number, number]): string {
  const axes = [...order].map((c) => c.toLowerCase());
  const rings = frame === 'intrinsic' ? [0, 1, 2] : [2, 1, 0];
  const names = ['outer', 'middle', 'inner'];
  const fmt = (v: number) => (v < 0 ? `−${Math.abs(v).toFixed(1)}` : v.toFixed(1));
  return rings.map((i, k) => `${'abc'[i]} = ${fmt(angles[i]!)}° about ${axes[i]} (${names[k]} ring)`).join(', ');
}
