// Lesson 5: quaternion algebra. A calculator for the product (both orders), conjugate, norm
// and inverse of two quaternions the student types.
import { conjugate, inverse, multiply, norm, quat, type Quat } from '../math';
import { el } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { fmt, texNum, texQuat } from '../text/format';
import { list, math, p, type Lesson, type LessonWidget, type WidgetContext } from './types';

export interface CalculatorValue {
  readonly q1: Quat | null;
  readonly q2: Quat | null;
}

/** Products that agree to this (relative to the norms) count as equal: typed values are exact-ish. */
const COMMUTE_TOLERANCE = 1e-9;
/** Largest |component| accepted: beyond it products overflow into meaningless numbers. */
const MAX_COMPONENT = 1e6;
const COMPONENTS = ['w', 'x', 'y', 'z'] as const;

function isCalculatorValue(value: unknown): value is CalculatorValue {
  return typeof value === 'object' && value !== null && 'q1' in value && 'q2' in value;
}

/** The task: two quaternions with non-zero vector parts whose products agree in both orders. */
export function checkCommuting(value: unknown): { done: boolean; feedback: string } {
  if (!isCalculatorValue(value) || !value.q1 || !value.q2) {
    return { done: false, feedback: 'Type two valid quaternions into the calculator first.' };
  }
  const { q1, q2 } = value;
  const v1 = Math.hypot(q1.x, q1.y, q1.z);
  const v2 = Math.hypot(q2.x, q2.y, q2.z);
  if (v1 === 0 || v2 === 0) {
    return { done: false, feedback: 'A quaternion with no vector part is a plain number, and numbers commute with everything. Give both a non-zero vector part.' };
  }
  const a = multiply(q1, q2);
  const b = multiply(q2, q1);
  const gap = Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
  if (gap <= COMMUTE_TOLERANCE * Math.max(1, norm(q1) * norm(q2))) {
    return {
      done: true,
      feedback: 'q₁·q₂ = q₂·q₁: the vector parts are parallel, so v₁ × v₂ = 0, the only term of the product that changes sign with the order. As rotations, these turn about one axis, and turns about one axis commute.',
    };
  }
  return {
    done: false,
    feedback: `q₁·q₂ − q₂·q₁ = (${fmt(a.w - b.w)}, ${fmt(a.x - b.x)}, ${fmt(a.y - b.y)}, ${fmt(a.z - b.z)}), which is 2 v₁ × v₂: not zero yet.`,
  };
}

function calculator(context: WidgetContext): LessonWidget {
  const element = el('form', 'lesson-calculator');
  element.setAttribute('aria-label', 'Quaternion calculator');
  element.addEventListener('submit', (event) => event.preventDefault());
  const initial: Record<'q1' | 'q2', readonly number[]> = { q1: [0, 1, 0, 0], q2: [0, 0, 1, 0] };
  const values: Record<'q1' | 'q2', Quat | null> = { q1: quat(0, 1, 0, 0), q2: quat(0, 0, 1, 0) };
  const results = el('div', 'calc-results');
  const slots = Array.from({ length: 6 }, () => new TexSlot(true));
  results.append(...slots.map((s) => s.element));

  const refresh = () => {
    const { q1, q2 } = values;
    slots.forEach((s, i) => (s.element.hidden = (!q1 || !q2) && i > 0));
    if (!q1 || !q2) {
      slots[0]!.set('\\text{(fix the highlighted field)}');
      context.recheck();
      return;
    }
    slots[0]!.set(`q_1 q_2 = ${texQuat(multiply(q1, q2))}`);
    slots[1]!.set(`q_2 q_1 = ${texQuat(multiply(q2, q1))}`);
    slots[2]!.set(`\\bar q_1 = ${texQuat(conjugate(q1))}`);
    const n1 = norm(q1);
    slots[3]!.set(`\\|q_1\\| = ${texNum(n1)}`);
    slots[4]!.set(n1 === 0 ? 'q_1^{-1}\\ \\text{does not exist}' : `q_1^{-1} = ${texQuat(inverse(q1))}`);
    slots[5]!.set(`\\|q_1 q_2\\| = ${texNum(norm(multiply(q1, q2)))} = ${texNum(n1)} \\times ${texNum(norm(q2))}`);
    context.recheck();
  };

  for (const name of ['q1', 'q2'] as const) {
    const fieldset = el('fieldset', 'calc-quat');
    const legend = el('legend', undefined, name === 'q1' ? 'q₁ = w + xi + yj + zk' : 'q₂ = w + xi + yj + zk');
    const error = el('p', 'field-error');
    error.id = `calc-${name}-error`;
    error.setAttribute('aria-live', 'polite');
    const inputs = COMPONENTS.map((c, i) => {
      const label = el('label', 'calc-field');
      const input = el('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.size = 5;
      input.value = String(initial[name][i]);
      input.setAttribute('aria-label', `${name === 'q1' ? 'q₁' : 'q₂'} ${c}`);
      input.setAttribute('aria-describedby', error.id);
      label.append(el('span', undefined, c), input);
      return { label, input, c };
    });
    const read = () => {
      const parsed: number[] = [];
      let problem = '';
      for (const { input, c } of inputs) {
        const text = input.value.trim();
        const value = Number(text);
        const bad = text === '' || !Number.isFinite(value) || Math.abs(value) > MAX_COMPONENT;
        input.setAttribute('aria-invalid', String(bad));
        if (bad && !problem) problem = `${c} must be a number between −${MAX_COMPONENT} and ${MAX_COMPONENT}`;
        parsed.push(value);
      }
      error.textContent = problem;
      values[name] = problem ? null : quat(parsed[0]!, parsed[1]!, parsed[2]!, parsed[3]!);
      refresh();
    };
    for (const { input } of inputs) input.addEventListener('input', read);
    fieldset.append(legend, ...inputs.map((i) => i.label), error);
    element.append(fieldset);
  }
  element.append(results);
  refresh();
  return {
    element,
    update() {},
    value: (): CalculatorValue => ({ q1: values.q1, q2: values.q2 }),
  };
}

export const quaternionAlgebra: Lesson = {
  id: 'quaternion-algebra',
  title: 'Quaternion algebra',
  short: 'ijk',
  text: [
    p('Hamilton\'s quaternions (1843) are numbers $q = w + xi + yj + zk$, or $[s, v]$: a scalar and a 3D vector. The units multiply as $i^2 = j^2 = k^2 = ijk = -1$, so $ij = k$ but $ji = -k$. The product of two quaternions is'),
    math('[s_1, v_1]\\,[s_2, v_2] = [\\,s_1 s_2 - v_1\\cdot v_2,\\ \\ s_1 v_2 + s_2 v_1 + v_1\\times v_2\\,]'),
    p('Only the cross product $v_1 \\times v_2$ changes sign when the factors swap, so the order matters exactly when the vector parts are not parallel.'),
    list(
      'Conjugate: $\\bar q = [s, -v]$, and $\\overline{q_1 q_2} = \\bar q_2\\,\\bar q_1$.',
      'Norm: $\\|q\\|^2 = q\\bar q = s^2 + |v|^2$, and $\\|q_1 q_2\\| = \\|q_1\\|\\,\\|q_2\\|$.',
      'Inverse: $q^{-1} = \\bar q / \\|q\\|^2$; for a unit quaternion it is just the conjugate.',
      'As rotations, $i$, $j$ and $k$ are half turns about $x$, $y$ and $z$ (the keys of this lesson\'s scene).',
    ),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, q: { w: 1, x: 0, y: 0, z: 0 } },
      { time: 1, q: { w: 0, x: 1, y: 0, z: 0 } },
      { time: 2, q: { w: 0, x: 0, y: 1, z: 0 } },
      { time: 3, q: { w: 0, x: 0, y: 0, z: 1 } },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['stage', 'sphere'],
  steps: [
    { caption: 'i · j = k, but j · i = −k: the order of a product matters.', time: 0 },
    { caption: 'The quaternion i is a half turn about x.', time: 1 },
    { caption: 'j is a half turn about y.', time: 2 },
    { caption: 'k is a half turn about z; and |q₁ q₂| = |q₁| |q₂| for any two.', time: 3 },
  ],
  task: {
    prompt: 'With the calculator, find two quaternions, both with a non-zero vector part, whose product is the same in both orders: q₁·q₂ = q₂·q₁.',
    check: (_state, value) => checkCommuting(value),
  },
  widget: calculator,
};
