// Classroom-grade layout: for every lesson's preset, at 1280×720 and in presenter mode at
// 1920×1080, no visible text is too small to read from the back of a room, no control is cut
// off or lies on text or on another control, and no row overflows sideways; on a phone and a
// tablet nothing is cut off horizontally and every view can be reached. A page with a finding is
// screenshot and attached to the test; E2E_SHOTS=1 keeps a screenshot of every lesson in each mode.
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { audit, auditScreen, DESKTOP, HANDHELD, lessonCount, openLesson, PRESENTER, settled } from './layoutAudit';

// The 3D views draw on a dark background; the screenshots show the scheme they are drawn for.
// Emulated on the page (the tidy-up undoes it), so the tests share the pages the other specs open
// with the same window, not contexts of their own.
test.beforeEach(async ({ page }) => page.emulateMedia({ colorScheme: 'dark' }));

const axisFontPx = (page: Page) =>
  page.evaluate(() => {
    // What the canvas axes were drawn at, and what the stylesheet asks for now: both count.
    const plots = document.querySelector<HTMLElement>('.plots')!;
    return Math.min(Number(plots.dataset.axisPx), parseFloat(getComputedStyle(plots).getPropertyValue('--plot-axis-size')));
  });

test.describe('layout at 1280×720', () => {
  test('every lesson: text at least 13 px, nothing cut off, nothing on a control', async ({ app, page }, testInfo) => {
    test.setTimeout(180_000);
    await app.open();
    const found: string[] = [];
    const sizes: number[] = [];
    const count = await lessonCount(page);
    for (let i = 0; i < count; i++) {
      const name = await openLesson(page, i);
      const { result, found: here } = await auditScreen(page, testInfo, DESKTOP, `lesson ${i + 1} (${name})`, `desktop-lesson-${i + 1}`);
      sizes.push(result.smallest.px);
      found.push(...here);
    }
    // The other panels, once each, in gimbal lock (its badges and messages are the widest text).
    await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [-30, 90, 10] }, { time: 1, euler: [30, 90, -170] }], time: 0 }));
    for (const tab of ['Rig', 'Keyframes', 'Readouts', 'Share']) {
      await page.getByRole('tab', { name: tab }).click();
      if (tab === 'Keyframes') await page.locator('#ke-list').getByRole('option').first().click();
      await settled(page);
      found.push(...(await auditScreen(page, testInfo, DESKTOP, `the ${tab} panel`, `desktop-panel-${tab.toLowerCase()}`)).found);
    }
    expect(await axisFontPx(page), 'the plots draw their axes at the scale’s size').toBeGreaterThanOrEqual(13);
    testInfo.annotations.push({ type: 'smallest text (px)', description: String(Math.min(...sizes)) });
    expect(found).toEqual([]);
  });

  test('the side panel’s tabs sit in one row, and the panel widens with the screen', async ({ app, page }) => {
    await app.open();
    const tops = await page.getByRole('tab').evaluateAll((tabs) => tabs.map((t) => Math.round(t.getBoundingClientRect().top)));
    expect(new Set(tops).size).toBe(1);
    const narrow = (await page.locator('#side').boundingBox())!.width;
    await page.setViewportSize({ width: 1920, height: 1080 });
    await expect.poll(async () => (await page.locator('#side').boundingBox())!.width).toBeGreaterThan(narrow + 100);
    const wideTops = await page.getByRole('tab').evaluateAll((tabs) => tabs.map((t) => Math.round(t.getBoundingClientRect().top)));
    expect(new Set(wideTops).size).toBe(1);
  });

  test('between a tablet and a wide screen (1180×720), too, nothing is cut off', async ({ app, page }, testInfo) => {
    await page.setViewportSize({ width: 1180, height: 720 });
    await app.open();
    await openLesson(page, 8);
    expect((await auditScreen(page, testInfo, DESKTOP, '1180×720', 'desktop-1180-lesson-9')).found).toEqual([]);
  });

    test('a notice has a strip of its own: it covers no view, legend, control or panel', async ({ app, page }) => {
    await app.open();
    await openLesson(page, 2);
    const status = page.getByRole('status').and(page.locator('#status'));
    await expect(status).not.toBeEmpty();
    const box = (await status.boundingBox())!;
    for (const selector of ['#views', '.tab-panel:not([hidden])', '#timeline', '.app-header']) {
      const other = (await page.locator(selector).boundingBox())!;
      const overlaps = box.x < other.x + other.width && other.x < box.x + box.width && box.y < other.y + other.height && other.y < box.y + box.height;
      expect(overlaps, `the status strip overlaps ${selector}`).toBe(false);
    }
  });

  test.describe(() => {
    // page.clock replaces the page's timers from start-up on, and stays with the page: a page of its own.
    test.use({ freshPage: true });
    test('the same notice twice is shown once, and said again', async ({ app, page }) => {
      // Time flows as usual; the clock lets the test jump past the quiet time without waiting.
      await page.clock.install();
      await app.open();
      await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [0, 1, 2, 3].map((t) => ({ time: t, euler: [10 * t, 0, 0] as [number, number, number] })) }));
      await page.getByRole('tab', { name: 'Keyframes' }).click();
      const status = page.locator('#status');
      await page.locator('#ke-list').getByRole('option').nth(1).click();
      await page.getByRole('button', { name: /^Delete/ }).click();
      await expect(status).toHaveText(/delete/i);
      const said = await status.textContent();
      // Record what the live region goes through: a repeat clears it and sets the words again.
      await page.evaluate(() => {
        const texts: string[] = [];
        (window as unknown as { statusTexts: string[] }).statusTexts = texts;
        new MutationObserver(() => texts.push(document.getElementById('status')!.textContent ?? '')).observe(document.getElementById('status')!, {
          childList: true, characterData: true, subtree: true,
        });
      });
      // Past the quiet time that keeps one drag's steps to one notice.
      await page.clock.fastForward(2000);
      await page.locator('#ke-list').getByRole('option').nth(1).click();
      await page.getByRole('button', { name: /^Delete/ }).click();
      await expect.poll(() => page.evaluate(() => (window as unknown as { statusTexts: string[] }).statusTexts)).toEqual(['', said]);
      await expect(status).toHaveText(said!);
      await expect(page.locator('#status')).toHaveCount(1);
    });
  });
});

test.describe('the layout audit', () => {
  test('finds small text, a cut-off control, a select too narrow for its choice, overflow, and text or controls lying on each other', async ({ app, page }) => {
    await app.open();
    await page.evaluate(() => {
      const side = document.querySelector<HTMLElement>('.tab-panel:not([hidden])')!;
      const fixture = document.createElement('div');
      fixture.id = 'audit-fixture';
      fixture.style.cssText = 'position: relative; height: 120px;';
      const small = Object.assign(document.createElement('p'), { textContent: 'tiny print' });
      small.style.cssText = 'font-size: 10px; margin: 0;';
      const first = Object.assign(document.createElement('button'), { textContent: 'First' });
      const second = Object.assign(document.createElement('button'), { textContent: 'Second' });
      first.style.cssText = 'position: absolute; left: 0; top: 30px;';
      second.style.cssText = 'position: absolute; left: 10px; top: 34px;';
      const cover = Object.assign(document.createElement('span'), { textContent: 'covering words' });
      cover.style.cssText = 'position: absolute; left: 120px; top: 30px;';
      const under = Object.assign(document.createElement('span'), { textContent: 'words beneath' });
      under.style.cssText = 'position: absolute; left: 126px; top: 34px;';
      const box = document.createElement('div');
      box.style.cssText = 'position: absolute; left: 0; top: 80px; width: 60px; overflow: hidden; white-space: nowrap;';
      const cut = Object.assign(document.createElement('button'), { textContent: 'A button too wide for its box' });
      box.append(cut);
      // A select narrower than its chosen option (its text would be cut short), and one that fits.
      const narrow = document.createElement('select');
      narrow.append(new Option('A choice far too long for its select'));
      narrow.style.cssText = 'position: absolute; left: 200px; top: 80px; width: 80px;';
      const roomy = document.createElement('select');
      roomy.append(new Option('Fits'), new Option('A longer option, not chosen'));
      roomy.style.cssText = 'position: absolute; left: 200px; top: 0; width: 150px;';
      fixture.append(small, first, second, cover, under, box, narrow, roomy);
      side.prepend(fixture);
    });
    const result = await audit(page, DESKTOP);
    expect(result.small.join('\n')).toContain('tiny print');
    expect(result.controlOnControl.join('\n')).toMatch(/"First" lies on .*"Second"/);
    expect(result.textOnText.join('\n')).toMatch(/covering words.*words beneath/);
    expect(result.clipped.join('\n')).toContain('A button too wide');
    expect(result.clipped.join('\n')).toMatch(/"A choice far too long for its select" does not fit \(\d+ px in 80 px\)/);
    expect(result.clipped.join('\n')).not.toContain('"Fits"');
    expect(result.overflowing.join('\n')).toMatch(/content \d+ px wide in 60 px/);
    expect(result.textOnControl.join('\n')).toMatch(/"Second"/);
    // The planted elements are the test's, not the app's: reset() does not know them.
    await page.evaluate(() => document.getElementById('audit-fixture')!.remove());
  });
});

test.describe('presenter mode at 1920×1080', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });

  test('every lesson: text at least 20 px in the views, the plots and the caption, nothing cut off', async ({ app, page }, testInfo) => {
    test.setTimeout(180_000);
    await app.open();
    const found: string[] = [];
    const sizes: number[] = [];
    const count = await lessonCount(page);
    await page.keyboard.press('p');
    await expect(page.locator('html')).toHaveClass(/presenter/);
    for (let i = 0; i < count; i++) {
      // The header's lessons are hidden at the projector: openLesson presses the lesson's
      // button there all the same (one re-render per lesson, where leaving and coming back costs three).
      const name = await openLesson(page, i);
      const { result, found: here } = await auditScreen(page, testInfo, PRESENTER, `presenter, lesson ${i + 1} (${name})`, `presenter-lesson-${i + 1}`);
      sizes.push(result.smallest.px);
      found.push(...here);
      if (await page.getByTestId('view-plots').isVisible()) {
        expect(await axisFontPx(page), 'the plots’ axis text').toBeGreaterThanOrEqual(PRESENTER.viewMinPx);
      }
    }
    testInfo.annotations.push({ type: 'smallest text (px)', description: String(Math.min(...sizes)) });
    expect(found).toEqual([]);
  });
});

test.describe('on a phone (390×844)', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('every lesson fits the width, and every view can be brought up', async ({ app, page }, testInfo) => {
    test.setTimeout(180_000);
    await app.open();
    const found: string[] = [];
    const count = await lessonCount(page);
    for (let i = 0; i < count; i++) {
      const name = await openLesson(page, i);
      found.push(...(await auditScreen(page, testInfo, HANDHELD, `phone, lesson ${i + 1} (${name})`, `phone-lesson-${i + 1}`, true)).found);
    }
    expect(found).toEqual([]);

    const switcher = page.getByRole('group', { name: 'Views' });
    const views = [['Rig', 'view-gimbal'], ['S³', 'view-sphere'], ['Stage', 'view-stage'], ['Plots', 'view-plots']] as const;
    for (const [label, id] of views) {
      await switcher.getByRole('button', { name: label }).click();
      await expect(switcher.getByRole('button', { name: label })).toHaveAttribute('aria-pressed', 'true');
      const view = page.getByTestId(id);
      await expect(view).toBeVisible();
      for (const [, other] of views) if (other !== id) await expect(page.getByTestId(other)).toBeHidden();
      const box = (await view.boundingBox())!;
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(390);
      expect(box.width).toBeGreaterThan(340);
      expect(box.height).toBeGreaterThan(300);
    }
    // Formulas in a narrow panel: shrunk to fit, or (past the shrink floor) scrolling and reachable by keyboard.
    await page.getByRole('tab', { name: 'Readouts' }).click();
    await settled(page);
    const formulas = await page.locator('#panel-readouts .readout-formula').evaluateAll((boxes) =>
      boxes.map((b) => ({ fits: b.scrollWidth <= b.clientWidth + 1, focusable: (b as HTMLElement).tabIndex === 0, fit: Number((b as HTMLElement).style.getPropertyValue('--fit') || 1) })),
    );
    expect(formulas.length).toBeGreaterThan(0);
    for (const f of formulas) {
      expect(f.fits || f.focusable).toBe(true);
      expect(f.fit).toBeGreaterThanOrEqual(0.8);
    }
    expect((await auditScreen(page, testInfo, HANDHELD, 'phone, the Readouts panel', 'phone-panel-readouts', true)).found).toEqual([]);

    // The timeline is usable: a wide scrubber, in the window's width.
    const scrubber = (await page.getByRole('slider', { name: 'Playhead time' }).boundingBox())!;
    expect(scrubber.width).toBeGreaterThan(300);
    expect(scrubber.x + scrubber.width).toBeLessThanOrEqual(390);
  });
});

test.describe('on a tablet (820×1180)', () => {
  test.use({ viewport: { width: 820, height: 1180 }, hasTouch: true, isMobile: true });

  test('all four views show at once, the panels below, nothing cut off', async ({ app, page }, testInfo) => {
    test.setTimeout(120_000);
    await app.open();
    await openLesson(page, 0);
    for (const id of ['view-gimbal', 'view-sphere', 'view-stage', 'view-plots']) {
      const box = (await page.getByTestId(id).boundingBox())!;
      expect(box.width, id).toBeGreaterThan(380);
      expect(box.height, id).toBeGreaterThan(300);
      expect(box.x + box.width).toBeLessThanOrEqual(820);
    }
    const views = (await page.locator('#views').boundingBox())!;
    const side = (await page.locator('#side').boundingBox())!;
    expect(side.y).toBeGreaterThanOrEqual(views.y + views.height);
    expect((await auditScreen(page, testInfo, HANDHELD, 'tablet', 'tablet-lesson-1', true)).found).toEqual([]);
  });
});
