// Lesson 12: SLERP, derived the lecture's way (slides 31–32): q(u) = α(u) q₀ + β(u) q₁ on the
// unit sphere at constant speed, with live α(u), β(u) curves; slide 32's intermediate slip
// (the correct step is β² sin²φ = sin² uφ); both forms of the formula take the long arc when
// q₀·q₁ < 0; and the Euler-angle detour on the same keys.
import { angleBetween, dot, fromAxisAngle, negate, vec3, type Method, type Quat } from '../math';
import { el, setText, svg } from '../dom/el';
import { orientationAt } from '../model/sampling';
import type { Scene, SlerpPath } from '../model/scene';
import type { AppState } from '../model/store';
import { fmt } from '../text/format';
import { deg, directArcScene, length, numberField, quatText, rad, scale } from './format';
import { distinctMistakes } from './judge';
import type { Random } from './random';
import { sceneTable } from './widgets';
import { figure, math, p, type Challenge, type LessonParts, type LessonWidget, type WidgetContext } from './types';
import { arcSliceWidget } from './figures/arcSlice';
import { headlineChallenge } from './traps/headline';
import { byRound } from './traps/rounds';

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

const AXES = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 1, 0), vec3(0, 1, 1), vec3(1, 0, -1)];
const FRACTIONS = [0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8] as const;

function unitAxis(random: Random) {
  const raw = random.pick(AXES);
  return scale(raw, 1 / length(raw));
}

function slerpChallenge(random: Random): Challenge {
  let q0: Quat;
  let q1: Quat;
  let phi: number;
  // A clear angle on S³, not close to 0°, 90° or 180°, where the weights are hard to tell apart.
  do {
    q0 = fromAxisAngle(unitAxis(random), rad(random.int(2, 12) * 10));
    q1 = fromAxisAngle(unitAxis(random), rad(random.int(6, 17) * 10));
    if (random.next() < 0.5) q1 = negate(q1);
    phi = Math.acos(Math.max(-1, Math.min(1, dot(q0, q1))));
  } while (deg(phi) < 25 || deg(phi) > 155 || Math.abs(deg(phi) - 90) < 8);
  const u = random.pick(FRACTIONS);
  const { alpha, beta } = slerpWeights(phi, u);
  const turned = 2 * deg(phi);
  const long = dot(q0, q1) < 0;
  const flipped = Math.PI - phi;
  const short = slerpWeights(flipped, u);
  const mistakes = [
    { answer: { alpha: 1 - u, beta: u, turned }, feedback: 'Those are the weights of a straight blend (LERP): its points leave the unit sphere. Keeping ‖q(u)‖ = 1 and the angle uφ from q₀ gives sines.' },
    { answer: { alpha, beta, turned: deg(phi) }, feedback: 'The weights are right. φ is the arc on S³; the body turns twice that, because a quaternion holds the half angle.' },
    ...(long
      ? [
          { answer: { alpha: short.alpha, beta: short.beta, turned: 2 * deg(flipped) }, feedback: 'You took the short way round, with −q₁. The question is about the formula as written, with q₀·q₁ < 0: it takes the long arc.' },
          { answer: { alpha, beta, turned: 2 * deg(flipped) }, feedback: 'The weights are right, but with q₀·q₁ < 0 the formula as written takes the long arc: the body turns the long way round.' },
        ]
      : []),
  ];
  const fields = [numberField('alpha', 'α', 0.01), numberField('beta', 'β', 0.01), numberField('turned', 'Turned in all', 1, '°')];
  const solutions = [{ alpha, beta, turned }];
  return {
    question: [
      p(`q₀ = ${quatText(q0, 4)} and q₁ = ${quatText(q1, 4)} (w, x, y, z). With the lecture's formula as written, q(u) = α(u) q₀ + β(u) q₁ (no sign flip), what are α and β at u = ${u}, and how far does the body turn in all from q₀ to q₁?`),
    ],
    fields,
    solutions,
    mistakes: distinctMistakes(fields, solutions, mistakes),
    explanation: `cos φ = q₀·q₁, α = sin((1 − u)φ)/sin φ and β = sin(uφ)/sin φ, and the body turns 2φ in all${long ? ': more than 180°, the long way round, because q₀·q₁ < 0' : ''}. The keys now hold q₀ and q₁ on the direct path, the playhead at u; the curves show α(u) and β(u).`,
    hints: [
      'Start from the angle between the two keys on S³: cos φ = q₀·q₁, the 4D dot product, as given (with its sign).',
      'α(u) = sin((1 − u)φ)/sin φ and β(u) = sin(uφ)/sin φ; the rotation angle is twice the arc, 2φ.',
      'Checks: α + β > 1 inside the arc (the chord is shorter than the arc), and with cos φ < 0 the direct formula goes the long way, so the turn is more than 180°.',
    ],
    reveal: directArcScene(q0, q1, u),
    revealView: { antipodes: false },
  };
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
    label.append(input, document.createTextNode(path === 'shortest' ? ' shortest (flip q₁ when q₀·q₁ < 0)' : ' direct (the formula as written)'));
    group.append(label);
    return input;
  });
  const picture = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const text = (x: number, y: number, value: string, cls = 'svg-label', anchor = 'middle') => {
    const t = svg('text', { x, y, 'text-anchor': anchor, class: cls });
    t.textContent = value;
    return t;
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
        setText(caption, 'Keys 1 and 2 are the same quaternion: there is no arc to interpolate along.');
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
        `Keys 1 → 2: φ = ${fmt(deg(phi), 1)}° on S³${flip ? ' (q₁ flipped, the shortest path)' : d < 0 ? ' (q₀·q₁ < 0 and no flip: the long arc)' : ''}, so the body turns ${fmt(2 * deg(phi), 1)}° in all. At the playhead, u = ${fmt(u, 2)}: α = ${fmt(alpha, 3)}, β = ${fmt(beta, 3)}, α + β = ${fmt(alpha + beta, 3)} (dashed: the straight blend 1 − u and u).`,
      );
    },
  };
}

function comparisonTable(): LessonWidget {
  const speed = (s: SegmentStats) => (s.maxSpeed - s.minSpeed < 0.05 ? fmt(s.maxSpeed, 1) : `${fmt(s.minSpeed, 1)}–${fmt(s.maxSpeed, 1)}`);
  return sceneTable('Each segment, both ways (angles in degrees, speeds in degrees per second)', ['Keys', 'Euler turns', 'Euler speed', 'SLERP turns', 'SLERP speed'], (scene) =>
    scene.keyframes.slice(1).map((_, i) => {
      const euler = segmentStats(scene, 'euler', i);
      const slerp = segmentStats(scene, 'slerp', i);
      return [`${i + 1}→${i + 2}`, fmt(euler.turned, 1), speed(euler), fmt(slerp.turned, 1), speed(slerp)];
    }),
  );
}

/** What documents/slerp-vs-euler.md places by name: its figures (with what each holds back) and its question maker. */
export const slerpVsEulerParts: LessonParts = {
  figures: {
    'slerp-weights': figure(weightsWidget, ['interpolation', 'path-measures']),
    'arc-slice': figure(arcSliceWidget, ['interpolation', 'path-measures', 'quaternion']),
    'slerp-euler-table': figure(comparisonTable, ['interpolation', 'path-measures']),
  },
  generators: { 'slerp-vs-euler': byRound(slerpChallenge, headlineChallenge) },
};
