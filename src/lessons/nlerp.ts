// Lesson 13: NLERP against SLERP (after lecture slide 32). Normalising the straight blend puts
// every point on the same great-circle arc as SLERP, but not at constant speed: behind SLERP
// in the first half, ahead in the second. How much, and when it matters.
import { angleBetween } from '../math';
import { t } from '../i18n';
import { el, setText, svg } from '../dom/el';
import { smallPlot } from './figures/smallPlot';
import type { Scene } from '../model/scene';
import type { AppState } from '../model/store';
import { fmt, textList } from '../text/format';
import { deg, rad } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** The angle (degrees) NLERP has turned at u between keys θ degrees apart: 2 atan(u sin φ / (1 − u + u cos φ)), φ = θ/2. */
export function nlerpTurned(thetaDeg: number, u: number): number {
  const phi = rad(thetaDeg) / 2;
  return 2 * deg(Math.atan2(u * Math.sin(phi), 1 - u + u * Math.cos(phi)));
}

/** NLERP's lead over SLERP (degrees; negative = behind) at u. */
export const nlerpLead = (thetaDeg: number, u: number): number => nlerpTurned(thetaDeg, u) - u * thetaDeg;

/** The largest |lead| over the segment, sampled finely (the curve is smooth, with one extreme per half). */
export function worstLead(thetaDeg: number): number {
  let worst = 0;
  for (let i = 1; i < 200; i++) worst = Math.max(worst, Math.abs(nlerpLead(thetaDeg, i / 200)));
  return worst;
}

const W = 300;
const H = 140;
const PAD_L = 34;
const PAD_R = 10;
const PAD_T = 12;
const PAD_B = 26;
const STEPS = 60;

function leadWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const caption = el('figcaption');
  caption.id = 'nlerp-lead-caption';
  const picture = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const curve = svg('polyline', { class: 'svg-curve svg-nlerp' });
  const zero = svg('line', { x1: PAD_L, x2: W - PAD_R, class: 'svg-axis' });
  const playhead = svg('line', { y1: PAD_T, y2: H - PAD_B, class: 'svg-playhead' });
  const top = svg('text', { x: PAD_L - 4, y: PAD_T + 4, 'text-anchor': 'end', class: 'svg-label' });
  const bottom = svg('text', { x: PAD_L - 4, y: H - PAD_B + 4, 'text-anchor': 'end', class: 'svg-label' });
  const uLabel = svg('text', { x: (PAD_L + W - PAD_R) / 2, y: H - 4, 'text-anchor': 'middle', class: 'svg-label' });
  uLabel.textContent = t('figure.nlerpLead.axis');
  picture.append(svg('line', { x1: PAD_L, y1: PAD_T, x2: PAD_L, y2: H - PAD_B, class: 'svg-axis' }), zero, curve, playhead, top, bottom, uLabel);
  element.append(picture, caption);
  let shownScene: Scene | null = null;
  let shownTime = NaN;
  return {
    element,
    update(state: AppState) {
      if (state.scene === shownScene && state.time === shownTime) return;
      shownScene = state.scene;
      shownTime = state.time;
      const [k0, k1] = state.scene.keyframes;
      if (!k0 || !k1) return;
      const theta = deg(angleBetween(k0.q, k1.q));
      const worst = Math.max(worstLead(theta), 0.01);
      const gx = (u: number) => PAD_L + u * (W - PAD_L - PAD_R);
      const gy = (v: number) => PAD_T + ((worst - v) / (2 * worst)) * (H - PAD_T - PAD_B);
      zero.setAttribute('y1', String(gy(0)));
      zero.setAttribute('y2', String(gy(0)));
      curve.setAttribute('points', Array.from({ length: STEPS + 1 }, (_, i) => i / STEPS).map((u) => `${gx(u)},${gy(nlerpLead(theta, u))}`).join(' '));
      setText(top, `+${fmt(worst, 1)}`);
      setText(bottom, `−${fmt(worst, 1)}`);
      const u = Math.min(1, Math.max(0, (state.time - k0.time) / (k1.time - k0.time)));
      playhead.setAttribute('x1', String(gx(u)));
      playhead.setAttribute('x2', String(gx(u)));
      const lead = nlerpLead(theta, u);
      setText(caption, t('figure.nlerpLead.caption', { theta: fmt(theta, 1), u: fmt(u, 2), side: lead >= 0 ? 'ahead' : 'behind', gap: fmt(Math.abs(lead), 2), worst: fmt(worstLead(theta), 2) }));
    },
  };
}

const TURNS = [5, 15, 30, 60, 90, 120, 180] as const;

/** The largest gap (degrees) against the angle between the keys, 0° to 180°: the curve the table's rows sit on. */
export function gapCurve(steps = 36): [number, number][] {
  return Array.from({ length: steps + 1 }, (_, i) => (180 * i) / steps).map((t) => [t, t === 0 ? 0 : worstLead(t)] as [number, number]);
}

/** How the largest gap grows with the angle between the keys: a plot, its rows (the old table) under it. */
function errorPlot(): LessonWidget {
  const plot = smallPlot({
    axisLabel: t('figure.gap.axis'),
    unit: '°',
    legend: [{ className: 'svg-curve svg-nlerp', label: t('figure.gap.legend') }],
    tableCaption: t('figure.gap.table'),
    columns: [t('figure.gap.apart'), t('figure.gap.largest'), t('figure.gap.relative')],
  });
  const at = (turn: number) => t('figure.gap.at', { gap: fmt(worstLead(turn), worstLead(turn) < 0.01 ? 4 : worstLead(turn) < 1 ? 2 : 1), angle: turn });
  const percent = (value: number, digits: number) => t('units.percent', { value: fmt(value, digits) });
  plot.draw({
    series: [
      { className: 'svg-curve svg-nlerp', points: gapCurve() },
      { className: 'svg-curve svg-nlerp', points: TURNS.map((turn) => [turn, worstLead(turn)] as [number, number]), dotsOnly: true },
    ],
    xRange: [0, 180],
    xEnds: ['0°', '180°'],
    caption: t('figure.gap.caption', { list: textList([at(15), at(60), at(90), at(180)]), percent: percent((100 * worstLead(180)) / 180, 1) }),
    rows: TURNS.map((turn) => [`${turn}°`, `${fmt(worstLead(turn), 3)}°`, percent((100 * worstLead(turn)) / turn, 2)]),
  });
  return { element: plot.element, update() {} };
}

/** What documents/nlerp.md places by name: its figures (with what each holds back) and its question maker. */
export const nlerpParts: LessonParts = {
  figures: {
    'nlerp-lead': figure(leadWidget, ['interpolation']),
    'nlerp-error-plot': figure(errorPlot, ['interpolation']),
    // The old name of the same figure (the table became this plot, the table its numbers), for documents that name it.
    'nlerp-error-table': figure(errorPlot, ['interpolation']),
  },
};
