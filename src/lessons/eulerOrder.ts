// Lesson 2: Euler angles, and why the order matters (lecture slides 11–14). The slides'
// matrices are written for row vectors; transposed, slide 14's Rz·Ry·Rx is Rx·Ry·Rz, this
// lab's intrinsic XYZ. The same three numbers read in other orders give other poses; the
// reversed order about fixed axes, with the angles reversed, gives the same one. The task is a
// template in documents/euler-order.md.
import { angleBetween, fromEuler, type EulerOrder, type Mat3 } from '../math';
import { t } from '../i18n';
import { dataTable, el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { DEG, toRadians, type Degrees3 } from '../model/scene';
import type { AppState } from '../model/store';
import { fmt, texMatrix, texNum, textList } from '../text/format';
import { degText } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

export const ORDER_ANGLES: Degrees3 = [30, 45, 30];
const TAIT_BRYAN: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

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
const angles = (a: readonly number[]) => `(${textList(a.map((x) => degText(x, 0)))})`;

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
      setText(readout, t('figure.orderMatrices.readout', { frame, order, a: fmt(key.euler[0], 1), b: fmt(key.euler[1], 1), c: fmt(key.euler[2], 1) }));
      // One factor per line: side by side they are wider than the panel.
      factors.set(`\\begin{aligned} ${sequence.map((f, i) => `R_${f.axis.toLowerCase()}(${texNum(f.value, 1)}^\\circ) &= ${texMatrix(matrices[i]!, 2)}`).join(' \\\\[4pt] ')} \\end{aligned}`);
      product.set(`M = ${sequence.map((f) => `R_${f.axis.toLowerCase()}(${f.name})`).join('\\,')} = ${texMatrix(m, 2)}`);
    },
  };
}

function orderTable(): LessonWidget {
  const table = dataTable('', [t('figure.orderTable.order'), t('figure.orderTable.differs')]);
  const element = el('figure', 'lesson-figure');
  element.append(table.element);
  let shown: Degrees3 | null = null;
  return {
    element,
    update(state: AppState) {
      const key = state.scene.keyframes[1];
      if (!key || key.euler === shown) return;
      shown = key.euler;
      table.setCaption(t('figure.orderTable.caption', { angles: angles(key.euler.map((x) => Math.round(x))) }));
      const base = fromEuler(toRadians(key.euler), 'XYZ', 'intrinsic');
      table.setRows(TAIT_BRYAN.map((order) => [order, `${fmt(angleBetween(base, fromEuler(toRadians(key.euler), order, 'intrinsic')) / DEG, 1)}°`]));
    },
  };
}

/** What documents/euler-order.md places by name: its figures, with what each holds back (its task is a template there). */
export const eulerOrderParts: LessonParts = {
  figures: {
    'order-matrices': figure(matricesWidget, ['euler-angles']),
    'order-table': figure(orderTable, ['euler-angles']),
  },
};
