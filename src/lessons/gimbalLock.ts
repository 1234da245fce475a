// Lesson 3: gimbal lock (lecture slides 14–15). With the middle ring at its singular angle the
// outer and inner rings turn the body about the same axis and only a + c or a − c is left:
// the lecture's derivation, live, and the rule for which combination survives, which the
// student predicts for a fresh order before the rig shows it.
import { EULER_ORDERS, fromEuler, isProperEuler, lockedCombination, toMatrix, type EulerFrame, type EulerOrder } from '../math';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { gimbalAt } from '../model/sampling';
import { toRadians } from '../model/scene';
import type { AppState } from '../model/store';
import { combinationText } from '../text/rigText';
import { fmt, texMatrix, texNum } from '../text/format';
import { angleField, choiceField, degText, rad } from './format';
import type { Random } from './random';
import { figure, list, math, p, type Challenge, type Lesson, type LessonWidget } from './types';

export type Combination = 'a+c' | 'a-c';

const CYCLIC: readonly EulerOrder[] = ['XYZ', 'YZX', 'ZXY'];

/**
 * The rule as the lesson states it: proper Euler keeps a + c at b = 0° and a − c at 180°;
 * Tait–Bryan keeps a + c at b = +90° for the cyclic orders in the intrinsic frame, and each of
 * "anticyclic", "extrinsic" and "b = −90°" swaps the two.
 */
export function lockRule(order: EulerOrder, frame: EulerFrame, middleDeg: number): Combination {
  if (isProperEuler(order)) return Math.abs(middleDeg) < 90 ? 'a+c' : 'a-c';
  let sign = CYCLIC.includes(order) ? 1 : -1;
  if (frame === 'extrinsic') sign = -sign;
  if (middleDeg < 0) sign = -sign;
  return sign > 0 ? 'a+c' : 'a-c';
}

export const combinationValue = (combination: Combination, a: number, c: number): number => (combination === 'a+c' ? a + c : a - c);

/** The swaps from intrinsic XYZ at +90° to this order, frame and middle angle, in words. */
function swaps(order: EulerOrder, frame: EulerFrame, middleDeg: number): string {
  const list = [
    CYCLIC.includes(order) ? `${order} is cyclic (no swap)` : `${order} is not cyclic (one swap)`,
    frame === 'extrinsic' ? 'the frame is extrinsic (one swap)' : 'the frame is intrinsic (no swap)',
    middleDeg < 0 ? 'b is −90° (one swap)' : 'b is +90° (no swap)',
  ];
  return list.join('; ');
}

function lockChallenge(random: Random): Challenge {
  const proper = random.next() < 0.25;
  const order = random.pick(EULER_ORDERS.filter((o) => isProperEuler(o) === proper));
  const frame: EulerFrame = random.pick(['intrinsic', 'extrinsic'] as const);
  const b = proper ? random.pick([0, 180]) : random.pick([90, -90]);
  const a = random.sign() * random.int(1, 17) * 5;
  // a + c, a − c and c − a must all differ (by more than the tolerance), so answers are told apart.
  let c: number;
  do c = random.sign() * random.int(2, 17) * 5;
  while (Math.abs(Math.abs(a) - Math.abs(c)) < 10);
  const combination = lockRule(order, frame, b);
  const other: Combination = combination === 'a+c' ? 'a-c' : 'a+c';
  const sense = combination === 'a+c' ? 'the same way, so the two turns add' : 'opposite ways, so the two turns subtract';
  const where = isProperEuler(order) ? `b = ${b}°` : `b = ${b > 0 ? '+' : '−'}90°`;
  const pose = {
    order,
    frame,
    keyframes: [
      { time: 0, euler: [0, 0, 0] as [number, number, number] },
      { time: 2, euler: [a, b, c] as [number, number, number] },
    ],
    compare: ['euler', 'slerp'] as ['euler', 'slerp'],
    time: 2,
  };
  return {
    question: [
      p(`At key 2 (2 s on the timeline) the rig shows ${frame} ${order} with a = ${degText(a, 0)}, b = ${degText(b, 0)}, c = ${degText(c, 0)}: locked. Which combination of a and c is all that is left, and what is its value?`),
    ],
    situation: pose,
    fields: [
      choiceField('combination', 'What is left', [['a+c', 'a + c'], ['a-c', 'a − c']]),
      angleField('value', 'Its value', 0.5),
    ],
    solutions: [{ combination, value: combinationValue(combination, a, c) }],
    mistakes: [
      {
        answer: { combination: other, value: combinationValue(other, a, c) },
        feedback: `For ${frame} ${order} at ${where} the middle turn carries the inner ring's axis onto the outer ring's axis pointing the other way round from what you assumed. Check the rule: cyclic or not, the frame, and the sign of b each swap it.`,
      },
      ...(combination === 'a-c' ? [{ answer: { combination, value: c - a }, feedback: 'The combination is right, the sign is not: the first angle minus the third, a − c.' }] : []),
    ],
    working: proper
      ? [p(`${order} is a proper Euler order (its first axis is also its last): at b = 0° the middle turn leaves the inner axis along the outer one, at 180° it flips it. Here ${where}, so ${combinationText(combination)} survives: ${combination === 'a+c' ? `${degText(a, 0)} + ${degText(c, 0)}` : `${degText(a, 0)} − (${degText(c, 0)})`} = ${degText(combinationValue(combination, a, c), 0)}.`)]
      : [p(`Start from intrinsic XYZ at b = +90°, where a + c survives. Swaps: ${swaps(order, frame, b)}. ${combinationText(combination)} survives, and its value is ${combination === 'a+c' ? `${degText(a, 0)} + ${degText(c, 0)}` : `${degText(a, 0)} − (${degText(c, 0)})`} = ${degText(combinationValue(combination, a, c), 0)}.`)],
    explanation: `At ${where} the inner ring's axis lies along the outer ring's axis, pointing ${sense}. The rig now shows this pose, locked: turn a and c against each other (the Rig panel) and the body does not move.`,
    hints: [
      proper
        ? 'A proper Euler order (first axis = last) locks with the middle ring at 0° or 180°: does the middle turn leave the inner axis pointing along the outer axis, or flip it?'
        : 'Is the order cyclic (XYZ, YZX, ZXY) or not? Is the frame intrinsic or extrinsic? Is b +90° or −90°? Each one swaps the answer.',
      'Start from intrinsic XYZ at b = +90°, where a + c survives (the lecture\'s slide 14), and swap once for each difference.',
      'An experiment on the rig in this pose: raise a by 10° (Rig panel), then find the change of c that puts the body back where it was. If c must go down by 10°, the two turns add; if up, they subtract.',
    ],
    reveal: pose,
  };
}

function lockWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const matrix = new TexSlot(true);
  element.append(readout, matrix.element);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const { angles, locked } = gimbalAt(state.scene, state.time);
      const [a, b, c] = angles;
      const { order, frame } = state.scene;
      const combination = locked ? lockedCombination(order, rad(b), frame) : null;
      const line =
        locked && combination
          ? `Locked (${frame} ${order}): a = ${fmt(a, 1)}°, b = ${fmt(b, 1)}°, c = ${fmt(c, 1)}°. Only ${combinationText(combination)} is determined: 2 degrees of freedom.`
          : `${frame} ${order} at the playhead: a = ${fmt(a, 1)}°, b = ${fmt(b, 1)}°, c = ${fmt(c, 1)}°: 3 degrees of freedom.`;
      if (line === shown) return;
      shown = line;
      setText(readout, line);
      const m = toMatrix(fromEuler(toRadians(angles), order, frame));
      matrix.set(`M(${texNum(a, 1)}^\\circ,\\ ${texNum(b, 1)}^\\circ,\\ ${texNum(c, 1)}^\\circ) = ${texMatrix(m, 2)}`);
    },
  };
}

export const gimbalLock: Lesson = {
  id: 'gimbal-lock',
  title: 'Gimbal lock',
  short: 'Lock',
  slides: 'slides 14–15',
  text: [
    p('A gimbal is three nested rings, one per Euler angle. In intrinsic XYZ the outer ring turns about $x$ by $a$, the middle ring about its $y$ by $b$, the inner ring about its $z$ by $c$. Slide 14 multiplies out the three turns and sets $\\beta = \\pi/2$, i.e. $b = 90°$. In column form (the transpose of the slide\'s matrix) that is'),
    math('M(a, 90°, c) = \\begin{pmatrix} 0 & 0 & 1 \\\\ \\sin\\theta & \\cos\\theta & 0 \\\\ -\\cos\\theta & \\sin\\theta & 0 \\end{pmatrix}, \\qquad \\theta = a + c'),
    p('$a$ and $c$ appear only through their sum (slide 14: "where $\\theta = \\alpha + \\gamma$, so one degree of freedom is lost"): the middle turn has laid the inner ring\'s axis onto the outer ring\'s, so both turn the body about the same axis, and no ring can turn it about the third. The matrix is still a perfectly good rotation: the lock is in the description by angles, not in the orientation. Below, the matrix at the playhead.'),
    figure(lockWidget, ['lock-combination', 'euler-angles']),
    p('Which combination survives depends on the order, the frame and the middle angle:'),
    list(
      'Tait–Bryan orders lock at $b = \\pm 90°$. For the cyclic orders XYZ, YZX, ZXY in the intrinsic frame, $a + c$ survives at $b = +90°$ and $a - c$ at $b = -90°$.',
      'The other three (XZY, YXZ, ZYX) swap the two; so does the extrinsic frame, and so does the sign of $b$. Two swaps cancel.',
      'Proper Euler orders (XYX, XZX, YXY, YZY, ZXZ, ZYZ) lock at $b = 0°$, where $a + c$ survives, and at $b = 180°$, where $a - c$ does, in either frame.',
    ),
    p('Why: at $b = +90°$ in intrinsic XYZ the middle turn carries the inner axis $z$ onto $+x$, the outer axis pointing the same way, so the two turns add; at $-90°$ it lands on $-x$ and they subtract. The lecture\'s own OrientationInterpolator, a quarter turn about $-y$, ends exactly at this lock in XYZ: $b = -90°$.'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 2, euler: [40, 90, 30] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['gimbal', 'stage'],
  steps: [
    { caption: 'Three rings, three angles, in the order the rig names: a on one ring, b on the middle ring, c on the third.', time: 0 },
    { caption: 'Three quarters of the way: the middle ring nears its singular angle (±90°; for proper orders such as ZXZ, 0° or 180°), and the outer and inner rings swing towards one axis.', time: 1.5 },
    { caption: 'Key 2, locked: the outer and inner rings share an axis, no ring turns the body about the lost axis (the arrow), and only one combination of a and c is left. 3 degrees of freedom became 2.', time: 2 },
  ],
  task: {
    withhold: ['lock-combination', 'euler-angles'],
    prompt: 'Predict which combination of a and c survives a lock, and its value, for a fresh order, frame and middle angle, three times in a row; the rig then shows it.',
    // Three in a row: the combination is one of two, so a guess passes a round half the time.
    rounds: 3,
    make: lockChallenge,
  },
};
