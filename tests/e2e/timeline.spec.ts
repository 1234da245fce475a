// The timeline bar: scrubbing, play/pause, loop, speed, stepping key to key, the page-wide
// keys (and when they stay out of the way), the compared methods, reduced motion, axe.
import { test, expect } from './fixtures';
import type { Page } from '@playwright/test';

const SCENE = {
  order: 'XYZ',
  frame: 'intrinsic',
  compare: ['euler', 'slerp'],
  keyframes: [
    { time: 0, euler: [0, 0, 0] },
    { time: 2, euler: [90, 60, 0] },
    { time: 6, euler: [-30, 10, 170] },
  ],
  time: 0,
} as const;

async function openTimeline(app: { open(): Promise<void>; page: Page }, scene: object = SCENE): Promise<void> {
  await app.open();
  await app.page.evaluate((s) => window.gimbalLab.setScene(s as Parameters<typeof window.gimbalLab.setScene>[0]), scene);
}

const time = (page: Page) => page.evaluate(() => window.gimbalLab.getState().time);
const playButton = (page: Page, name: 'Play' | 'Pause') => page.getByRole('button', { name, exact: true });

/** The playhead over `frames` animation frames, measured by the page itself (no sleeping). */
function timesOverFrames(page: Page, frames: number): Promise<[number, number][]> {
  return page.evaluate(
    (n) =>
      new Promise<[number, number][]>((resolve) => {
        const samples: [number, number][] = [];
        const tick = (now: number) => {
          samples.push([now, window.gimbalLab.getState().time]);
          if (samples.length < n) requestAnimationFrame(tick);
          else resolve(samples);
        };
        requestAnimationFrame(tick);
      }),
    frames,
  );
}

test.describe('scrubbing', () => {
  test('the scrubber spans the key range and moves the playhead', async ({ app, page }) => {
    await openTimeline(app);
    const scrubber = page.getByRole('slider', { name: 'Playhead time' });
    await expect(scrubber).toHaveAttribute('min', '0');
    await expect(scrubber).toHaveAttribute('max', '6');
    await scrubber.fill('1.5');
    expect(await time(page)).toBe(1.5);
    await expect(scrubber).toHaveAttribute('aria-valuetext', '1.50 s');
    await expect(page.locator('#timeline')).toContainText('1.50 s');
  });

  test('dragging along the track scrubs through time', async ({ app, page }) => {
    await openTimeline(app);
    const box = (await page.getByRole('slider', { name: 'Playhead time' }).boundingBox())!;
    await page.mouse.move(box.x + 8, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 5 });
    const middle = await time(page);
    expect(middle).toBeGreaterThan(2);
    expect(middle).toBeLessThan(4);
    await page.mouse.move(box.x + box.width - 2, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    expect(await time(page)).toBeCloseTo(6, 6);
  });

  test('arrow keys on the scrubber step by a thirtieth of the range, Shift by a sixth', async ({ app, page }) => {
    await openTimeline(app);
    const scrubber = page.getByRole('slider', { name: 'Playhead time' });
    await scrubber.focus();
    await page.keyboard.press('ArrowRight');
    expect(await time(page)).toBeCloseTo(0.2, 12);
    await page.keyboard.press('Shift+ArrowRight');
    expect(await time(page)).toBeCloseTo(1.2, 12);
    await page.keyboard.press('ArrowLeft');
    expect(await time(page)).toBeCloseTo(1.0, 12);
    await page.keyboard.press('End');
    expect(await time(page)).toBe(6);
    await page.keyboard.press('ArrowRight');
    expect(await time(page)).toBe(6);
    await page.keyboard.press('Home');
    expect(await time(page)).toBe(0);
  });

  test('a key marker takes the playhead to its key and selects it', async ({ app, page }) => {
    await openTimeline(app);
    await page.getByRole('button', { name: 'Go to K2 at 2.00 s' }).click();
    expect(await time(page)).toBe(2);
    await page.getByRole('tab', { name: 'Keyframes' }).click();
    await expect(page.getByRole('option', { name: /^K2,/ })).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByRole('button', { name: /^Go to K/ })).toHaveCount(3);
  });
});

test.describe('playback', () => {
  test('play advances time, pause stops it', async ({ app, page }) => {
    await openTimeline(app);
    await playButton(page, 'Play').click();
    await expect(playButton(page, 'Pause')).toBeVisible();
    await expect.poll(() => time(page)).toBeGreaterThan(0.1);
    expect((await app.state()).playing).toBe(true);
    await playButton(page, 'Pause').click();
    await expect(playButton(page, 'Play')).toBeVisible();
    expect((await app.state()).playing).toBe(false);
    const samples = await timesOverFrames(page, 20);
    expect(new Set(samples.map(([, t]) => t)).size).toBe(1);
  });

  test('time stands still until play is pressed, with or without reduced motion', async ({ app, page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openTimeline(app);
    const samples = await timesOverFrames(page, 20);
    expect(samples.every(([, t]) => t === 0)).toBe(true);
    expect((await app.state()).playing).toBe(false);
    await playButton(page, 'Play').click();
    await expect.poll(() => time(page)).toBeGreaterThan(0);
  });

  test('without loop, playback stops on the last key; with loop it wraps', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 0.5, euler: [0, 90, 0] }] });
    const loop = page.getByRole('button', { name: 'Loop' });
    await expect(loop).toHaveAttribute('aria-pressed', 'true');
    await loop.click();
    await expect(loop).toHaveAttribute('aria-pressed', 'false');
    await playButton(page, 'Play').click();
    await expect.poll(async () => (await app.state()).playing).toBe(false);
    expect(await time(page)).toBe(0.5);
    await expect(playButton(page, 'Play')).toBeVisible();

    await loop.click();
    await page.evaluate(() => window.gimbalLab.seek(0.4));
    await page.evaluate(() => window.gimbalLab.play());
    // Wrapping shows as the playhead falling back below where it started.
    await expect.poll(() => time(page)).toBeLessThan(0.3);
    expect((await app.state()).playing).toBe(true);
    await page.evaluate(() => window.gimbalLab.pause());
  });

  test('speed scales the rate at which time advances', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 100, euler: [0, 90, 0] }] });
    const speed = page.getByRole('combobox', { name: 'Speed' });
    await expect(speed.getByRole('option')).toHaveText(['0.25×', '0.5×', '1×', '2×', '4×']);
    await speed.selectOption('4');
    await playButton(page, 'Play').click();
    await expect.poll(() => time(page)).toBeGreaterThan(0);
    const samples = await timesOverFrames(page, 30);
    await page.evaluate(() => window.gimbalLab.pause());
    // The clock advances speed × (frame interval, capped at 0.1 s so a stalled tab does not
    // jump); on a busy machine most frames hit that cap, so compare with the same capped sum.
    let played = 0;
    let frames = 0;
    for (let i = 1; i < samples.length; i++) {
      played += samples[i]![1] - samples[i - 1]![1];
      frames += Math.min(0.1, (samples[i]![0] - samples[i - 1]![0]) / 1000);
    }
    expect(frames).toBeGreaterThan(0);
    expect(played / frames).toBeGreaterThan(3);
    expect(played / frames).toBeLessThan(5);
    await expect(speed).toHaveValue('4');
  });

  test('pressing play on the last key starts again from the first', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, time: 6 });
    await playButton(page, 'Play').click();
    await expect.poll(() => time(page)).toBeLessThan(3);
    await playButton(page, 'Pause').click();
  });
});

test.describe('stepping and keys', () => {
  test('previous and next key buttons walk the keys', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, time: 1 });
    const next = page.getByRole('button', { name: 'Next key' });
    const prev = page.getByRole('button', { name: 'Previous key' });
    await next.click();
    expect(await time(page)).toBe(2);
    await next.click();
    expect(await time(page)).toBe(6);
    await next.click();
    expect(await time(page)).toBe(6);
    await prev.click();
    expect(await time(page)).toBe(2);
    await prev.click();
    await prev.click();
    expect(await time(page)).toBe(0);
  });

  test('Space, ←/→ and Home/End work page-wide when no field has focus', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, time: 3 });
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('ArrowRight');
    expect(await time(page)).toBeCloseTo(3.2, 12);
    await page.keyboard.press('Shift+ArrowLeft');
    expect(await time(page)).toBeCloseTo(2.2, 12);
    await page.keyboard.press('End');
    expect(await time(page)).toBe(6);
    await page.keyboard.press('Home');
    expect(await time(page)).toBe(0);
    await page.keyboard.press(' ');
    await expect.poll(async () => (await app.state()).playing).toBe(true);
    await page.keyboard.press(' ');
    await expect.poll(async () => (await app.state()).playing).toBe(false);
  });

  test('the page-wide keys leave text fields and selects alone', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, time: 3 });
    await page.getByRole('tab', { name: 'Keyframes' }).click();
    await page.getByRole('option', { name: /^K2,/ }).click();
    const field = page.getByLabel('Time of K2');
    await field.focus();
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press(' ');
    expect(await app.state()).toMatchObject({ time: 2, playing: false });
    await expect(field).toHaveValue(' 2');
    await page.getByRole('combobox', { name: 'Speed' }).focus();
    await page.keyboard.press('Home');
    expect(await app.state()).toMatchObject({ time: 2, playing: false });
  });

  test('Space on a focused button presses that button only', async ({ app, page }) => {
    await openTimeline(app, { ...SCENE, time: 3 });
    await page.getByRole('button', { name: 'Next key' }).focus();
    await page.keyboard.press(' ');
    expect(await app.state()).toMatchObject({ time: 6, playing: false });
    await playButton(page, 'Play').focus();
    await page.keyboard.press(' ');
    await expect.poll(async () => (await app.state()).playing).toBe(true);
    await expect(playButton(page, 'Pause')).toBeFocused();
    await page.keyboard.press(' ');
    await expect.poll(async () => (await app.state()).playing).toBe(false);
  });
});

test.describe('compared methods', () => {
  test('default to Euler angles against SLERP and can compare any two', async ({ app, page }) => {
    await app.open();
    const first = page.getByRole('combobox', { name: 'First method' });
    const second = page.getByRole('combobox', { name: 'Second method' });
    await expect(first).toHaveValue('euler');
    await expect(second).toHaveValue('slerp');
    await first.selectOption('squad');
    await second.selectOption('nlerp');
    expect((await app.state()).compare).toEqual(['squad', 'nlerp']);
    await page.evaluate(() => window.gimbalLab.setScene({ compare: ['slerp', 'euler'] }));
    await expect(first).toHaveValue('slerp');
    await expect(second).toHaveValue('euler');
  });

  test('the direct SLERP path keeps the sign of each key (the long way round)', async ({ app, page }) => {
    // K2 is −q of a 90° turn: shortest SLERP flips it, the direct path goes the long way.
    const c = Math.SQRT1_2;
    await openTimeline(app, {
      ...SCENE,
      keyframes: [{ time: 0, q: { w: 1, x: 0, y: 0, z: 0 } }, { time: 1, q: { w: -c, x: 0, y: 0, z: -c } }],
    });
    const path = page.getByRole('combobox', { name: 'SLERP path' });
    await expect(path).toHaveValue('shortest');
    const shortest = await page.evaluate(() => window.gimbalLab.sample(0.5).slerp);
    await path.selectOption('direct');
    const direct = await page.evaluate(() => window.gimbalLab.sample(0.5).slerp);
    // Halfway along the short way is a 45° turn (|w| = cos 22.5°); the long way, a 135° turn.
    expect(Math.abs(shortest.w)).toBeCloseTo(Math.cos(Math.PI / 8), 9);
    expect(Math.abs(direct.w)).toBeCloseTo(Math.cos((3 * Math.PI) / 8), 9);
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    await expect(path).toHaveValue('shortest');
  });
});

test('the timeline passes an axe check while playing', async ({ app, page }) => {
  await openTimeline(app);
  await playButton(page, 'Play').click();
  expect(await app.axe()).toEqual([]);
  await playButton(page, 'Pause').click();
});
