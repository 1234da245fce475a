// Lesson 1: keyframes and tweening. The lecture's bouncing ball (a PositionInterpolator) is
// drawn here as a small graph that follows the playhead; its OrientationInterpolator (a
// quarter turn about −y) is the preset the 3D views play.
import { angleBetween } from '../math';
import { orientationAt } from '../model/sampling';
import type { AppState } from '../model/store';
import { el, setText } from '../dom/el';
import { fmt } from '../text/format';
import { math, p, type Lesson, type LessonWidget } from './types';

/** The lecture's PositionInterpolator: key [0 0.5 1], y 0.5 → 2.5 → 0.5 (x = 0, z = 0). */
export const BOUNCE_KEYS = [0, 0.5, 1] as const;
export const BOUNCE_Y = [0.5, 2.5, 0.5] as const;

/** The ball's height at `time`: linear between keys, held outside them, as a VRML player does. */
export function bounceY(time: number): number {
  if (time <= BOUNCE_KEYS[0]) return BOUNCE_Y[0];
  for (let i = 1; i < BOUNCE_KEYS.length; i++) {
    const t1 = BOUNCE_KEYS[i]!;
    if (time <= t1) {
      const t0 = BOUNCE_KEYS[i - 1]!;
      const u = (time - t0) / (t1 - t0);
      return BOUNCE_Y[i - 1]! + (BOUNCE_Y[i]! - BOUNCE_Y[i - 1]!) * u;
    }
  }
  return BOUNCE_Y[BOUNCE_Y.length - 1]!;
}

/** How close to the top of the bounce (t = 0.5 s) the playhead must be: a scrubber step or two. */
const TOP_TOLERANCE_S = 0.02;

const SVG = 'http://www.w3.org/2000/svg';
const W = 260;
const H = 120;
const PAD = 22;
const Y_MAX = 3;

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG, tag);
  for (const [name, value] of Object.entries(attrs)) node.setAttribute(name, String(value));
  return node;
}

const px = (t: number) => PAD + t * (W - 2 * PAD);
const py = (y: number) => H - PAD - (y / Y_MAX) * (H - 2 * PAD);

function bounceWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const graph = svg('svg', { viewBox: `0 0 ${W} ${H}`, width: '100%', role: 'img', 'aria-labelledby': 'bounce-caption' });
  graph.append(
    svg('line', { x1: PAD, y1: py(0), x2: W - PAD, y2: py(0), class: 'bounce-axis' }),
    svg('line', { x1: PAD, y1: py(0), x2: PAD, y2: py(Y_MAX), class: 'bounce-axis' }),
    svg('polyline', { points: BOUNCE_KEYS.map((t, i) => `${px(t)},${py(BOUNCE_Y[i]!)}`).join(' '), class: 'bounce-path' }),
    ...BOUNCE_KEYS.map((t, i) => svg('rect', { x: px(t) - 4, y: py(BOUNCE_Y[i]!) - 4, width: 8, height: 8, class: 'bounce-key' })),
  );
  const playhead = svg('line', { y1: py(0), y2: py(Y_MAX), class: 'bounce-playhead' });
  const ball = svg('circle', { r: 7, class: 'bounce-ball' });
  const label = (x: number, y: number, text: string, anchor = 'middle') => {
    const t = svg('text', { x, y, 'text-anchor': anchor, class: 'bounce-label' });
    t.textContent = text;
    return t;
  };
  graph.append(playhead, ball, label(px(0), H - 4, '0 s'), label(px(0.5), H - 4, '0.5 s'), label(px(1), H - 4, '1 s'), label(PAD - 4, py(2.5) + 4, '2.5', 'end'), label(PAD - 4, py(0.5) + 4, '0.5', 'end'));
  const caption = el('figcaption');
  caption.id = 'bounce-caption';
  element.append(graph, caption);
  let shown = NaN;
  return {
    element,
    update(state: AppState) {
      if (state.time === shown) return;
      shown = state.time;
      const y = bounceY(state.time);
      const t = Math.min(1, Math.max(0, state.time));
      playhead.setAttribute('x1', String(px(t)));
      playhead.setAttribute('x2', String(px(t)));
      ball.setAttribute('cx', String(px(t)));
      ball.setAttribute('cy', String(py(y)));
      setText(caption, `The ball's PositionInterpolator at t = ${fmt(state.time)} s: y = ${fmt(y)} (keys shown as squares).`);
    },
  };
}

export const tweening: Lesson = {
  id: 'tweening',
  title: 'Keyframes and tweening',
  short: 'Tween',
  text: [
    p('An animator sets a few key poses; the computer fills in every frame between them. Filling in is called tweening ("in between"), and it is interpolation: a key is a time and a value, and the value at any other time is computed from the keys around it.'),
    p('The lecture\'s bouncing ball is a PositionInterpolator with keys at $0$, $0.5$ and $1$ s and heights $0.5 \\to 2.5 \\to 0.5$. Between two keys $t_0 < t < t_1$ the value is blended linearly:'),
    math('u = \\frac{t - t_0}{t_1 - t_0}, \\qquad y(t) = (1-u)\\,y_0 + u\\,y_1'),
    p('Positions blend easily. Orientations are harder: the lecture\'s OrientationInterpolator turns the body from no rotation to a quarter turn about $-y$ (keyValue $0\\ {-1}\\ 0\\ 1.570796$), and "in between" must again be a rotation. The views play those two keys; here both methods agree, because the turn is about one fixed axis.'),
  ],
  preset: {
    order: 'YXZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 1, euler: [-90, 0, 0] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 0,
  },
  views: ['stage', 'plots'],
  steps: [
    { caption: 'Two keys: at 0 s the body has no rotation, at 1 s it has turned 90° about −y.', time: 0 },
    { caption: 'At 0.5 s, in between: the ball is at its highest key, the body has turned half way, 45°.', time: 0.5 },
    { caption: 'At 1 s the second key is reached; nothing between the keys was stored, all of it was tweened.', time: 1 },
  ],
  task: {
    prompt: 'Move the playhead to the moment the ball is at the top of its bounce. How far has the body turned there?',
    check(state) {
      const turned = angleBetween(state.scene.keyframes[0]!.q, orientationAt(state.scene, 'slerp', state.time)) / (Math.PI / 180);
      if (Math.abs(state.time - 0.5) <= TOP_TOLERANCE_S) {
        return {
          done: true,
          feedback: `At t = ${fmt(state.time)} s the ball is at y = ${fmt(bounceY(state.time))} and the body has turned ${fmt(turned, 1)}°, about half of the 90°. Neither value is stored: both were tweened from the keys.`,
        };
      }
      const y = bounceY(state.time);
      const where = state.time < 0.5 ? 'still rising' : 'falling again';
      return { done: false, feedback: `At t = ${fmt(state.time)} s the ball is at y = ${fmt(y)}, ${where}. Scrub the timeline until it reaches the top.` };
    },
  },
  widget: bounceWidget,
};
