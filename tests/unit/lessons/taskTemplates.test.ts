// The editor's task templates, run as a teacher's lesson: each template (and each of its
// variants) is written into a lesson document, parsed and compiled by the lesson format, and
// asked over many seeds; every question's accepted answer is checked with the math module
// from the question's own numbers, and every drawn number stays inside the teacher's range.
import { describe, expect, it } from 'vitest';
import {
  angleBetween, fromAxisAngle, fromEuler, multiply, quat, rotate, slerp, toEuler, toMatrix, vec3, EULER_ORDERS,
  type EulerFrame, type EulerOrder, type Vec3,
} from '../../../src/math';
import { parseDocument } from '../../../src/lessons/authoring/documents';
import { draftText, presetOf, type LessonDraft } from '../../../src/lessons/authoring/draft';
import { defaultChoice, drawExpression, rangeProblem, TASK_TEMPLATES, type TaskChoice } from '../../../src/lessons/authoring/taskTemplates';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Answer, Challenge } from '../../../src/lessons/types';
import { defaultScene } from '../../../src/model/scene';

const DEG = Math.PI / 180;
const SEEDS = 120;
const num = (s: string) => Number(s.replace(/−/g, '-'));
const NUM = '([-−]?\\d+(?:\\.\\d+)?)';

function draft(choice: TaskChoice): LessonDraft {
  return {
    id: 'template-test', title: 'Template test', text: 'A paragraph with $a + c$.', views: ['gimbal'],
    steps: [{ caption: 'Start', time: 0 }], preset: presetOf(defaultScene(), 0), choice, customTask: null,
  };
}

function compile(choice: TaskChoice) {
  const { text } = draftText(draft(choice));
  const parsed = parseDocument(text, 'template-test.lesson.md');
  if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors, null, 2));
  return parsed.lesson;
}

function questions(choice: TaskChoice): { challenge: Challenge; text: string }[] {
  const lesson = compile(choice);
  return Array.from({ length: SEEDS }, (_, seed) => {
    const challenge = lesson.task.make(questionRandom(seed, lesson.id), 0);
    return { challenge, text: blocksToText(challenge.question) };
  });
}

function near(answer: Answer, expected: Record<string, number | string>, tolerance = 1e-6): void {
  for (const [id, value] of Object.entries(expected)) {
    if (typeof value === 'string') expect(answer[id]).toBe(value);
    else expect(Math.abs((answer[id] as number) - value)).toBeLessThan(tolerance);
  }
}

const AXES: Record<string, Vec3> = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1), X: vec3(1, 0, 0), Y: vec3(0, 1, 0), Z: vec3(0, 0, 1) };

describe('the task templates', () => {
  it('Euler angles at a time: each angle moves the fraction t/4 of the way, inside the range', () => {
    const choice = { ...defaultChoice('euler-at-time'), ranges: { angle: [-40, 40], time: [1, 3] } } as TaskChoice;
    for (const { challenge, text } of questions(choice)) {
      const m = new RegExp(`\\(${NUM}°, ${NUM}°, ${NUM}°\\), key 2 at 4 s has \\(${NUM}°, ${NUM}°, ${NUM}°\\).* t = ${NUM} s`).exec(text)!;
      const [a1, a2, a3, b1, b2, b3, t] = m.slice(1).map(num) as number[];
      for (const v of [a1, a2, a3, b1, b2, b3]) expect(Math.abs(v!)).toBeLessThanOrEqual(40);
      expect(t).toBeGreaterThanOrEqual(1);
      expect(t).toBeLessThanOrEqual(3);
      const u = t! / 4;
      near(challenge.solutions[0]!, { a1: a1! + (b1! - a1!) * u, a2: a2! + (b2! - a2!) * u, a3: a3! + (b3! - a3!) * u });
    }
  });

  it('What survives a lock: the combination that keeps the pose, and its value', () => {
    for (const { challenge, text } of questions(defaultChoice('lock-combination'))) {
      const m = new RegExp(`shows (intrinsic|extrinsic) ([XYZ]{3}) with a = ${NUM}°, b = ${NUM}°, c = ${NUM}°`).exec(text)!;
      const [a, b, c] = m.slice(3).map(num) as [number, number, number];
      const pose = (x: number, z: number) => fromEuler([x * DEG, b * DEG, z * DEG], m[2] as EulerOrder, m[1] as EulerFrame);
      const sum = angleBetween(pose(a, c), pose(a + 7, c - 7)) < 1e-9;
      expect(Math.abs(a)).toBeLessThanOrEqual(60);
      near(challenge.solutions[0]!, { combination: sum ? 'a+c' : 'a-c', value: sum ? a + c : a - c });
    }
  });

  it('a product: the Hamilton product of the two quaternions the question gives', () => {
    for (const { challenge, text } of questions(defaultChoice('quaternion-product'))) {
      const m = new RegExp(`a = \\(${NUM}, ${NUM}, ${NUM}, ${NUM}\\) and b = \\(${NUM}, ${NUM}, ${NUM}, ${NUM}\\)`).exec(text)!;
      const [aw, ax, ay, az, bw, bx, by, bz] = m.slice(1).map(num) as number[];
      const p = multiply(quat(aw!, ax!, ay!, az!), quat(bw!, bx!, by!, bz!));
      near(challenge.solutions[0]!, { w: p.w, x: p.x, y: p.y, z: p.z });
    }
  });

  it('q v q̄: the vector turned by the angle about the axis', () => {
    for (const { challenge, text } of questions({ ...defaultChoice('quaternion-product'), variant: 'sandwich' })) {
      const m = new RegExp(`turns by ${NUM}° about the ([xyz]) axis. Where does q v q̄ take v = \\(${NUM}, ${NUM}, ${NUM}\\)`).exec(text)!;
      const r = rotate(fromAxisAngle(AXES[m[2]!]!, num(m[1]!) * DEG), vec3(num(m[3]!), num(m[4]!), num(m[5]!)));
      near(challenge.solutions[0]!, { x: r.x, y: r.y, z: r.z }, 1e-9);
    }
  });

  it('a matrix entry: row i, column j of the rotation matrix', () => {
    for (const { challenge, text } of questions({ ...defaultChoice('quaternion-product'), variant: 'matrix' })) {
      const m = new RegExp(`turns by ${NUM}° about the ([xyz]) axis. What is the entry in row (\\d), column (\\d)`).exec(text)!;
      const matrix = toMatrix(fromAxisAngle(AXES[m[2]!]!, num(m[1]!) * DEG));
      near(challenge.solutions[0]!, { entry: matrix[(Number(m[3]) - 1) * 3 + Number(m[4]) - 1]! }, 1e-9);
    }
  });

  it('SLERP: the angle turned is u times the turn, and the weights rebuild SLERP', () => {
    for (const variant of ['angle', 'weights']) {
      for (const { challenge, text } of questions({ ...defaultChoice('slerp-weights'), variant })) {
        const m = new RegExp(`turns by ${NUM}° about the ([xyz]) axis.* At u = ${NUM}|turns by ${NUM}° about the ([xyz]) axis.* at u = ${NUM}`).exec(text)!;
        const [angle, axis, u] = m[1] ? [num(m[1]), m[2]!, num(m[3]!)] : [num(m[4]!), m[5]!, num(m[6]!)];
        const q1 = fromAxisAngle(AXES[axis]!, angle * DEG);
        const at = slerp(quat(1, 0, 0, 0), q1, u);
        if (variant === 'angle') near(challenge.solutions[0]!, { turned: angleBetween(quat(1, 0, 0, 0), at) / DEG }, 1e-6);
        else {
          const { w0, w1 } = challenge.solutions[0] as { w0: number; w1: number };
          const mix = quat(w0 + w1 * q1.w, w1 * q1.x, w1 * q1.y, w1 * q1.z);
          expect(angleBetween(mix, at)).toBeLessThan(1e-6);
        }
      }
    }
  });

  it('which order locks: the answer is the one order of four at a lock for the pose', () => {
    for (const { challenge, text } of questions(defaultChoice('which-order-locks'))) {
      const m = new RegExp(`turned by ${NUM}° about the ([XYZ]) axis.* A: ([XYZ]{3}), B: ([XYZ]{3}), C: ([XYZ]{3}), D: ([XYZ]{3})`).exec(text)!;
      const pose = fromAxisAngle(AXES[m[2]!]!, num(m[1]!) * DEG);
      const locked = m.slice(3, 7).map((o) => toEuler(pose, o as EulerOrder).gimbalLock);
      expect(locked.filter(Boolean)).toHaveLength(1);
      expect(challenge.solutions[0]).toEqual({ order: 'ABCD'[locked.indexOf(true)] });
    }
  });

  it('draw numbers in the range\'s steps, both ends included, and say why a range cannot work', () => {
    expect(drawExpression(-60, 60, 5)).toBe('round(-60 + 5 * int(0, 24), 6)');
    const spec = TASK_TEMPLATES[1]!.ranges[0]!;
    expect(rangeProblem(spec, [-50, 50])).toBeNull();
    expect(rangeProblem(spec, [-50, 999])).toMatch(/Keep it within −170 … 170°/);
    expect(rangeProblem(spec, [20, 10])).toMatch(/lowest value is above the highest/);
    expect(rangeProblem(spec, [10, 12])).toMatch(/Leave room for fresh numbers/);
    expect(rangeProblem(spec, [Number.NaN, 12])).toMatch(/Both ends must be numbers/);
    expect(EULER_ORDERS).toHaveLength(12);
  });
});
