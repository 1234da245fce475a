import { readFile } from 'node:fs/promises';
// The linked views: the stage, the S³ projection and the plots. They draw, describe what
// they show in their aria-labels, follow the one playhead, and the plots seek on click and
// drag. Pixels are read only to check that a view is drawn in the methods' colours.
import type { Locator, Page, TestInfo } from '@playwright/test';
import { test, expect, THREE_KEYS } from './fixtures';

const ORANGE = [0xff, 0x9f, 0x1c] as const; // METHOD_CSS.euler
const VIOLET = [0xd0, 0x70, 0xff] as const; // METHOD_CSS.slerp

/** How many pixels of a screenshot are within `tolerance` of each colour, and how many colours it has (coarsely). */
async function colourCensus(page: Page, png: Buffer, colours: readonly (readonly [number, number, number])[], tolerance = 48) {
  return page.evaluate(
    async ({ base64, colours, tolerance }) => {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext('2d')!;
      ctx.drawImage(bitmap, 0, 0);
      const { data } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
      const counts = colours.map(() => 0);
      const buckets = new Set<number>();
      for (let i = 0; i < data.length; i += 4) {
        const r = data[i]!, g = data[i + 1]!, b = data[i + 2]!;
        buckets.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
        colours.forEach((c, k) => {
          if (Math.abs(r - c[0]!) + Math.abs(g - c[1]!) + Math.abs(b - c[2]!) < tolerance) counts[k]!++;
        });
      }
      return { counts, distinct: buckets.size };
    },
    { base64: png.toString('base64'), colours: colours.map((c) => [...c]), tolerance },
  );
}

async function attach(testInfo: TestInfo, name: string, locator: Locator): Promise<Buffer> {
  const png = await locator.screenshot();
  await testInfo.attach(name, { body: png, contentType: 'image/png' });
  return png;
}

/** Resolves after n animation frames, counted by the page itself (not a sleep). */
const frames = (page: Page, n: number) =>
  page.evaluate(
    (count) =>
      new Promise<number>((resolve) => {
        let i = 0;
        const tick = () => (++i < count ? requestAnimationFrame(tick) : resolve(window.gimbalLab.stats().framesRendered));
        requestAnimationFrame(tick);
      }),
    n,
  );

test.describe('the linked views', () => {
  // The projector's dark scheme, whose colours the constants above are; the light scheme is checked in a11y.spec.
  test.use({ colorScheme: 'dark' });
  test.beforeEach(async ({ app, page }) => {
    await app.open();
    await page.evaluate((scene) => window.gimbalLab.setScene(scene as never), THREE_KEYS);
    await page.evaluate(() => window.gimbalLab.seek(1.2));
  });

  test('the stage draws both bodies in their colours and says what it shows', async ({ page }, testInfo) => {
    const stage = page.getByTestId('view-stage');
    await expect(stage).toHaveAttribute('aria-label', /Stage: Euler angles \(orange\) and SLERP \(violet\) bodies side by side at t = 1\.20 s, \d+° apart; nose paths on a sphere/);
    const census = await colourCensus(page, await attach(testInfo, 'stage', stage), [ORANGE, VIOLET]);
    expect(census.counts[0], 'orange (Euler angles) pixels').toBeGreaterThan(200);
    expect(census.counts[1], 'violet (SLERP) pixels').toBeGreaterThan(200);
    expect(census.distinct).toBeGreaterThan(60);
    await expect(stage.getByText('Euler angles', { exact: true })).toBeVisible();
    await expect(stage.getByText('SLERP', { exact: true })).toBeVisible();
  });

  test('the stage overlays the bodies as solid and ghost on request', async ({ page }, testInfo) => {
    const stage = page.getByTestId('view-stage');
    const toggle = stage.getByRole('button', { name: 'Overlay the two bodies (solid and ghost)' });
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    await toggle.click();
    await expect(toggle).toHaveAttribute('aria-pressed', 'true');
    await expect(stage).toHaveAttribute('aria-label', /overlaid, SLERP as a ghost at t = 1\.20 s/);
    await expect(stage.getByText('ghost: SLERP')).toBeVisible();
    const census = await colourCensus(page, await attach(testInfo, 'stage overlaid', stage), [ORANGE, VIOLET]);
    expect(census.counts[0]).toBeGreaterThan(100);
    expect(census.counts[1]).toBeGreaterThan(100);
  });

  test('the S³ view draws both paths and the keyframes, with a legend, in both modes', async ({ page }, testInfo) => {
    const sphere = page.getByTestId('view-sphere');
    await expect(sphere).toHaveAttribute('aria-label', /S³ projection, stereographic projection from −1 .*3 keyframes; Euler angles path \(orange\) and SLERP path \(violet\); playhead at t = 1\.20 s; antipodes −q hidden/);
    for (const k of ['K1', 'K2', 'K3']) await expect(sphere.getByText(k, { exact: true })).toBeVisible();
    await expect(sphere.getByText('Euler angles path')).toBeVisible();
    await expect(sphere.getByText('sphere: 180° turns')).toBeVisible();
    let census = await colourCensus(page, await attach(testInfo, 'S3 stereographic', sphere), [ORANGE, VIOLET]);
    expect(census.counts[0]).toBeGreaterThan(100);
    expect(census.counts[1]).toBeGreaterThan(100);

    const ball = sphere.getByRole('button', { name: 'The w ≥ 0 ball' });
    await ball.click();
    await expect(ball).toHaveAttribute('aria-pressed', 'true');
    await expect(sphere.getByRole('button', { name: 'Stereographic projection from −1' })).toHaveAttribute('aria-pressed', 'false');
    await expect(sphere).toHaveAttribute('aria-label', /the w ≥ 0 ball/);
    census = await colourCensus(page, await attach(testInfo, 'S3 ball', sphere), [ORANGE, VIOLET]);
    expect(census.counts[0]).toBeGreaterThan(100);

    const antipodes = sphere.getByRole('button', { name: 'Show the antipodes −q' });
    await antipodes.click();
    await expect(antipodes).toHaveAttribute('aria-pressed', 'true');
    await expect(sphere).toHaveAttribute('aria-label', /antipodes −q shown/);
    await expect(sphere.getByText('−K2', { exact: true })).toBeVisible();
  });

  test('the plots draw both methods and the numbers beside them', async ({ page }, testInfo) => {
    const plots = page.getByTestId('view-plots');
    await expect(plots).toHaveAttribute('aria-label', /Plots: angular speed and Euler angles against time for Euler angles and SLERP; playhead at t = 1\.20 s/);
    await expect(plots.getByRole('figure', { name: /Angular speed against time/ })).toBeVisible();
    await expect(plots.getByRole('figure', { name: /Euler angles against time/ })).toBeVisible();
    await expect(plots.getByText('Geodesic total')).toBeVisible();
    await expect(plots.getByText('Most apart')).toBeVisible();
    const census = await colourCensus(page, await attach(testInfo, 'plots', plots), [ORANGE, VIOLET]);
    expect(census.counts[0]).toBeGreaterThan(100);
    expect(census.counts[1]).toBeGreaterThan(50);
  });

  test('the plots’ playhead follows a key range that changes: after the first key is deleted it is where the time is', async ({ page }) => {
    await page.evaluate(() => window.gimbalLab.seek(3));
    await page.getByRole('tab', { name: 'Keyframes' }).click();
    await page.getByRole('option', { name: /^K1,/ }).click();
    await page.getByRole('button', { name: 'Delete K1' }).click();
    // The range is now 2 s to 4 s; the playhead sits where the time is, in both plots.
    const time = await page.evaluate(() => window.gimbalLab.getState().time);
    for (const name of [/Angular speed against time/, /Euler angles against time/]) {
      const figure = page.getByRole('figure', { name });
      const over = (await figure.locator('.u-over').boundingBox())!;
      const want = over.x + ((time - 2) / 2) * over.width;
      await expect.poll(async () => {
        const line = (await figure.locator('.plot-playhead').boundingBox())!;
        return Math.abs(line.x + line.width / 2 - want);
      }).toBeLessThan(3);
    }
  });

  test('clicking a plot moves the playhead there, and dragging scrubs', async ({ page, app }) => {
    const over = page.getByRole('figure', { name: /Angular speed against time/ }).locator('.u-over');
    const box = (await over.boundingBox())!;
    const y = box.y + box.height / 2;
    await page.mouse.click(box.x + box.width * 0.75, y);
    await expect.poll(async () => (await app.state()).time).toBeCloseTo(3, 1);
    await expect(page.getByTestId('view-stage')).toHaveAttribute('aria-label', /t = 3\.0\d s/);

    const euler = page.getByRole('figure', { name: /Euler angles against time/ }).locator('.u-over');
    const eb = (await euler.boundingBox())!;
    await page.mouse.move(eb.x + eb.width * 0.25, eb.y + eb.height / 2);
    await page.mouse.down();
    await expect.poll(async () => (await app.state()).time).toBeCloseTo(1, 1);
    await page.mouse.move(eb.x + eb.width * 0.5, eb.y + eb.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect.poll(async () => (await app.state()).time).toBeCloseTo(2, 1);
    await expect(page.getByTestId('view-sphere')).toHaveAttribute('aria-label', /playhead at t = 2\.0\d s/);
  });

  test('a three-key scene played changes every view; paused, nothing is rendered', async ({ page, app }) => {
    const stage = page.getByTestId('view-stage');
    const sphere = page.getByTestId('view-sphere');
    const before = { stage: await stage.screenshot(), sphere: await sphere.screenshot(), label: await stage.getAttribute('aria-label') };
    const framesBefore = await frames(page, 2);
    await page.evaluate(() => window.gimbalLab.play());
    await expect.poll(async () => (await app.state()).time).toBeGreaterThan(1.6);
    await page.evaluate(() => window.gimbalLab.pause());
    expect(await frames(page, 2)).toBeGreaterThan(framesBefore + 5);
    expect(await stage.getAttribute('aria-label')).not.toBe(before.label);
    expect((await stage.screenshot()).equals(before.stage)).toBe(false);
    expect((await sphere.screenshot()).equals(before.sphere)).toBe(false);

    const idle = await frames(page, 2);
    expect(await frames(page, 30)).toBe(idle);
  });

  test('playing writes only what moves: the views and the timeline, nothing in the header or the panels', async ({ page }) => {
    // Every write is work for the frame (style, layout, the accessibility tree): what does not
    // move is left as it is (the header's Presenter mode button once wrote its state every frame).
    const written = await page.evaluate(async () => {
      window.gimbalLab.play();
      const places = new Set<string>();
      const observer = new MutationObserver((records) => {
        for (const record of records) {
          const element = record.target instanceof Element ? record.target : record.target.parentElement;
          const place = element?.closest('#views, #timeline');
          places.add(place ? `#${place.id}` : `${element?.tagName.toLowerCase()}.${element?.className} (${record.type} ${record.attributeName ?? ''})`);
        }
      });
      observer.observe(document.body, { subtree: true, attributes: true, childList: true, characterData: true });
      const start = window.gimbalLab.stats().framesRendered;
      await new Promise<void>((resolve) => {
        const tick = () => (window.gimbalLab.stats().framesRendered - start < 20 ? requestAnimationFrame(tick) : resolve());
        requestAnimationFrame(tick);
      });
      observer.disconnect();
      window.gimbalLab.pause();
      return [...places].sort();
    });
    expect(written).toEqual(['#timeline', '#views']);
  });

  test('sample() agrees with an independent SLERP reference to 1e-9', async ({ page }) => {
    const result = await page.evaluate(() => {
      const keys = window.gimbalLab.getState().keyframes;
      // Each key taken on the side of the previous one (the shortest way), chained from K1.
      const chain = [keys[0]!.q];
      for (let k = 1; k < keys.length; k++) {
        const p = chain[k - 1]!;
        const q = keys[k]!.q;
        chain.push(p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0 ? { w: -q.w, x: -q.x, y: -q.y, z: -q.z } : q);
      }
      let worst = 0;
      for (let i = 0; i <= 40; i++) {
        const t = (4 * i) / 40;
        const s = Math.min(keys.length - 2, Math.floor(t / 2));
        const a = chain[s]!;
        const b = chain[s + 1]!;
        const u = (t - keys[s]!.time) / (keys[s + 1]!.time - keys[s]!.time);
        // The lecture's formula, with φ from the chord (accurate for any key distance here).
        const phi = 2 * Math.asin(Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z) / 2);
        const wa = Math.sin((1 - u) * phi) / Math.sin(phi);
        const wb = Math.sin(u * phi) / Math.sin(phi);
        const want = { w: wa * a.w + wb * b.w, x: wa * a.x + wb * b.x, y: wa * a.y + wb * b.y, z: wa * a.z + wb * b.z };
        const got = window.gimbalLab.sample(t).slerp;
        const minus = Math.hypot(got.w - want.w, got.x - want.x, got.y - want.y, got.z - want.z);
        const plus = Math.hypot(got.w + want.w, got.x + want.x, got.y + want.y, got.z + want.z);
        worst = Math.max(worst, 4 * Math.asin(Math.min(1, Math.min(minus, plus) / 2)));
      }
      return worst;
    });
    expect(result).toBeLessThan(1e-9);
  });

  test('saves a PNG of the views', async ({ app, page }) => {
    await app.open();
    await page.getByRole('tab', { name: 'Share' }).click();
    const panel = page.getByRole('tabpanel', { name: 'Share' });
    const download = page.waitForEvent('download');
    await panel.getByRole('button', { name: 'Save PNG of the views' }).click();
    const file = await download;
    expect(file.suggestedFilename()).toBe('gimbal-lab-views.png');
    const data = await readFile((await file.path())!);
    expect(data.subarray(1, 4).toString('ascii')).toBe('PNG');
    const width = data.readUInt32BE(16);
    const height = data.readUInt32BE(20);
    expect(width).toBeGreaterThan(600);
    expect(height).toBeGreaterThan(400);
  });
});
