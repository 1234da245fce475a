// Lesson 5: Euler's theorem and axis-angle (lecture slides 16–17). Any orientation is one turn
// about one axis; Rodrigues' formula rotates a vector, its three terms shown for the current
// orientation. The task: the single axis and angle of two quarter turns in a row.
import { angleBetween, fromAxisAngle, fromEuler, multiply, toAxisAngle, vec3, type Quat, type Vec3 } from '../math';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import type { AppState } from '../model/store';
import { METHOD_LABELS } from '../text/methods';
import { fmt, texNum, texVec } from '../text/format';
import {
  add, alreadyShown, angleField, AXIS_LETTERS, presetQuats, axisTurn, cross, currentQuat, deg, dot3, length, numberField, quaternionMethod, rad, scale,
  snapByRotation, vecText, X,
} from './format';
import type { Random } from './random';
import { figure, math, p, type Answer, type Challenge, type LessonParts, type LessonWidget, type Preset } from './types';

/** Typed axes (two decimals) and angles (a degree) land within this of the exact turn. */
const SAME_TURN_RAD = rad(1.5);

/** The three Rodrigues terms for rotating v by θ about unit n. */
export function rodriguesTerms(n: Vec3, angleRad: number, v: Vec3): [Vec3, Vec3, Vec3] {
  const c = Math.cos(angleRad);
  return [scale(v, c), scale(n, dot3(n, v) * (1 - c)), scale(cross(n, v), Math.sin(angleRad))];
}

export function rodrigues(n: Vec3, angleRad: number, v: Vec3): Vec3 {
  return add(...rodriguesTerms(n, angleRad, v));
}

const axisAngleAnswer = (axis: Vec3, angle: number): Answer => ({ nx: axis.x, ny: axis.y, nz: axis.z, angle });

function answerQuat(answer: Answer): Quat | null {
  const axis = vec3(Number(answer.nx), Number(answer.ny), Number(answer.nz));
  const angle = Number(answer.angle);
  if (![axis.x, axis.y, axis.z, angle].every(Number.isFinite) || length(axis) === 0) return null;
  return fromAxisAngle(axis, rad(angle));
}

/** The axis made unit and the angle brought into [0°, 180°] (flipping the axis if needed). */
function normalForm(answer: Answer): Answer {
  const q = answerQuat(answer);
  if (!q) return answer;
  const { axis, angle } = toAxisAngle(q);
  return axisAngleAnswer(axis, deg(angle));
}

interface Turn {
  readonly axis: 0 | 1 | 2;
  readonly degrees: number;
}

const turnText = (t: Turn) => `${t.degrees > 0 ? '+' : '−'}${Math.abs(t.degrees)}° about ${AXIS_LETTERS[t.axis]}`;

function axisAngleChallenge(random: Random, _round: number, preset: Preset): Challenge {
  let first: Turn, second: Turn, body: boolean, q1: Quat, q2: Quat, q: Quat;
  // Not the preset's own key 2, whose axis and angle the lesson states.
  do {
    first = { axis: random.int(0, 2) as 0 | 1 | 2, degrees: random.pick([90, -90, 90, 180]) };
    second = { axis: ((first.axis + random.int(1, 2)) % 3) as 0 | 1 | 2, degrees: random.pick([90, -90]) };
    body = random.next() < 0.5;
    q1 = axisTurn(first.axis, first.degrees);
    q2 = axisTurn(second.axis, second.degrees);
    // About a body axis the second turn multiplies on the right, about a world axis on the left.
    q = body ? multiply(q1, q2) : multiply(q2, q1);
  } while (alreadyShown(q, presetQuats(preset)));
  const other = body ? multiply(q2, q1) : multiply(q1, q2);
  const { axis, angle } = toAxisAngle(q);
  const solution = axisAngleAnswer(axis, deg(angle));
  const solutions = Math.abs(deg(angle) - 180) < 1e-9 ? [solution, axisAngleAnswer(scale(axis, -1), 180)] : [solution];
  const wrongOrder = toAxisAngle(other);
  const otherAnswer = axisAngleAnswer(wrongOrder.axis, deg(wrongOrder.angle));
  const mistakes =
    angleBetween(other, q) <= SAME_TURN_RAD
      ? []
      : [{ answer: otherAnswer, feedback: `That is the two turns in the other sequence. The second turn is about the ${body ? 'body\'s own, already turned' : 'fixed world'} ${AXIS_LETTERS[second.axis]} axis.` }];
  return {
    question: [
      p(`The body turns ${turnText(first)} (the world axis), then ${turnText(second)} (${body ? 'the body\'s own axis, as the first turn left it' : 'the fixed world axis'}). By Euler's theorem that is one turn: give its axis (any length) and its angle.`),
    ],
    fields: [numberField('nx', 'Axis x', 0.02), numberField('ny', 'Axis y', 0.02), numberField('nz', 'Axis z', 0.02), angleField('angle', 'Angle', 1)],
    solutions,
    mistakes,
    canonical: (answer) => snapByRotation(normalForm(answer), [...solutions, ...mistakes.map((m) => m.answer)], answerQuat, SAME_TURN_RAD),
    explanation: 'The axis is the one direction the two turns leave where it was, and the angle is how far everything else turns about it. Key 2 now holds the composite: SLERP turns about that single axis all the way.',
    hints: [
      'Follow the body\'s axes: where do x, y and z end up after both turns? The rotation axis is the direction that ends up where it started.',
      'Multiply the two turns as quaternions, [cos θ/2, n sin θ/2] each, then read the axis and angle from the product: w = cos θ/2. A turn about a body axis multiplies on the right, about a world axis on the left.',
      'Check your product before you answer: it must be a unit quaternion, its w is cos of half the angle you give, and its vector part points along your axis.',
    ],
    reveal: {
      keyframes: [
        { time: 0, euler: [0, 0, 0] },
        { time: 2, q: { w: q.w, x: q.x, y: q.y, z: q.z } },
      ],
      time: 2,
    },
  };
}

function rodriguesWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const formula = new TexSlot(true);
  element.append(readout, formula.element);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const { axis, angle } = toAxisAngle(currentQuat(state));
      const [t1, t2, t3] = rodriguesTerms(axis, angle, X);
      const line = `${METHOD_LABELS[quaternionMethod(state)]} at t = ${fmt(state.time)} s: one turn of ${fmt(deg(angle), 1)}° about n = ${vecText(axis, 2)}. Where x = (1, 0, 0) goes, term by term:`;
      if (line === shown) return;
      shown = line;
      setText(readout, line);
      // One term per line: the three underbraced terms side by side are wider than the panel.
      formula.set(
        `\\begin{aligned} R(x) &= \\underbrace{${texVec(t1, 2)}}_{x\\cos\\theta} \\\\ &+ \\underbrace{${texVec(t2, 2)}}_{n(n\\cdot x)(1-\\cos\\theta)}` +
          ` \\\\ &+ \\underbrace{${texVec(t3, 2)}}_{(n\\times x)\\sin\\theta} \\\\ &= ${texVec(add(t1, t2, t3), 2)}, \\quad \\theta = ${texNum(deg(angle), 1)}^\\circ \\end{aligned}`,
      );
    },
  };
}

/** Key 2 of the preset, two quarter turns (intrinsic XYZ a = 90°, c = 90°), as one turn. */
const PRESET_TURN = toAxisAngle(fromEuler([Math.PI / 2, 0, Math.PI / 2], 'XYZ', 'intrinsic'));
const presetAxis = vecText(PRESET_TURN.axis, 3);

/** What documents/axis-angle.md places by name: its figures (with what each holds back) and its question maker. */
export const axisAngleParts: LessonParts = {
  figures: {
    'rodrigues': figure(rodriguesWidget, ['quaternion']),
  },
  generators: { 'axis-angle': axisAngleChallenge },
};
