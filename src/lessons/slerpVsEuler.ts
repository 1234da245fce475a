// Lesson 12: SLERP, derived the lecture's way (slides 31–32): q(u) = α(u) q₀ + β(u) q₁ on the
// unit sphere at constant speed, with live α(u), β(u) curves; slide 32's intermediate slip
// (the correct step is β² sin²φ = sin² uφ); both forms of the formula take the long arc when
// q₀·q₁ < 0; and the Euler-angle detour on the same keys.
import { angleBetween, dot, type Method } from '../math';
import { t } from '../i18n';
import { el, setText, svg } from '../dom/el';
import { orientationAt } from '../model/sampling';
import type { Scene, SlerpPath } from '../model/scene';
import type { AppState } from '../model/store';
import { fmt } from '../text/format';
import { deg } from './format';
import { sceneTable } from './widgets';
import { figure, type LessonParts, type LessonWidget, type WidgetContext } from './types';
import { arcSliceWidget } from './figures/arcSlice';

/** Samples per segment for path length and speed: enough for 0.1° accuracy on these turns. */
const SAMPLES = 240;

/** The lecture's weights: α(u) = sin((1−u)φ)/sin φ, β(u) = sin(uφ)/sin φ (φ in radians, 0 < φ < π). */
export function slerpWeights(phi: number, u: number): { alpha: number; beta: number } {
  const s = Math.sin(phi);
  return { alpha: Math.sin((1 - u) * phi) / s, beta: Math.sin(u * phi) / s };
}

/** Slide 32's intermediate equation as printed, β² cos²φ + β cos φ (1 − 2 cos uφ) − 1: not 0 at the true β. */
export function lectureQuadratic(phi: number, u: number, beta: number): number {
  const c = Math.cos(phi);
  return beta * beta * c * c + beta * c * (1 - 2 * Math.cos(u * phi)) - 1;
}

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
    const step = deg(angleBetween(previous, q));
    turned += step;
    minSpeed = Math.min(minSpeed, step / dt);
    maxSpeed = Math.max(maxSpeed, step / dt);
    previous = q;
  }
  return { turned, minSpeed, maxSpeed };
}

const W = 300;
const H = 150;
const PAD_L = 30;
const PAD_R = 10;
const PAD_T = 10;
const PAD_B = 26;
const Y_MAX = 1.6;
const Y_MIN = -0.2;
const STEPS = 60;

const gx = (u: number) => PAD_L + u * (W - PAD_L - PAD_R);
const gy = (v: number) => PAD_T + ((Y_MAX - v) / (Y_MAX - Y_MIN)) * (H - PAD_T - PAD_B);

/** α(u) and β(u) for keys 1 and 2 of the scene, with the playhead's u marked; and the path choice. */
function weightsWidget(context: WidgetContext): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const caption = el('figcaption');
  caption.id = 'slerp-weights-caption';
  const group = el('fieldset', 'lesson-choice');
  group.append(el('legend', undefined, t('figure.weights.legend')));
  const radios = (['shortest', 'direct'] as const).map((path) => {
    const label = el('label');
    const input = el('input');
    input.type = 'radio';
    input.name = 'lesson-slerp-path';
    input.value = path;
    input.addEventListener('change', () => {
      if (input.checked) context.commands.setSlerpPath(path);
    });
    label.append(input, document.createTextNode(` ${t(path === 'shortest' ? 'figure.weights.shortest' : 'figure.weights.direct')}`));
    group.append(label);
    return input;
  });
  const picture = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const text = (x: number, y: number, value: string, cls = 'svg-label', anchor = 'middle') => {
    const node = svg('text', { x, y, 'text-anchor': anchor, class: cls });
    node.textContent = value;
    return node;
  };
  const alphaPath = svg('polyline', { class: 'svg-curve svg-alpha' });
  const betaPath = svg('polyline', { class: 'svg-curve svg-beta' });
  const linear = svg('polyline', { points: `${gx(0)},${gy(1)} ${gx(1)},${gy(0)}`, class: 'svg-curve svg-linear' });
  const linear2 = svg('polyline', { points: `${gx(0)},${gy(0)} ${gx(1)},${gy(1)}`, class: 'svg-curve svg-linear' });
  const playhead = svg('line', { y1: gy(Y_MAX), y2: gy(Y_MIN), class: 'svg-playhead' });
  picture.append(
    svg('line', { x1: PAD_L, y1: gy(0), x2: W - PAD_R, y2: gy(0), class: 'svg-axis' }),
    svg('line', { x1: PAD_L, y1: gy(Y_MIN), x2: PAD_L, y2: gy(Y_MAX), class: 'svg-axis' }),
    svg('line', { x1: PAD_L, y1: gy(1), x2: W - PAD_R, y2: gy(1), class: 'svg-grid' }),
    linear, linear2, alphaPath, betaPath, playhead,
    text(PAD_L - 4, gy(1) + 4, '1', 'svg-label', 'end'), text(PAD_L - 4, gy(0) + 4, '0', 'svg-label', 'end'),
    text(gx(0), H - 12, '0'), text(gx(1), H - 12, '1'), text(gx(0.5), H - 2, 'u'),
    text(gx(0.06), gy(1.45), 'α(u)', 'svg-label svg-alpha-label', 'start'), text(gx(0.94), gy(1.45), 'β(u)', 'svg-label svg-beta-label', 'end'),
  );
  element.append(group, picture, caption);
  let shownScene: Scene | null = null;
  let shownTime = NaN;
  let shownPath: SlerpPath | null = null;
  return {
    element,
    update(state: AppState) {
      const { scene } = state;
      if (scene.slerpPath !== shownPath) {
        shownPath = scene.slerpPath;
        for (const radio of radios) radio.checked = radio.value === scene.slerpPath;
      }
      if (scene === shownScene && state.time === shownTime) return;
      shownScene = scene;
      shownTime = state.time;
      const [k0, k1] = scene.keyframes;
      if (!k0 || !k1) return;
      const d = dot(k0.q, k1.q);
      const flip = scene.slerpPath === 'shortest' && d < 0;
      const phi = Math.acos(Math.max(-1, Math.min(1, flip ? -d : d)));
      if (phi < 1e-6) {
        setText(caption, t('figure.weights.same'));
        return;
      }
      const points = (f: (u: number) => number) =>
        Array.from({ length: STEPS + 1 }, (_, i) => i / STEPS).map((u) => `${gx(u)},${gy(Math.max(Y_MIN, Math.min(Y_MAX, f(u))))}`).join(' ');
      alphaPath.setAttribute('points', points((u) => slerpWeights(phi, u).alpha));
      betaPath.setAttribute('points', points((u) => slerpWeights(phi, u).beta));
      const u = Math.min(1, Math.max(0, (state.time - k0.time) / (k1.time - k0.time)));
      playhead.setAttribute('x1', String(gx(u)));
      playhead.setAttribute('x2', String(gx(u)));
      const { alpha, beta } = slerpWeights(phi, u);
      setText(
        caption,
        t('figure.weights.caption', {
          phi: fmt(deg(phi), 1), path: flip ? 'flipped' : d < 0 ? 'long' : 'short', turn: fmt(2 * deg(phi), 1),
          u: fmt(u, 2), alpha: fmt(alpha, 3), beta: fmt(beta, 3), sum: fmt(alpha + beta, 3),
        }),
      );
    },
  };
}

function comparisonTable(): LessonWidget {
  const speed = (s: SegmentStats) => (s.maxSpeed - s.minSpeed < 0.05 ? fmt(s.maxSpeed, 1) : `${fmt(s.minSpeed, 1)}–${fmt(s.maxSpeed, 1)}`);
  const columns = [t('figure.keys'), ...(['Euler', 'SLERP'] as const).flatMap((method) => [t('figure.compare.turns', { method }), t('figure.compare.speed', { method })])];
  return sceneTable(t('figure.compare.caption'), columns, (scene) =>
    scene.keyframes.slice(1).map((_, i) => {
      const euler = segmentStats(scene, 'euler', i);
      const slerp = segmentStats(scene, 'slerp', i);
      return [`${i + 1}→${i + 2}`, fmt(euler.turned, 1), speed(euler), fmt(slerp.turned, 1), speed(slerp)];
    }),
  );
}

/** What documents/slerp-vs-euler.md places by name: its figures, with what each holds back (its task is a template there). */
export const slerpVsEulerParts: LessonParts = {
  figures: {
    'slerp-weights': figure(weightsWidget, ['interpolation', 'path-measures']),
    'arc-slice': figure(arcSliceWidget, ['interpolation', 'path-measures', 'quaternion']),
    'slerp-euler-table': figure(comparisonTable, ['interpolation', 'path-measures']),
  },
};
