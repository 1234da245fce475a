// Lesson 6: quaternion algebra (lecture slides 18–20). A calculator for the product (both
// orders), conjugate, norm and inverse of two quaternions the student types; the task solves
// q₁·q = p, where the side the inverse goes on is the whole point.
import { conjugate, inverse, multiply, norm, quat, type Quat } from '../math';
import { normalizeNumerals, t } from '../i18n';
import { el } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { texNum, texQuat } from '../text/format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** Largest |component| the calculator accepts: beyond it products overflow into meaningless numbers. */
const MAX_COMPONENT = 1e6;
const COMPONENTS = ['w', 'x', 'y', 'z'] as const;

function calculator(): LessonWidget {
  const element = el('form', 'lesson-calculator');
  element.setAttribute('aria-label', t('figure.calc.label'));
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
      slots[0]!.set(`\\text{(${t('figure.calc.fix')})}`);
      return;
    }
    slots[0]!.set(`q_1 q_2 = ${texQuat(multiply(q1, q2))}`);
    slots[1]!.set(`q_2 q_1 = ${texQuat(multiply(q2, q1))}`);
    slots[2]!.set(`\\bar q_1 = ${texQuat(conjugate(q1))}`);
    const n1 = norm(q1);
    slots[3]!.set(`\\|q_1\\| = ${texNum(n1)}`);
    slots[4]!.set(n1 === 0 ? `q_1^{-1}\\ \\text{${t('figure.calc.noInverse')}}` : `q_1^{-1} = ${texQuat(inverse(q1))}`);
    slots[5]!.set(`\\|q_1 q_2\\| = ${texNum(norm(multiply(q1, q2)))} = ${texNum(n1)} \\times ${texNum(norm(q2))}`);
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
        // A decimal comma where the page's language writes one (1,5 in Spanish); never a guess.
        const typed = normalizeNumerals(input.value.trim().replace('−', '-'));
        const text = typed.ok ? typed.text : '';
        const value = Number(text);
        const bad = text === '' || !Number.isFinite(value) || Math.abs(value) > MAX_COMPONENT;
        input.setAttribute('aria-invalid', String(bad));
        if (bad && !problem) problem = typed.ok ? t('figure.calc.range', { component: c, max: String(MAX_COMPONENT) }) : `${c}: ${typed.error}`;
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
  return { element, update() {} };
}

/** What documents/quaternion-algebra.md places by name: its figures (with what each holds back) and its question maker. */
export const quaternionAlgebraParts: LessonParts = {
  figures: {
    'quaternion-calculator': figure(calculator, ['quaternion-algebra']),
  },
};
