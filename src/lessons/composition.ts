// Lesson 8: composing rotations (lecture slide 23's composition theorem). With v′ = q v q̄,
// "q₁, then q₂" is q₂q₁; the lecture's q̄ v q reads it as q₁q₂. A turn about a world axis
// multiplies on the left, about the body's own axis on the right: intrinsic angles compose on
// the right, extrinsic on the left, matrices alike. The lesson's task is a template in
// documents/composition.md; here is its figure.
import { multiply, type Quat } from '../math';
import { t } from '../i18n';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { texQuat } from '../text/format';
import { axisTurn, bodyAxisAfter, X, Z } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** The figure's fixed example: 90° about z, then 90° about x. */
const DEMO_Q1 = axisTurn(2, 90);
const DEMO_Q2 = axisTurn(0, 90);

/** The composite of q₁ and then q₂, the second about a world axis (left) or the body's own (right). */
export function compose(q1: Quat, q2: Quat, secondAbout: 'world' | 'body'): Quat {
  return secondAbout === 'world' ? multiply(q2, q1) : multiply(q1, q2);
}

/** The fixed demonstration: 90° about z, then 90° about x, about the world axis or the body's. */
function bothWaysWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const group = el('fieldset', 'lesson-choice');
  group.append(el('legend', undefined, t('figure.bothWays.legend')));
  const formula = new TexSlot(true);
  const readout = el('p', 'lesson-readout');
  const draw = (about: 'world' | 'body') => {
    const q = compose(DEMO_Q1, DEMO_Q2, about);
    formula.set(`${about === 'world' ? 'q_2\\,q_1' : 'q_1\\,q_2'} = ${texQuat(q)}`);
    setText(readout, t('figure.bothWays.readout', { nose: bodyAxisAfter(q, X), fin: bodyAxisAfter(q, Z) }));
  };
  for (const about of ['world', 'body'] as const) {
    const label = el('label');
    const input = el('input');
    input.type = 'radio';
    input.name = 'composition-demo';
    input.checked = about === 'world';
    input.addEventListener('change', () => input.checked && draw(about));
    label.append(input, document.createTextNode(` ${t(about === 'world' ? 'figure.bothWays.world' : 'figure.bothWays.body')}`));
    group.append(label);
  }
  element.append(group, formula.element, readout);
  draw('world');
  return { element, update() {} };
}

/** What documents/composition.md places by name: its figure, with what it holds back. */
export const compositionParts: LessonParts = {
  figures: {
    'both-ways': figure(bothWaysWidget, ['quaternion']),
  },
};
