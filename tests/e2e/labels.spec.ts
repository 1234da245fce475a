// The 3D views' labels never overlap: not each other, not the view's title, legend, toolbar
// buttons or overlay text, and they stay inside their view. Checked for every lesson's
// preset at its first key, half way and its last key, at 1280×720 and in presenter mode at
// 1920×1080 (where type is larger and two views fill the screen); and on the rig with its rings
// seen edge-on from all round.
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { lessonCount, openLesson } from './layoutAudit';

interface Box { left: number; top: number; right: number; bottom: number; what: string }

/** Two animation frames: the views draw, then lay their labels out after drawing. */
const frames = (page: Page) => page.evaluate(() => new Promise<void>((done) => requestAnimationFrame(() => requestAnimationFrame(() => done()))));

/** Every problem with the labels now on screen, in words. */
function labelProblems(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const problems: string[] = [];
    const box = (e: Element, what: string): Box => {
      const r = e.getBoundingClientRect();
      return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, what };
    };
    const overlap = (a: Box, b: Box) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 0.5 && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 0.5;
    const shown = (e: Element) => {
      const r = e.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && getComputedStyle(e).display !== 'none' && getComputedStyle(e).visibility !== 'hidden';
    };
    for (const view of document.querySelectorAll<HTMLElement>('.view:not(.view-plots)')) {
      if (!shown(view)) continue;
      const name = view.dataset.testid ?? view.id;
      const labels = [...view.querySelectorAll('.view-labels > .view-label, .rig-labels > .rig-label, .rig-labels > .rig-gizmo-label')]
        .filter(shown)
        .map((e) => box(e, `${name} label "${e.textContent}"`));
      const fixed = [...view.querySelectorAll('.view-title, .view-legend, .view-toolbar button, .rig-legend, .rig-banner, .rig-order-caption, .rig-reset')]
        .filter(shown)
        .map((e) => box(e, `${name} ${e.className || e.tagName} "${(e.textContent ?? '').slice(0, 24)}"`));
      const frame = box(view, name);
      labels.forEach((a, i) => {
        if (a.left < frame.left - 0.5 || a.top < frame.top - 0.5 || a.right > frame.right + 0.5 || a.bottom > frame.bottom + 0.5) {
          problems.push(`${a.what} leaves its view`);
        }
        for (const b of labels.slice(i + 1)) if (overlap(a, b)) problems.push(`${a.what} overlaps ${b.what}`);
        for (const b of fixed) if (overlap(a, b)) problems.push(`${a.what} overlaps ${b.what}`);
      });
    }
    return problems;
  });
}

async function checkEveryLesson(page: Page, presenter: boolean): Promise<string[]> {
  const problems: string[] = [];
  const count = await lessonCount(page);
  if (presenter) {
    await page.keyboard.press('p');
    await expect(page.locator('html')).toHaveClass(/presenter/);
  }
  for (let i = 0; i < count; i++) {
    // The header's lessons are hidden at the projector: openLesson presses the lesson's button
    // there all the same (one re-render per lesson, where leaving presenter mode and coming back costs three).
    await openLesson(page, i);
    const { id, times } = await page.evaluate(() => {
      const { lesson, keyframes: keys } = window.gimbalLab.getState();
      const first = keys[0]!.time;
      const last = keys[keys.length - 1]!.time;
      return { id: lesson, times: [first, (first + last) / 2, last] };
    });
    for (const t of times) {
      await page.evaluate((time) => window.gimbalLab.seek(time), t);
      await frames(page);
      problems.push(...(await labelProblems(page)).map((p) => `${id} at ${t.toFixed(2)} s: ${p}`));
    }
  }
  return problems;
}

test.describe('view labels', () => {
  test('never overlap each other or the views’ own text and buttons, in every lesson at 1280×720', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    expect(await checkEveryLesson(page, false)).toEqual([]);
  });

  test.describe('in presenter mode at 1920×1080', () => {
    test.use({ viewport: { width: 1920, height: 1080 } });
    test('never overlap each other or the views’ own text and buttons, in every lesson', async ({ app, page }) => {
      test.setTimeout(180_000);
      await app.open();
      expect(await checkEveryLesson(page, true)).toEqual([]);
    });
  });

  test('the rig’s ring labels stay clear of each other and stay shown with the rings edge-on (b = ±90°), the camera turned round', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    const view = page.getByTestId('view-gimbal');
    const problems: string[] = [];
    for (const b of [90, -90]) {
      // Locked: the outer and inner rings lie in one plane, so from most sides two of them are seen edge-on together.
      await page.evaluate((middle) => window.gimbalLab.setScene({ order: 'XYZ', keyframes: [{ time: 0, euler: [20, middle, 30] }, { time: 1, euler: [0, 0, 0] }], time: 0 }), b);
      await view.getByRole('button', { name: 'Reset view' }).click();
      const box = (await view.boundingBox())!;
      for (let step = 0; step < 8; step++) {
        await frames(page);
        problems.push(...(await labelProblems(page)).map((p) => `b = ${b}°, camera turn ${step}: ${p}`));
        const shown = await view.locator('.rig-labels > .rig-label:not(.rig-label-axis)').evaluateAll((labels) =>
          labels.filter((l) => l.getBoundingClientRect().width > 0 && getComputedStyle(l).visibility !== 'hidden' && getComputedStyle(l).display !== 'none').map((l) => l.textContent),
        );
        expect(shown, `b = ${b}°, camera turn ${step}: every ring keeps its tag`).toHaveLength(3);
        // Turn the camera: a drag from an empty corner of the view, round and up or down.
        await page.mouse.move(box.x + box.width - 30, box.y + 60);
        await page.mouse.down();
        await page.mouse.move(box.x + box.width - 75, box.y + 60 + (step % 2 ? 25 : -10), { steps: 5 });
        await page.mouse.up();
      }
    }
    expect(problems).toEqual([]);
  });

  test('the S³ view frames its content: a short path is not a speck, a long one stays in view', async ({ app, page }) => {
    await app.open();
    const sphere = page.getByTestId('view-sphere');
    const extent = async () => {
      await frames(page);
      const labels = await sphere.locator('.view-label-key').evaluateAll((els) => els.map((e) => e.getBoundingClientRect()).map((r) => [r.left, r.top]));
      const xs = labels.map((l) => l[0]!);
      const ys = labels.map((l) => l[1]!);
      return Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
    };
    const frame = (await sphere.boundingBox())!;
    // Two keys 20° apart: framed, their labels sit far apart on screen, not in one speck.
    await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [20, 0, 0] }, { time: 2, euler: [20, 10, 0] }] }));
    expect(await extent()).toBeGreaterThan(frame.height * 0.12);
    // A turn nearly all the way round goes far out in the projection; framed, every key (and so its label) is in view.
    await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, euler: [0, 0, 170] }, { time: 2, euler: [170, 0, 170] }] }));
    await frames(page);
    for (const k of ['K1', 'K2', 'K3']) await expect(sphere.locator('.view-label-key', { hasText: new RegExp(`^${k}$`) })).toBeVisible();
  });
});
