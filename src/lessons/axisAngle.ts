// Lesson 5: Euler's theorem and axis-angle (lecture slides 16–17). Any orientation is one turn
// about one axis; Rodrigues' formula rotates a vector, its three terms shown for the current
// orientation. The task (a template in documents/axis-angle.md): the single axis and angle of
// two quarter turns in a row, then Rodrigues' formula through its split.
import { toAxisAngle, type Vec3 } from '../math';
import { t } from '../i18n';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import type { AppState } from '../model/store';
import { METHOD_LABELS } from '../text/methods';
import { fmt, fmtSeconds, texNum, texVec } from '../text/format';
import { add, cross, currentQuat, deg, dot3, quaternionMethod, scale, vecText, X } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** The three Rodrigues terms for rotating v by θ about unit n. */
export function rodriguesTerms(n: Vec3, angleRad: number, v: Vec3): [Vec3, Vec3, Vec3] {
  const c = Math.cos(angleRad);
  return [scale(v, c), scale(n, dot3(n, v) * (1 - c)), scale(cross(n, v), Math.sin(angleRad))];
}

export function rodrigues(n: Vec3, angleRad: number, v: Vec3): Vec3 {
  return add(...rodriguesTerms(n, angleRad, v));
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
      const line = t('figure.rodrigues.readout', { method: METHOD_LABELS[quaternionMethod(state)], time: fmtSeconds(state.time), angle: fmt(deg(angle), 1), axis: vecText(axis, 2), x: vecText(X, 0) });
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

/** What documents/axis-angle.md places by name: its figures, with what each holds back (its task is a template there). */
export const axisAngleParts: LessonParts = {
  figures: {
    'rodrigues': figure(rodriguesWidget, ['quaternion']),
  },
};
