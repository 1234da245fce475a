// Lesson 3: gimbal lock (lecture slides 14–15). With the middle ring at its singular angle the
// outer and inner rings turn the body about the same axis and only a + c or a − c is left:
// the lecture's derivation, live, and the rule for which combination survives, which the
// student predicts for a fresh order before the rig shows it.
import { fromEuler, isProperEuler, lockedCombination, toMatrix, type EulerFrame, type EulerOrder } from '../math';
import { t } from '../i18n';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { gimbalAt } from '../model/sampling';
import { toRadians } from '../model/scene';
import type { AppState } from '../model/store';
import { combinationText } from '../text/rigText';
import { fmt, texMatrix, texNum } from '../text/format';
import { rad } from './format';
import { rigSketchWidget } from './figures/rigSketch';
import { figure, type LessonParts, type LessonWidget } from './types';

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
          ? t('figure.lockMatrix.locked', { frame, order, a: fmt(a, 1), b: fmt(b, 1), c: fmt(c, 1), combination: combinationText(combination) })
          : t('figure.lockMatrix.free', { frame, order, a: fmt(a, 1), b: fmt(b, 1), c: fmt(c, 1) });
      if (line === shown) return;
      shown = line;
      setText(readout, line);
      const m = toMatrix(fromEuler(toRadians(angles), order, frame));
      matrix.set(`M(${texNum(a, 1)}^\\circ,\\ ${texNum(b, 1)}^\\circ,\\ ${texNum(c, 1)}^\\circ) = ${texMatrix(m, 2)}`);
    },
  };
}

/** What documents/gimbal-lock.md places by name: its figures, with what each holds back (its task is a template in the document). */
export const gimbalLockParts: LessonParts = {
  figures: {
    'lock-matrix': figure(lockWidget, ['lock-combination', 'euler-angles']),
    // The sketch's drawing stays while asking (to reason from); its words hold back which combination is left.
    'lock-rig-sketch': figure(rigSketchWidget, []),
  },
};
