// Adaptive drawing resolution for the render host: while the picture moves (playing, a drag,
// a camera orbit), the pixel ratio follows the measured frame interval, stepping down when
// frames are slow or the display misses some (a stutter), and back up, with hysteresis, when
// they keep up without a miss; when the picture stands
// still it is drawn at full resolution again. Changes in quick succession that nothing marks as
// motion (not playing, no drag: values typed, clicks, keys) are drawn at full resolution until
// they have gone on for a window of frames. Pure logic on the times it is given (no clock,
// no DOM), so it is tested on its own; renderHost.ts feeds it and applies the ratio.

/** The frame time to hold: one frame of a 60 Hz display. */
export const FRAME_BUDGET_MS = 1000 / 60;
/** A frame that starts within this long of the one before continues the same motion. */
export const MOTION_GAP_MS = 100;
/**
 * How long after the last frame drawn below full resolution the host draws one at full
 * resolution (longer than MOTION_GAP_MS, so that frame counts as still).
 */
export const SETTLE_MS = 150;
/** Frame intervals per decision: enough that one late frame (a GC, a layout) decides nothing. */
const WINDOW = 6;
/** A window whose median interval exceeds this is too slow: one step down. */
const SLOW_MS = 1.25 * FRAME_BUDGET_MS;
/** A window whose median is at most this keeps up (vsync jitter included). */
const KEEPS_UP_MS = 1.1 * FRAME_BUDGET_MS;
/** An interval longer than this is a frame the display missed (at 60 Hz it shows the last one twice). */
const LATE_MS = 1.5 * FRAME_BUDGET_MS;
/**
 * Missed frames are counted over the last few windows judged at one level (48 frames, about
 * 0.8 s)…
 */
const LATE_WINDOWS = 8;
/**
 * …and this many there (one frame in 24) is too slow even when every median keeps up: the motion
 * stutters (a p95 interval of two refreshes needs one frame in 20). Only a window with no miss
 * among them counts towards a step up.
 */
const LATE_TOO_MANY = 2;
/** Each step scales the pixel ratio by this: about 28% fewer pixels a step down. */
const STEP = 0.85;
/**
 * A step down goes at most this far at once: the pixel ratio that would hold the budget if a
 * frame's time were all fill (time ∝ pixels ∝ ratio²), so a frame of 4× the budget halves the
 * ratio in one window instead of four.
 */
const MAX_STEP_DOWN = 0.5;
/** The least pixel ratio drawn while moving: a quarter of the pixels of a standard screen. */
export const MIN_PIXEL_RATIO = 0.5;
/**
 * A step down that leaves the mean interval above this share of the one before it did not pay: the
 * frames are held up by something else (scripts, a loaded machine), so the step is undone
 * and the ratio stays until frames keep up again or the motion ends.
 */
const NO_GAIN = 0.95;
/**
 * Windows that must keep up before a step up (72 frames, about 1.2 s at 60 fps): each change of
 * level reallocates the drawing buffer, and the display misses two or three frames then…
 */
const UP_AFTER_WINDOWS = 12;
/** …doubled each time a step up proves too slow, up to this many (hysteresis, no flicker). */
const MAX_UP_AFTER_WINDOWS = 96;

/** What the host knows at the start of a frame. */
export interface FrameInput {
  /** The frame's start (ms, any monotonic clock). */
  readonly now: number;
  /** When this frame was first asked for (requestRender), on the same clock. */
  readonly requestedAt: number;
  /** True while playing: every frame is then part of a motion. */
  readonly playing: boolean;
  /** True while every frame is part of a motion even when sparse (the render host: start-up). */
  readonly gesture?: boolean;
  /** The pixel ratio of a still picture (full sharpness). */
  readonly full: number;
  /** The most this motion may draw at (playing draws at most at the display's own ratio). */
  readonly cap: number;
}

export class DrawingResolution {
  /** The pixel ratio motion draws at, adapted to the measured frame intervals (Infinity: the cap). */
  private level = Infinity;
  private lastFrame = -Infinity;
  private intervals: number[] = [];
  /** Frames drawn since the picture last stood still (0 for a still frame). */
  private motionFrames = 0;
  private keptUp = 0;
  private upAfter = UP_AFTER_WINDOWS;
  private lastStepWasUp = false;
  /** The last step down: the mean interval before it and the level it left; null when none is on trial. */
  private lastDown: { mean: number; level: number } | null = null;
  /** A step down did not pay: no more until frames keep up or the motion ends. */
  private stalled = false;
  /** The missed frames of each of the last LATE_WINDOWS windows judged at this level. */
  private recentLate: number[] = [];
  /** The window right after a change of level is not judged: it holds the resize and its first frames. */
  private settling = false;

  /** The pixel ratio to draw the frame at; call once per drawn frame. */
  frame({ now, requestedAt, playing, gesture = false, full, cap }: FrameInput): number {
    const moving = playing || gesture || now - this.lastFrame < MOTION_GAP_MS;
    this.motionFrames = moving ? this.motionFrames + 1 : 0;
    // A few changes in quick succession that nothing marks as motion (a value typed, a click, a
    // key or two) stay at full resolution: drawing them at the level learned while moving would
    // reallocate the canvas down and back up for a handful of frames, which costs more than
    // their pixels save. Only once such a run has lasted a window does it draw (and count) as motion.
    if (moving && !playing && !gesture && this.motionFrames <= WINDOW) {
      this.lastFrame = now;
      return full;
    }
    const ratio = Math.max(Math.min(MIN_PIXEL_RATIO, full), Math.min(cap, full, this.level));
    if (moving) {
      // From the later of the previous frame and the request: a sparse drag is not slow.
      this.intervals.push(now - Math.max(this.lastFrame, requestedAt));
      if (this.intervals.length >= WINDOW) this.decide(ratio, full);
    } else {
      this.intervals = [];
      this.lastDown = null;
      this.stalled = false;
      this.recentLate = [];
    }
    this.lastFrame = now;
    return moving ? ratio : full;
  }

  /** One window's verdict (none for the window right after a change of level). */
  private decide(drawn: number, full: number): void {
    const sorted = [...this.intervals].sort((a, b) => a - b);
    const median = sorted[Math.floor(sorted.length / 2)]!;
    const mean = sorted.reduce((sum, interval) => sum + interval, 0) / sorted.length;
    const late = sorted.filter((interval) => interval > LATE_MS).length;
    this.intervals = [];
    if (this.settling) {
      this.settling = false;
      return;
    }
    this.recentLate.push(late);
    if (this.recentLate.length > LATE_WINDOWS) this.recentLate.shift();
    const level = this.level;
    this.judge({ median, mean, late: this.recentLate.reduce((sum, n) => sum + n, 0) }, drawn, full);
    if (this.level !== level) {
      this.settling = true;
      this.recentLate = [];
    }
  }

  /**
   * A step down, a step towards a step up, or nothing, for one window: its median interval, its
   * mean (what a step down is judged by: the missed frames count in it) and the missed frames of
   * the last windows at this level.
   */
  private judge({ median, mean, late }: { median: number; mean: number; late: number }, drawn: number, full: number): void {
    if (median > SLOW_MS || late >= LATE_TOO_MANY) {
      this.keptUp = 0;
      if (this.stalled || drawn <= MIN_PIXEL_RATIO) return;
      if (this.lastDown && mean > NO_GAIN * this.lastDown.mean) {
        this.level = this.lastDown.level;
        this.stalled = true;
        return;
      }
      if (this.lastStepWasUp) this.upAfter = Math.min(MAX_UP_AFTER_WINDOWS, this.upAfter * 2);
      const factor = Math.max(MAX_STEP_DOWN, Math.min(STEP, Math.sqrt(FRAME_BUDGET_MS / median)));
      this.lastDown = { mean, level: this.level };
      this.level = Math.max(MIN_PIXEL_RATIO, drawn * factor);
      this.lastStepWasUp = false;
    } else if (median <= KEEPS_UP_MS && late === 0 && this.level < full) {
      this.lastDown = null;
      this.stalled = false;
      this.lastStepWasUp = false; // the last step up (if it was one) held
      if (++this.keptUp < this.upAfter) return;
      this.level = this.level / STEP >= full * 0.99 ? Infinity : this.level / STEP;
      this.lastStepWasUp = true;
      this.keptUp = 0;
    } else {
      this.keptUp = 0;
    }
  }
}
