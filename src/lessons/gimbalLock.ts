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
import { rigSketchWidget } from './figures/rigSketch';
import { figure, list, math, p, type Challenge, type LessonParts, type LessonWidget } from './types';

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

/** What documents/gimbal-lock.md places by name: its figures (with what each holds back) and its question maker. */
export const gimbalLockParts: LessonParts = {
  figures: {
    'lock-matrix': figure(lockWidget, ['lock-combination', 'euler-angles']),
    // The sketch's drawing stays while asking (to reason from); its words hold back which combination is left.
    'lock-rig-sketch': figure(rigSketchWidget, []),
  },
  generators: { 'gimbal-lock': lockChallenge },
};
