// Lesson 3: gimbal lock. With the middle ring at ±90° the outer and inner rings turn about the
// same axis and only a + c (or a − c) is left: the lecture's derivation on slide 14, live.
import { fromEuler, isProperEuler, lockedCombination, toMatrix } from '../math';
import { gimbalAt } from '../model/sampling';
import { toRadians } from '../model/scene';
import type { AppState } from '../model/store';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { fmt, texMatrix, texNum } from '../text/format';
import { math, p, type Lesson, type LessonWidget } from './types';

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
      const m = toMatrix(fromEuler(toRadians(angles), state.scene.order, state.scene.frame));
      const combination = locked ? lockedCombination(state.scene.order, b * (Math.PI / 180), state.scene.frame) : null;
      const line = locked && combination
        ? `Locked (${state.scene.frame} ${state.scene.order}): a = ${fmt(a, 1)}°, b = ${fmt(b, 1)}°, c = ${fmt(c, 1)}°. Only ${combination === 'a+c' ? 'a + c' : 'a − c'} = ${fmt(combination === 'a+c' ? a + c : a - c, 1)}° is determined: 2 degrees of freedom.`
        : `${state.scene.frame} ${state.scene.order}: a = ${fmt(a, 1)}°, b = ${fmt(b, 1)}°, c = ${fmt(c, 1)}°: 3 degrees of freedom.`;
      if (line === shown) return;
      shown = line;
      setText(readout, line);
      matrix.set(`M(${texNum(a, 1)}^\\circ,\\ ${texNum(b, 1)}^\\circ,\\ ${texNum(c, 1)}^\\circ) = ${texMatrix(m, 2)}`);
    },
  };
}

export const gimbalLock: Lesson = {
  id: 'gimbal-lock',
  title: 'Gimbal lock',
  short: 'Lock',
  text: [
    p('A gimbal is three nested rings, one per Euler angle. In intrinsic XYZ the outer ring turns about $x$ by $a$, the middle ring about $y$ by $b$, the inner ring about $z$ by $c$. Multiplying out $R_x(a)R_y(b)R_z(c)$ and setting $b = 90°$ gives'),
    math('M = \\begin{pmatrix} 0 & 0 & 1 \\\\ \\sin\\theta & \\cos\\theta & 0 \\\\ -\\cos\\theta & \\sin\\theta & 0 \\end{pmatrix}, \\qquad \\theta = a + c'),
    p('$a$ and $c$ appear only as their sum: turning the outer ring one way and the inner ring the other way by the same amount changes nothing. Two rings now share an axis, and the rig has lost a degree of freedom: it cannot turn about the axis that the missing ring used to cover. (The lecture\'s slide shows the transpose, written for row vectors; the conclusion is the same.)'),
    p('The matrix is still a perfectly good rotation: the lock is in the description by angles, not in the orientation. At $b = -90°$ only $a - c$ is left. Incidentally, the lecture\'s own OrientationInterpolator, a quarter turn about $-y$, ends exactly at this lock in XYZ order.'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 2, euler: [40, 75, 30] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['gimbal', 'stage'],
  steps: [
    { caption: 'Three rings, three angles: a about x, b about the middle ring\'s y, c about z.', time: 0 },
    { caption: 'b climbs towards 90°: the outer and inner rings swing towards one axis.', time: 1.5 },
    { caption: 'Key 2 stops at b = 75°. At exactly 90° two rings would share an axis, leaving only a + c: one degree of freedom gone.', time: 2 },
  ],
  task: {
    prompt: 'Make the rig lose a degree of freedom: bring the middle ring to 90° (set key 2\'s middle angle in the Rig panel or the keyframe editor, with the playhead on that key).',
    check(state) {
      const { angles, locked } = gimbalAt(state.scene, state.time);
      if (locked) {
        return { done: true, feedback: `Locked at b = ${fmt(angles[1], 1)}°: the first and third rings turn about the same axis, so only their combination matters. The rig has 2 degrees of freedom left.` };
      }
      const b = angles[1];
      const proper = isProperEuler(state.scene.order);
      const toGo = proper ? Math.min(Math.abs(b), Math.abs(180 - Math.abs(b))) : 90 - Math.abs(b);
      const lock = proper ? '0° or 180°' : '±90°';
      return { done: false, feedback: `The middle angle at the playhead is ${fmt(b, 1)}°, ${fmt(toGo, 1)}° away from the lock at ${lock}. It has to be exactly there.` };
    },
  },
  widget: lockWidget,
};
