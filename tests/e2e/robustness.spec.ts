import { test, expect } from './fixtures';

const TWO_KEYS = {
  order: 'ZYX',
  keyframes: [
    { time: 0, euler: [10, 20, 30] },
    { time: 3, euler: [-40, 50, 60] },
  ],
  time: 1.5,
} as const;

test.describe('bad input through window.gimbalLab.setScene', () => {
  const cases: [string, unknown, 'RangeError' | 'TypeError', RegExp][] = [
    ['an unknown order', { order: 'XYQ' }, 'RangeError', /order/],
    ['an unknown frame', { frame: 'sideways' }, 'RangeError', /frame/],
    ['an unknown method', { compare: ['euler', 'cubic'] }, 'RangeError', /cubic/],
    ['a single keyframe', { keyframes: [{ time: 0, euler: [0, 0, 0] }] }, 'RangeError', /at least 2/],
    ['no keyframes', { keyframes: [] }, 'RangeError', /at least 2/],
    ['unsorted times', { keyframes: [{ time: 1, euler: [0, 0, 0] }, { time: 0, euler: [0, 0, 0] }] }, 'RangeError', /increase/],
    ['equal times', { keyframes: [{ time: 1, euler: [0, 0, 0] }, { time: 1, euler: [1, 0, 0] }] }, 'RangeError', /increase/],
    ['a NaN time', { keyframes: [{ time: NaN, euler: [0, 0, 0] }, { time: 1, euler: [0, 0, 0] }] }, 'RangeError', /finite/],
    ['a zero quaternion', { keyframes: [{ time: 0, q: { w: 0, x: 0, y: 0, z: 0 } }, { time: 1, euler: [0, 0, 0] }] }, 'RangeError', /zero/],
    ['a string angle', { keyframes: [{ time: 0, euler: ['1', 0, 0] }, { time: 1, euler: [0, 0, 0] }] }, 'TypeError', /number/],
    ['a huge angle', { keyframes: [{ time: 0, euler: [1e300, 0, 0] }, { time: 1, euler: [0, 0, 0] }] }, 'RangeError', /within/],
    ['a huge time', { time: 1e300 }, 'RangeError', /within/],
    ['not an object', 'XYZ', 'TypeError', /object/],
    ['an unknown field', { speed: 3 }, 'TypeError', /unknown scene field/],
  ];
  for (const [what, input, errorName, message] of cases) {
    // Through the API only, each case setting its own scene first: one page per worker serves them all.
    test(`rejects ${what} with a ${errorName} and changes nothing`, async ({ apiApp: app }) => {
      const { page } = app;
      await app.open();
      await page.evaluate((scene) => window.gimbalLab.setScene(scene as never), TWO_KEYS);
      const before = await app.state();
      const thrown = await page.evaluate((scene) => {
        try {
          window.gimbalLab.setScene(scene as never);
          return null;
        } catch (error) {
          return { name: (error as Error).name, message: (error as Error).message };
        }
      }, input);
      expect(thrown?.name).toBe(errorName);
      expect(thrown?.message).toMatch(message);
      expect(await app.state()).toEqual(before);
    });
  }
});

test('the scene and playhead survive a reload', async ({ app, page }) => {
  await app.open();
  await page.evaluate((scene) => window.gimbalLab.setScene(scene as never), TWO_KEYS);
  const before = await app.state();
  // The save is deferred; wait until local storage holds this scene.
  await expect.poll(() => page.evaluate(() => localStorage.getItem('gimbal-lab:scene') ?? '')).toContain('"ZYX"');
  await page.evaluate(() => (location.hash = ''));
  await page.reload();
  await page.evaluate(() => window.gimbalLab.ready);
  const after = await app.state();
  expect(after.order).toBe('ZYX');
  expect(after.keyframes).toEqual(before.keyframes);
  expect(after.time).toBe(before.time);
});

test.describe(() => {
  // What start-up makes of storage set before the page loads (an init script stays with a page): a page of its own.
  test.use({ freshPage: true });
  test('a corrupt saved scene is ignored', async ({ app, page }) => {
    await page.addInitScript(() => {
      localStorage.setItem('gimbal-lab:scene', '{"version":1,"scene":{"order":"<img src=x onerror=alert(1)>"}}');
    });
    await app.open();
    const state = await app.state();
    expect(state.order).toBe('XYZ');
    await expect(page.locator('img[src="x"]')).toHaveCount(0);
  });
});

test.describe(() => {
  // A page whose canvas never gives a WebGL context, from start-up on: a page of its own.
  test.use({ freshPage: true });
  test('without WebGL the page says so and the rest still works', async ({ app, page }) => {
    await page.addInitScript(() => {
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (type.startsWith('webgl')) return null;
        return original.call(this, type as '2d', ...(rest as []));
      } as typeof original;
    });
    await app.open();
    await expect(page.getByRole('alert')).toContainText('WebGL');
    await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [0, 90, 0] }, { time: 1, euler: [0, 0, 0] }] }));
    expect((await app.state()).gimbal.locked).toBe(true);
  });
});

test.describe(() => {
  // The page's WebGL context is lost and restored: a page of its own.
  test.use({ freshPage: true });
  test('a lost WebGL context is restored and redrawn', async ({ app, page }) => {
    await app.open();
    const before = await page.evaluate(() => window.gimbalLab.stats().framesRendered);
    await page.evaluate(async () => {
      const canvas = document.getElementById('gl') as HTMLCanvasElement;
      const gl = canvas.getContext('webgl2')!;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      const lost = new Promise((ok) => canvas.addEventListener('webglcontextlost', ok, { once: true }));
      ext.loseContext();
      await lost;
      // Restoring is allowed only once the loss has been fully dispatched: give it a frame.
      await new Promise((ok) => requestAnimationFrame(ok));
      const restored = new Promise((ok) => canvas.addEventListener('webglcontextrestored', ok, { once: true }));
      ext.restoreContext();
      await restored;
    });
    // Seek (which schedules a render), then read the canvas in a later callback of the same
    // animation frame, before the browser composites and clears the drawing buffer.
    const painted = await page.evaluate(
      () =>
        new Promise<boolean>((resolve) => {
          window.gimbalLab.seek(0.5);
          requestAnimationFrame(() => {
            const canvas = document.getElementById('gl') as HTMLCanvasElement;
            const copy = document.createElement('canvas');
            copy.width = 64;
            copy.height = 64;
            const ctx = copy.getContext('2d')!;
            ctx.drawImage(canvas, 0, 0, 64, 64);
            const data = ctx.getImageData(0, 0, 64, 64).data;
            let opaque = 0;
            for (let i = 3; i < data.length; i += 4) if (data[i]! > 0) opaque++;
            resolve(opaque > 100);
          });
        }),
    );
    expect(await page.evaluate(() => window.gimbalLab.stats().framesRendered)).toBeGreaterThan(before);
    expect(painted).toBe(true);
  });
});

test('the built page carries a Content-Security-Policy without inline scripts or eval', async ({ page }) => {
  await page.goto('./');
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toContain("script-src 'self'");
  expect(csp).not.toContain('unsafe-eval');
  expect(csp).not.toMatch(/script-src[^;]*unsafe-inline/);
  expect(await page.locator('script:not([src])').count()).toBe(0);
});

test.describe(() => {
  // Another address, a service worker taking control and the context offline: a page and context of its own.
  test.use({ freshPage: true, serviceWorkers: 'allow' });
  test('works from a sub-folder and offline after the first visit', async ({ page, context }) => {
    await page.goto('/sub/folder/');
    await page.evaluate(() => window.gimbalLab.ready);
    await page.evaluate(async () => {
      await navigator.serviceWorker.ready;
    });
    // Reload once so the page is controlled by the worker, then cut the network.
    await page.reload();
    await page.evaluate(() => window.gimbalLab.ready);
    await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
    await context.setOffline(true);
    await page.reload();
    await page.evaluate(() => window.gimbalLab.ready);
    expect((await page.evaluate(() => window.gimbalLab.getState())).keyframes.length).toBeGreaterThanOrEqual(2);
    await context.setOffline(false);
  });
});
