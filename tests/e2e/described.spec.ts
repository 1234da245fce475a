// The views in words and by keyboard: each view's live description follows the state (once
// it settles, never a flood while playing), a Describe button gives the full description, a
// pass near gimbal lock is said once, the rig's rings turn from the keyboard, formulas are
// no tab stops, a skip link leads to Play, and crowded S³ labels merge. Through roles and
// labels; each view's description region is found by its class (it is visually hidden).
import type { Page } from '@playwright/test';
import { test, expect, THREE_KEYS } from './fixtures';

const VIEWS = [
  { id: 'view-gimbal', button: 'Describe the gimbal rig in words', region: 'Gimbal rig in words' },
  { id: 'view-sphere', button: 'Describe the S³ view in words', region: 'S³ view in words' },
  { id: 'view-stage', button: 'Describe the stage in words', region: 'Stage in words' },
  { id: 'view-plots', button: 'Describe the plots in words', region: 'Plots in words' },
] as const;

const live = (page: Page, id: string) => page.getByTestId(id).locator('.view-live');

async function setScene(page: Page, scene: unknown): Promise<void> {
  await page.evaluate((s) => window.gimbalLab.setScene(s as Parameters<typeof window.gimbalLab.setScene>[0]), scene);
}

test.describe('the views in words', () => {
  test('each view’s live description follows the state once it settles', async ({ app, page }) => {
    await app.open();
    await setScene(page, THREE_KEYS);
    for (const view of VIEWS) await expect(live(page, view.id)).toHaveText(/at K1 \(0\.00 s\)|a 0\.0°, b 0\.0°, c 0\.0°/);
    const before = await Promise.all(VIEWS.map((v) => live(page, v.id).textContent()));
    await page.evaluate(() => window.gimbalLab.seek(3));
    for (const [i, view] of VIEWS.entries()) await expect(live(page, view.id)).not.toHaveText(before[i]!);
    await expect(live(page, 'view-gimbal')).toHaveText(/^Rig, intrinsic XYZ: a .*°\. (No two rings line up|Nearly locked|Locked)/);
    await expect(live(page, 'view-sphere')).toHaveText(/between K2 and K3, 50 % of the way \(3\.00 s\).*Euler angles 1\.\d\d×, SLERP 1\.00×/);
    await expect(live(page, 'view-stage')).toHaveText(/Euler angles: nose .*; SLERP: nose .*; the bodies are \d+° apart\./);
    await expect(live(page, 'view-plots')).toHaveText(/Euler angles peaks at \d+°\/s at \d\.\d\d s.*The speeds differ most at/);
    // Only one view speaks: the rig at first, then the view the student works in; the others stay current in silence.
    await expect(live(page, 'view-gimbal')).toHaveAttribute('aria-live', 'polite');
    for (const id of ['view-sphere', 'view-stage', 'view-plots']) await expect(live(page, id)).toHaveAttribute('aria-live', 'off');
    await page.getByTestId('view-sphere').getByRole('button', { name: 'Reset the S³ camera' }).focus();
    await expect(live(page, 'view-sphere')).toHaveAttribute('aria-live', 'polite');
    await expect(live(page, 'view-gimbal')).toHaveAttribute('aria-live', 'off');
    // The views keep their own aria-label, and the rig's still says whether it is locked.
    await expect(page.getByTestId('view-gimbal')).toHaveAttribute('aria-label', /^Gimbal rig, intrinsic XYZ: .*; not locked, lock gauge \d+%\.$/);
  });

  test('Describe shows the full description, which follows the state, and axe finds nothing', async ({ app, page }) => {
    await app.open();
    await setScene(page, THREE_KEYS);
    for (const view of VIEWS) {
      const button = page.getByRole('button', { name: view.button });
      await expect(button).toHaveAttribute('aria-expanded', 'false');
      await button.click();
      await expect(button).toHaveAttribute('aria-expanded', 'true');
      await expect(page.getByRole('region', { name: view.region, exact: true })).toBeVisible();
    }
    const sphere = page.getByRole('region', { name: 'S³ view in words', exact: true });
    await expect(sphere).toContainText('stereographically from −1');
    await expect(sphere).toContainText(/Euler angles \(orange\) turns \d+°, a detour of 1\.\d\d× the shortest way/);
    await expect(page.getByRole('region', { name: 'Gimbal rig in words', exact: true })).toContainText('Lock comes at b = ±90°');
    await expect(page.getByRole('region', { name: 'Plots in words', exact: true })).toContainText('angular speed');
    const stage = page.getByRole('region', { name: 'Stage in words', exact: true });
    const first = await stage.textContent();
    await page.evaluate(() => window.gimbalLab.seek(2));
    await expect(stage).not.toHaveText(first!);
    await expect(stage).toContainText('Stage at K2 (2.00 s)');
    expect(await app.axe(['#views'])).toEqual([]);
    await page.getByRole('button', { name: VIEWS[1].button }).click();
    await expect(sphere).toBeHidden();
  });

  test('playing says nothing but one line as it passes near the lock', async ({ app, page }) => {
    await app.open();
    await setScene(page, {
      order: 'XYZ', frame: 'intrinsic', compare: ['euler', 'slerp'], time: 0,
      keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [0, 88, 0] }, { time: 4, euler: [0, 0, 0] }],
    });
    // Every view has said the new scene once it settled (slow under load): only then listen.
    await expect(live(page, 'view-plots')).toContainText('44°/s');
    await page.waitForTimeout(1000);
    await page.evaluate(() => {
      const said: string[] = [];
      (window as unknown as { said: string[] }).said = said;
      for (const region of document.querySelectorAll('.view [aria-live]')) {
        new MutationObserver(() => said.push(`${region.getAttribute('aria-live')}: ${region.textContent ?? ''}`)).observe(region, { childList: true, characterData: true, subtree: true });
      }
    });
    await page.evaluate(() => window.gimbalLab.play());
    await page.waitForFunction(() => window.gimbalLab.getState().time > 3, undefined, { timeout: 30_000 });
    await page.evaluate(() => window.gimbalLab.pause());
    const said = await page.evaluate(() => (window as unknown as { said: string[] }).said);
    expect(said).toHaveLength(1);
    expect(said[0]).toMatch(/^polite: Passing near gimbal lock at \d\.\d\d s: b is 8\d\.\d°/);
    // Paused, the views say where they are once more.
    await expect(live(page, 'view-sphere')).toHaveText(/^S³: 3 keys/);
  });
});

test.describe('the rig by keyboard', () => {
  test('a ring slider per ring: arrows turn 1°, Shift+arrows 15°, End takes the middle ring to the lock', async ({ app, page }) => {
    await app.open();
    await setScene(page, { order: 'XYZ', frame: 'intrinsic', keyframes: [{ time: 0, euler: [10, 20, 30] }, { time: 1, euler: [0, 0, 0] }], time: 0 });
    const rig = page.getByTestId('view-gimbal');
    const outer = rig.getByRole('slider', { name: 'Outer ring a, about x' });
    await expect(rig.getByRole('slider', { name: 'Middle ring b, about y' })).toHaveAttribute('aria-valuenow', '20');
    await expect(rig.getByRole('slider', { name: 'Inner ring c, about z' })).toHaveAttribute('aria-valuetext', '30.0°');
    await outer.focus();
    const focus = await outer.evaluate((el) => getComputedStyle(el).outlineWidth);
    expect(parseFloat(focus)).toBeGreaterThanOrEqual(2);
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await app.state()).gimbal.angles).toEqual([11, 20, 30]);
    await page.keyboard.press('Shift+ArrowRight');
    await expect.poll(async () => (await app.state()).gimbal.angles).toEqual([26, 20, 30]);
    await page.keyboard.press('ArrowDown');
    await expect.poll(async () => (await app.state()).gimbal.angles).toEqual([25, 20, 30]);
    await expect(outer).toHaveAttribute('aria-valuenow', '25');
    // The time stayed (the arrows belong to the slider, not to the timeline).
    expect((await app.state()).time).toBe(0);
    await page.keyboard.press('Tab');
    await expect(rig.getByRole('slider', { name: 'Middle ring b, about y' })).toBeFocused();
    await page.keyboard.press('End');
    await expect.poll(async () => (await app.state()).gimbal.locked).toBe(true);
    await expect(rig).toHaveAttribute('aria-label', /gimbal locked: only a \+ c is determined/);
    await expect(live(page, 'view-gimbal')).toHaveText(/Locked: the outer ring \(a, about x\) and the inner ring \(c, about z\) turn about the same axis/);
    // Each press was one undo step.
    await page.keyboard.press('Control+z');
    await expect.poll(async () => (await app.state()).gimbal.angles[1]).toBe(20);
  });
});

test.describe('the tab order', () => {
  test('the first Tab reaches "Skip to playback controls", which leads to Play', async ({ app, page }) => {
    await app.open();
    await page.keyboard.press('Tab');
    const skip = page.getByRole('link', { name: 'Skip to playback controls' });
    await expect(skip).toBeFocused();
    await expect(skip).toBeInViewport();
    const hash = await page.evaluate(() => location.hash);
    await page.keyboard.press('Enter');
    await expect(page.getByRole('button', { name: 'Play' })).toBeFocused();
    expect(await page.evaluate(() => location.hash)).toBe(hash);
  });

  test('formulas are no tab stops (only a formula too wide for its box, which scrolls)', async ({ app, page }) => {
    await app.open();
    await page.getByRole('navigation', { name: /Lessons/ }).getByRole('button').first().click();
    await page.getByRole('tab', { name: 'Rig' }).click();
    await expect(page.locator('#panel-rig .katex').first()).toBeVisible();
    await page.getByRole('tab', { name: 'Lesson' }).click();
    await expect(page.locator('#panel-lesson .katex').first()).toBeVisible();
    await page.waitForTimeout(300);
    const stops = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('[tabindex="0"]')]
        .filter((e) => e.querySelector('.katex') !== null && !e.matches('[role="tabpanel"]'))
        .map((e) => ({ text: (e.textContent ?? '').slice(0, 30), scrolls: e.scrollWidth > e.clientWidth + 1 })),
    );
    expect(stops.filter((s) => !s.scrolls)).toEqual([]);
  });
});

test.describe('crowded views', () => {
  test('S³ key labels that pile up merge into one', async ({ app, page }) => {
    await app.open();
    await setScene(page, {
      compare: ['euler', 'slerp'], time: 0,
      keyframes: [
        { time: 0, euler: [0, 0, 0] }, { time: 1, euler: [0, 0, 0] }, { time: 2, euler: [0, 0, 0] },
        { time: 3, euler: [90, 0, 0] }, { time: 4, euler: [0, 0, 0] },
      ],
    });
    const sphere = page.getByTestId('view-sphere');
    await expect(sphere.locator('.view-label-key:visible', { hasText: /^K1–K3, K5$/ })).toHaveCount(1);
    await expect(sphere.locator('.view-label-key:visible', { hasText: /^K4$/ })).toHaveCount(1);
    await expect(sphere.locator('.view-label-key:visible')).toHaveCount(2);
  });

  test.describe('on a phone', () => {
    test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    test('the S³ legend starts folded and the Legend button unfolds it', async ({ app, page }) => {
      await app.open();
      await page.getByRole('button', { name: 'S³', exact: true }).click();
      const sphere = page.getByTestId('view-sphere');
      await expect(sphere).toBeVisible();
      const toggle = sphere.getByRole('button', { name: 'Show the legend' });
      await expect(toggle).toHaveAttribute('aria-pressed', 'false');
      await expect(sphere.getByText('now (playhead)')).toBeHidden();
      await toggle.click();
      await expect(toggle).toHaveAttribute('aria-pressed', 'true');
      await expect(sphere.getByText('now (playhead)')).toBeVisible();
      expect(await app.axe(['#views'])).toEqual([]);
    });

    test('green feedback text has a contrast of at least 4.5:1 on the task card, in both schemes', async ({ app, page }) => {
      for (const colorScheme of ['light', 'dark'] as const) {
        await page.emulateMedia({ colorScheme });
        await app.open();
        const ratio = await page.evaluate(() => {
          const probe = document.createElement('p');
          probe.style.color = 'var(--ok)';
          probe.style.background = 'var(--panel-2)';
          document.body.append(probe);
          const rgb = (text: string) => (text.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number);
          const style = getComputedStyle(probe);
          const [fg, bg] = [rgb(style.color), rgb(style.backgroundColor)];
          probe.remove();
          const lum = (c: number[]) => {
            const [r, g, b] = c.map((v) => v / 255).map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
            return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
          };
          const [a, b] = [lum(fg), lum(bg)];
          return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
        });
        expect(ratio, colorScheme).toBeGreaterThanOrEqual(4.5);
      }
    });
  });
});
