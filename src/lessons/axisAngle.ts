// Lesson 4: Euler's theorem and axis-angle. Any orientation is one turn about one axis; the
// Rodrigues formula rotates a vector with its three terms shown for the current orientation.
import { rotate, toAxisAngle, vec3, type Vec3 } from '../math';
import type { AppState } from '../model/store';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import { fmt, texNum, texVec } from '../text/format';
import { currentQuat, DEGREE, quaternionMethod, vecNear } from './format';
import { math, p, type Lesson, type LessonWidget } from './types';
import { METHOD_LABELS } from '../text/methods';

const X = vec3(1, 0, 0);
const Y = vec3(0, 1, 0);
const Z = vec3(0, 0, 1);
/** Vectors typed to a few decimals land this close to the exact images. */
const IMAGE_TOLERANCE = 0.01;

const cross = (a: Vec3, b: Vec3): Vec3 => vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
const scale = (v: Vec3, s: number): Vec3 => vec3(v.x * s, v.y * s, v.z * s);
const add = (...vs: Vec3[]): Vec3 => vs.reduce((s, v) => vec3(s.x + v.x, s.y + v.y, s.z + v.z), vec3(0, 0, 0));

/** The three Rodrigues terms for rotating v by θ about unit n. */
export function rodriguesTerms(n: Vec3, angleRad: number, v: Vec3): [Vec3, Vec3, Vec3] {
  const c = Math.cos(angleRad);
  const dotNV = n.x * v.x + n.y * v.y + n.z * v.z;
  return [scale(v, c), scale(n, dotNV * (1 - c)), scale(cross(n, v), Math.sin(angleRad))];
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
      const tex =
        `R(x) = \\underbrace{${texVec(t1, 2)}}_{x\\cos\\theta} + \\underbrace{${texVec(t2, 2)}}_{n(n\\cdot x)(1-\\cos\\theta)}` +
        ` + \\underbrace{${texVec(t3, 2)}}_{(n\\times x)\\sin\\theta} = ${texVec(add(t1, t2, t3), 2)}`;
      const line = `${METHOD_LABELS[quaternionMethod(state)]} at t = ${fmt(state.time)} s: one turn of ${fmt(angle / DEGREE, 1)}° about n = (${fmt(axis.x)}, ${fmt(axis.y)}, ${fmt(axis.z)}). Where x = (1, 0, 0) goes:`;
      if (line === shown) return;
      shown = line;
      setText(readout, line);
      formula.set(`\\theta = ${texNum(angle / DEGREE, 1)}^\\circ:\\quad ${tex}`);
    },
  };
}

export const axisAngle: Lesson = {
  id: 'axis-angle',
  title: "Euler's theorem and axis-angle",
  short: 'Axis',
  text: [
    p('Euler proved that every rigid motion that keeps one point fixed is a single rotation about a single axis through that point. However many turns an orientation was built from, one unit axis $n$ and one angle $\\theta$ describe it: four numbers with one constraint, $|n| = 1$.'),
    p('Rotating a vector $v$ by $\\theta$ about $n$: the part along $n$ stays, the part across $n$ turns in its plane. Written out, that is the Rodrigues formula, three terms:'),
    math('R(v) = v\\cos\\theta + n\\,(n\\cdot v)(1-\\cos\\theta) + (n\\times v)\\sin\\theta'),
    p('Below, the formula is evaluated for the orientation at the playhead, applied to $x = (1, 0, 0)$. Key 2 is built from two Euler turns of 90°, yet it is one turn of 120° about a diagonal.'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 2, euler: [90, 0, 90] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 2,
  },
  views: ['stage', 'sphere'],
  steps: [
    { caption: 'Key 2 is two Euler turns: 90° about x, then 90° about the new z.', time: 2 },
    { caption: 'SLERP turns about one fixed axis all the way; the Euler path does not.', time: 1 },
    { caption: 'Euler\'s theorem: the end result is one turn of 120° about the diagonal (1, −1, 1)/√3.', time: 2 },
  ],
  task: {
    prompt: 'Give key 2 the orientation that sends x to y, y to z and z to x (with Euler angles or an axis and an angle). Which single axis and angle is it?',
    check(state) {
      const key = state.scene.keyframes[1];
      if (!key) return { done: false, feedback: 'The scene needs a second keyframe; open the lesson again to get it back.' };
      const ix = rotate(key.q, X);
      const iy = rotate(key.q, Y);
      if (vecNear(ix, Y, IMAGE_TOLERANCE) && vecNear(iy, Z, IMAGE_TOLERANCE)) {
        const { axis, angle } = toAxisAngle(key.q);
        return {
          done: true,
          feedback: `Key 2 is one turn of ${fmt(angle / DEGREE, 1)}° about (${fmt(axis.x)}, ${fmt(axis.y)}, ${fmt(axis.z)}), the diagonal (1, 1, 1)/√3: the three axes swap round it, like the faces of a die turned about a corner.`,
        };
      }
      const f = (v: Vec3) => `(${fmt(v.x)}, ${fmt(v.y)}, ${fmt(v.z)})`;
      return { done: false, feedback: `Key 2 sends x to ${f(ix)} and y to ${f(iy)}; the task wants x → y = (0, 1, 0) and y → z = (0, 0, 1).` };
    },
  },
  widget: rodriguesWidget,
};
