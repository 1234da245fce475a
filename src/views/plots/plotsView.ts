// The plots: angular speed |ω(t)| and the three Euler angles against time, for both compared
// methods, with the playhead as a vertical line; clicking or dragging on a plot seeks
// (./plotCharts.ts). Beside them, the numbers: rotation travelled per method, the geodesic
// total, and how far apart the two bodies get. Data is rebuilt only when the scene changes;
// a time change moves one DOM line.
import type uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './plots.css';
import { t } from '../../i18n';
import type { Method } from '../../math';
import { NEAR_LOCK_DEG } from '../../model/lockSpans';
import { angularSpeed, geodesicTotal, largestSeparation, lockSpansOf, pathLength, samplePath } from '../../model/paths';
import { singularText } from '../../text/rigText';
import { isWithheld, WITHHELD_TEXT } from '../../model/lessonSession';
import { DEG, type Scene } from '../../model/scene';
import type { AppState } from '../../model/store';
import { el, setAttr, setText } from '../../dom/el';
import { fmt, fmtSeconds } from '../../text/format';
import { METHOD_LABELS } from '../../text/methods';
import { cssColor, methodVar, type ColorName } from '../../theme';
import { currentScheme, onSchemeChange, type Scheme } from '../palette';
import { plotsFull, plotsLive } from '../../text/viewText';
import { ViewNarrator } from '../viewNarrator';
import { afterFrame } from '../afterFrame';

/** A colour of the page's scheme (the colour table), for the canvas the plots draw on. */
const schemeColor = (name: ColorName): string => cssColor(currentScheme(), name);
const methodColor = (m: Method) => schemeColor(`m-${m}`);
const axisColor = (a: Axis3) => schemeColor(`axis-${a}`);
import type { StateSource, ViewIntents } from '../intents';
import { axisStyleKey, chartOptions, eulerData, keySpan, makeChart, MIN_CHART_HEIGHT, MIN_CHART_WIDTH, speedData, yAxisLabel, type Chart } from './plotCharts';

/** The charts' y axis labels, and what stands for them on a chart too short for the words: the unit. */
const Y_LABELS = { speed: () => '|ω| (°/s)', angle: () => t('plots.angleAxis') } as const;
const Y_SHORT_LABELS = { speed: '°/s', angle: '°' } as const;

/**
 * While a drag or a held key changes the scene, the curves follow at most this often (and once
 * more at the end), each time right after a frame (../afterFrame.ts), so the frame that shows
 * the dragged ring is not held up by redrawing them.
 */
const GESTURE_REFRESH_MS = 120;

/** The second compared method is dashed in both plots, so the two stay apart also without colour. */
const SECOND_DASH = [7, 5];
type Axis3 = 'x' | 'y' | 'z';
/** "1st", "2nd", "3rd" in the page's language. */
const ordinal = (k: number) => t('plots.ordinal', { k: String(k) });

const fmtDeg = (rad: number) => `${fmt(rad / DEG, 1)}°`;

function axisLetters(scene: Scene): [Axis3, Axis3, Axis3] {
  const o = scene.order.toLowerCase();
  return [o[0] as Axis3, o[1] as Axis3, o[2] as Axis3];
}

function tint(hex: string, amount: number): string {
  const n = parseInt(hex.slice(1), 16);
  const mix = (v: number) => Math.round(v + (255 - v) * amount);
  return `rgb(${mix((n >> 16) & 255)}, ${mix((n >> 8) & 255)}, ${mix(n & 255)})`;
}

/** Colours of the three angles: the axis colours; a proper-Euler order's repeated axis gets a lighter tint. */
function angleColors(scene: Scene): [string, string, string] {
  const [a, b, c] = axisLetters(scene);
  return [axisColor(a), axisColor(b), c === a ? tint(axisColor(c), 0.55) : axisColor(c)];
}

/** The lock yellow, faint, behind the curves. */
const LOCK_BAND = 'rgb(255 225 77 / 0.22)';

/** Where the first compared method's Euler angles come near gimbal lock. */
function nearLock(scene: Scene): readonly { start: number; end: number }[] {
  return lockSpansOf(scene, scene.compare[0]);
}

function swatch(color: string, dashed: boolean): HTMLElement {
  const s = el('span', dashed ? 'plot-swatch plot-swatch-dashed' : 'plot-swatch');
  s.style.setProperty('--swatch', color);
  s.setAttribute('aria-hidden', 'true');
  return s;
}

function methodSeries(methods: readonly [Method, Method]): uPlot.Series[] {
  return methods.map((m, i) => ({
    label: `${METHOD_LABELS[m]} |ω|`, stroke: methodColor(m), width: 2.5, ...(i === 1 ? { dash: SECOND_DASH } : {}), points: { show: false },
  }));
}

function angleSeries(scene: Scene): uPlot.Series[] {
  const colors = angleColors(scene);
  const letters = axisLetters(scene);
  return [0, 1].flatMap((i) =>
    [0, 1, 2].map((k) => ({
      label: t('plots.seriesAngle', { method: METHOD_LABELS[scene.compare[i]!], ordinal: ordinal(k), axis: letters[k]!.toUpperCase() }),
      stroke: colors[k]!, width: i === 0 ? 2.5 : 2, ...(i === 1 ? { dash: SECOND_DASH } : {}), points: { show: false }, spanGaps: false,
    })),
  );
}

/** The legend, captions, figure labels and numbers: rebuilt per scene, in words as well as colours. */
class PlotText {
  readonly legend = el('p', 'plots-legend');
  readonly eulerCaption = el('figcaption', 'plot-caption');
  readonly numbers = el('dl', 'plots-numbers');

  constructor(private readonly speedFigure: HTMLElement, private readonly eulerFigure: HTMLElement) {}

  /** What the legend and the caption show, so that a drag's refreshes (new numbers, the same words) rebuild neither. */
  private legendShows = '';
  private captionShows = '';

  /** `held`: a lesson's open question asks for the path measures; the numbers wait for the answer. */
  show(scene: Scene, held = false): void {
    const [m0, m1] = scene.compare;
    const names = [METHOD_LABELS[m0], METHOD_LABELS[m1]] as const;
    const legend = `${m0} ${m1} ${currentScheme()}`;
    if (legend !== this.legendShows) {
      this.legendShows = legend;
      this.legend.replaceChildren(swatch(methodColor(m0), false), ` ${t('plots.solid', { method: names[0] })}  `, swatch(methodColor(m1), true), ` ${t('plots.dashed', { method: names[1] })}`);
    }
    const paths = scene.compare.map((m) => samplePath(scene, m));
    const speeds = paths.map((p) => angularSpeed(p).radPerSecond);
    const range = (s: Float64Array) => (held ? `(${WITHHELD_TEXT})` : t('plots.speedRange', { from: fmt(Math.min(...s) / DEG, 0), to: fmt(Math.max(...s) / DEG, 0) }));
    setAttr(this.speedFigure, 'aria-label', t('plots.speedLabel', { first: names[0], firstRange: range(speeds[0]!), second: names[1], secondRange: range(speeds[1]!) }));
    const colors = angleColors(scene);
    // Short, so that it takes one line at 1280 px (two with the near-lock key) and the chart keeps its height.
    // One item per series, so that a short view can list them beside the chart (plots.css).
    const item = (...parts: (Node | string)[]) => {
      const span = el('span', 'plot-caption-item');
      span.append(...parts);
      return span;
    };
    const near = nearLock(scene).length > 0;
    const caption = `${scene.frame} ${scene.order} ${colors.join(' ')} ${near}`;
    if (caption !== this.captionShows) {
      this.captionShows = caption;
      this.eulerCaption.replaceChildren(item(`${t('order.caption', { frame: scene.frame, order: scene.order })}: `));
      axisLetters(scene).forEach((letter, k) => this.eulerCaption.append(item(swatch(colors[k]!, false), ` ${ordinal(k)} (${letter.toUpperCase()})  `)));
      if (near) {
        this.eulerCaption.append(item(swatch(LOCK_BAND, false), ` ${t('plots.nearLock', { degrees: NEAR_LOCK_DEG, singular: singularText(scene.order).replaceAll('b = ', '') })}`));
      }
    }
    setAttr(this.eulerFigure, 'aria-label', t('plots.eulerLabel', { order: scene.order, first: names[0], second: names[1] }));
    const apart = largestSeparation(paths[0]!, paths[1]!);
    const shown = (text: string) => (held ? WITHHELD_TEXT : text);
    const rows: [string, string, string?][] = [
      // Words in the method's colour for the page's scheme (styles.css --m-*), readable on the light plots too.
      [t('plots.turns', { method: names[0] }), shown(fmtDeg(pathLength(paths[0]!))), methodVar(m0)],
      [t('plots.turns', { method: names[1] }), shown(fmtDeg(pathLength(paths[1]!))), methodVar(m1)],
      [t('plots.geodesic'), shown(fmtDeg(geodesicTotal(scene)))],
      [t('plots.apart'), shown(t('plots.apartValue', { angle: fmtDeg(apart.angle), time: fmtSeconds(apart.time) }))],
    ];
    // The same terms as before (a drag): only the values change, in place.
    const terms = rows.map(([term, , color]) => `${term} ${color ?? ''}`).join('\n');
    if (terms === this.termsShown) {
      rows.forEach(([, value], i) => setText(this.numbers.children[i]!.lastElementChild!, value));
      return;
    }
    this.termsShown = terms;
    this.numbers.replaceChildren(
      ...rows.map(([term, value, color]) => {
        const row = el('div', 'plots-number');
        const dt = el('dt', undefined, term);
        if (color) dt.style.color = color;
        row.append(dt, el('dd', undefined, value));
        return row;
      }),
    );
  }

  private termsShown = '';
}

export interface PlotsView {
  /** Resolves once both charts have drawn. */
  readonly firstDraw: Promise<void>;
}

class Plots {
  private readonly speedBox = el('div', 'plot-box');
  private readonly eulerBox = el('div', 'plot-box');
  private readonly root = el('div', 'plots');
  private readonly text: PlotText;
  private speed: Chart | null = null;
  private euler: Chart | null = null;
  /** Whether the numbers are held back now. */
  private held = false;
  private builtFor: { scene: Scene; compare: readonly [Method, Method]; order: string; scheme: Scheme; axes: string } | null = null;
  private lastTime = NaN;
  private lastRefresh = -Infinity;
  private trailing: ReturnType<typeof setTimeout> | null = null;
  private drawn = 0;
  private resolveFirst!: () => void;
  readonly firstDraw = new Promise<void>((resolve) => (this.resolveFirst = resolve));

  constructor(
    private readonly element: HTMLElement,
    private readonly state: StateSource & { readonly gestureOpen?: boolean },
    private readonly intents: ViewIntents,
    describe: HTMLElement,
  ) {
    const root = this.root;
    const speedFigure = el('figure', 'plot');
    const eulerFigure = el('figure', 'plot');
    this.text = new PlotText(speedFigure, eulerFigure);
    speedFigure.append(this.speedBox);
    eulerFigure.append(this.text.eulerCaption, this.eulerBox);
    const footer = el('div', 'plots-footer');
    footer.append(this.text.numbers, describe);
    root.append(this.text.legend, speedFigure, eulerFigure, footer);
    element.append(root);
    const resize = new ResizeObserver(() => this.resize());
    resize.observe(this.speedBox);
    resize.observe(this.eulerBox);
  }

  private chart(box: HTMLElement, yLabel: string, series: uPlot.Series[], upper: boolean, data: uPlot.AlignedData): Chart {
    const options = chartOptions({
      box, yLabel, yShortLabel: Y_SHORT_LABELS[upper ? 'speed' : 'angle'], series, upper,
      // The Euler plot shades where the first method's angles come near gimbal lock.
      ...(upper ? {} : { bands: () => nearLock(this.state.get().scene), bandColor: LOCK_BAND }),
      span: () => keySpan(this.state.get().scene),
      onFirstDraw: () => {
        if (++this.drawn === 2) this.resolveFirst();
      },
      // New data (a key deleted, the range changed) rescales x only when uPlot redraws.
      onDraw: () => this.placePlayheads(),
    });
    return makeChart(box, options, data, (t) => this.intents.seek(t));
  }

  private build(state: AppState): void {
    const scene = state.scene;
    this.speed?.plot.destroy();
    this.euler?.plot.destroy();
    this.speed = this.chart(this.speedBox, Y_LABELS.speed(), methodSeries(scene.compare), true, speedData(scene, scene.compare));
    this.euler = this.chart(this.eulerBox, Y_LABELS.angle(), angleSeries(scene), false, eulerData(scene, scene.compare));
    const axes = axisStyleKey(this.speedBox);
    this.builtFor = { scene, compare: scene.compare, order: `${scene.frame} ${scene.order}`, scheme: currentScheme(), axes };
    // The size the canvas axes were drawn at, for tests (canvas text cannot be measured in the DOM).
    this.root.dataset.axisPx = axes.split(' ')[0]!;
    this.showText(state);
  }

  /** The numbers beside the charts, held back while a lesson's question asks for them. */
  private showText(state: AppState): void {
    this.held = isWithheld(state.session, 'path-measures');
    this.text.show(state.scene, this.held);
  }

  /**
   * In a gesture, the curves are not redrawn in the input's own frame: one refresh follows,
   * right after a frame and at least GESTURE_REFRESH_MS after the last, and draws the latest.
   */
  private heldForGesture(): boolean {
    if (!this.state.gestureOpen) return false;
    if (this.trailing === null) {
      const wait = Math.max(0, this.lastRefresh + GESTURE_REFRESH_MS - performance.now());
      this.trailing = setTimeout(() => afterFrame(this.refreshHeld), wait);
    }
    return true;
  }

  private readonly refreshHeld = (): void => {
    this.trailing = null;
    this.render(this.state.get(), true);
  };

  private refreshData(state: AppState): void {
    this.lastRefresh = performance.now();
    const scene = state.scene;
    this.speed?.plot.setData(speedData(scene, scene.compare));
    this.euler?.plot.setData(eulerData(scene, scene.compare));
    if (this.builtFor) this.builtFor = { ...this.builtFor, scene };
    this.showText(state);
  }

  private placePlayheads(): void {
    const time = this.state.get().time;
    for (const chart of [this.speed, this.euler]) {
      if (!chart) continue;
      chart.playhead.style.transform = `translateX(${chart.plot.valToPos(time, 'x').toFixed(1)}px)`;
    }
  }

  private movePlayhead(time: number): void {
    this.lastTime = time;
    this.placePlayheads();
    const [a, b] = this.state.get().scene.compare;
    this.element.setAttribute(
      'aria-label',
      t('plots.label', { first: METHOD_LABELS[a], second: METHOD_LABELS[b], time: fmtSeconds(time) }),
    );
  }

  /** `now`: draw new data even in a gesture (the held refresh). */
  render(state: AppState, now = false): void {
    const scene = state.scene;
    const built = this.builtFor;
    const sameSeries =
      built !== null && built.compare[0] === scene.compare[0] && built.compare[1] === scene.compare[1] &&
      built.order === `${scene.frame} ${scene.order}` && built.scheme === currentScheme();
    if (!sameSeries) this.build(state);
    else if (built.scene !== scene) {
      if (!now && this.heldForGesture()) {
        if (state.time !== this.lastTime) this.movePlayhead(state.time);
        return;
      }
      this.refreshData(state);
    }
    else if (isWithheld(state.session, 'path-measures') !== this.held) this.showText(state);
    else if (state.time === this.lastTime) return;
    this.movePlayhead(state.time);
  }

  private resize(): void {
    // Presenter mode and the type scale change the axes' text size after the charts were built:
    // canvas text does not follow the stylesheet, so build them again at the new size.
    if (this.builtFor && this.builtFor.axes !== axisStyleKey(this.speedBox)) {
      this.build(this.state.get());
      this.movePlayhead(this.state.get().time);
      return;
    }
    for (const [chart, kind] of [[this.speed, 'speed'], [this.euler, 'angle']] as const) {
      if (!chart) continue;
      const rect = chart.box.getBoundingClientRect();
      const width = Math.max(MIN_CHART_WIDTH, Math.floor(rect.width));
      const height = Math.max(MIN_CHART_HEIGHT, Math.floor(rect.height));
      const label = yAxisLabel(chart.box, kind === 'speed', height, Y_LABELS[kind](), Y_SHORT_LABELS[kind]);
      // The y label's words grew too long for the chart's height, or fit again: uPlot lays its axes out once.
      if (label !== chart.plot.axes[1]?.label) {
        this.build(this.state.get());
        break;
      }
      if (width !== chart.plot.width || height !== chart.plot.height) chart.plot.setSize({ width, height });
    }
    this.movePlayhead(this.state.get().time);
  }
}

export function mountPlots(
  element: HTMLElement,
  state: StateSource & { subscribe(listener: (state: AppState) => void): unknown; readonly gestureOpen?: boolean },
  intents: ViewIntents,
): PlotsView {
  const narrator = new ViewNarrator(element, 'plots', {
    live: (s) => plotsLive(s.scene, s.time),
    full: (s) => plotsFull(s.scene, s.time),
  }, ['path-measures', 'interpolation']);
  const plots = new Plots(element, state, intents, narrator.toggle);
  plots.render(state.get());
  narrator.update(state.get());
  onSchemeChange(() => plots.render(state.get()));
  state.subscribe((s) => {
    plots.render(s);
    narrator.update(s);
  });
  return plots;
}
