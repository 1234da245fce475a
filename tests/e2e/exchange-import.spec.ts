// Importing from the Share panel: BVH motion capture with its lock and jump report and the
// Euler filter, glTF tracks to pick from, the reduction tolerance, and errors that change nothing.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { fromEuler, toEuler } from '../../src/math';
import { writeBvh, writeGlb } from '../unit/exchange/fixtures';

/** A real file from tests/fixtures (see its README for origin and licence), as Playwright gives files. */
const fixture = (path: string) => ({ name: path.slice(path.lastIndexOf('/') + 1), mimeType: 'application/octet-stream', buffer: readFileSync(new URL(`../fixtures/${path}`, import.meta.url)) });
const TRIANGLE = ['AnimatedTriangle.gltf', 'AnimatedTriangle_geometry.bin', 'AnimatedTriangle_animation.bin'].map((f) => `gltf-sample-assets/AnimatedTriangle/${f}`);

const DEG = Math.PI / 180;
const SHOTS = process.env.E2E_SCREENSHOTS;

/**
 * Five seconds of motion capture at 120 Hz, written the way exporters write it: each frame's
 * orientation as Euler angles in their usual ranges. The spine's middle angle rises past 90°
 * (over the top: a flip) and its first angle turns through 180° (a wrap) before that.
 */
function mocap(): string {
  const frames: number[][] = [];
  for (let f = 0; f < 600; f++) {
    const t = f / 120;
    const spine = toEuler(fromEuler([(150 + 40 * t) * DEG, 95 * Math.sin((Math.PI * t) / 5) * DEG, 20 * Math.sin(t) * DEG], 'ZXY'), 'ZXY').angles;
    const hips = [10 * Math.sin(t), 5 * Math.cos(2 * t), 30 * t];
    frames.push([0, 90, 0, ...hips, ...spine.map((a) => a / DEG)]);
  }
  return writeBvh([{ name: 'Hips', order: 'ZXY', parent: -1 }, { name: 'Spine', order: 'ZXY', parent: 0 }], 1 / 120, frames);
}

async function share(page: Page) {
  await page.getByRole('tab', { name: 'Share' }).click();
  return page.getByRole('tabpanel', { name: 'Share' });
}

/** With E2E_SCREENSHOTS=<folder>, a 1280×720 screenshot with the import's result in view. */
async function shot(page: Page, name: string) {
  if (!SHOTS) return;
  await page.locator('.share-import-result').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/${name}.png` });
}

test('a BVH file imports one joint in its own channel order, with where it nears lock and where its curves jump', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'walk.bvh', mimeType: 'text/plain', buffer: Buffer.from(mocap()) });
  // Spine moves most, so it is the default track.
  await expect(page.locator('#status')).toHaveText(/Imported joint Spine from BVH: \d+ of 600 frames kept, worst error 0\.\d+° \(tolerance 0\.5°\)/);
  const track = panel.getByRole('combobox', { name: 'Track' });
  await expect(track.getByRole('option')).toHaveText([/^joint Hips \(intrinsic ZXY, 600 frames\)/, /^\u2003joint Spine \(intrinsic ZXY, 600 frames\)/]);
  await track.selectOption({ index: 1 }); // Spine, indented under Hips
  const report = panel.getByRole('list', { name: 'What was read' });
  await expect(report).toContainText('Read: joint Spine (intrinsic ZXY, 600 frames) from BVH');
  await expect(report).toContainText(/Near lock: within 10° of lock once: [\d.]+ s–[\d.]+ s \(closest [\d.]+° at [\d.]+ s\)/);
  await expect(report).toContainText(/Angle jumps: \d+ wraps? across ±180° \(at [^)]+\); \d+ flips? to the other solution \(at [^)]+\) — the Euler filter removes them/);
  let state = await app.state();
  expect(state.order).toBe('ZXY');
  expect(state.frame).toBe('intrinsic');
  const jumpy = state.keyframes.some((k, i) => i > 0 && Math.abs(k.euler[0] - state.keyframes[i - 1]!.euler[0]) > 180);
  expect(jumpy).toBe(true);
  await shot(page, 'share-bvh-report');

  await panel.getByRole('checkbox', { name: /Euler filter/ }).check();
  await expect(report).toContainText(/— removed by the Euler filter/);
  state = await app.state();
  for (let i = 1; i < state.keyframes.length; i++) {
    for (let c = 0; c < 3; c++) expect(Math.abs(state.keyframes[i]!.euler[c]! - state.keyframes[i - 1]!.euler[c]!)).toBeLessThan(180);
  }
  const report1 = await page.evaluate(() => window.gimbalLab.lastImport());
  expect(report1).toMatchObject({ format: 'BVH', eulerFilter: true, order: 'ZXY', frames: 600, reduced: true });
  expect(report1!.worstErrorDeg).toBeLessThanOrEqual(0.5);
  await shot(page, 'share-bvh-filtered');

  // A looser tolerance keeps fewer keys; undo goes back one step at a time.
  const tolerance = panel.getByRole('spinbutton', { name: /Reduction tolerance/ });
  await tolerance.fill('3');
  await tolerance.press('Enter');
  await expect.poll(async () => (await page.evaluate(() => window.gimbalLab.lastImport()))!.kept).toBeLessThan(report1!.kept);
  await expect(report).toContainText(/tolerance 3°/);
});

test('a reduction tolerance that is not a number, or that keeps too many keys, is refused beside the field and changes nothing', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'walk.bvh', mimeType: 'text/plain', buffer: Buffer.from(mocap()) });
  await expect(page.locator('#status')).toHaveText(/Imported joint Spine/);
  const before = await app.state();
  const tolerance = panel.getByRole('spinbutton', { name: /Reduction tolerance/ });
  await tolerance.fill('0');
  await tolerance.press('Enter');
  await expect(tolerance).toHaveAttribute('aria-invalid', 'true');
  await expect(panel.locator('#share-import-tolerance-error')).toHaveText(/a number of degrees from 0\.001 to 45/);
  expect(await app.state()).toEqual(before);
  // Spine at 0.001°: every frame would be a key.
  await panel.getByRole('combobox', { name: 'Track' }).selectOption({ index: 1 });
  const spine = await app.state();
  await tolerance.fill('0.001');
  await tolerance.press('Enter');
  await expect(panel.locator('#share-import-tolerance-error')).toHaveText(/needs \d+ keys; the lab holds 256\. A tolerance of [\d.]+° keeps it within 256, or import a time window of about [\d.]+ s/);
  expect(await app.state()).toEqual(spine);
  await expect(tolerance).toHaveValue('0.5');
  await shot(page, 'share-tolerance-error');
});

test('a glTF with several animated nodes lets the student pick one, and a broken file names the byte and changes nothing', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  const turn = (deg: number, axis: [number, number, number]) => {
    const s = Math.sin((deg * DEG) / 2);
    return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos((deg * DEG) / 2)];
  };
  const glb = writeGlb({
    nodes: [{ name: 'Body', children: [1] }, { name: 'Head' }],
    channels: [
      { node: 0, times: [0, 1, 2], values: [0, 90, 180].flatMap((d) => turn(d, [0, 1, 0])) },
      { node: 1, times: [0, 0.5, 1.5], values: [0, 45, 30].flatMap((d) => turn(d, [1, 0, 0])), interpolation: 'CUBICSPLINE' as const },
    ].map((c) => (c.interpolation ? { ...c, values: c.values.flatMap((v, i) => (i % 4 === 0 ? [0, 0, 0, 0, ...c.values.slice(i, i + 4), 0, 0, 0, 0] : [])) } : c)),
    animationName: 'Nod',
  });
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'nod.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from(glb) });
  await expect(page.locator('#status')).toHaveText(/Imported node “Body” rotation, animation “Nod” from glTF: 3 keys, over 2 s/);
  expect((await app.state()).keyframes.map((k) => k.time)).toEqual([0, 1, 2]);
  const track = panel.getByRole('combobox', { name: 'Track' });
  await track.selectOption({ index: 1 });
  await expect(page.locator('#status')).toHaveText(/Imported node “Head” rotation, animation “Nod” from glTF: \d+ of \d+ frames kept/);
  await expect(panel.getByRole('list', { name: 'What was read' })).toContainText('CUBICSPLINE: the cubic is sampled between keys');
  await shot(page, 'share-gltf-tracks');

  const before = await app.state();
  const broken = Buffer.from(glb.subarray(0, glb.length - 8));
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: broken });
  await expect(panel.locator('#share-import-error')).toHaveText(/^byte 8: the header says the file is \d+ bytes, but it is \d+/);
  expect(await app.state()).toEqual(before);
  await shot(page, 'share-import-error');
});

test('the Share panel with an import report has no accessibility violations', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'walk.bvh', mimeType: 'text/plain', buffer: Buffer.from(mocap()) });
  await expect(panel.getByRole('list', { name: 'What was read' })).toBeVisible();
  expect(await app.axe()).toEqual([]);
});

test('a .gltf with its .bin files imports when they are picked or dropped together; without them the error names the file and the old report goes', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  const input = panel.getByLabel(/Import from a file/);
  await input.setInputFiles(TRIANGLE.map(fixture));
  await expect(page.locator('#status')).toHaveText(/Imported node 0 rotation, animation 0 from glTF: 5 keys, over 1 s/);
  expect((await app.state()).keyframes.map((k) => k.time)).toEqual([0, 0.25, 0.5, 0.75, 1]);
  // The last segment crosses the sign flip: the lab, like players, goes on round to 360°.
  const q = await page.evaluate(() => window.gimbalLab.sample(0.875).slerp);
  const half = (7 * Math.PI) / 8;
  expect(Math.abs(Math.abs(q.w * Math.cos(half) - q.y * Math.sin(half)) - 1)).toBeLessThan(1e-9);
  const report = panel.getByRole('list', { name: 'What was read' });
  await expect(report).toContainText('kept from the scene that was open');

  // The .gltf alone: refused, naming the missing buffer; the previous file's list and report are cleared.
  const before = await app.state();
  await input.setInputFiles([fixture(TRIANGLE[0]!)]);
  await expect(panel.locator('#share-import-error')).toHaveText(/the buffer is in another file, “AnimatedTriangle_animation\.bin”, which was not given/);
  await expect(panel.getByRole('combobox', { name: 'Track' })).toBeHidden();
  await expect(report).toBeHidden();
  expect(await page.evaluate(() => window.gimbalLab.lastImport())).toBeNull();
  expect(await app.state()).toEqual(before);

  // Dropped together on the Import section.
  await page.evaluate(async (files) => {
    const transfer = new DataTransfer();
    for (const f of files) transfer.items.add(new File([new Uint8Array(f.bytes)], f.name));
    const section = document.getElementById('share-import-text')!.closest('section')!;
    section.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, TRIANGLE.map((p) => { const f = fixture(p); return { name: f.name, bytes: [...f.buffer] }; }));
  await expect(panel.locator('#share-import-error')).toHaveText('');
  await expect(report).toContainText('Read: node 0 rotation, animation 0 (5 keys, LINEAR) from glTF');
});

test('each new file starts at the default tolerance, and a track that does not move is marked', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'walk.bvh', mimeType: 'text/plain', buffer: Buffer.from(mocap()) });
  const tolerance = panel.getByRole('spinbutton', { name: /Reduction tolerance/ });
  await tolerance.fill('3');
  await tolerance.press('Enter');
  await expect(panel.getByRole('list', { name: 'What was read' })).toContainText(/tolerance 3°/);
  const still = writeBvh([{ name: 'Root', order: 'ZXY', parent: -1 }, { name: 'Arm', order: 'ZXY', parent: 0 }], 1 / 30,
    Array.from({ length: 60 }, (_, f) => [0, 0, 0, 5, 5, 5, 90 * Math.sin(f / 20), 0, 0]));
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'still.bvh', mimeType: 'text/plain', buffer: Buffer.from(still) });
  await expect(page.locator('#status')).toHaveText(/Imported joint Arm from BVH: .*\(tolerance 0\.5°\)/);
  await expect(tolerance).toHaveValue('0.5');
  await expect(panel.getByRole('combobox', { name: 'Track' }).getByRole('option')).toHaveText([/^joint Root .* — does not move$/, /^\u2003joint Arm \(intrinsic ZXY, 60 frames\)$/]);
  const report = panel.getByRole('list', { name: 'What was read' });
  await expect(report).toContainText('Not used: 3 position channels of joint Root (root motion)');
  await expect(report).toContainText('Rotation: local: relative to its parent joint');
  // Arm's world orientation: Root's fixed 5° turns composed with Arm's own.
  await panel.getByRole('combobox', { name: 'Rotation' }).selectOption('world');
  await expect(report).toContainText("Rotation: world orientation: the parent chain composed (Root → Arm), in the file's axes");
  expect((await page.evaluate(() => window.gimbalLab.lastImport()))!.space).toBe('world');
});

test('a clip too long for 256 keys keeps its track list, and a time window of it imports, shown on a strip of the whole clip', async ({ app, page }) => {
  await app.open();
  const panel = await share(page);
  const frames = Array.from({ length: 3600 }, (_, f) => {
    const t = f / 60;
    return [0, 0, 0, 60 * Math.sin(3.1 * t), 40 * Math.sin(2.3 * t + 1), 70 * Math.sin(1.7 * t)];
  });
  const dance = writeBvh([{ name: 'Dancer', order: 'ZXY', parent: -1 }], 1 / 60, frames);
  const before = await app.state();
  await panel.getByLabel(/Import from a file/).setInputFiles({ name: 'dance.bvh', mimeType: 'text/plain', buffer: Buffer.from(dance) });
  await expect(panel.locator('#share-import-error')).toHaveText(/needs \d+ keys; the lab holds 256\. .* or import a time window of about [\d.]+ s of its 59\.983 s\./);
  expect(await app.state()).toEqual(before);
  await expect(panel.getByRole('combobox', { name: 'Track' })).toBeVisible();
  const strip = panel.getByRole('img', { name: /^Clip 0–59\.983 s/ });
  await expect(strip).toHaveAttribute('aria-label', 'Clip 0–59.983 s: all imported');
  await panel.getByRole('spinbutton', { name: 'Window start' }).fill('10');
  await panel.getByRole('spinbutton', { name: 'Window end' }).fill('14');
  await panel.getByRole('spinbutton', { name: 'Window end' }).press('Enter');
  await expect(page.locator('#status')).toHaveText(/Imported joint Dancer from BVH: \d+ of 241 frames kept.*\(the window 10–14 s of 0–59\.983 s\)/);
  await expect(strip).toHaveAttribute('aria-label', 'Clip 0–59.983 s: the window 10–14 s imported');
  await expect(panel.getByRole('list', { name: 'What was read' })).toContainText("Time window: 10 s–14 s of the clip's 0 s–59.983 s");
  const keys = (await app.state()).keyframes;
  expect(keys[0]!.time).toBeCloseTo(10, 6);
  expect(keys.at(-1)!.time).toBeCloseTo(14, 6);
  await panel.getByRole('button', { name: 'Whole clip' }).click();
  await expect(panel.locator('#share-import-tolerance-error')).toHaveText(/needs \d+ keys/);
});
