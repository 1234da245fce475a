// The editor's task templates, run as a teacher's lesson: each template is an example document
// (src/lessons/templates/) whose ranges the builder fills in; the draft is written into a
// lesson document, parsed and compiled by the lesson format, and asked over many seeds; every
// question's accepted answer is checked with the math module from the question's own numbers,
// and every drawn number stays inside the teacher's range.
import { describe, expect, it } from 'vitest';
import {
  angleBetween, fromAxisAngle, fromEuler, multiply, quat, rotate, slerp, toEuler, toMatrix, vec3, EULER_ORDERS,
  type EulerFrame, type EulerOrder, type Vec3,
} from '../../../src/math';
import { parseDocument } from '../../../src/lessons/authoring/documents';
import { draftText, presetOf, type LessonDraft } from '../../../src/lessons/authoring/draft';
import { ANY_VARIANT, buildTask, defaultChoice, drawExpression, drawRange, rangeProblem, rangeQuestions, rangeUsed, TASK_TEMPLATES, TEMPLATE_IDS, type TaskChoice } from '../../../src/lessons/authoring/taskTemplates';
import { parseLessonDocument } from '../../../src/lessons/doc/parse';
import { TEMPLATE_FILES } from '../../../src/lessons/templateLibrary';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Answer, Challenge } from '../../../src/lessons/types';
import { defaultScene } from '../../../src/model/scene';

const DEG = Math.PI / 180;
const SEEDS = 120;
const fix = (x: number) => Number(x.toFixed(6));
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
  it('Euler angles at a time: the SLERP orientation read in the asked order, the key and the time inside the ranges', () => {
    const choice = { ...defaultChoice('euler-at-time'), ranges: { angle: [-40, 40], time: [0.5, 1] } } as TaskChoice;
    for (const { challenge, text } of questions(choice)) {
      const m = new RegExp(`and \\(${NUM}, ${NUM}, ${NUM}\\) \\(degrees\\).* intrinsic ([XYZ]{3}) angles a, b, c of the body at ${NUM} s`).exec(text)!;
      const [kx, ky, kz] = m.slice(1, 4).map(num) as [number, number, number];
      const t = num(m[5]!);
      for (const v of [kx, ky, kz]) expect(Math.abs(v)).toBeLessThanOrEqual(40);
      expect(t).toBeGreaterThanOrEqual(0.5);
      expect(t).toBeLessThanOrEqual(1);
      const want = slerp(quat(1, 0, 0, 0), fromEuler([kx * DEG, ky * DEG, kz * DEG], 'XYZ'), t / 2);
      const s = challenge.solutions[0] as { a: number; b: number; c: number };
      expect(angleBetween(fromEuler([s.a * DEG, s.b * DEG, s.c * DEG], m[4] as EulerOrder), want)).toBeLessThan(1e-6);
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
    for (const { challenge, text } of questions({ ...defaultChoice('quaternion-product'), variant: 'product', ranges: { component: [-3, 1], angle: [30, 180] } })) {
      const m = new RegExp(`a = \\(${NUM}, ${NUM}, ${NUM}, ${NUM}\\) and b = \\(${NUM}, ${NUM}, ${NUM}, ${NUM}\\)`).exec(text)!;
      const [aw, ax, ay, az, bw, bx, by, bz] = m.slice(1).map(num) as number[];
      for (const c of [aw, ax, ay, az, bw, bx, by, bz]) expect(c! >= -3 && c! <= 1).toBe(true);
      expect(challenge.fields.map((f) => f.id)).toEqual(['w', 'x', 'y', 'z']);
      const p = multiply(quat(aw!, ax!, ay!, az!), quat(bw!, bx!, by!, bz!));
      near(challenge.solutions[0]!, { w: p.w, x: p.x, y: p.y, z: p.z });
    }
  });

  it('q v q̄: the vector turned by the angle about the axis', () => {
    for (const { challenge, text } of questions({ ...defaultChoice('quaternion-product'), variant: 'sandwich' })) {
      const m = new RegExp(`turns by ${NUM}° about the ([xyz]) axis. Where does q v q̄ take v = \\(${NUM}, ${NUM}, ${NUM}\\)`).exec(text)!;
      const r = rotate(fromAxisAngle(AXES[m[2]!]!, num(m[1]!) * DEG), vec3(num(m[3]!), num(m[4]!), num(m[5]!)));
      near(challenge.solutions[0]!, { vx: r.x, vy: r.y, vz: r.z }, 1e-9);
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
        expect(challenge.fields.map((f) => f.id)).toEqual(variant === 'angle' ? ['turned'] : ['w0', 'w1']);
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
    expect(drawRange('round(-60 + 5 * int(0, 24), 6)')).toEqual({ min: -60, max: 60, step: 5 });
    expect(drawRange('sign() * int(1, 17) * 5')).toBeNull();
    const spec = TASK_TEMPLATES[1]!.ranges[0]!;
    expect(rangeProblem(spec, [-50, 50])).toBeNull();
    expect(rangeProblem(spec, [-50, 999])).toMatch(/Keep it within −170 … 170°/);
    expect(rangeProblem(spec, [20, 10])).toMatch(/lowest value is above the highest/);
    expect(rangeProblem(spec, [10, 12])).toMatch(/Leave room for fresh numbers/);
    expect(rangeProblem(spec, [Number.NaN, 12])).toMatch(/Both ends must be numbers/);
    expect(EULER_ORDERS).toHaveLength(12);
    // The product's components matter only when the product is asked; every range matters for "any".
    const [component, angle] = TASK_TEMPLATES.find((t) => t.id === 'quaternion-product')!.ranges;
    expect([ANY_VARIANT, 'product', 'sandwich', 'matrix'].map((v) => rangeUsed(component!, v))).toEqual([true, true, false, false]);
    expect([ANY_VARIANT, 'product', 'sandwich', 'matrix'].map((v) => rangeUsed(angle!, v))).toEqual([true, false, true, true]);
  });

  it('with "Any of them", every range any question draws from is the teacher\'s, each saying which questions draw it', () => {
    // Fresh numbers a kind draws that are not a range: which entry of the matrix is asked (a position, not a size).
    const NOT_RANGES: Record<string, readonly string[]> = { 'quaternion-product': ['row', 'col'] };
    for (const template of TASK_TEMPLATES) {
      const parsed = parseLessonDocument(template.file.text, `${template.id}.md`);
      if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
      const ranged = new Set(template.ranges.flatMap((r) => r.params));
      const drawsNumbers = parsed.document.task.template!.params.filter(([, e]) => /\b(int|uniform)\(/.test(e)).map(([name]) => name);
      expect(drawsNumbers.filter((name) => !ranged.has(name)), template.id).toEqual(NOT_RANGES[template.id] ?? []);
      // Shown for "any": all of them.
      expect(template.ranges.filter((r) => !rangeUsed(r, ANY_VARIANT)), template.id).toEqual([]);
    }
    const product = TASK_TEMPLATES.find((t) => t.id === 'quaternion-product')!;
    const vector = product.ranges.find((r) => r.id === 'vector')!;
    expect(vector.params).toEqual(['v1', 'v2', 'v3']);
    expect([ANY_VARIANT, 'product', 'sandwich', 'matrix'].map((v) => rangeUsed(vector, v))).toEqual([true, false, true, false]);
    expect(product.ranges.map((r) => rangeQuestions(product, r))).toEqual([
      ['The product a b'], ['A vector turned: q v q̄', 'An entry of the matrix'], ['A vector turned: q v q̄'],
    ]);
    // A range every question uses needs no such note.
    const slerp = TASK_TEMPLATES.find((t) => t.id === 'slerp-weights')!;
    expect(slerp.ranges.map((r) => rangeQuestions(slerp, r))).toEqual([[], []]);
  });

  it('"Any of them" draws each question from the teacher\'s ranges: the product\'s components, the turn and q v q̄\'s vector', () => {
    const choice: TaskChoice = { ...defaultChoice('quaternion-product'), ranges: { component: [1, 3], angle: [60, 90], vector: [3, 5] } };
    expect(choice.variant).toBe(ANY_VARIANT);
    const asked = new Set<string>();
    for (const { challenge, text } of questions(choice)) {
      const ids = challenge.fields.map((f) => f.id).join(' ');
      asked.add(ids);
      const product = /Let a = \(([^)]*)\) and b = \(([^)]*)\)/.exec(text);
      const turn = new RegExp(`turns by ${NUM}°`).exec(text);
      const v = new RegExp(`take v = \\(${NUM}, ${NUM}, ${NUM}\\)`).exec(text);
      if (ids === 'w x y z') for (const c of [...product![1]!.split(', '), ...product![2]!.split(', ')].map(num)) expect([1, 2, 3]).toContain(c);
      else expect([60, 90]).toContain(num(turn![1]!));
      if (ids === 'vx vy vz') for (const c of v!.slice(1).map(num)) expect([3, 4, 5]).toContain(c);
    }
    expect([...asked].sort()).toEqual(['entry', 'vx vy vz', 'w x y z']);
  });

  it('are the example documents: the document\'s own choice builds the document\'s task, and a choice changes only its draws and its pick', () => {
    expect(TASK_TEMPLATES.map((t) => t.id)).toEqual([...TEMPLATE_IDS]);
    expect(TEMPLATE_FILES.map((f) => f.id)).toEqual([...TEMPLATE_IDS]);
    for (const template of TASK_TEMPLATES) {
      const parsed = parseLessonDocument(template.file.text, `${template.id}.md`);
      if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
      expect(template.title).toBe(parsed.document.title);
      expect(buildTask(defaultChoice(template.id))).toEqual(parsed.document.task);
      // Narrowed ranges and a pinned question touch only the params the kind names.
      const choice: TaskChoice = {
        ...defaultChoice(template.id, 5),
        ranges: Object.fromEntries(template.ranges.map((r) => [r.id, [r.min, fix(r.min + r.step)] as const])),
        variant: template.variant?.choices[1]!.value ?? '',
      };
      const built = buildTask(choice);
      expect(built.rounds).toBe(5);
      const named = new Set([...template.ranges.flatMap((r) => r.params), ...(template.variant ? [template.variant.param] : [])]);
      built.template!.params.forEach(([name, e], i) => {
        const [writtenName, written] = parsed.document.task.template!.params[i]!;
        expect(name).toBe(writtenName);
        if (!named.has(name)) expect(e).toBe(written);
      });
      for (const r of template.ranges) for (const name of r.params) expect(drawRange(built.template!.params.find(([n]) => n === name)![1])).toEqual({ min: r.min, max: fix(r.min + r.step), step: r.step });
      if (template.variant) {
        expect(template.variant.choices[0]!.value).toBe(ANY_VARIANT);
        expect(built.template!.params.find(([n]) => n === template.variant!.param)![1]).toBe(JSON.stringify(template.variant.choices[1]!.value));
      }
      // Every range the editor allows at its narrowest still makes questions (the schema draws 20 seeds).
      for (const ends of ['lowest', 'highest'] as const) {
        const narrow: TaskChoice = {
          ...defaultChoice(template.id),
          ranges: Object.fromEntries(template.ranges.map((r) => [r.id, ends === 'lowest' ? [r.lowest, fix(r.lowest + r.step)] as const : [fix(r.highest - r.step), r.highest] as const])),
        };
        expect(() => compile(narrow), `${template.id} at its ${ends} range`).not.toThrow();
      }
    }
  });

  it('a field\'s when is checked: an expression that does not parse, or gives no boolean, is refused naming the field', () => {
    const text = TEMPLATE_FILES.find((f) => f.id === 'quaternion-product')!.text;
    const broken = (when: string) => {
      const result = parseLessonDocument(text.replace(`id: w, label: w of a b, tolerance: 0.01, when: 'ask == "product"'`, `id: w, label: w of a b, tolerance: 0.01, when: '${when}'`), 'qp.md');
      expect(result.ok).toBe(false);
      return result.ok ? '' : result.errors.map((e) => `${e.field}: ${e.message}`).join('\n');
    };
    expect(broken('ask ==')).toMatch(/task\.template\.fields\[0\]\.when: /);
    expect(broken('ask')).toMatch(/fields\[0\]\.when: must be true or false, got a string/);
  });
});
