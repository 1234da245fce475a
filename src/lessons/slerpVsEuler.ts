// Lesson 9: SLERP against Euler-angle interpolation on the same keys: the geodesic at constant
// angular speed against the detour at uneven speed, and the long way round.
import { angleBetween, dot, type Method } from '../math';
import { orientationAt } from '../model/sampling';
import type { Scene, SlerpPath } from '../model/scene';
import type { AppState } from '../model/store';
import { el } from '../dom/el';
import { fmt } from '../text/format';
import { DEGREE } from './format';
import { math, p, type Lesson, type LessonWidget, type WidgetContext } from './types';

/** Samples per segment for path length and speed: enough for 0.1° accuracy on these turns. */
const SAMPLES = 240;

export interface SegmentStats {
  /** Total angle turned along the way, degrees. */
  readonly turned: number;
  readonly minSpeed: number;
  readonly maxSpeed: number;
}

/** How far, and how evenly, a method turns between keys i and i + 1 (degrees, degrees per second). */
export function segmentStats(scene: Scene, method: Method, i: number): SegmentStats {
  const a = scene.keyframes[i]!;
  const b = scene.keyframes[i + 1]!;
  const dt = (b.time - a.time) / SAMPLES;
  let turned = 0;
  let minSpeed = Infinity;
  let maxSpeed = 0;
  let previous = orientationAt(scene, method, a.time);
  for (let s = 1; s <= SAMPLES; s++) {
    const q = orientationAt(scene, method, a.time + s * dt);
    const step = angleBetween(previous, q) / DEGREE;
    turned += step;
    minSpeed = Math.min(minSpeed, step / dt);
    maxSpeed = Math.max(maxSpeed, step / dt);
    previous = q;
  }
  return { turned, minSpeed, maxSpeed };
}

/** The first pair of neighbouring keys whose quaternions lie on opposite sides (a·b < 0), or −1. */
export function firstOppositePair(scene: Scene): number {
  for (let i = 0; i + 1 < scene.keyframes.length; i++) {
    if (dot(scene.keyframes[i]!.q, scene.keyframes[i + 1]!.q) < 0) return i;
  }
  return -1;
}

function comparisonWidget(context: WidgetContext): LessonWidget {
  const element = el('div', 'lesson-figure');
  const group = el('fieldset', 'lesson-choice');
  group.append(el('legend', undefined, 'SLERP path'));
  const radios = (['shortest', 'direct'] as const).map((path) => {
    const label = el('label');
    const input = el('input');
    input.type = 'radio';
    input.name = 'lesson-slerp-path';
    input.value = path;
    input.addEventListener('change', () => {
      if (input.checked) context.commands.setSlerpPath(path);
    });
    label.append(input, document.createTextNode(path === 'shortest' ? ' shortest (flip b when a·b < 0)' : ' direct (the formula as written)'));
    group.append(label);
    return input;
  });
  const table = el('table', 'lesson-table');
  const caption = el('caption', undefined, 'Each segment, both ways (angles in degrees, speeds in degrees per second)');
  const head = el('tr');
  head.append(...['Keys', 'Euler turns', 'Euler speed', 'SLERP turns', 'SLERP speed'].map((t) => {
    const th = el('th', undefined, t);
    th.scope = 'col';
    return th;
  }));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  table.append(caption, thead, body);
  element.append(group, table);
  let shown: Scene | null = null;
  let shownPath: SlerpPath | null = null;
  return {
    element,
    update(state: AppState) {
      const { scene } = state;
      if (scene.slerpPath !== shownPath) {
        shownPath = scene.slerpPath;
        for (const radio of radios) radio.checked = radio.value === scene.slerpPath;
      }
      if (scene === shown) return;
      shown = scene;
      const rows = scene.keyframes.slice(1).map((_, i) => {
        const euler = segmentStats(scene, 'euler', i);
        const slerp = segmentStats(scene, 'slerp', i);
        const row = el('tr');
        const name = el('th', undefined, `${i + 1}→${i + 2}`);
        name.scope = 'row';
        const speed = (s: SegmentStats) => (s.maxSpeed - s.minSpeed < 0.05 ? fmt(s.maxSpeed, 1) : `${fmt(s.minSpeed, 1)}–${fmt(s.maxSpeed, 1)}`);
        row.append(name, el('td', undefined, fmt(euler.turned, 1)), el('td', undefined, speed(euler)), el('td', undefined, fmt(slerp.turned, 1)), el('td', undefined, speed(slerp)));
        return row;
      });
      body.replaceChildren(...rows);
    },
  };
}

export const slerpVsEuler: Lesson = {
  id: 'slerp-vs-euler',
  title: 'SLERP against Euler interpolation',
  short: 'SLERP',
  text: [
    p('The obvious way to tween two orientations is to tween their Euler angles, each linearly. The body does arrive at the right key, but on the way it follows whatever path the three rings trace: usually a detour, at a speed that rises and falls, and near gimbal lock a wild one.'),
    p('SLERP walks the great circle between the two unit quaternions: the geodesic on $S^3$, which is a turn about one fixed axis at constant angular speed. With $\\cos\\varphi = q_0 \\cdot q_1$:'),
    math('\\operatorname{slerp}(q_0, q_1; u) = \\frac{\\sin (1-u)\\varphi}{\\sin\\varphi}\\,q_0 + \\frac{\\sin u\\varphi}{\\sin\\varphi}\\,q_1 = q_0\\,(q_0^{-1} q_1)^u'),
    p('One catch: $q_1$ and $-q_1$ are the same orientation, but on $S^3$ one of them is nearer. If $q_0 \\cdot q_1 < 0$ the formula as written takes the long arc, a turn of $360° - \\theta$ instead of $\\theta$. Players (VRML, X3D, glTF) flip $q_1$ first: the "shortest" path. Euler angles have their own long way: from $c = 160°$ to $c = -160°$ they turn $320°$ backwards, where $40°$ forwards would do (keys 2 and 3 below).'),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 2, euler: [100, 50, 160] },
      { time: 4, euler: [100, 50, -160] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['stage', 'plots'],
  steps: [
    { caption: 'Same keys, two methods: orange interpolates Euler angles, violet is SLERP.', time: 0 },
    { caption: 'Half way to key 2: SLERP is on the geodesic; the Euler body is off on a detour.', time: 1 },
    { caption: 'Keys 2 → 3: the Euler angle c runs from 160° down to −160°, the long way round; SLERP turns 40°.', time: 3 },
  ],
  task: {
    prompt: 'Make SLERP take the long way: switch its path to "direct" (below, or in the method picker) with two neighbouring keys whose quaternions have a negative dot product.',
    check(state) {
      const { scene } = state;
      const pair = firstOppositePair(scene);
      if (scene.slerpPath === 'direct' && pair >= 0) {
        const a = scene.keyframes[pair]!.q;
        const b = scene.keyframes[pair + 1]!.q;
        const short = angleBetween(a, b) / DEGREE;
        return {
          done: true,
          feedback: `Keys ${pair + 1} and ${pair + 2} have q·q = ${fmt(dot(a, b), 3)} < 0, so the direct formula turns ${fmt(360 - short, 1)}° where ${fmt(short, 1)}° would do: the long way round. "Shortest" flips the sign first, as every player does.`,
        };
      }
      if (scene.slerpPath !== 'direct') {
        return { done: false, feedback: 'SLERP is on its "shortest" path: whatever the signs of the keys, it flips one so the arc is the short one. Switch the path to "direct".' };
      }
      return { done: false, feedback: 'The path is "direct", but every pair of neighbouring keys has a positive dot product, so the arc is already short. Give a key its −q, or an angle past 180°.' };
    },
  },
  widget: comparisonWidget,
};
