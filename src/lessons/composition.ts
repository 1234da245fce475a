// Lesson 8: composing rotations (lecture slide 23's composition theorem). With v′ = q v q̄,
// "q₁, then q₂" is q₂q₁; the lecture's q̄ v q reads it as q₁q₂. A turn about a world axis
// multiplies on the left, about the body's own axis on the right: intrinsic angles compose on
// the right, extrinsic on the left, matrices alike.
import { multiply, negate, type Quat } from '../math';
import { t } from '../i18n';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { texQuat } from '../text/format';
import {
  alreadyShown, AXIS_LETTERS, axisTurn, bodyAxisAfter, choiceField, quatAnswer, quatFields, SIGNED_AXES, X, Z,
} from './format';
import type { Random } from './random';
import { figure, math, p, type Answer, type Challenge, type LessonParts, type LessonWidget } from './types';
import { compositionErrors } from './traps/errors';
import { byRound } from './traps/rounds';

interface Turn {
  readonly axis: 0 | 1 | 2;
  readonly degrees: number;
}

const turnText = (t: Turn) => `${t.degrees > 0 ? '+' : '−'}${Math.abs(t.degrees)}° about ${AXIS_LETTERS[t.axis]}`;
const AXIS_OPTIONS = SIGNED_AXES.map((a) => [a, a] as const);
/** The figure's fixed example: 90° about z, then 90° about x. */
const DEMO_Q1 = axisTurn(2, 90);
const DEMO_Q2 = axisTurn(0, 90);

/** The composite of q₁ and then q₂, the second about a world axis (left) or the body's own (right). */
export function compose(q1: Quat, q2: Quat, secondAbout: 'world' | 'body'): Quat {
  return secondAbout === 'world' ? multiply(q2, q1) : multiply(q1, q2);
}

function poseAnswer(q: Quat): Answer {
  return { ...quatAnswer('q', q), nose: bodyAxisAfter(q, X), fin: bodyAxisAfter(q, Z) };
}

function compositionChallenge(random: Random): Challenge {
  let first: Turn, second: Turn, about: 'world' | 'body', q1: Quat, q2: Quat, q: Quat;
  // Not one of the two products the lesson's own figure shows.
  do {
    first = { axis: random.int(0, 2) as 0 | 1 | 2, degrees: random.pick([90, -90]) };
    second = { axis: ((first.axis + random.int(1, 2)) % 3) as 0 | 1 | 2, degrees: random.pick([90, -90, 180]) };
    about = random.next() < 0.5 ? 'world' : 'body';
    q1 = axisTurn(first.axis, first.degrees);
    q2 = axisTurn(second.axis, second.degrees);
    q = compose(q1, q2, about);
  } while (alreadyShown(q, [compose(DEMO_Q1, DEMO_Q2, 'world'), compose(DEMO_Q1, DEMO_Q2, 'body')]));
  const other = compose(q1, q2, about === 'world' ? 'body' : 'world');
  const same = (a: Quat, b: Quat) => Math.abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) > 1 - 1e-9;
  const mistakes = same(q, other)
    ? []
    : [
        {
          answer: poseAnswer(other),
          feedback: about === 'world'
            ? 'That is q₁q₂, the second turn about the body\'s own axis. About a fixed world axis the second turn acts on the pose q₁ made, from the left: q₂q₁.'
            : 'That is q₂q₁, the second turn about the fixed world axis. About the body\'s own axis (q₁ q₂ q̄₁, the world axis carried along by q₁) it multiplies on the right: q₁q₂.',
        },
        {
          answer: { ...quatAnswer('q', other), nose: bodyAxisAfter(q, X), fin: bodyAxisAfter(q, Z) },
          feedback: 'The pose is right, the product is not: you multiplied in the other order. Which side the second turn goes on is the whole question.',
        },
      ];
  return {
    question: [
      p(`q₁ is a turn of ${turnText(first)}; q₂ is a turn of ${turnText(second)}. The body turns by q₁, then by q₂ about the ${about === 'world' ? 'fixed world' : 'body\'s own (turned)'} ${AXIS_LETTERS[second.axis]} axis. Give the quaternion of the whole turn (either sign), and where the body's nose (+x) and fin (+z) end up pointing.`),
    ],
    fields: [
      ...quatFields('q', 'Product', 0.01),
      choiceField('nose', 'The nose points along', AXIS_OPTIONS),
      choiceField('fin', 'The fin points along', AXIS_OPTIONS),
    ],
    solutions: [poseAnswer(q), poseAnswer(negate(q))],
    mistakes: [...mistakes, ...mistakes.map((m) => ({ ...m, answer: { ...m.answer, ...quatAnswer('q', negate(readAnswerQuat(m.answer))) } }))],
    explanation: `With v′ = q v q̄ the first turn stands on the right: ${about === 'world' ? 'q₂ q₁, the world-axis turn applied to the pose q₁ made' : 'q₁ q₂, the body-axis turn expressed inside q₁'}. The keys now show the body at rest, after q₁, and after both.`,
    hints: [
      'Two things decide the product: with q v q̄ the first turn stands on the right, and a turn about the body\'s own axis is that world turn carried along by the first turn.',
      'About a world axis: q = q₂ q₁. About the body\'s axis: q = q₁ q₂. Multiply with the product rule, each turn being [cos θ/2, n sin θ/2].',
      'For the pose, follow the nose and the fin turn by turn: a quarter turn about z sends +x to +y; about x it sends +z to −y; about y it sends +z to +x.',
    ],
    reveal: {
      keyframes: [
        { time: 0, euler: [0, 0, 0] },
        { time: 1, q: { w: q1.w, x: q1.x, y: q1.y, z: q1.z } },
        { time: 2, q: { w: q.w, x: q.x, y: q.y, z: q.z } },
      ],
      time: 2,
    },
  };
}

function readAnswerQuat(answer: Answer): Quat {
  return { w: Number(answer.qw), x: Number(answer.qx), y: Number(answer.qy), z: Number(answer.qz) };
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

const Q1 = DEMO_Q1;
const BOTH = compose(DEMO_Q1, DEMO_Q2, 'body');

/** What documents/composition.md places by name: its figures (with what each holds back) and its question maker. */
export const compositionParts: LessonParts = {
  figures: {
    'both-ways': figure(bothWaysWidget, ['quaternion']),
  },
  generators: { 'composition': byRound(compositionChallenge, compositionChallenge, compositionErrors) },
};
