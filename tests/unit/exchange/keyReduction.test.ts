import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween, fromAxisAngle, fromEuler, slerp, toEuler, vec3, type Quat } from '../../../src/math';
import { reduceKeys, toleranceForKeys, type Frame } from '../../../src/exchange/keyReduction';
import { DEG, defaultScene, toDegrees, type Degrees3 } from '../../../src/model/scene';
import { buildImport, readTracks } from '../../../src/exchange/trackImport';
import { writeBvh } from './fixtures';

function frameOf(time: number, q: Quat): Frame {
  return { time, q, euler: toDegrees(toEuler(q, 'XYZ').angles as [number, number, number]) as Degrees3 };
}

/** A long synthetic motion-capture-like track: 2 000 frames at 100 Hz, a slow wobble with a turn. */
function longTrack(n = 2000): Frame[] {
  return Array.from({ length: n }, (_, i) => {
    const t = i / 100;
    return frameOf(t, fromEuler([0.8 * Math.sin(0.7 * t), 0.5 * Math.sin(0.31 * t + 1), 0.6 * Math.cos(0.5 * t)], 'XYZ'));
  });
}

/** The reduced track's worst error against every frame, measured independently. */
function measured(frames: readonly Frame[], kept: readonly number[]): number {
  let worst = 0;
  for (let s = 1; s < kept.length; s++) {
    const a = frames[kept[s - 1]!]!;
    const b = frames[kept[s]!]!;
    for (let k = kept[s - 1]! + 1; k < kept[s]!; k++) {
      const f = frames[k]!;
      const u = (f.time - a.time) / (b.time - a.time);
      const e = a.euler.map((x, c) => (x + (b.euler[c]! - x) * u) * DEG) as [number, number, number];
      worst = Math.max(worst, angleBetween(slerp(a.q, b.q, u), f.q), angleBetween(fromEuler(e, 'XYZ'), f.q));
    }
  }
  return worst;
}

describe('keyframe reduction', () => {
  it('keeps the first and last frame and keeps every frame within the tolerance, both ways the lab plays keys', () => {
    const frames = longTrack();
    for (const toleranceDeg of [0.05, 0.5, 2]) {
      const { kept, worstError } = reduceKeys(frames, 'XYZ', 'intrinsic', toleranceDeg * DEG);
      expect(kept[0]).toBe(0);
      expect(kept[kept.length - 1]).toBe(frames.length - 1);
      expect(worstError).toBeLessThanOrEqual(toleranceDeg * DEG);
      expect(measured(frames, kept)).toBeCloseTo(worstError, 12);
    }
  });

  it('keeps fewer keys as the tolerance grows; 0.5° keeps a 2 000-frame wobble to a few dozen', () => {
    const frames = longTrack();
    const counts = [0.05, 0.5, 2].map((t) => reduceKeys(frames, 'XYZ', 'intrinsic', t * DEG).kept.length);
    expect(counts[0]).toBeGreaterThan(counts[1]!);
    expect(counts[1]).toBeGreaterThan(counts[2]!);
    expect(counts[1]).toBeLessThan(80);
  });

  it('reduces frames on one slerp arc to its two ends', () => {
    const a = fromAxisAngle(vec3(0, 0, 1), 0);
    const b = fromAxisAngle(vec3(0, 0, 1), 1);
    const frames = Array.from({ length: 50 }, (_, i) => frameOf(i, slerp(a, b, i / 49)));
    expect(reduceKeys(frames, 'XYZ', 'intrinsic', 1e-6).kept).toEqual([0, 49]);
  });

  it('suggests the tolerance that fits a track within a number of keys', () => {
    const frames = longTrack();
    const tolerance = toleranceForKeys(frames, 'XYZ', 'intrinsic', 20, 0.5 * DEG);
    expect(reduceKeys(frames, 'XYZ', 'intrinsic', tolerance).kept.length).toBeLessThanOrEqual(20);
    expect(reduceKeys(frames, 'XYZ', 'intrinsic', tolerance * 0.97).kept.length).toBeGreaterThan(20);
  });

  it('never exceeds the tolerance on random tracks', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -1.5, max: 1.5, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })), { minLength: 3, maxLength: 60 }), fc.double({ min: 0.01, max: 10, noNaN: true }), (angles, toleranceDeg) => {
        const frames = angles.map((a, i) => frameOf(i * 0.1, fromEuler(a, 'XYZ')));
        const { kept, worstError } = reduceKeys(frames, 'XYZ', 'intrinsic', toleranceDeg * DEG);
        expect(worstError).toBeLessThanOrEqual(toleranceDeg * DEG);
        expect(measured(frames, kept)).toBeLessThanOrEqual(toleranceDeg * DEG);
      }),
      { numRuns: 200 },
    );
  });
});

describe('a time window of a clip too long for the lab', () => {
  // 60 s at 30 Hz of a joint that never rests: far more than 256 keys at 0.5°.
  const frames = Array.from({ length: 1800 }, (_, f) => {
    const t = f / 30;
    return [0, 0, 0, 40 * Math.sin(2.1 * t), 30 * Math.sin(1.3 * t + 1), 50 * Math.sin(0.7 * t)];
  });
  const bvh = writeBvh([{ name: 'Dancer', order: 'ZXY', parent: -1 }], 1 / 30, frames);

  it('says which tolerance fits, and about how long a window does', () => {
    const read = readTracks(bvh);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene(), { toleranceDeg: 0.05 });
    expect(built).toMatchObject({ ok: false, error: expect.stringMatching(/needs \d+ keys; the lab holds 256\. A tolerance of [\d.]+° keeps it within 256, or import a time window of about [\d.]+ s of its 59\.967 s\./) });
  });

  it('imports the frames in the window, its times as in the file, and reports the window and the clip', () => {
    const read = readTracks(bvh);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene(), { toleranceDeg: 0.05, window: { start: 10, end: 15 } });
    if (!built.ok) throw new Error(built.error);
    const times = built.input.keyframes!.map((k) => k.time);
    expect(times[0]).toBeCloseTo(10, 9);
    expect(times[times.length - 1]).toBeCloseTo(15, 9);
    expect(built.report.window).toEqual({ start: times[0], end: times[times.length - 1] });
    expect(built.report.clip).toEqual({ start: 0, end: 1799 / 30 });
    expect(built.report.frames).toBe(151);
    expect(built.summary).toMatch(/\(the window 10–15 s of 0–59\.967 s\)$/);
  });

  it('refuses a window that is backwards or holds fewer than two frames', () => {
    const read = readTracks(bvh);
    if (!read.ok) throw new Error(read.error);
    expect(buildImport(read.file, defaultScene(), { window: { start: 5, end: 5 } })).toMatchObject({ ok: false, error: expect.stringMatching(/runs from a start to a later end/) });
    expect(buildImport(read.file, defaultScene(), { window: { start: 70, end: 80 } })).toMatchObject({ ok: false, error: expect.stringMatching(/the window 70–80 s holds 0 frames of this track \(0–59\.967 s\); at least 2 are needed/) });
  });
});
