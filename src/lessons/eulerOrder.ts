// Lesson 2: Euler angles, and why the order matters (lecture slides 11–14). The slides'
// matrices are written for row vectors; transposed, slide 14's Rz·Ry·Rx is Rx·Ry·Rz, this
// lab's intrinsic XYZ. The same three numbers read in other orders give other poses; the
// reversed order about fixed axes, with the angles reversed, gives the same one.
import { angleBetween, EULER_ORDERS, fromEuler, type EulerFrame, type EulerOrder, type Mat3, type Quat } from '../math';
import { dataTable, el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { DEG, toRadians, type Degrees3 } from '../model/scene';
import type { AppState } from '../model/store';
import { fmt, texMatrix, texNum } from '../text/format';
import { angleField, degText, rad, snapByRotation } from './format';
import type { Random } from './random';
import { figure, math, p, type Answer, type Challenge, type LessonParts, type LessonWidget } from './types';

export const ORDER_ANGLES: Degrees3 = [30, 45, 30];
const TAIT_BRYAN: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
/** Typed angles agree with the pose to about a degree; a different reading is tens of degrees off. */
const SAME_POSE_RAD = rad(0.5);

/** Rx(a), Ry(b), Rz(c) for column vectors (v′ = M v), row-major. */
export function axisMatrix(axis: 'X' | 'Y' | 'Z', radians: number): Mat3 {
  const c = Math.cos(radians);
  const s = Math.sin(radians);
  if (axis === 'X') return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 'Y') return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

export function matMul(a: Mat3, b: Mat3): Mat3 {
  const out: number[] = [];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) out.push(a[3 * r]! * b[c]! + a[3 * r + 1]! * b[3 + c]! + a[3 * r + 2]! * b[6 + c]!);
  return out as unknown as Mat3;
}

export function transpose(m: Mat3): Mat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** The lecture's slide 13 matrices (row vectors, v′ = v R): the transposes of ours. */
export const lectureRowMatrix = (axis: 'X' | 'Y' | 'Z', radians: number): Mat3 => transpose(axisMatrix(axis, radians));

export const reversed = (order: EulerOrder): EulerOrder => [...order].reverse().join('') as EulerOrder;
const otherFrame = (frame: EulerFrame): EulerFrame => (frame === 'intrinsic' ? 'extrinsic' : 'intrinsic');
const angles = (a: readonly number[]) => `(${a.map((x) => degText(x, 0)).join(', ')})`;

type Kind = 'same' | 'inverse-reversed' | 'inverse-frame';

export function orderChallenge(random: Random): Challenge {
  const order = random.pick(EULER_ORDERS);
  const frame: EulerFrame = random.pick(['intrinsic', 'extrinsic'] as const);
  const kind: Kind = random.pick(['same', 'same', 'inverse-reversed', 'inverse-frame'] as const);
  const proper = order[0] === order[2];
  const a = random.sign() * random.int(2, 16) * 5;
  let c = random.sign() * random.int(2, 16) * 5;
  // a and c far apart, so that reading the numbers the other way round is a visibly different pose.
  if (Math.abs(a - c) < 20) c = a > 0 ? a - 40 : a + 40;
  const b = proper ? random.int(3, 30) * 5 : random.sign() * random.int(2, 14) * 5;
  const given: Degrees3 = [a, b, c];
  const pose = fromEuler(toRadians(given), order, frame);
  const target =
    kind === 'same'
      ? { order: reversed(order), frame: otherFrame(frame), q: pose, solution: [c, b, a] }
      : kind === 'inverse-reversed'
        ? { order: reversed(order), frame, q: conjugateOf(pose), solution: [-c, -b, -a] }
        : { order, frame: otherFrame(frame), q: conjugateOf(pose), solution: [-a, -b, -c] };
  const toQuat = (answer: Answer): Quat | null => {
    const v = [answer.a, answer.b, answer.c];
    return v.every((x) => typeof x === 'number' && Number.isFinite(x)) ? fromEuler(toRadians(v as unknown as Degrees3), target.order, target.frame) : null;
  };
  const triple = (t: readonly number[]): Answer => ({ a: t[0]!, b: t[1]!, c: t[2]! });
  const solution = triple(target.solution);
  const unchanged = 'Those are the given numbers, unchanged. Read in another order or frame they turn about other axes in another sequence, which ends in another pose: rotations do not commute.';
  const wrong: { angles: number[]; feedback: string }[] =
    kind === 'same'
      ? [
          { angles: [a, b, c], feedback: unchanged },
          { angles: [-c, -b, -a], feedback: 'That pose turns the body back to rest: it is the inverse. The question asks for the same pose, described the other way.' },
        ]
      : kind === 'inverse-reversed'
        ? [
            { angles: [a, b, c], feedback: unchanged },
            { angles: [c, b, a], feedback: 'Reversing the sequence alone does not undo anything: the turn back also needs every angle negated.' },
            { angles: [-a, -b, -c], feedback: 'Negating every angle is half of the inverse. Undoing turns also undoes them in the reverse sequence: (R₁R₂R₃)⁻¹ = R₃⁻¹R₂⁻¹R₁⁻¹.' },
          ]
        : [
            { angles: [a, b, c], feedback: `${unchanged} And the inverse needs every angle negated.` },
            { angles: [-c, -b, -a], feedback: 'You reversed the angles as well as switching the frame. Switching the frame already reverses the sequence of the turns, so the angles keep their places.' },
          ];
  const mistakes = wrong
    .filter((m) => {
      const q = toQuat(triple(m.angles));
      return q !== null && angleBetween(q, target.q) > 10 * SAME_POSE_RAD;
    })
    .map((m) => ({ answer: triple(m.angles), feedback: m.feedback }));
  const what =
    kind === 'same'
      ? `the same pose in ${target.frame} ${target.order}`
      : `the inverse pose (the turn that brings the body back to rest) in ${target.frame} ${target.order}`;
  return {
    question: [p(`A pose is given as ${frame} ${order} with (a, b, c) = ${angles(given)}. Give the angles a, b, c of ${what}.`)],
    fields: [angleField('a', 'a'), angleField('b', 'b'), angleField('c', 'c')],
    solutions: [solution],
    mistakes,
    canonical: (answer) => snapByRotation(answer, [solution, ...mistakes.map((m) => m.answer)], toQuat, SAME_POSE_RAD),
    explanation:
      kind === 'same'
        ? 'Turning about the moving axes in one sequence is turning about the fixed axes in the reverse sequence: the same matrix product, read from the other end. The rig now shows the pose in the new order.'
        : kind === 'inverse-reversed'
          ? 'The inverse undoes the last turn first: every angle negated, the sequence reversed, the frame kept. The rig now shows the inverse pose.'
          : 'The inverse reverses the sequence and negates the angles; switching the frame reverses the sequence back, so the angles keep their places, negated. The rig now shows the inverse pose.',
    hints: [
      'Write the given pose as a product of three axis matrices (intrinsic ABC is R_A(a)·R_B(b)·R_C(c), extrinsic ABC is R_C(c)·R_B(b)·R_A(a)), then write the asked order the same way.',
      kind === 'same'
        ? 'Match the two products factor by factor: the same three matrices must appear in the same left-to-right sequence.'
        : 'The inverse of a product is the product of the inverses in reverse: (R₁R₂R₃)⁻¹ = R₃(−)·R₂(−)·R₁(−). Then match it factor by factor with the asked order.',
      'Set the order and frame in the Rig panel and type your angles into key 2: the body should come out as described.',
    ],
    reveal: {
      order: target.order,
      frame: target.frame,
      keyframes: [
        { time: 0, euler: [0, 0, 0] },
        { time: 2, euler: [target.solution[0]!, target.solution[1]!, target.solution[2]!] },
      ],
      time: 2,
    },
  };
}

function conjugateOf(q: Quat): Quat {
  return { w: q.w, x: -q.x, y: -q.y, z: -q.z };
}

/** The three axis matrices of key 2's angles in the scene's order and frame, and their product. */
function matricesWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const factors = new TexSlot(true);
  const product = new TexSlot(true);
  element.append(readout, factors.element, product.element);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const key = state.scene.keyframes[1];
      if (!key) return;
      const { order, frame } = state.scene;
      const signature = `${order}${frame}${key.euler.join()}`;
      if (signature === shown) return;
      shown = signature;
      const axes = [...order] as ('X' | 'Y' | 'Z')[];
      const names = ['a', 'b', 'c'] as const;
      const parts = axes.map((axis, i) => ({ axis, name: names[i]!, value: key.euler[i]! }));
      // Intrinsic multiplies in the order's sequence; extrinsic in reverse (the first turn rightmost).
      const sequence = frame === 'intrinsic' ? parts : [...parts].reverse();
      const matrices = sequence.map((f) => axisMatrix(f.axis, f.value * DEG));
      const m = matrices.reduce((acc, next) => matMul(acc, next));
      setText(readout, `Key 2 in ${frame} ${order}: a = ${fmt(key.euler[0], 1)}°, b = ${fmt(key.euler[1], 1)}°, c = ${fmt(key.euler[2], 1)}°, as three column-vector matrices:`);
      // One factor per line: side by side they are wider than the panel.
      factors.set(`\\begin{aligned} ${sequence.map((f, i) => `R_${f.axis.toLowerCase()}(${texNum(f.value, 1)}^\\circ) &= ${texMatrix(matrices[i]!, 2)}`).join(' \\\\[4pt] ')} \\end{aligned}`);
      product.set(`M = ${sequence.map((f) => `R_${f.axis.toLowerCase()}(${f.name})`).join('\\,')} = ${texMatrix(m, 2)}`);
    },
  };
}

function orderTable(): LessonWidget {
  const table = dataTable('', ['Order (intrinsic)', 'Pose differs from XYZ by']);
  const element = el('figure', 'lesson-figure');
  element.append(table.element);
  let shown: Degrees3 | null = null;
  return {
    element,
    update(state: AppState) {
      const key = state.scene.keyframes[1];
      if (!key || key.euler === shown) return;
      shown = key.euler;
      table.setCaption(`Key 2's numbers ${angles(key.euler.map((x) => Math.round(x)))} read in each order`);
      const base = fromEuler(toRadians(key.euler), 'XYZ', 'intrinsic');
      table.setRows(TAIT_BRYAN.map((order) => [order, `${fmt(angleBetween(base, fromEuler(toRadians(key.euler), order, 'intrinsic')) / DEG, 1)}°`]));
    },
  };
}

const RX = '\\begin{pmatrix} 1 & 0 & 0 \\\\ 0 & \\cos a & -\\sin a \\\\ 0 & \\sin a & \\cos a \\end{pmatrix}';
const RY = '\\begin{pmatrix} \\cos b & 0 & \\sin b \\\\ 0 & 1 & 0 \\\\ -\\sin b & 0 & \\cos b \\end{pmatrix}';
const RZ = '\\begin{pmatrix} \\cos c & -\\sin c & 0 \\\\ \\sin c & \\cos c & 0 \\\\ 0 & 0 & 1 \\end{pmatrix}';

/** What documents/euler-order.md places by name: its figures (with what each holds back) and its question maker. */
export const eulerOrderParts: LessonParts = {
  figures: {
    'order-matrices': figure(matricesWidget, ['euler-angles']),
    'order-table': figure(orderTable, ['euler-angles']),
  },
  generators: { 'euler-order': orderChallenge },
};
