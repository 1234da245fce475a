// The two uPlot charts of the plots view: their options (axes, scales, type size), their
// data from the sampled paths, a playhead line, and seeking by click or drag (which asks
// through ViewIntents.seek). uPlot draws with canvas 2D, so the plots work without WebGL too.
import uPlot from 'uplot';
import type { Method } from '../../math';
import { angularSpeed, eulerSeries, samplePath, sampleTimes } from '../../model/paths';
import { DEG, keyRange, type Scene } from '../../model/scene';
import { el } from '../../dom/el';
import { formatNumber, t } from '../../i18n';

/** A time tick (0.25, 1, 2.5) as the locale writes it, with no more decimals than it has. */
const formatTick = (value: number) => formatNumber(value);

/** What the axes look like when the stylesheet's properties cannot be read (the dark scheme's values). */
const FALLBACK_AXIS = { px: 13, stroke: '#c9d1d9', grid: 'rgba(201, 209, 217, 0.14)' } as const;
/** Least distance between time ticks, in axis type sizes: a label and a gap. */
const X_TICK_SPACE_EM = 4.6;
const ANGLE_TICKS = [15, 30, 45, 90, 180, 360];
export const MIN_CHART_HEIGHT = 60;
export const MIN_CHART_WIDTH = 120;

export interface Chart {
  readonly plot: uPlot;
  readonly box: HTMLElement;
  readonly playhead: HTMLElement;
}

export interface ChartOptions {
  readonly box: HTMLElement;
  readonly yLabel: string;
  /** The y label where `yLabel` is longer than the chart is high (its unit alone). */
  readonly yShortLabel?: string;
  readonly series: uPlot.Series[];
  /** The upper plot (speed) leaves the time labels to the lower one, to give its curves the height. */
  readonly upper: boolean;
  /** The key range, read when the x scale is laid out. */
  readonly span: () => uPlot.Range.MinMax;
  readonly onFirstDraw: () => void;
  /** After every redraw (new data moves the x scale only when uPlot draws). */
  readonly onDraw: () => void;
  /** Stretches of time shaded behind the curves (the Euler plot: near gimbal lock), and their colour. */
  readonly bands?: () => readonly { readonly start: number; readonly end: number }[];
  readonly bandColor?: string;
}

/** A shaded stretch is at least this wide (device px), so a brief pass near lock still shows. */
const MIN_BAND_PX = 3;

/** Angle ticks at least this many em apart, so the labels have air between them at a distance. */
const Y_TICK_SPACE_EM = 1.7;

interface AxisStyle {
  readonly px: number;
  readonly stroke: string;
  readonly grid: string;
}

function axes(upper: boolean, { px, stroke, grid }: AxisStyle): uPlot.Axis[] {
  const font = `${px}px system-ui, sans-serif`;
  return [
    {
      // Time labels ("0.25 s") are about 3.5 em wide: ticks at least X_TICK_SPACE_EM apart never run together.
      stroke, font, size: upper ? 6 : 2.2 * px, space: X_TICK_SPACE_EM * px,
      grid: { stroke: grid }, ticks: { stroke: grid, size: upper ? 4 : 6 },
      values: (_u, splits) => splits.map((v) => (upper ? '' : t('units.seconds', { value: formatTick(v) }))),
    },
    {
      stroke, font, size: 3.7 * px, labelFont: font, labelSize: 1.35 * px, space: Y_TICK_SPACE_EM * px,
      grid: { stroke: grid }, ticks: { stroke: grid }, ...(upper ? {} : { incrs: ANGLE_TICKS }),
    },
  ];
}

/**
 * uPlot draws on a canvas, so it takes the stylesheet's type size and colours as values:
 * --plot-axis-size (the type scale, so presenter mode enlarges it), --view-line and
 * --view-grid (the colour scheme). They are registered properties (styles.css), so they
 * read as px and rgb() rather than as their formulas.
 */
function axisStyle(element: HTMLElement): AxisStyle {
  const style = getComputedStyle(element);
  const px = parseFloat(style.getPropertyValue('--plot-axis-size'));
  return {
    px: Number.isFinite(px) && px > 0 ? px : FALLBACK_AXIS.px,
    stroke: style.getPropertyValue('--view-line').trim() || FALLBACK_AXIS.stroke,
    grid: style.getPropertyValue('--view-grid').trim() || FALLBACK_AXIS.grid,
  };
}

/** The axis style the stylesheet asks for now, as one string: when it changes, the charts are built again. */
export function axisStyleKey(element: HTMLElement): string {
  const { px, stroke, grid } = axisStyle(element);
  return `${px} ${stroke} ${grid}`;
}

let measurer: CanvasRenderingContext2D | null | undefined;

/**
 * The y axis label a chart `height` px high shows: uPlot writes it up the chart's side, so a
 * label longer than the plotting area (a longer language, a short chart) would run into the
 * chart above; then the short label (the unit) stands for it, and the caption says the rest.
 */
export function yAxisLabel(box: HTMLElement, upper: boolean, height: number, label: string, short = label): string {
  if (short === label) return label;
  measurer ??= document.createElement('canvas').getContext('2d');
  if (!measurer) return label;
  const { px } = axisStyle(box);
  measurer.font = `${px}px system-ui, sans-serif`;
  const room = height - (upper ? 6 : 2.2 * px) - px;
  return measurer.measureText(label).width <= room ? label : short;
}

export function chartOptions({ box, yLabel, yShortLabel, series, upper, span, onFirstDraw, onDraw, bands, bandColor }: ChartOptions): uPlot.Options {
  const rect = box.getBoundingClientRect();
  let firstDrawSeen = false;
  const [xAxis, yAxis] = axes(upper, axisStyle(box));
  const height = Math.max(MIN_CHART_HEIGHT, Math.floor(rect.height));
  return {
    width: Math.max(MIN_CHART_WIDTH, Math.floor(rect.width)),
    height,
    legend: { show: false },
    cursor: { show: false, drag: { x: false, y: false } },
    scales: {
      // Both plots span the key range exactly (the speed samples sit at interval midpoints),
      // so a time is at the same x in both and under the timeline's playhead.
      x: { time: false, range: span },
      // Speeds start at zero, so "twice as fast" looks twice as high.
      ...(upper ? { y: { range: (_u: uPlot, _min: number, max: number): uPlot.Range.MinMax => [0, max > 0 ? max * 1.1 : 1] } } : {}),
    },
    axes: [xAxis!, { ...yAxis!, label: yAxisLabel(box, upper, height, yLabel, yShortLabel) }],
    series: [{}, ...series],
    hooks: {
      drawClear: [(u) => shadeBands(u, bands?.() ?? [], bandColor ?? 'transparent')],
      draw: [
        () => {
          onDraw();
          if (firstDrawSeen) return;
          firstDrawSeen = true;
          onFirstDraw();
        },
      ],
    },
  };
}

/** Fills each band's stretch of time over the plotting area, behind the axes and curves. */
function shadeBands(u: uPlot, spans: readonly { start: number; end: number }[], color: string): void {
  if (spans.length === 0) return;
  const { ctx, bbox } = u;
  ctx.save();
  ctx.fillStyle = color;
  for (const { start, end } of spans) {
    const x0 = u.valToPos(start, 'x', true);
    const x1 = u.valToPos(end, 'x', true);
    ctx.fillRect(Math.min(x0, x1 - MIN_BAND_PX / 2), bbox.top, Math.max(MIN_BAND_PX, x1 - x0), bbox.height);
  }
  ctx.restore();
}

/** Clicking or dragging on a chart seeks to the time under the pointer. */
function attachSeeking(plot: uPlot, seek: (time: number) => void): void {
  const over = plot.over;
  let dragging: number | null = null;
  const seekAt = (clientX: number) => {
    const rect = over.getBoundingClientRect();
    const t = plot.posToVal(Math.min(rect.width, Math.max(0, clientX - rect.left)), 'x');
    if (Number.isFinite(t)) seek(t);
  };
  over.addEventListener('pointerdown', (event) => {
    if (event.button !== 0) return;
    dragging = event.pointerId;
    over.setPointerCapture(event.pointerId);
    seekAt(event.clientX);
    if (event.cancelable) event.preventDefault();
  });
  over.addEventListener('pointermove', (event) => {
    if (dragging === event.pointerId) seekAt(event.clientX);
  });
  const end = (event: PointerEvent) => {
    if (dragging === event.pointerId) dragging = null;
  };
  over.addEventListener('pointerup', end);
  over.addEventListener('pointercancel', end);
}

export function makeChart(box: HTMLElement, options: uPlot.Options, data: uPlot.AlignedData, seek: (time: number) => void): Chart {
  box.replaceChildren();
  const plot = new uPlot(options, data, box);
  const playhead = el('div', 'plot-playhead');
  playhead.setAttribute('aria-hidden', 'true');
  plot.over.append(playhead);
  attachSeeking(plot, seek);
  return { plot, box, playhead };
}

export function keySpan(scene: Scene): uPlot.Range.MinMax {
  const { start, end } = keyRange(scene);
  return [start, end];
}

/** |ω| in degrees per second for both methods, at the midpoints of the sample intervals. */
export function speedData(scene: Scene, methods: readonly [Method, Method]): uPlot.AlignedData {
  const [a, b] = methods.map((m) => angularSpeed(samplePath(scene, m)));
  return [Array.from(a!.times), Array.from(a!.radPerSecond, (v) => v / DEG), Array.from(b!.radPerSecond, (v) => v / DEG)];
}

/** The three Euler angles of both methods on the sample grid (null where an angle wraps). */
export function eulerData(scene: Scene, methods: readonly [Method, Method]): uPlot.AlignedData {
  const times = Array.from(sampleTimes(scene));
  const [a, b] = methods.map((m) => eulerSeries(scene, m));
  return [times, ...a!, ...b!] as uPlot.AlignedData;
}
