// Lesson 6: rotating with quaternions. The half angle, v' = q v q⁻¹, q and −q as one rotation
// (the double cover), and the convention trap: q̄ v q turns the other way (the lecture's slip).
import { conjugate, multiply, quat, rotate, toAxisAngle, type Quat } from '../math';
import type { AppState } from '../model/store';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { fmt, texQuat, textQuat } from '../text/format';
import { DEGREE } from './format';
import { math, p, type Lesson, type LessonWidget } from './types';

const HALF = Math.SQRT1_2;
/** Key 2 of the preset: a quarter turn about z, q = [cos 45°, (0, 0, sin 45°)]. */
export const QUARTER_TURN_Z: Quat = quat(HALF, 0, 0, HALF);
/** Four typed decimals of 0.7071 are this close to √½. */
const TYPED_TOLERANCE = 1e-3;

const pure = (v: { x: number; y: number; z: number }) => quat(0, v.x, v.y, v.z);

function trapWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const active = new TexSlot(true);
  const passive = new TexSlot(true);
  element.append(readout, active.element, passive.element);
  let shown: Quat | null = null;
  return {
    element,
    update(state: AppState) {
      const key = state.scene.keyframes[1];
      if (!key || key.q === shown) return;
      shown = key.q;
      const q = key.q;
      const v = pure({ x: 1, y: 0, z: 0 });
      const right = multiply(multiply(q, v), conjugate(q));
      const wrong = multiply(multiply(conjugate(q), v), q);
      const { axis, angle } = toAxisAngle(q);
      setText(readout, `Key 2: q = ${textQuat(q)}, a turn of ${fmt(angle / DEGREE, 1)}° about (${fmt(axis.x)}, ${fmt(axis.y)}, ${fmt(axis.z)}). Applied to v = x:`);
      active.set(`q\\,v\\,\\bar q = ${texQuat(right)}`);
      passive.set(`\\bar q\\,v\\,q = ${texQuat(wrong)} \\quad(\\text{the opposite turn})`);
    },
  };
}

export const quaternionRotation: Lesson = {
  id: 'quaternion-rotation',
  title: 'Rotating with quaternions',
  short: 'Rotate',
  text: [
    p('A turn by $\\theta$ about the unit axis $n$ is the unit quaternion with half the angle:'),
    math('q = \\left[\\cos\\tfrac{\\theta}{2},\\ n\\sin\\tfrac{\\theta}{2}\\right], \\qquad v\' = q\\,v\\,q^{-1} = q\\,v\\,\\bar q'),
    p('The vector $v$ is written as the quaternion $[0, v]$; the sandwich returns a pure vector again, turned by the full angle $\\theta$: each side contributes half.'),
    p('Because $q$ appears twice, $-q$ gives the same result: $(-q)\\,v\\,(-\\bar q) = q\\,v\\,\\bar q$. Every rotation has exactly two quaternions, antipodes on the unit sphere: the double cover. A turn by $\\theta$ about $n$ and by $360° - \\theta$ about $-n$ are the same orientation, and their quaternions are $q$ and $-q$.'),
    p('A trap: the lecture writes the rotation as $\\bar q\\,v\\,q$ on one slide, while its matrix on the following slides is that of $q\\,v\\,\\bar q$. The two differ: $\\bar q\\,v\\,q$ turns by $-\\theta$. This lab uses $q\\,v\\,\\bar q$ (Hamilton\'s product, active rotations) throughout.'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, q: { w: 1, x: 0, y: 0, z: 0 } },
      { time: 2, q: { w: HALF, x: 0, y: 0, z: HALF } },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 2,
  },
  view: { antipodes: true },
  views: ['stage', 'sphere'],
  steps: [
    { caption: 'A quarter turn about z: q = [cos 45°, (0, 0, sin 45°)], half the angle in the quaternion.', time: 2 },
    { caption: 'Half way the quaternion has moved half way along its arc on S³.', time: 1 },
    { caption: 'q and −q are the same orientation: the S³ view shows both, antipodes.', time: 2 },
  ],
  task: {
    prompt: 'Give key 2 the quaternion −q (all four signs flipped) in the keyframe editor. Does the body move? Where does the key go on S³?',
    check(state) {
      const key = state.scene.keyframes[1];
      if (!key) return { done: false, feedback: 'The scene needs a second keyframe; open the lesson again to get it back.' };
      const q = key.q;
      const flipped = [q.w + HALF, q.x, q.y, q.z + HALF].every((d) => Math.abs(d) <= TYPED_TOLERANCE);
      if (flipped) {
        return {
          done: true,
          feedback: `Key 2 is now ${textQuat(q)} = −q. The rotation q v q̄ is unchanged (the two signs cancel), so the body and the rig stay where they were; on S³ the key jumped to the opposite point.`,
        };
      }
      const rotated = rotate(q, { x: 1, y: 0, z: 0 });
      return {
        done: false,
        feedback: `Key 2 is ${textQuat(q)} and sends x to (${fmt(rotated.x)}, ${fmt(rotated.y)}, ${fmt(rotated.z)}). Enter (−0.7071, 0, 0, −0.7071).`,
      };
    },
  },
  widget: trapWidget,
};
