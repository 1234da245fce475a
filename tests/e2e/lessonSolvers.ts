// How a student who understood each lesson answers its question: the numbers are read from the
// question on the page (window.gimbalLab reports the same text), the answer is computed here
// from src/math, independently of the lessons' own question generators, and typed into the
// fields by their labels.
import { expect, type Locator, type Page } from '@playwright/test';
import {
  angleBetween, conjugate, dot, fromAxisAngle, fromEuler, interpolate, inverse, multiply, quat, rotate, toAxisAngle, toEuler, vec3,
  type EulerFrame, type EulerOrder, type Quat, type Vec3,
} from '../../src/math';
import { trapFor } from './trapSolvers';

export const DEG = Math.PI / 180;
export const AXIS = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) } as const;
type Letter = keyof typeof AXIS;

/** A field to fill: a number by its label, a radio option in a group, or a list box option. */
export type Fill =
  | { readonly label: string; readonly value: number }
  | { readonly group: string; readonly option: string }
  | { readonly select: string; readonly option: string };

/** Numbers as the questions print them (true minus signs), in order. */
export function numbers(text: string): number[] {
  return [...text.replace(/−/g, '-').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
}

export function tuple(text: string, after: string, count: number): number[] {
  const start = text.indexOf(after);
  if (start < 0) throw new Error(`"${after}" not in: ${text}`);
  const open = text.indexOf('(', start);
  const close = text.indexOf(')', open);
  const values = numbers(text.slice(open, close));
  if (values.length !== count) throw new Error(`expected ${count} numbers after "${after}" in: ${text}`);
  return values;
}

export const q4 = (v: number[]): Quat => quat(v[0]!, v[1]!, v[2]!, v[3]!);
const fixed = (v: number, digits = 4) => Number(v.toFixed(digits));
const signedAxis = (v: Vec3) => {
  const c = [v.x, v.y, v.z];
  const i = c.reduce((best, value, k) => (Math.abs(value) > Math.abs(c[best]!) ? k : best), 0);
  return `${c[i]! < 0 ? '−' : '+'}${'xyz'[i]}`;
};
const rad3 = (d: number[]) => [d[0]! * DEG, d[1]! * DEG, d[2]! * DEG] as const;

export function match(text: string, pattern: RegExp): RegExpMatchArray {
  const m = text.replace(/−/g, '-').match(pattern);
  if (!m) throw new Error(`${pattern} does not match: ${text}`);
  return m;
}

/** What a lock at the Euler angles `degrees` leaves: a + c (sum) or a − c, and its value in degrees. */
export function lockedAnswer(frame: EulerFrame, order: EulerOrder, degrees: readonly [number, number, number]): { sum: boolean; value: number } {
  const [a, b, c] = degrees;
  const base = fromEuler([a * DEG, b * DEG, c * DEG], order, frame);
  // If turning a forward and c back keeps the pose, only their sum is left.
  const sum = angleBetween(base, fromEuler([(a + 0.2) * DEG, b * DEG, (c - 0.2) * DEG], order, frame)) < 1e-9;
  return { sum, value: sum ? a + c : a - c };
}

/** The answers, lesson by lesson, as a function of the question text. */
export const SOLVERS: Record<string, (question: string) => Fill[]> = {
  tweening(question) {
    const [, cycle, at] = match(question, /cycleInterval ([\d.]+) s.*At t = ([\d.]+) s/);
    const f = (Number(at) % Number(cycle)) / Number(cycle);
    const y = f <= 0.5 ? 4 * f : 4 * (1 - f);
    return [{ label: 'Ball height y', value: fixed(y) }, { label: 'Body turned', value: fixed(90 * f, 2) }];
  },
  'euler-order'(question) {
    const [, frame, order, given] = match(question, /given as (intrinsic|extrinsic) ([XYZ]{3}) with \(a, b, c\) = \(([^)]*)\)/);
    const [, which, targetFrame, targetOrder] = match(question, /of (the same pose|the inverse pose).* in (intrinsic|extrinsic) ([XYZ]{3})\./);
    const pose = fromEuler(rad3(numbers(given!)), order as EulerOrder, frame as EulerFrame);
    const target = which === 'the same pose' ? pose : conjugate(pose);
    const angles = toEuler(target, targetOrder as EulerOrder, targetFrame as EulerFrame).angles.map((a) => a / DEG);
    return (['a', 'b', 'c'] as const).map((label, i) => ({ label, value: fixed(angles[i]!, 3) }));
  },
  'gimbal-lock'(question) {
    const [, frame, order, a, b, c] = match(question, /shows (intrinsic|extrinsic) ([XYZ]{3}) with a = (-?\d+)°, b = (-?\d+)°, c = (-?\d+)°/);
    const { sum, value } = lockedAnswer(frame as EulerFrame, order as EulerOrder, [Number(a), Number(b), Number(c)]);
    return [
      { group: 'What is left', option: sum ? 'a + c' : 'a − c' },
      { label: 'Its value', value },
    ];
  },
  'lock-everywhere'(question) {
    const orders = [...question.matchAll(/(\d)\. (intrinsic|extrinsic) ([XYZ]{3})/g)];
    const names = { x: 'body x (nose)', y: 'body y (wing)', z: 'body z (fin)' } as const;
    return orders.map(([, n, frame, order]) => {
      const middle = order![0] === order![2] ? 0 : Math.PI / 2;
      const q = fromEuler([0.3, middle, 0.7], order as EulerOrder, frame as EulerFrame);
      for (const body of ['x', 'y', 'z'] as const) {
        const image = rotate(q, AXIS[body]);
        const world = (['x', 'y', 'z'] as const).find((w) => Math.abs(image[w]) > 0.999);
        if (world) return { select: `${n}. ${frame} ${order} locks with`, option: `${names[body]} along world ${world}` };
      }
      throw new Error(`no locked axis for ${frame} ${order}`);
    });
  },
  'axis-angle'(question) {
    const [, s1, a1, x1, s2, a2, x2, about] = match(question, /turns ([+-])(\d+)° about ([xyz]) .*then ([+-])(\d+)° about ([xyz]) \((the body|the fixed)/);
    const q1 = fromAxisAngle(AXIS[x1 as Letter], (s1 === '-' ? -1 : 1) * Number(a1) * DEG);
    const q2 = fromAxisAngle(AXIS[x2 as Letter], (s2 === '-' ? -1 : 1) * Number(a2) * DEG);
    const { axis, angle } = toAxisAngle(about === 'the body' ? multiply(q1, q2) : multiply(q2, q1));
    return [
      { label: 'Axis x', value: fixed(axis.x) }, { label: 'Axis y', value: fixed(axis.y) }, { label: 'Axis z', value: fixed(axis.z) },
      { label: 'Angle', value: fixed(angle / DEG, 2) },
    ];
  },
  'quaternion-algebra'(question) {
    const q1 = q4(tuple(question, 'q₁ =', 4));
    const p = q4(tuple(question, 'p =', 4));
    const q = multiply(inverse(q1), p);
    return (['w', 'x', 'y', 'z'] as const).map((c) => ({ label: `q ${c}`, value: fixed(q[c]) }));
  },
  'quaternion-rotation'(question) {
    const q = q4(tuple(question, 'q =', 4));
    const v = tuple(question, 'v =', 3);
    const pure = quat(0, v[0]!, v[1]!, v[2]!);
    const lecture = question.includes('What is q̄ v q');
    const r = lecture ? multiply(multiply(conjugate(q), pure), q) : multiply(multiply(q, pure), conjugate(q));
    return (['x', 'y', 'z'] as const).map((c) => ({ label: `Result ${c}`, value: fixed(r[c]) }));
  },
  composition(question) {
    const [, s1, a1, x1, s2, a2, x2, about] = match(question, /q₁ is a turn of ([+-])(\d+)° about ([xyz]); q₂ is a turn of ([+-])(\d+)° about ([xyz])\. .* about the (fixed world|body's own)/);
    const q1 = fromAxisAngle(AXIS[x1 as Letter], (s1 === '-' ? -1 : 1) * Number(a1) * DEG);
    const q2 = fromAxisAngle(AXIS[x2 as Letter], (s2 === '-' ? -1 : 1) * Number(a2) * DEG);
    const q = about === 'fixed world' ? multiply(q2, q1) : multiply(q1, q2);
    return [
      ...(['w', 'x', 'y', 'z'] as const).map((c) => ({ label: `Product ${c}`, value: fixed(q[c]) })),
      { select: 'The nose points along', option: signedAxis(rotate(q, AXIS.x)) },
      { select: 'The fin points along', option: signedAxis(rotate(q, AXIS.z)) },
    ];
  },
  'double-cover'(question) {
    const [, letter, rate, at] = match(question, /about ([xyz]) at (\d+)°\/s.*At t = ([\d.]+) s/);
    const theta = Number(rate) * Number(at) * DEG;
    return [
      { label: 'w', value: fixed(Math.cos(theta / 2)) },
      { label: `${letter} component`, value: fixed(Math.sin(theta / 2)) },
      { label: 'q back at +1 after', value: fixed(720 / Number(rate), 3) },
    ];
  },
  'quaternion-matrix'(question) {
    const m = numbers(question.slice(question.indexOf('pmatrix}'), question.lastIndexOf('\\end')));
    const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m as [number, number, number, number, number, number, number, number, number];
    // Shepperd: start from the largest of 4w², 4x², 4y², 4z² (a half turn has w = 0).
    const candidates = [1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22];
    const k = candidates.indexOf(Math.max(...candidates));
    const r = Math.sqrt(candidates[k]!) / 2;
    const q =
      k === 0 ? quat(r, (m21 - m12) / (4 * r), (m02 - m20) / (4 * r), (m10 - m01) / (4 * r))
        : k === 1 ? quat((m21 - m12) / (4 * r), r, (m01 + m10) / (4 * r), (m02 + m20) / (4 * r))
          : k === 2 ? quat((m02 - m20) / (4 * r), (m01 + m10) / (4 * r), r, (m12 + m21) / (4 * r))
            : quat((m10 - m01) / (4 * r), (m02 + m20) / (4 * r), (m12 + m21) / (4 * r), r);
    return (['w', 'x', 'y', 'z'] as const).map((c) => ({ label: `q ${c}`, value: fixed(q[c]) }));
  },
  sphere(question) {
    const [w, x, y, z] = tuple(question, 'q =', 4) as [number, number, number, number];
    const p = [x / (1 + w), y / (1 + w), z / (1 + w)];
    const a = [-x / (1 - w), -y / (1 - w), -z / (1 - w)];
    return [
      ...(['x', 'y', 'z'] as const).map((c, i) => ({ label: `Image of q, ${c}`, value: fixed(p[i]!) })),
      ...(['x', 'y', 'z'] as const).map((c, i) => ({ label: `Image of −q, ${c}`, value: fixed(a[i]!) })),
    ];
  },
  'slerp-vs-euler'(question) {
    const q0 = q4(tuple(question, 'q₀ =', 4));
    const q1 = q4(tuple(question, 'q₁ =', 4));
    const [, u] = match(question, /at u = ([\d.]+)/);
    const phi = Math.acos(dot(q0, q1));
    return [
      { label: 'α', value: fixed(Math.sin((1 - Number(u)) * phi) / Math.sin(phi)) },
      { label: 'β', value: fixed(Math.sin(Number(u) * phi) / Math.sin(phi)) },
      { label: 'Turned in all', value: fixed((2 * phi) / DEG, 2) },
    ];
  },
  nlerp(question) {
    const [, theta, u] = match(question, /Two keys (\d+)° apart .* u = ([\d.]+)/);
    const keys = [{ time: 0, q: quat(1, 0, 0, 0) }, { time: 1, q: fromAxisAngle(AXIS.y, Number(theta) * DEG) }];
    const turned = angleBetween(keys[0]!.q, interpolate(keys, Number(u), 'nlerp')) / DEG;
    const slerp = Number(u) * Number(theta);
    return [
      { label: 'NLERP has turned', value: fixed(turned) },
      { group: 'NLERP is', option: turned > slerp ? 'ahead of SLERP (turned more)' : 'behind SLERP (turned less)' },
      { label: 'By', value: fixed(Math.abs(turned - slerp)) },
    ];
  },
  'several-keys'(question) {
    const segments = [...question.matchAll(/(\d+)° about (?:the body's )?([xyz]) in ([\d.]+) s/g)].map(([, a, axis, s]) => ({
      turn: fromAxisAngle(AXIS[axis as Letter], Number(a) * DEG),
      axis,
      seconds: Number(s),
    }));
    let q = quat(1, 0, 0, 0);
    const speeds = segments.map(({ turn, seconds }) => {
      const next = multiply(q, turn);
      const speed = angleBetween(q, next) / DEG / seconds;
      q = next;
      return speed;
    });
    const jumps = [speeds[1]! - speeds[0]!, speeds[2]! - speeds[1]!];
    const at = Math.abs(jumps[0]!) > Math.abs(jumps[1]!) ? 0 : 1;
    return [
      { group: 'Bigger change at', option: `key ${at + 2}` },
      { label: 'Change in speed', value: fixed(jumps[at]!, 3) },
      { group: 'The axis of turning at that key', option: segments[at]!.axis === segments[at + 1]!.axis ? 'stays the same' : 'changes' },
    ];
  },
};

/** The answer to a lesson's question: its trap's when the question is one of the traps (./trapSolvers.ts). */
export function solve(id: string, question: string): Fill[] {
  return (trapFor(id, question)?.solve ?? SOLVERS[id]!)(question);
}

const taskRegion = (page: Page) => page.getByRole('region', { name: 'Your task' });

/** Types the fills into the task's fields, through their labels (`task`: the task's region, named in another language). */
export async function fillAnswer(page: Page, fills: readonly Fill[], task: Locator = taskRegion(page)): Promise<void> {
  for (const fill of fills) {
    if ('label' in fill) await task.getByLabel(fill.label, { exact: true }).fill(String(fill.value));
    else if ('group' in fill) await task.getByRole('group', { name: fill.group }).getByRole('radio', { name: fill.option, exact: true }).check();
    else await task.getByLabel(fill.select, { exact: true }).selectOption({ label: fill.option });
  }
}

export async function submit(page: Page): Promise<void> {
  await taskRegion(page).getByRole('button', { name: 'Check' }).click();
}

export async function nextQuestion(page: Page): Promise<void> {
  await taskRegion(page).getByRole('button', { name: /Next question|Another question/ }).click();
}

export { taskRegion };

/** Answers the open question the intended way (computed from its text alone) and checks it. */
export async function answerRight(page: Page, id: string): Promise<Fill[]> {
  const task = await page.evaluate(() => window.gimbalLab.getState().task);
  const fills = solve(id, task!.question);
  await fillAnswer(page, fills);
  await submit(page);
  await expect(taskRegion(page).locator('.task-feedback')).toHaveText(/^Right\./);
  return fills;
}
