// Lesson 1: keyframes and tweening (lecture slides 7–10). A VRML key is a fraction of a
// TimeSensor's cycle; the lecture's bouncing ball (a PositionInterpolator) is drawn as a small
// graph that follows the playhead, its OrientationInterpolator (a quarter turn about −y, an
// axis-angle keyValue the slide calls a quaternion) is the preset the 3D views play.
import { t } from '../i18n';
import { el, setText, svg } from '../dom/el';
import type { AppState } from '../model/store';
import { fmt } from '../text/format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** The lecture's PositionInterpolator: key [0 0.5 1], keyValue [0 0 .5, 0 2 .5, 0 0 .5]: y 0 → 2 → 0. */
export const BOUNCE_KEYS = [0, 0.5, 1] as const;
export const BOUNCE_Y = [0, 2, 0] as const;
/** The OrientationInterpolator's second key: a quarter turn (1.570796 rad) about −y. */
export const TURN_DEG = 90;

/** The ball's height at cycle fraction f: linear between keys, held outside them, as a VRML player does. */
export function bounceY(fraction: number): number {
  if (fraction <= BOUNCE_KEYS[0]) return BOUNCE_Y[0];
  for (let i = 1; i < BOUNCE_KEYS.length; i++) {
    const f1 = BOUNCE_KEYS[i]!;
    if (fraction <= f1) {
      const f0 = BOUNCE_KEYS[i - 1]!;
      const u = (fraction - f0) / (f1 - f0);
      return BOUNCE_Y[i - 1]! + (BOUNCE_Y[i]! - BOUNCE_Y[i - 1]!) * u;
    }
  }
  return BOUNCE_Y[BOUNCE_Y.length - 1]!;
}

/** A looping TimeSensor's fraction_changed at time t (started at 0): (t mod T) / T. */
export function cycleFraction(seconds: number, cycleInterval: number): number {
  return (seconds % cycleInterval) / cycleInterval;
}

const W = 300;
const H = 142;
const PAD_L = 40;
const PAD_R = 12;
const PAD_T = 10;
const PAD_B = 40;
const Y_MAX = 2.5;

const px = (f: number) => PAD_L + f * (W - PAD_L - PAD_R);
const py = (y: number) => H - PAD_B - (y / Y_MAX) * (H - PAD_T - PAD_B);

function bounceWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const caption = el('figcaption');
  caption.id = 'bounce-caption';
  const graph = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const label = (x: number, y: number, text: string, anchor = 'middle') => {
    const node = svg('text', { x, y, 'text-anchor': anchor, class: 'svg-label' });
    node.textContent = text;
    return node;
  };
  graph.append(
    svg('line', { x1: PAD_L, y1: py(0), x2: W - PAD_R, y2: py(0), class: 'svg-axis' }),
    svg('line', { x1: PAD_L, y1: py(0), x2: PAD_L, y2: py(Y_MAX), class: 'svg-axis' }),
    svg('polyline', { points: BOUNCE_KEYS.map((f, i) => `${px(f)},${py(BOUNCE_Y[i]!)}`).join(' '), class: 'svg-path' }),
    ...BOUNCE_KEYS.map((f, i) => svg('rect', { x: px(f) - 4, y: py(BOUNCE_Y[i]!) - 4, width: 8, height: 8, class: 'svg-key' })),
    label(px(0), H - 22, '0'), label(px(0.5), H - 22, fmt(0.5, 1)), label(px(1), H - 22, '1'),
    label(px(0.5), H - 2, t('figure.bounce.axis')),
    label(PAD_L - 12, py(2) + 4, '2', 'end'), label(PAD_L - 12, py(0) + 4, '0', 'end'), label(PAD_L - 12, py(2.5) - 2, 'y', 'end'),
  );
  const playhead = svg('line', { y1: py(0), y2: py(Y_MAX), class: 'svg-playhead' });
  const ball = svg('circle', { r: 7, class: 'svg-ball' });
  graph.append(playhead, ball);
  element.append(graph, caption);
  let shown = NaN;
  return {
    element,
    update(state: AppState) {
      if (state.time === shown) return;
      shown = state.time;
      const f = Math.min(1, Math.max(0, state.time));
      const y = bounceY(f);
      playhead.setAttribute('x1', String(px(f)));
      playhead.setAttribute('x2', String(px(f)));
      ball.setAttribute('cx', String(px(f)));
      ball.setAttribute('cy', String(py(y)));
      setText(caption, t('figure.bounce.caption', { fraction: fmt(f), y: fmt(y), turned: fmt(TURN_DEG * f, 1) }));
    },
  };
}

/** What documents/tweening.md places by name: its figures, with what each holds back (its task is a template there). */
export const tweeningParts: LessonParts = {
  figures: {
    'euler-bounce': figure(bounceWidget, ['interpolation']),
  },
};
