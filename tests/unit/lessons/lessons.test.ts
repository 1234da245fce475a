import { describe, expect, it } from 'vitest';
import { fromAxisAngle, quat, vec3 } from '../../../src/math';
import { LESSONS } from '../../../src/lessons/catalogue';
import katex from 'katex';
import { splitInlineMath } from '../../../src/lessons/text';
import type { Lesson } from '../../../src/lessons/types';
import { bounceY } from '../../../src/lessons/tweening';
import { checkCommuting } from '../../../src/lessons/quaternionAlgebra';
import { stereographicRadius } from '../../../src/lessons/sphere';
import { defaultScene, keyRange } from '../../../src/model/scene';
import { applySceneInput, type SceneInput } from '../../../src/model/sceneInput';
import { initialState, type AppState } from '../../../src/model/store';

const TITLES = [
  'Keyframes and tweening',
  'Euler angles, and why order matters',
  'Gimbal lock',
  "Euler's theorem and axis-angle",
  'Quaternion algebra',
  'Rotating with quaternions',
  'Quaternion ↔ matrix',
  'The 4D sphere and geodesics',
  'SLERP against Euler interpolation',
  'Several keyframes: SLERP against SQUAD',
];

function presetState(lesson: Lesson, change: SceneInput = {}): AppState {
  const base = applySceneInput({ ...lesson.preset, lesson: lesson.id }, defaultScene(), 0);
  const { scene, time } = applySceneInput(change, base.scene, base.time);
  return { ...initialState(scene), time };
}

const HALF = Math.SQRT1_2;
const diagonalTurn = fromAxisAngle(vec3(1, 1, 1), (2 * Math.PI) / 3);

/** For each lesson, one way a student completes its task (scene changes the UI can make). */
const SOLUTIONS: Record<string, { change: SceneInput; widget?: unknown }> = {
  tweening: { change: { time: 0.5 } },
  'euler-order': { change: { order: 'ZYX', frame: 'extrinsic' } },
  'gimbal-lock': { change: { keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [40, 90, 30] }], time: 2 } },
  'axis-angle': { change: { keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w: diagonalTurn.w, x: diagonalTurn.x, y: diagonalTurn.y, z: diagonalTurn.z } }] } },
  'quaternion-algebra': { change: {}, widget: { q1: quat(0, 1, 0, 0), q2: quat(2, 3, 0, 0) } },
  'quaternion-rotation': { change: { keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w: -0.7071, x: 0, y: 0, z: -0.7071 } }] } },
  'quaternion-matrix': {
    change: { keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, q: { w: HALF, x: 0, y: 0, z: -HALF } }, { time: 2, euler: [180, 0, 0] }], time: 2 },
  },
  sphere: { change: { keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [0, 0, 270] }] } },
  'slerp-vs-euler': { change: { slerpPath: 'direct' } },
  'several-keys': {
    change: { keyframes: [0, 1, 3, 4].map((t) => ({ time: t, euler: [30 * t, 0, 0] as [number, number, number] })) },
  },
};

const DEFAULT_CALCULATOR = { q1: quat(0, 1, 0, 0), q2: quat(0, 0, 1, 0) };

describe('the lesson catalogue', () => {
  it('has the ten lessons of the syllabus, in order, with unique slug ids', () => {
    expect(LESSONS.map((l) => l.title)).toEqual(TITLES);
    const ids = LESSONS.map((l) => l.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) expect(id).toMatch(/^[a-z0-9-]{1,40}$/);
  });

  it('keeps the header labels short enough for ten to fit', () => {
    for (const lesson of LESSONS) expect(lesson.short.length).toBeLessThanOrEqual(7);
  });

  it.each(LESSONS.map((l) => [l.id, l] as const))('%s: every formula typesets with KaTeX', (_id, lesson) => {
    const tex: string[] = [];
    for (const block of lesson.text) {
      if (block.kind === 'math') tex.push(block.tex);
      const texts = block.kind === 'p' ? [block.text] : block.kind === 'list' ? block.items : [];
      for (const text of texts) {
        const parts = splitInlineMath(text);
        expect(parts.length % 2, `unbalanced $ in: ${text}`).toBe(1);
        tex.push(...parts.filter((_, i) => i % 2 === 1));
      }
    }
    expect(tex.length).toBeGreaterThan(0);
    for (const t of tex) expect(() => katex.renderToString(t, { throwOnError: true })).not.toThrow();
  });

  it.each(LESSONS.map((l) => [l.id, l] as const))('%s: the preset is a valid scene, it opens on step 1, and every step lies on its timeline', (_id, lesson) => {
    const state = presetState(lesson);
    expect(state.scene.lesson).toBe(lesson.id);
    expect(lesson.preset.time).toBe(lesson.steps[0]!.time);
    const { start, end } = keyRange(state.scene);
    expect(lesson.steps.length).toBeGreaterThanOrEqual(2);
    for (const step of lesson.steps) {
      expect(step.time).toBeGreaterThanOrEqual(start);
      expect(step.time).toBeLessThanOrEqual(end);
      expect(step.caption.length).toBeGreaterThan(10);
    }
    // One or two views: large enough to read from the back of a room.
    expect(lesson.views.length).toBeGreaterThan(0);
    expect(lesson.views.length).toBeLessThanOrEqual(2);
  });

  it.each(LESSONS.map((l) => [l.id, l] as const))('%s: the task is not done by the preset alone, and the solution completes it', (_id, lesson) => {
    const solution = SOLUTIONS[lesson.id]!;
    const before = lesson.task.check(presetState(lesson), DEFAULT_CALCULATOR);
    expect(before.done).toBe(false);
    expect(before.feedback.length).toBeGreaterThan(10);
    const after = lesson.task.check(presetState(lesson, solution.change), solution.widget ?? DEFAULT_CALCULATOR);
    expect(after.feedback.length).toBeGreaterThan(10);
    expect(after.done).toBe(true);
  });
});

describe('lesson helpers', () => {
  it("follows the lecture's bouncing ball: 0.5 → 2.5 → 0.5, linear in between", () => {
    expect([0, 0.25, 0.5, 0.75, 1].map(bounceY)).toEqual([0.5, 1.5, 2.5, 1.5, 0.5]);
    expect(bounceY(-1)).toBe(0.5);
    expect(bounceY(2)).toBe(0.5);
  });

  it('says i and j do not commute, and that a quaternion and a multiple of its vector part do', () => {
    expect(checkCommuting({ q1: quat(0, 1, 0, 0), q2: quat(0, 0, 1, 0) }).done).toBe(false);
    expect(checkCommuting({ q1: quat(1, 2, 3, 4), q2: quat(-5, 4, 6, 8) }).done).toBe(true);
    expect(checkCommuting({ q1: quat(1, 0, 0, 0), q2: quat(0, 0, 1, 0) }).done).toBe(false);
    expect(checkCommuting({ q1: null, q2: quat(0, 0, 1, 0) }).done).toBe(false);
    expect(checkCommuting('not a calculator').done).toBe(false);
  });

  it('puts the identity at the origin and a half turn on the unit sphere of the projection', () => {
    expect(stereographicRadius(quat(1, 0, 0, 0))).toBe(0);
    expect(stereographicRadius(quat(0, 1, 0, 0))).toBeCloseTo(1, 15);
    expect(stereographicRadius(quat(-1, 0, 0, 0))).toBe(Infinity);
  });
});
