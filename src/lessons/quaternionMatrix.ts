// Lesson 10: quaternion ↔ matrix (lecture slides 24–28). The live matrix of the quaternion at
// the playhead and the way back from it; slide 26's slip (x from M₃₂ − M₂₃, not M₂₂ − M₃₃);
// half turns as ±i, ±j, ±k, where the w-first formula divides by zero; and which of ±q a
// conversion returns (w ≥ 0). The lesson's task is a template in documents/quaternion-matrix.md;
// here are its figure and the lecture's two ways back from a matrix (checked in lecture.test.ts).
import { dot, fromMatrix, toMatrix, type Mat3, type Quat } from '../math';
import { t } from '../i18n';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import type { AppState } from '../model/store';
import { METHOD_LABELS } from '../text/methods';
import { fmt, fmtSeconds, texMatrix, texNum, texQuat } from '../text/format';
import { currentQuat, quatText, quaternionMethod } from './format';
import { figure, p, type LessonParts, type LessonWidget } from './types';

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
      setText(readout, t('figure.matrix.readout', { method: METHOD_LABELS[quaternionMethod(state)], time: fmtSeconds(state.time), q: quatText(q) }));
      matrix.set(`M = ${texMatrix(m)}`);
      const w = Math.sqrt(Math.max(0, m[0] + m[4] + m[8] + 1)) / 2;
      const recovered = fromMatrix(m);
      back.set(`\\begin{aligned} w &= \\tfrac{1}{2}\\sqrt{1 + M_{11} + M_{22} + M_{33}} = ${texNum(w)} \\\\ q_{\\text{${t('figure.matrix.back')}}} &= ${texQuat(recovered)} \\end{aligned}`);
      const sign = t(dot(recovered, q) < 0 ? 'figure.matrix.otherSign' : 'figure.matrix.sameSign');
      setText(
        note,
        4 * w < SMALL_FOUR_W
          ? t('figure.matrix.halfTurn')
          : `${t('figure.matrix.wayBack', { w4: fmt(4 * w, 3), x: fmt((m[7] - m[5]) / (4 * w), 3), y: fmt((m[2] - m[6]) / (4 * w), 3), z: fmt((m[3] - m[1]) / (4 * w), 3) })} ${sign}`,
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
