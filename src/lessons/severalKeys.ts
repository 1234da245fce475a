// Lesson 14: several keyframes (lecture slide 33). Piecewise SLERP changes its angular velocity
// abruptly at every interior key; SQUAD, a C¹ spline, passes through the same keys with a
// continuous angular velocity, but its angular acceleration still jumps there (not C²).
import { angularVelocity, type Method, type Vec3 } from '../math';
import { el, setText, svg } from '../dom/el';
import { orientationAt } from '../model/sampling';
import { keyRange, type Scene } from '../model/scene';
import type { AppState } from '../model/store';
import { t } from '../i18n';
import { fmt, fmtSeconds, textList } from '../text/format';
import { deg, length, sub } from './format';
import { smallPlot } from './figures/smallPlot';
import { figure, type LessonParts, type LessonWidget } from './types';

/** Half-width of the finite difference around a key, as a fraction of the shorter segment. */
const PROBE_FRACTION = 1e-4;
/** Step of the second differences for angular acceleration, as a fraction of the shorter segment. */
const ACCEL_FRACTION = 2e-3;

/** ω between two nearby moments (world frame, rad/s): the velocity at their midpoint. */
function omega(scene: Scene, method: Method, t0: number, t1: number): Vec3 {
  return angularVelocity(orientationAt(scene, method, t0), orientationAt(scene, method, t1), t1 - t0);
}

function shortestSegment(scene: Scene, i: number): number {
  const keys = scene.keyframes;
  return Math.min(keys[i]!.time - keys[i - 1]!.time, keys[i + 1]!.time - keys[i]!.time);
}

/** |ω after − ω before| at interior key i (degrees per second), from one-sided differences. */
export function velocityJump(scene: Scene, method: Method, i: number): number {
  const t = scene.keyframes[i]!.time;
  const h = PROBE_FRACTION * shortestSegment(scene, i);
  return deg(length(sub(omega(scene, method, t, t + h), omega(scene, method, t - h, t))));
}

/** Angular speed just before and just after interior key i (degrees per second). */
export function speedsAround(scene: Scene, method: Method, i: number): { before: number; after: number } {
  const t = scene.keyframes[i]!.time;
  const h = PROBE_FRACTION * shortestSegment(scene, i);
  return { before: deg(length(omega(scene, method, t - h, t))), after: deg(length(omega(scene, method, t, t + h))) };
}

/** |α after − α before| at interior key i (degrees per second squared), from one-sided second differences. */
export function accelerationJump(scene: Scene, method: Method, i: number): number {
  const t = scene.keyframes[i]!.time;
  const h = ACCEL_FRACTION * shortestSegment(scene, i);
  const before = sub(omega(scene, method, t - h, t), omega(scene, method, t - 2 * h, t - h));
  const after = sub(omega(scene, method, t + h, t + 2 * h), omega(scene, method, t, t + h));
  return deg(length(sub(after, before))) / h;
}

/** |α| at time t (degrees per second squared), by central differences of ω. */
export function accelerationAt(scene: Scene, method: Method, t: number, h: number): number {
  return deg(length(sub(omega(scene, method, t, t + h), omega(scene, method, t - h, t)))) / h;
}

const interior = (scene: Scene) => scene.keyframes.map((_, i) => i).slice(1, -1);

const W = 300;
const H = 144;
const PAD_L = 40;
const PAD_R = 10;
const PAD_T = 10;
const PAD_B = 38;
const SAMPLES = 160;

/** SQUAD's angular acceleration against time, with the keys marked: steps at the keys. */
function accelerationWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const caption = el('figcaption');
  caption.id = 'squad-acceleration-caption';
  const picture = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const curve = svg('polyline', { class: 'svg-curve svg-squad' });
  const marks = svg('g');
  const top = svg('text', { x: PAD_L - 4, y: PAD_T + 4, 'text-anchor': 'end', class: 'svg-label' });
  const axisLabel = svg('text', { x: (PAD_L + W - PAD_R) / 2, y: H - 4, 'text-anchor': 'middle', class: 'svg-label' });
  axisLabel.textContent = t('figure.squad.axis');
  const zero = svg('text', { x: PAD_L - 4, y: H - PAD_B - 2, 'text-anchor': 'end', class: 'svg-label' });
  zero.textContent = '0';
  picture.append(
    svg('line', { x1: PAD_L, y1: H - PAD_B, x2: W - PAD_R, y2: H - PAD_B, class: 'svg-axis' }),
    svg('line', { x1: PAD_L, y1: PAD_T, x2: PAD_L, y2: H - PAD_B, class: 'svg-axis' }),
    marks, curve, top, zero, axisLabel,
  );
  element.append(picture, caption);
  let shown: Scene | null = null;
  return {
    element,
    update(state: AppState) {
      if (state.scene === shown) return;
      shown = state.scene;
      const scene = state.scene;
      const { start, end } = keyRange(scene);
      const span = end - start;
      const h = span / SAMPLES / 4;
      const times = Array.from({ length: SAMPLES + 1 }, (_, i) => start + (span * i) / SAMPLES).map((t) =>
        Math.min(end - 2 * h, Math.max(start + 2 * h, t)),
      );
      // Never sample across a key: a difference straddling it would blur the step into a spike.
      const values = times.map((t) => {
        const keyNear = scene.keyframes.find((k) => Math.abs(k.time - t) < h * 1.01);
        const at = keyNear ? (t < keyNear.time ? keyNear.time - 1.5 * h : keyNear.time + 1.5 * h) : t;
        return accelerationAt(scene, 'squad', at, h / 2);
      });
      const max = Math.max(...values, 1e-6);
      const gx = (t: number) => PAD_L + ((t - start) / span) * (W - PAD_L - PAD_R);
      const gy = (v: number) => H - PAD_B - (v / max) * (H - PAD_T - PAD_B);
      curve.setAttribute('points', times.map((t, i) => `${gx(t)},${gy(values[i]!)}`).join(' '));
      marks.replaceChildren(
        ...scene.keyframes.map((k, i) => {
          const g = svg('g');
          const line = svg('line', { x1: gx(k.time), x2: gx(k.time), y1: PAD_T, y2: H - PAD_B, class: 'svg-grid' });
          const label = svg('text', { x: gx(k.time), y: H - PAD_B + 15, 'text-anchor': 'middle', class: 'svg-label svg-small' });
          label.textContent = `K${i + 1}`;
          g.append(line, label);
          return g;
        }),
      );
      setText(top, fmt(max, 0));
      const jumps = interior(scene).map((i) => t('figure.squad.jump', { n: i + 1, value: fmt(accelerationJump(scene, 'squad', i), 0) }));
      setText(caption, t('figure.squad.caption', { max: fmt(max, 0), jumps: jumps.length > 0 ? textList(jumps) : t('figure.squad.none') }));
    },
  };
}

/** Samples per segment of the speed plot. */
const SPEED_SAMPLES = 24;

/**
 * Angular speed |ω| against time (degrees per second), segment by segment: every difference
 * stays inside its segment, so a step at a key is drawn as a step and never blurred into a ramp.
 */
export function speedCurve(scene: Scene, method: Method): [number, number][] {
  const keys = scene.keyframes;
  const points: [number, number][] = [];
  for (let s = 0; s + 1 < keys.length; s++) {
    const a = keys[s]!.time, b = keys[s + 1]!.time;
    const h = (b - a) * PROBE_FRACTION * 10;
    for (let i = 0; i <= SPEED_SAMPLES; i++) {
      const t = a + ((b - a) * i) / SPEED_SAMPLES;
      const t0 = Math.max(a, t - h), t1 = Math.min(b, t0 + 2 * h);
      points.push([t, deg(length(omega(scene, method, t1 - 2 * h, t1)))]);
    }
  }
  return points;
}

/** Angular speed against time, SLERP and SQUAD, keys marked; its numbers (the jumps at the keys) in a table under it. */
function speedPlot(): LessonWidget {
  const plot = smallPlot({
    axisLabel: t('figure.speed.axis'),
    unit: '°/s',
    legend: [
      { className: 'svg-curve small-plot-slerp', label: 'SLERP |ω|' },
      { className: 'svg-curve svg-squad', label: 'SQUAD |ω|', dashed: true },
    ],
    tableCaption: t('figure.speed.table'),
    columns: [t('figure.key'), t('figure.compare.speed', { method: 'SLERP' }), 'SLERP |Δω|', 'SQUAD |Δω|', 'SQUAD |Δα|'],
  });
  let shown: Scene | null = null;
  return {
    element: plot.element,
    update(state: AppState) {
      if (state.scene === shown) return;
      shown = state.scene;
      const scene = state.scene;
      const { start, end } = keyRange(scene);
      const inner = interior(scene);
      const steps = inner.map((i) => ({ i, ...speedsAround(scene, 'slerp', i) }));
      const said = textList(steps.map(({ i, before, after }) => t('figure.speed.step', { n: i + 1, before: fmt(before, 0), after: fmt(after, 0) })));
      plot.draw({
        series: [
          { className: 'svg-curve small-plot-slerp', points: speedCurve(scene, 'slerp') },
          { className: 'svg-curve svg-squad', points: speedCurve(scene, 'squad'), dashed: true },
        ],
        marks: scene.keyframes.map((k, i) => ({ x: k.time, label: `K${i + 1}` })),
        xRange: [start, end],
        xEnds: [fmtSeconds(start), fmtSeconds(end)],
        caption: inner.length === 0 ? t('figure.speed.noInterior') : t('figure.speed.caption', { steps: said }),
        rows: inner.length === 0
          ? [[t('figure.speed.noInteriorRow')]]
          : steps.map(({ i, before, after }) => [
            `${i + 1} (${fmtSeconds(scene.keyframes[i]!.time)})`,
            `${fmt(before, 1)} → ${fmt(after, 1)}`,
            fmt(velocityJump(scene, 'slerp', i), 1),
            fmt(velocityJump(scene, 'squad', i), 1),
            fmt(accelerationJump(scene, 'squad', i), 0),
          ]),
      });
    },
  };
}

/** What documents/several-keys.md places by name: its figures, with what each holds back (its task is a template in the document). */
export const severalKeysParts: LessonParts = {
  figures: {
    'key-acceleration': figure(accelerationWidget, ['interpolation']),
    'key-speed-plot': figure(speedPlot, ['interpolation']),
    // The old name of the same figure (the jump table became this plot, the table its numbers), for documents that name it.
    'key-jump-table': figure(speedPlot, ['interpolation']),
  },
};
