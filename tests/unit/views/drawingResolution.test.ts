import { describe, expect, it } from 'vitest';
import { DrawingResolution, FRAME_BUDGET_MS, MIN_PIXEL_RATIO, MOTION_GAP_MS } from '../../../src/views/drawingResolution';

/** Drives the controller like the render host: frames `every` ms apart, each asked for by the one before. */
function play(res: DrawingResolution, start: number, frames: number, every: (ratio: number) => number, full = 2, cap = 2) {
  let now = start, ratio = full;
  const ratios: number[] = [];
  for (let i = 0; i < frames; i++) {
    ratio = res.frame({ now, requestedAt: now - every(ratio) + 1, playing: true, full, cap });
    ratios.push(ratio);
    now += every(ratio);
  }
  return { now, ratios };
}

/** A frame time all fill, ∝ ratio²: 66.7 ms at ratio 2 (the app at devicePixelRatio 2 today), the budget at 1. */
const fillBound = (ratio: number) => Math.max(FRAME_BUDGET_MS, FRAME_BUDGET_MS * ratio * ratio);

describe('DrawingResolution', () => {
  it('draws still frames, and motion that keeps up, at full resolution', () => {
    const res = new DrawingResolution();
    expect(res.frame({ now: 0, requestedAt: 0, playing: false, full: 1.5, cap: 1.5 })).toBe(1.5);
    const { ratios } = play(res, 1000, 120, () => FRAME_BUDGET_MS, 1.5, 1.5);
    expect(new Set(ratios)).toEqual(new Set([1.5]));
  });

  it('plays at most at the cap (the display ratio) and returns to full when still', () => {
    const res = new DrawingResolution();
    const { now, ratios } = play(res, 0, 30, () => FRAME_BUDGET_MS, 1.5, 1);
    expect(Math.max(...ratios)).toBe(1);
    expect(res.frame({ now: now + MOTION_GAP_MS + 50, requestedAt: now + MOTION_GAP_MS + 40, playing: false, full: 1.5, cap: 1.5 })).toBe(1.5);
  });

  it('draws frames marked as motion (start-up) as motion, however sparse, and still frames at full again', () => {
    const res = new DrawingResolution();
    // Start-up: a frame now and then while the page comes in.
    for (const now of [0, 400, 800]) expect(res.frame({ now, requestedAt: now - 1, playing: false, gesture: true, full: 1.5, cap: 1 })).toBe(1);
    expect(res.frame({ now: 1200, requestedAt: 1199, playing: false, gesture: false, full: 1.5, cap: 1.5 })).toBe(1.5);
  });

  it('steps down until the frame time holds the budget, and no further', () => {
    const res = new DrawingResolution();
    const { ratios } = play(res, 0, 200, fillBound);
    const last = ratios.at(-1)!;
    expect(last).toBeLessThanOrEqual(1.25);
    expect(last).toBeGreaterThanOrEqual(MIN_PIXEL_RATIO);
    // Settled: the last 100 frames hold one ratio or step between neighbours only rarely.
    const changes = ratios.slice(100).filter((r, i, a) => i > 0 && r !== a[i - 1]).length;
    expect(changes).toBeLessThanOrEqual(4);
  });

  it('goes no lower than MIN_PIXEL_RATIO however slow the frames, while lowering helps', () => {
    const res = new DrawingResolution();
    const { ratios } = play(res, 0, 200, (r) => 40 * FRAME_BUDGET_MS * r * r);
    expect(Math.min(...ratios)).toBe(MIN_PIXEL_RATIO);
    expect(ratios.at(-1)).toBe(MIN_PIXEL_RATIO);
  });

  it('keeps the resolution when lowering it does not make frames faster (held up by something else)', () => {
    const res = new DrawingResolution();
    const { ratios } = play(res, 0, 200, () => 3 * FRAME_BUDGET_MS);
    // One step down on trial, undone when it gains nothing; then the full ratio stays.
    expect(ratios.at(-1)).toBe(2);
    expect(ratios.filter((r) => r < 2).length).toBeLessThanOrEqual(12); // the trial: two windows
  });

  it('steps back up when frames become fast again', () => {
    const res = new DrawingResolution();
    const slow = play(res, 0, 40, (r) => 2 * fillBound(r));
    expect(slow.ratios.at(-1)!).toBeLessThan(2);
    const fast = play(res, slow.now, 600, () => FRAME_BUDGET_MS);
    expect(fast.ratios.at(-1)).toBe(2);
  });

  it('draws a short run of quick changes nothing marks as motion at full resolution, though playing had to draw lower', () => {
    const res = new DrawingResolution();
    const slow = play(res, 0, 60, (r) => 2 * fillBound(r));
    expect(slow.ratios.at(-1)!).toBeLessThan(2);
    // Paused; then values typed or keys pressed 40 ms apart, six frames in a row: none lowers the resolution
    // (each change of ratio would reallocate the canvas, twice for a handful of frames).
    let now = slow.now + 1000;
    expect(res.frame({ now, requestedAt: now - 5, playing: false, full: 2, cap: 2 })).toBe(2);
    for (let i = 0; i < 6; i++) {
      now += 40;
      expect(res.frame({ now, requestedAt: now - 5, playing: false, full: 2, cap: 2 })).toBe(2);
    }
    // A run that goes on (the camera turned by a hand) draws at the level playing learned from the next frame on.
    now += 17;
    expect(res.frame({ now, requestedAt: now - 16, playing: false, full: 2, cap: 2 })).toBe(slow.ratios.at(-1));
    // Played again: at that level from its first frame.
    now += 1000;
    expect(res.frame({ now, requestedAt: now - 1, playing: true, full: 2, cap: 2 })).toBe(slow.ratios.at(-1));
  });

  it('does not take a sparse drag (frames asked for late) for a slow machine', () => {
    const res = new DrawingResolution();
    let now = 0;
    for (let i = 0; i < 100; i++) {
      // A pointer move every 40 ms, each drawn 10 ms after it was asked for.
      expect(res.frame({ now, requestedAt: now - 10, playing: false, full: 2, cap: 2 })).toBe(2);
      now += 40;
    }
  });
});

/** As play(), for an interval that depends on the frame's number too (a pattern of jitter or misses). */
function playFrames(res: DrawingResolution, start: number, frames: number, interval: (frame: number, ratio: number) => number, full: number, cap: number) {
  let now = start, previous = start - FRAME_BUDGET_MS;
  const ratios: number[] = [];
  const intervals: number[] = [];
  for (let i = 0; i < frames; i++) {
    // Each frame asked for by the one before, just after it was drawn.
    const ratio = res.frame({ now, requestedAt: previous + 1, playing: true, full, cap });
    previous = now;
    const t = interval(i, ratio);
    ratios.push(ratio);
    intervals.push(t);
    now += t;
  }
  return { now, ratios, intervals };
}

/**
 * A frame time near the budget, with jitter, on a 60 Hz display: each interval is a whole number
 * of refreshes (a frame that misses one is shown a refresh late). 10 ms of scripts and 4 ms of fill
 * per unit of ratio², ± 3 ms in a fixed pattern: at ratio 1.25 about half the frames miss, yet the
 * median interval is one refresh.
 */
const vsync = (frame: number, ratio: number) =>
  Math.ceil((10 + 4 * ratio * ratio + [-3, 1, -1, 3, 0, -2, 2, -0.5][frame % 8]!) / FRAME_BUDGET_MS) * FRAME_BUDGET_MS;

describe('DrawingResolution, frames the display misses', () => {
  it('steps down while a third of a window misses the refresh, though its median keeps up, until few do', () => {
    const res = new DrawingResolution();
    const { ratios, intervals } = playFrames(res, 0, 600, vsync, 1.25, 1.25);
    const missed = (from: number, to: number) => intervals.slice(from, to).filter((t) => t > 1.5 * FRAME_BUDGET_MS).length / (to - from);
    // At the start (ratio 1.25) about half miss, while the median is one refresh; settled, under 5 % (the p95 interval is one refresh).
    expect(missed(0, 6)).toBeGreaterThanOrEqual(1 / 3);
    expect(missed(300, 600)).toBeLessThan(0.05);
    // It gives up no more sharpness than the misses ask for.
    expect(Math.min(...ratios)).toBeGreaterThanOrEqual(0.7);
  });

  it('counts a window with a missed frame as not yet keeping up (no step up from it)', () => {
    const res = new DrawingResolution();
    // Slow enough to step down first; then every sixth frame misses: no step up follows.
    const slow = play(res, 0, 40, (r) => 2 * fillBound(r));
    const low = slow.ratios.at(-1)!;
    expect(low).toBeLessThan(2);
    const fast = playFrames(res, slow.now, 600, (i) => (i % 6 === 5 ? 2 : 1) * FRAME_BUDGET_MS, 2, 2);
    expect(Math.max(...fast.ratios)).toBe(low);
    // Without the misses it does step up.
    const clean = playFrames(res, fast.now, 600, () => FRAME_BUDGET_MS, 2, 2);
    expect(clean.ratios.at(-1)).toBe(2);
  });
});
