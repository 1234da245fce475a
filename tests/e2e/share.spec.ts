import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';

// Links and the address bar are the subject here, and the files the Share tab imports and
// exports. The tests share the worker's page (reset after each, and checked to be as fresh as a
// new one); a link opened with app.open(hash) is a page load with that link, as a student opening
// it has. Nothing here reads the 3D views, so the spec runs without them (playwright.config.ts);
// the PNG of the views is views.spec's.

const LECTURE_OI = `#VRML V2.0 utf8
DEF OI OrientationInterpolator {
  key [ 0 1 ]
  keyValue [
    0 0 1 0,
    0 -1 0 1.570796
  ]
}`;

const SCENE = {
  order: 'ZXZ',
  frame: 'extrinsic',
  compare: ['nlerp', 'squad'],
  slerpPath: 'direct',
  lesson: 'sphere',
  keyframes: [
    { time: 0.25, euler: [10, 20, 30] },
    { time: 1.75, q: { w: -0.5, x: 0.5, y: -0.5, z: 0.5 } },
    { time: 3.125, euler: [370, -45.5, 0.001] },
  ],
  time: 1.3,
} as const;

/** The notice a link's problems are told in (the page without WebGL has an alert of its own: it cannot draw 3D). */
const linkNotice = (page: Page) => page.getByRole('alert').and(page.locator('.link-notice'));

const share = async (page: Page) => {
  await page.getByRole('tab', { name: 'Share' }).click();
  return page.getByRole('tabpanel', { name: 'Share' });
};

/** The scene part of the state (what a link carries), without playback. */
const sceneOf = (state: Awaited<ReturnType<Window['gimbalLab']['getState']>>) => {
  const { playing: _playing, ...rest } = state;
  return rest;
};

test.describe('sharing', () => {
  test('the URL hash follows the scene without adding history entries', async ({ app, page }) => {
    await app.open();
    const historyBefore = await page.evaluate(() => history.length);
    await page.evaluate((scene) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(scene))), SCENE);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('order=ZXZ&frame=extrinsic&compare=nlerp,squad&path=direct&time=1.3&lesson=sphere');
    for (const t of [0.5, 1, 1.5, 2]) await page.evaluate((time) => window.gimbalLab.seek(time), t);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('time=2&');
    expect(await page.evaluate(() => history.length)).toBe(historyBefore);
  });

  test('Copy link copies a link that restores the scene exactly', async ({ app, page, context, browser }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await app.open();
    await page.evaluate((scene) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(scene))), SCENE);
    const before = sceneOf(await app.state());
    await page.getByRole('button', { name: 'Copy link' }).click();
    await expect(page.locator('#status')).toHaveText(/Link copied/);
    const link = await page.evaluate(() => navigator.clipboard.readText());
    expect(link).toMatch(/#v=1&/);

    const other = await browser.newPage();
    const errors: string[] = [];
    other.on('pageerror', (e) => errors.push(e.message));
    other.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    await other.goto(link);
    await other.waitForFunction(() => window.gimbalLab !== undefined);
    await other.evaluate(() => window.gimbalLab.ready);
    const after = sceneOf(await other.evaluate(() => window.gimbalLab.getState()));
    expect(after).toEqual(before);
    expect(after.keyframes[1]!.q.w).toBe(-0.5);
    await expect(other.getByRole('navigation', { name: /Lessons/ }).getByRole('button', { name: /— The 4D sphere/ })).toHaveAttribute('aria-current', 'true');
    expect(errors).toEqual([]);
    await other.close();
  });

  test('opening a link restores it, on first load and when the hash changes', async ({ app, page }) => {
    await app.open();
    await page.evaluate((scene) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(scene))), SCENE);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('lesson=sphere');
    const hash = await page.evaluate(() => location.hash);
    const before = sceneOf(await app.state());
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'XYZ', frame: 'intrinsic', lesson: '' }));
    // The address follows the change (written between frames), so putting the link back in is a change of hash.
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('frame=intrinsic');
    await page.evaluate((h) => (location.hash = h), hash);
    await expect.poll(async () => sceneOf(await app.state())).toEqual(before);
    await app.open(hash.slice(1));
    expect(sceneOf(await app.state())).toEqual(before);
  });

  const hostile: [string, string][] = [
    ['garbage', 'v=1&keys=%%%'],
    ['markup', 'v=1&lesson=<img src=x onerror=alert(1)>&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0'],
    ['a script URL', 'javascript:alert(1)'],
    ['an impossible scene', 'v=1&keys=0:0,0,0:1,0,0,0;0:0,0,0:1,0,0,0'],
  ];
  for (const [what, hash] of hostile) {
    test(`a link with ${what} opens the default scene with a visible notice and no injected markup`, async ({ app, page }) => {
      await app.open(hash);
      const notice = page.getByRole('alert').filter({ hasText: 'could not be opened' });
      await expect(notice).toBeVisible();
      expect(await notice.locator('img, script').count()).toBe(0);
      const state = await app.state();
      expect(state.order).toBe('XYZ');
      expect(state.keyframes.map((k) => k.euler)).toEqual([[0, 0, 0], [90, 60, 0], [-30, 10, 170]]);
      // One notice, the box; the link stays in the address bar, to be read and mended, until the scene changes.
      await expect(page.locator('#status')).not.toHaveText(/could not be opened/);
      await notice.getByRole('button', { name: 'Dismiss' }).click();
      await expect(notice).toBeHidden();
      // Not rewritten: the app's own links always name the order.
      expect(await page.evaluate(() => location.hash)).not.toMatch(/order=/);
      await page.evaluate(() => window.gimbalLab.setScene({ order: 'ZYX' }));
      await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#v=1&order=ZYX/);
    });
  }
});

test('the Link box always shows the current link, without Copy link', async ({ app, page }) => {
  await app.open();
  await page.getByRole('tab', { name: 'Share' }).click();
  const field = page.getByRole('textbox', { name: 'Link', exact: true });
  await page.evaluate(() => window.gimbalLab.setScene({ order: 'ZXZ', time: 1 }));
  await expect(field).toHaveValue(/#v=1&order=ZXZ&.*time=1&/);
  await expect.poll(() => page.evaluate(() => location.href)).toBe(await field.inputValue());
});

test('a link to an unknown lesson opens its scene and says the lesson was left out', async ({ app, page }) => {
  await app.open('v=1&lesson=no-such-lesson&keys=0:0,0,0:1,0,0,0;2:0,0,90:0.7071067811865476,0,0,0.7071067811865475');
  await expect(linkNotice(page)).toContainText('names a lesson "no-such-lesson" that this Gimbal Lab does not have');
  await expect.poll(async () => (await app.state()).lesson).toBe('');
  const state = await app.state();
  expect(state.lesson).toBe('');
  expect(state.keyframes[1]!.euler).toEqual([0, 0, 90]);
});

test('a hand-edited link whose Euler angles no longer match its quaternion opens the angles as written', async ({ app, page }) => {
  // Key 2's quaternion is a quarter turn about z; its angles were edited to 30° about x.
  await app.open('v=1&keys=0:0,0,0:1,0,0,0;2:30,0,0:0.7071067811865476,0,0,0.7071067811865475');
  await expect(linkNotice(page)).toContainText("key 2's Euler angles and quaternion describe different turns");
  const key = (await app.state()).keyframes[1]!;
  expect(key.euler).toEqual([30, 0, 0]);
  expect(key.q.x).toBeCloseTo(Math.sin(Math.PI / 12), 12);
});

test.describe('exchange', () => {
  test("the lecture's OrientationInterpolator imports by paste and plays", async ({ app, page }) => {
    await app.open();
    const panel = await share(page);
    await panel.getByLabel('Interpolator text').fill(LECTURE_OI);
    await panel.getByRole('button', { name: 'Import', exact: true }).click();
    await expect(page.locator('#status')).toHaveText(/Imported OrientationInterpolator OI from VRML97: 2 keys, over 1 s/);
    const state = await app.state();
    expect(state.keyframes.map((k) => k.time)).toEqual([0, 1]);
    const q = state.keyframes[1]!.q;
    expect(q.w).toBeCloseTo(Math.SQRT1_2, 6);
    expect(q.y).toBeCloseTo(-Math.SQRT1_2, 6);
    // Half way, SLERP has turned 45° about −y.
    const mid = await page.evaluate(() => window.gimbalLab.sample(0.5).slerp);
    expect(mid.w).toBeCloseTo(Math.cos(Math.PI / 8), 6);
    expect(mid.y).toBeCloseTo(-Math.sin(Math.PI / 8), 6);
    await page.evaluate(() => window.gimbalLab.play());
    await expect.poll(async () => (await app.state()).time).toBeGreaterThan(0);
  });

  test("the lecture's example button fills the field, and a file imports the same way", async ({ app, page }) => {
    await app.open();
    const panel = await share(page);
    await panel.getByRole('button', { name: "Paste the lecture's example" }).click();
    await expect(panel.getByLabel('Interpolator text')).toHaveValue(/DEF OI OrientationInterpolator/);
    await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'oi.wrl', mimeType: 'model/vrml', buffer: Buffer.from(LECTURE_OI.replace('[ 0 1 ]', '[ 0 2 ]')) });
    await expect.poll(async () => (await app.state()).keyframes.map((k) => k.time)).toEqual([0, 2]);
  });

  test('a failed import names the line, marks the field and changes nothing', async ({ app, page }) => {
    await app.open();
    const before = await app.state();
    const panel = await share(page);
    const field = panel.getByLabel('Interpolator text');
    await field.fill('DEF OI OrientationInterpolator {\n  key [ 0 1 ]\n  keyValue [ 0 0 1 0, 0 0 0 1 ]\n}');
    await panel.getByRole('button', { name: 'Import', exact: true }).click();
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(panel.locator('#share-import-error')).toHaveText(/^line 3: keyValue 2 has the zero axis/);
    expect(await app.state()).toEqual(before);
  });

  test('window.gimbalLab.importText imports the same way and reports errors with their line', async ({ app, page }) => {
    await app.open();
    const before = await app.state();
    const bad = await page.evaluate(() => window.gimbalLab.importText('OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0 ]\n}'));
    expect(bad).toEqual({ ok: false, error: expect.stringMatching(/^line 3: key has 2 entries but keyValue has 1/), line: 3 });
    expect(await app.state()).toEqual(before);
    const good = await page.evaluate((text) => window.gimbalLab.importText(text), LECTURE_OI);
    expect(good).toEqual({ ok: true });
    expect((await app.state()).keyframes).toHaveLength(2);
  });

  test('exports playable VRML97 and X3D worlds whose keys import back, timed from the first key', async ({ app, page }) => {
    await app.open();
    await page.evaluate((scene) => window.gimbalLab.setScene(JSON.parse(JSON.stringify({ ...scene, slerpPath: 'shortest' }))), SCENE);
    const before = await app.state();
    const panel = await share(page);
    const download = page.waitForEvent('download');
    await panel.getByRole('button', { name: 'Export VRML97 (.wrl)' }).click();
    const file = await download;
    expect(file.suggestedFilename()).toBe('gimbal-lab.wrl');
    const text = await readFile((await file.path())!, 'utf8');
    await expect(panel.getByLabel('Exported text')).toHaveValue(text);
    expect(text).toMatch(/^#VRML V2.0 utf8\n/);
    // Keys are fractions of the TimeSensor's cycle: (t − 0.25 s) / 2.875 s.
    expect(text).toContain('DEF Clock TimeSensor { cycleInterval 2.875 loop TRUE }');
    expect(text).toContain('key [ 0, 0.5217391304347826, 1 ]');

    const x3d = page.waitForEvent('download');
    await panel.getByRole('button', { name: 'Export X3D classic (.x3dv)' }).click();
    const x3dText = await readFile((await (await x3d).path())!, 'utf8');
    expect(x3dText).toMatch(/^#X3D V3.3 utf8\nPROFILE Interchange\n/);
    expect(x3dText).toContain('EXPORT OI');

    expect(await page.evaluate((t) => window.gimbalLab.importText(t), x3dText)).toEqual({ ok: true });
    const after = await app.state();
    expect(after.keyframes.map((k) => k.time)).toEqual(before.keyframes.map((k) => k.time - 0.25));
    after.keyframes.forEach((k, i) => {
      const e = before.keyframes[i]!.q;
      for (const c of ['w', 'x', 'y', 'z'] as const) expect(k.q[c]).toBeCloseTo(e[c], 12);
    });
  });

  test('exports a glTF binary with the bodies animated: SLERP from the keys, Euler angles baked on every key time', async ({ app, page }) => {
    await app.open();
    const panel = await share(page);
    const download = page.waitForEvent('download');
    await panel.getByRole('button', { name: 'Export glTF (.glb)' }).click();
    const file = await download;
    expect(file.suggestedFilename()).toBe('gimbal-lab.glb');
    const data = await readFile((await file.path())!);
    expect(data.subarray(0, 4).toString('ascii')).toBe('glTF');
    expect(data.readUInt32LE(4)).toBe(2);
    expect(data.readUInt32LE(8)).toBe(data.length);
    const jsonLength = data.readUInt32LE(12);
    expect(data.subarray(16, 20).toString('ascii')).toBe('JSON');
    const gltf = JSON.parse(data.subarray(20, 20 + jsonLength).toString('utf8')) as {
      asset: { version: string };
      nodes: { name?: string }[];
      accessors: { count: number }[];
      animations: { channels: { sampler: number; target: { node: number; path: string } }[]; samplers: { input: number; interpolation: string }[] }[];
    };
    expect(gltf.asset.version).toBe('2.0');
    const [animation] = gltf.animations;
    expect(animation!.channels).toHaveLength(2);
    const counts = Object.fromEntries(
      animation!.channels.map((c) => {
        const sampler = animation!.samplers[c.sampler]!;
        expect(c.target.path).toBe('rotation');
        expect(sampler.interpolation).toBe('LINEAR');
        return [gltf.nodes[c.target.node]!.name, gltf.accessors[sampler.input]!.count];
      }),
    );
    expect(counts.SLERP).toBe(3);
    expect(counts['Euler angles']).toBeGreaterThan(3);
    await expect(page.locator('#status')).toHaveText(/glTF exported, Y-up under the node “Z-up to Y-up”/);
  });
});
