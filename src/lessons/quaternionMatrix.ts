// Lesson 10: quaternion ↔ matrix (lecture slides 24–28). The live matrix of the quaternion at
// the playhead and the way back from it; slide 26's slip (x from M₃₂ − M₂₃, not M₂₂ − M₃₃);
// half turns as ±i, ±j, ±k, where the w-first formula divides by zero; and which of ±q a
// conversion returns (w ≥ 0). The lesson's task is a template in documents/quaternion-matrix.md;
// here are its figure and the lecture's two ways back from a matrix (checked in lecture.test.ts).
import { dot, fromMatrix, toMatrix, type Mat3, type Quat } from '../math';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import type { AppState } from '../model/store';
import { METHOD_LABELS } from '../text/methods';
import { fmt, texMatrix, texNum, texQuat } from '../text/format';
import { currentQuat, quatText, quaternionMethod } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** Below this 4w the w-first formula's division is numerically meaningless. */
const SMALL_FOUR_W = 1e-3;

/** The lecture's slide 26 as printed: w from the trace, then x from M₂₂ − M₃₃ (the slip), y and z correct. */
export function lectureFromMatrix(m: Mat3): Quat {
  const w = Math.sqrt(m[0] + m[4] + m[8] + 1) / 2;
  return { w, x: (m[4] - m[8]) / (4 * w), y: (m[2] - m[6]) / (4 * w), z: (m[3] - m[1]) / (4 * w) };
}

/** Slide 26 with the slip corrected: x = (M₃₂ − M₂₃)/4w. Divides by zero at a half turn. */
export function wFirstFromMatrix(m: Mat3): Quat {
  const w = Math.sqrt(m[0] + m[4] + m[8] + 1) / 2;
  return { w, x: (m[7] - m[5]) / (4 * w), y: (m[2] - m[6]) / (4 * w), z: (m[3] - m[1]) / (4 * w) };
}

function matrixWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const matrix = new TexSlot(true);
  const back = new TexSlot(true);
  const note = el('p', 'lesson-readout');
  element.append(readout, matrix.element, back.element, note);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const q = currentQuat(state);
      const signature = quatText(q, 4);
      if (signature === shown) return;
      shown = signature;
      const m = toMatrix(q);
      setText(readout, `${METHOD_LABELS[quaternionMethod(state)]} at t = ${fmt(state.time)} s: q = ${quatText(q)}, so`);
      matrix.set(`M = ${texMatrix(m)}`);
      const w = Math.sqrt(Math.max(0, m[0] + m[4] + m[8] + 1)) / 2;
      const recovered = fromMatrix(m);
      back.set(`\\begin{aligned} w &= \\tfrac{1}{2}\\sqrt{1 + M_{11} + M_{22} + M_{33}} = ${texNum(w)} \\\\ q_{\\text{back}} &= ${texQuat(recovered)} \\end{aligned}`);
      const sign = dot(recovered, q) < 0 ? ' That is −q of the quaternion on show: the same rotation, the other sign; the square root picked w ≥ 0.' : ' The square root picks w ≥ 0, here the quaternion on show itself.';
      setText(
        note,
        4 * w < SMALL_FOUR_W
          ? `A half turn: 4w = 0, and x = (M₃₂ − M₂₃)/4w divides by zero. The way back starts from the largest diagonal entry instead, and then makes that component positive (w = 0 cannot decide the sign).`
          : `Back from M: 4w = ${fmt(4 * w, 3)}, x = (M₃₂ − M₂₃)/4w = ${fmt((m[7] - m[5]) / (4 * w), 3)}, y = (M₁₃ − M₃₁)/4w = ${fmt((m[2] - m[6]) / (4 * w), 3)}, z = (M₂₁ − M₁₂)/4w = ${fmt((m[3] - m[1]) / (4 * w), 3)}.${sign}`,
      );
    },
  };
}

/** What documents/quaternion-matrix.md places by name: its figure, with what it holds back. */
export const quaternionMatrixParts: LessonParts = {
  figures: {
    'quaternion-matrix': figure(matrixWidget, ['quaternion']),
  },
};
