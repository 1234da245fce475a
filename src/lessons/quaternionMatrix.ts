// Lesson 7: quaternion ↔ matrix. The live matrix of the quaternion at the playhead, the
// lecture's three examples as keys, and why the w-first way back divides by zero at 180°.
import { toMatrix, type Mat3 } from '../math';
import { METHOD_LABELS } from '../text/methods';
import type { AppState } from '../model/store';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { fmt, texMatrix, texNum, texQuat, textQuat } from '../text/format';
import { currentQuat, quaternionMethod } from './format';
import { math, p, type Lesson, type LessonWidget } from './types';

const HALF = Math.SQRT1_2;
/** Below this 4w the w-first formula's division is numerically meaningless. */
const SMALL_FOUR_W = 1e-3;
/** Matrix entries typed or computed this close to diag(1, −1, −1) count as it. */
const ENTRY_TOLERANCE = 1e-3;
/** "On the key": a step of the scrubber, or exactly there after "next key". */
const ON_KEY_S = 0.01;
const HALF_TURN_X: Mat3 = [1, 0, 0, 0, -1, 0, 0, 0, -1];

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
      const m = toMatrix(q);
      const key = `${texQuat(q)}`;
      if (key === shown) return;
      shown = key;
      setText(readout, `${METHOD_LABELS[quaternionMethod(state)]} at t = ${fmt(state.time)} s: q = ${textQuat(q)}, so`);
      matrix.set(`M = ${texMatrix(m)}`);
      const trace = m[0] + m[4] + m[8];
      const w = Math.sqrt(Math.max(0, trace + 1)) / 2;
      back.set(`w = \\tfrac{1}{2}\\sqrt{1 + M_{11} + M_{22} + M_{33}} = ${texNum(w)}`);
      setText(
        note,
        4 * w < SMALL_FOUR_W
          ? 'Here 4w is 0: x = (M₃₂ − M₂₃)/4w divides by zero. The way back must start from the largest diagonal entry instead.'
          : `Back from M: 4w = ${fmt(4 * w, 3)}, x = (M₃₂ − M₂₃)/4w = ${fmt((m[7] - m[5]) / (4 * w), 3)}, y = (M₁₃ − M₃₁)/4w = ${fmt((m[2] - m[6]) / (4 * w), 3)}, z = (M₂₁ − M₁₂)/4w = ${fmt((m[3] - m[1]) / (4 * w), 3)}.`,
      );
    },
  };
}

export const quaternionMatrix: Lesson = {
  id: 'quaternion-matrix',
  title: 'Quaternion ↔ matrix',
  short: 'Matrix',
  text: [
    p('Writing $q v \\bar q$ out for $v = (v_x, v_y, v_z)$ gives a linear map, so a unit quaternion $q = [w, (x, y, z)]$ has a rotation matrix (column vectors, $v\' = Mv$):'),
    math('M = \\begin{pmatrix} 1-2y^2-2z^2 & 2xy-2wz & 2xz+2wy \\\\ 2xy+2wz & 1-2x^2-2z^2 & 2yz-2wx \\\\ 2xz-2wy & 2yz+2wx & 1-2x^2-2y^2 \\end{pmatrix}'),
    p('$q$ and $-q$ give the same $M$: every entry is a product of two components. The keys of this lesson are the lecture\'s three examples: no turn, $-90°$ about $z$, and $90°$ about $x$.'),
    p('Going back, the trace gives $w$ first: $1 + M_{11} + M_{22} + M_{33} = 4w^2$, then $x = (M_{32} - M_{23})/4w$ and likewise $y$ and $z$. (The lecture\'s slide writes $M_{22} - M_{33}$ for $x$, a slip: the difference that equals $4wx$ is $M_{32} - M_{23}$.) At a half turn $w = 0$, and the formula divides by zero. Robust code picks the largest of $w^2, x^2, y^2, z^2$ from the diagonal and starts from that one.'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, q: { w: 1, x: 0, y: 0, z: 0 } },
      { time: 1, q: { w: HALF, x: 0, y: 0, z: -HALF } },
      { time: 2, q: { w: HALF, x: HALF, y: 0, z: 0 } },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['stage', 'gimbal'],
  steps: [
    { caption: 'n = (0, 1, 0), θ = 0: q = (1, 0, 0, 0) and M is the identity.', time: 0 },
    { caption: 'n = (0, 0, 1), θ = −90°: q = (1/√2, 0, 0, −1/√2); M sends x to −y.', time: 1 },
    { caption: 'n = (1, 0, 0), θ = 90°: q = (1/√2, 1/√2, 0, 0); M sends y to z.', time: 2 },
  ],
  task: {
    prompt: 'Add or change a key so that its matrix is diag(1, −1, −1), and put the playhead on it. What does the w-first formula do there?',
    check(state) {
      const index = state.scene.keyframes.findIndex((k) => toMatrix(k.q).every((v, i) => Math.abs(v - HALF_TURN_X[i]!) <= ENTRY_TOLERANCE));
      if (index < 0) {
        return { done: false, feedback: 'No key has that matrix yet. It is a half turn about x: Euler angles (180°, 0°, 0°), axis (1, 0, 0) with 180°, or the quaternion (0, 1, 0, 0).' };
      }
      const key = state.scene.keyframes[index]!;
      if (Math.abs(state.time - key.time) > ON_KEY_S) {
        return { done: false, feedback: `Key ${index + 1} has the matrix diag(1, −1, −1); now put the playhead on it (t = ${fmt(key.time)} s).` };
      }
      return {
        done: true,
        feedback: `Key ${index + 1} is the quaternion i, a half turn about x (lecture slide 28). Its trace is −1, so w = ½√(1 − 1) = 0 and x = (M₃₂ − M₂₃)/4w is 0/0. The lab's conversion starts from the largest diagonal entry instead: 1 + M₁₁ − M₂₂ − M₃₃ = 4x².`,
      };
    },
  },
  widget: matrixWidget,
};
