// Lesson 4: no order escapes the lock (after lecture slide 15). Every three-angle order has
// poses where it locks; another order only moves the lock elsewhere. The rule says where:
// which body axis lies along which world axis. A table shows, for one body pose, how far
// each of the 24 order/frame pairs is from its lock.
import { EULER_ORDERS, fromEuler, isProperEuler, toEuler, type EulerFrame, type EulerOrder } from '../math';
import { dataTable, el } from '../dom/el';
import { orientationAt } from '../model/sampling';
import type { AppState } from '../model/store';
import { fmt } from '../text/format';
import { axisTurn, choiceField, deg, DEGREE, quatText } from './format';
import { multiply } from '../math';
import type { Random } from './random';
import { figure, p, type Answer, type Challenge, type LessonParts, type LessonWidget } from './types';

/** The preset's key 2, locked in intrinsic XYZ (b = 90°). */
export const KEY2_XYZ: readonly [number, number, number] = [30, 90, 0];
/** How far key 2's middle angle is from the ZYX lock (±90°), in degrees: computed, not written. */
export const KEY2_ZYX_GAP = 90 - Math.abs(deg(toEuler(fromEuler(KEY2_XYZ.map((d) => d * DEGREE) as [number, number, number], 'XYZ'), 'ZYX').angles[1]));

const AXIS_OF = { X: 'x', Y: 'y', Z: 'z' } as const;
const BODY_NAMES = { x: 'body x (nose)', y: 'body y (wing)', z: 'body z (fin)' } as const;
type Letter = 'x' | 'y' | 'z';

/** Which body axis must lie along which world axis (either way round) for the order to lock. */
export function lockAxes(order: EulerOrder, frame: EulerFrame): { body: Letter; world: Letter } {
  const [first, , last] = [...order].map((ch) => AXIS_OF[ch as 'X' | 'Y' | 'Z']) as [Letter, Letter, Letter];
  if (isProperEuler(order)) return { body: first, world: first };
  return frame === 'intrinsic' ? { body: last, world: first } : { body: first, world: last };
}

const pairValue = (body: Letter, world: Letter) => `${body}${world}`;
const PAIR_OPTIONS: readonly (readonly [string, string])[] = (['x', 'y', 'z'] as const).flatMap((body) =>
  (['x', 'y', 'z'] as const).map((world) => [pairValue(body, world), `${BODY_NAMES[body]} along world ${world}`] as const),
);

/** Distance (degrees) of the middle angle from the order's singular value(s). */
export function distanceFromLock(order: EulerOrder, middleDeg: number): number {
  return isProperEuler(order) ? Math.min(Math.abs(middleDeg), Math.abs(180 - middleDeg)) : 90 - Math.abs(middleDeg);
}

function lockChallenge(random: Random): Challenge {
  const pairs = random.shuffle(EULER_ORDERS.flatMap((order) => (['intrinsic', 'extrinsic'] as const).map((frame) => ({ order, frame }))));
  // Three orders whose locks are three different places (so one guess does not fit all).
  const chosen: { order: EulerOrder; frame: EulerFrame }[] = [];
  for (const pair of pairs) {
    const axes = lockAxes(pair.order, pair.frame);
    if (chosen.some((c) => pairValue(lockAxes(c.order, c.frame).body, lockAxes(c.order, c.frame).world) === pairValue(axes.body, axes.world))) continue;
    chosen.push(pair);
    if (chosen.length === 3) break;
  }
  const solution: Record<string, string> = {};
  chosen.forEach((c, i) => {
    const axes = lockAxes(c.order, c.frame);
    solution[`lock${i + 1}`] = pairValue(axes.body, axes.world);
  });
  // The usual slip: for Tait–Bryan, the body's first axis and the world's last (the frames swapped).
  const swapped: Record<string, string> = {};
  chosen.forEach((c, i) => {
    const axes = lockAxes(c.order, c.frame);
    swapped[`lock${i + 1}`] = isProperEuler(c.order) ? pairValue(axes.body, axes.world) : pairValue(axes.world, axes.body);
  });
  const anyTaitBryan = chosen.some((c) => !isProperEuler(c.order));
  return {
    question: [
      p(`Where does each of these orders lock? For each, choose which body axis must point along which world axis (either way round): ${chosen.map((c, i) => `${i + 1}. ${c.frame} ${c.order}`).join('; ')}.`),
    ],
    fields: chosen.map((c, i) => choiceField(`lock${i + 1}`, `${i + 1}. ${c.frame} ${c.order} locks with`, PAIR_OPTIONS)),
    solutions: [solution as Answer],
    mistakes: anyTaitBryan
      ? [{ answer: swapped as Answer, feedback: 'You swapped body and world for the Tait–Bryan orders. In the intrinsic frame the first turn is about a world axis and the last about a body axis; the extrinsic frame is the other way round.' }]
      : [],
    explanation: 'The lock comes when the middle turn lays the last turn\'s axis onto the first one\'s. The new keys hold one locked pose for each order: step through them with the lock table open, or set each order in the Rig panel.',
    hints: [
      'The lock is where the first and the last ring turn the body about the same axis. Which of them is a world axis and which a body axis depends on the frame.',
      'Intrinsic ABC: the first turn is about world A, the last about the body\'s C, and the order locks when body C lies along world A. Extrinsic ABC: every turn is about a world axis, A, then B, then C; the first turn, about world A, is carried by the other two onto the body\'s A axis, so the order locks when body A lies along world C. Proper ABA: both are A.',
      'Set an order in the Rig panel, put b at its lock (±90°, or 0° for a proper order) and look where the body\'s axes point in the stage.',
    ],
    reveal: {
      order: chosen[0]!.order,
      frame: chosen[0]!.frame,
      keyframes: [
        { time: 0, euler: [0, 0, 0] },
        ...chosen.map((c, i) => ({ time: 2 * (i + 1), q: lockedPose(c.order, c.frame, 20 + 15 * i) })),
      ],
      time: 2,
    },
  };
}

/** A pose locked in the given order (middle angle at its first singular value), as a plain quaternion. */
function lockedPose(order: EulerOrder, frame: EulerFrame, aDeg: number): { w: number; x: number; y: number; z: number } {
  const middle = isProperEuler(order) ? 0 : 90;
  const [A, B] = [...order] as ('X' | 'Y' | 'Z')[];
  const index = { X: 0, Y: 1, Z: 2 } as const;
  // Intrinsic ABC = R_A(a)·R_B(b)·R_C(0); extrinsic ABC with c = 0 is R_B(b)·R_A(a).
  const qa = axisTurn(index[A!], aDeg);
  const qb = axisTurn(index[B!], middle);
  const q = frame === 'intrinsic' ? multiply(qa, qb) : multiply(qb, qa);
  return { w: q.w, x: q.x, y: q.y, z: q.z };
}

function lockTable(): LessonWidget {
  const table = dataTable('', ['Order', 'Intrinsic', 'Extrinsic']);
  const element = el('figure', 'lesson-figure');
  element.append(table.element);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const q = orientationAt(state.scene, 'slerp', state.time);
      const signature = quatText(q, 4);
      if (signature === shown) return;
      shown = signature;
      table.setCaption(`How far the middle angle of each order is from its lock, for the pose at the playhead (SLERP, t = ${fmt(state.time)} s)`);
      const cell = (order: EulerOrder, frame: EulerFrame) => {
        const distance = distanceFromLock(order, deg(toEuler(q, order, frame).angles[1]));
        return distance < 0.05 ? 'locked' : `${fmt(distance, 1)}°`;
      };
      table.setRows(EULER_ORDERS.map((order) => [order, cell(order, 'intrinsic'), cell(order, 'extrinsic')]));
    },
  };
}

const NOSE_UP_ROLLED = multiply(axisTurn(1, -90), axisTurn(0, 90));

/** What documents/lock-everywhere.md places by name: its figures (with what each holds back) and its question maker. */
export const lockEverywhereParts: LessonParts = {
  figures: {
    'lock-table': figure(lockTable, ['lock-combination']),
  },
  generators: { 'lock-everywhere': lockChallenge },
};
