// Lesson 10: several keyframes. Piecewise SLERP changes its angular velocity abruptly at every
// interior key; SQUAD passes through the same keys with a smooth one.
import { angularVelocity, type Method, type Vec3 } from '../math';
import { orientationAt } from '../model/sampling';
import type { Scene } from '../model/scene';
import type { AppState } from '../model/store';
import { el } from '../dom/el';
import { fmt } from '../text/format';
import { DEGREE } from './format';
import { math, p, type Lesson, type LessonWidget } from './types';

/** Half-width of the finite difference around a key, as a fraction of the shorter segment. */
const PROBE_FRACTION = 1e-4;
/** A jump in angular velocity below this (degrees per second) is no kink one could see. */
export const SMOOTH_DEG_PER_S = 1;

const length = (v: Vec3) => Math.hypot(v.x, v.y, v.z);

/** |ω after − ω before| at interior key i (degrees per second), from one-sided differences. */
export function velocityJump(scene: Scene, method: Method, i: number): number {
  const keys = scene.keyframes;
  const t = keys[i]!.time;
  const h = PROBE_FRACTION * Math.min(t - keys[i - 1]!.time, keys[i + 1]!.time - t);
  const before = angularVelocity(orientationAt(scene, method, t - h), orientationAt(scene, method, t), h);
  const after = angularVelocity(orientationAt(scene, method, t), orientationAt(scene, method, t + h), h);
  return length({ x: after.x - before.x, y: after.y - before.y, z: after.z - before.z }) / DEGREE;
}

function interior(scene: Scene): number[] {
  return scene.keyframes.map((_, i) => i).slice(1, -1);
}

function jumpTable(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const table = el('table', 'lesson-table');
  const caption = el('caption', undefined, 'Jump in angular velocity at each interior key (degrees per second)');
  const head = el('tr');
  head.append(...['Key', 'Time', 'SLERP', 'SQUAD'].map((t) => {
    const th = el('th', undefined, t);
    th.scope = 'col';
    return th;
  }));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  table.append(caption, thead, body);
  element.append(table);
  let shown: Scene | null = null;
  return {
    element,
    update(state: AppState) {
      if (state.scene === shown) return;
      shown = state.scene;
      const scene = state.scene;
      const rows = interior(scene).map((i) => {
        const row = el('tr');
        const name = el('th', undefined, String(i + 1));
        name.scope = 'row';
        row.append(name, el('td', undefined, `${fmt(scene.keyframes[i]!.time)} s`), el('td', undefined, fmt(velocityJump(scene, 'slerp', i), 1)), el('td', undefined, fmt(velocityJump(scene, 'squad', i), 1)));
        return row;
      });
      body.replaceChildren(...rows);
      if (rows.length === 0) {
        const row = el('tr');
        const cell = el('td', undefined, 'Two keys have no interior key: add one.');
        cell.colSpan = 4;
        row.append(cell);
        body.append(row);
      }
    },
  };
}

export const severalKeys: Lesson = {
  id: 'several-keys',
  title: 'Several keyframes: SLERP against SQUAD',
  short: 'SQUAD',
  text: [
    p('With more than two keys, SLERP runs key to key, one great-circle arc after another. Each arc has its own constant angular velocity, so at every interior key the velocity jumps: the body changes direction and speed at once. Positions tweened linearly have the same corners; there, splines smooth them.'),
    p('SQUAD is the spline of $S^3$. Between keys $q_i$ and $q_{i+1}$ it blends two SLERPs, towards inner control points $s_i$ chosen from the neighbouring keys so that the curve arrives and leaves each key with the same angular velocity:'),
    math('\\operatorname{squad}(u) = \\operatorname{slerp}\\big(\\operatorname{slerp}(q_i, q_{i+1}; u),\\ \\operatorname{slerp}(s_i, s_{i+1}; u);\\ 2u(1-u)\\big)'),
    p('The price: SQUAD is no longer the shortest path between two keys. Here the keys are spaced unevenly in time, as VRML keys often are; this lab scales the control points by the segment durations so the speed stays continuous anyway. Watch the angular-speed plot: SLERP steps, SQUAD bends.'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 1, euler: [80, 0, 0] },
      { time: 3, euler: [80, 60, 0] },
      { time: 4, euler: [0, 60, 90] },
    ],
    compare: ['slerp', 'squad'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['plots', 'stage'],
  steps: [
    { caption: 'Four keys, unevenly spaced: violet is piecewise SLERP, cyan is SQUAD.', time: 0 },
    { caption: 'At key 2 SLERP turns a corner: its angular speed jumps.', time: 1 },
    { caption: 'At key 3 again; SQUAD passes through the same keys with a smooth curve.', time: 3 },
  ],
  task: {
    prompt: 'Make piecewise SLERP as smooth as SQUAD: change the keys so that its angular velocity jumps by less than 1°/s at every interior key.',
    check(state) {
      const { scene } = state;
      const keys = interior(scene);
      if (keys.length === 0) return { done: false, feedback: 'With two keys there is no interior key to be smooth at; add a key in between.' };
      const jumps = keys.map((i) => ({ i, jump: velocityJump(scene, 'slerp', i) }));
      const worst = jumps.reduce((a, b) => (b.jump > a.jump ? b : a));
      if (worst.jump < SMOOTH_DEG_PER_S) {
        return {
          done: true,
          feedback: `No corner left: the largest jump is ${fmt(worst.jump, 2)}°/s. That needs every key on one great circle, met at one constant speed; SQUAD gets smoothness without that restriction.`,
        };
      }
      return {
        done: false,
        feedback: `At key ${worst.i + 1} SLERP's angular velocity jumps by ${fmt(worst.jump, 1)}°/s. Smooth needs every key on one axis, reached at one speed: for example each key's Euler angles (30° × its time, 0°, 0°).`,
      };
    },
  },
  widget: jumpTable,
};
