// Lesson 8: the 4D sphere and geodesics. Unit quaternions live on S³; the S³ view projects
// them stereographically from −1, which keeps circles circles but stretches the far side.
import type { AppState } from '../model/store';
import type { Scene } from '../model/scene';
import { el, setText } from '../dom/el';
import { fmt } from '../text/format';
import { list, math, p, type Lesson, type LessonWidget } from './types';

/** Distance from the origin of q's stereographic image from −1: |v| / (1 + w) = tan(θ/4). */
export function stereographicRadius(q: { w: number; x: number; y: number; z: number }): number {
  const v = Math.hypot(q.x, q.y, q.z);
  return 1 + q.w <= 0 ? Infinity : v / (1 + q.w);
}

function radiusTable(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const table = el('table', 'lesson-table');
  const caption = el('caption', undefined, 'Where each key lands in the stereographic view');
  const head = el('tr');
  const cols = ['Key', 'w', 'Radius |v|/(1+w)', 'Unit ball'].map((t) => {
    const th = el('th', undefined, t);
    th.scope = 'col';
    return th;
  });
  head.append(...cols);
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
      body.replaceChildren(
        ...state.scene.keyframes.map((k, i) => {
          const row = el('tr');
          const name = el('th', undefined, String(i + 1));
          name.scope = 'row';
          const r = stereographicRadius(k.q);
          row.append(name, el('td', undefined, fmt(k.q.w, 3)), el('td', undefined, Number.isFinite(r) ? fmt(r, 3) : '∞'), el('td', undefined, r <= 1 ? 'inside' : 'outside'));
          return row;
        }),
      );
    },
  };
}

export const sphere: Lesson = {
  id: 'sphere',
  title: 'The 4D sphere and geodesics',
  short: 'S³',
  text: [
    p('Unit quaternions satisfy $w^2 + x^2 + y^2 + z^2 = 1$: they are the points of a sphere in four dimensions, $S^3$. It has three degrees of freedom, like orientations, and every orientation appears on it twice, as $q$ and $-q$.'),
    p('The shortest path between two points on a sphere runs along a great circle, the intersection with a plane through the centre: a geodesic. Interpolating orientations along geodesics of $S^3$ turns at a constant rate about one axis; that is SLERP, lesson 9.'),
    p('Four dimensions do not fit on a screen, so the S³ view projects. Stereographic projection from $-1$ sends $q = [w, v]$ to'),
    math('q \\mapsto \\frac{v}{1 + w}, \\qquad |{\\textstyle\\frac{v}{1+w}}| = \\tan\\frac{\\theta}{4}'),
    list(
      'The identity sits at the origin; the hemisphere $w > 0$ (turns under 180°) fills the unit ball, $w < 0$ lies outside, and $-1$ itself goes to infinity.',
      'Great circles come out as circles or straight lines; those through $\\pm 1$ (turns about one axis from rest) are straight lines through the origin.',
      'Lengths are not kept: the far side is stretched without bound. The w ≥ 0 ball view instead shows $\\pm q$ folded into one hemisphere, at the price of a jump where a path crosses $w = 0$.',
    ),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 2, euler: [0, 0, 150] },
      { time: 4, euler: [120, 30, 20] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  view: { antipodes: true },
  views: ['sphere', 'stage'],
  steps: [
    { caption: 'The identity is the centre of the projection; key 2, a turn about z, lies on a straight line through it.', time: 0 },
    { caption: 'SLERP follows a great circle: a straight line or a circle in the projection.', time: 2 },
    { caption: 'The Euler path (orange) leaves the great circle; the −q antipodes mirror every point through the far side.', time: 3 },
  ],
  task: {
    prompt: 'Make a keyframe land outside the unit ball of the stereographic view (w < 0). What turn does that take?',
    check(state) {
      const index = state.scene.keyframes.findIndex((k) => k.q.w < 0);
      if (index < 0) {
        const largest = Math.max(...state.scene.keyframes.map((k) => stereographicRadius(k.q)));
        return { done: false, feedback: `Every key has w ≥ 0, so all lie in the unit ball (largest radius ${fmt(largest, 3)}). w < 0 means a half angle above 90°: a turn past 180°, or simply −q.` };
      }
      const q = state.scene.keyframes[index]!.q;
      return {
        done: true,
        feedback: `Key ${index + 1} has w = ${fmt(q.w, 3)} < 0 and lands at radius ${fmt(stereographicRadius(q), 3)}, outside the ball: its half angle is past 90°. The same orientation also sits inside, at its antipode −q.`,
      };
    },
  },
  widget: radiusTable,
};
