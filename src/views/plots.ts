// The plots: angular speed |ω(t)| and the three Euler angles against time, for both compared
// methods, with the playhead as a vertical line; clicking or dragging on a plot seeks. Beside
// them, the numbers: rotation travelled per method, the geodesic total, and how far apart the
// two bodies get. uPlot draws with canvas 2D, so the plots work without WebGL too.
// Data is rebuilt only when the scene changes; a time change moves one DOM line.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './plots.css';
import type { Method } from '../math';
import type { Commands } from '../model/commands';
import {
  angularSpeed, eulerSeries, geodesicTotal, largestSeparation, pathLength, samplePath, sampleTimes,
} from '../model/paths';
import { DEG, keyRange, type Scene } from '../model/scene';
import { METHOD_LABELS } from '../text/methods';
import type { AppState, Store } from '../model/store';
import { AXIS_CSS, METHOD_CSS } from '../theme';
import { el } from '../dom/el';
import { fmt, fmtSeconds } from '../text/format';

/** The second compared method is dashed in both plots, so the two stay apart also without colour. */
const SECOND_DASH = [7, 5];
const AXIS_STROKE = '#c9d1d9';
const GRID_STROKE = 'rgba(201, 209, 217, 0.14)';
/** Axis type in CSS pixels: normal, and for presenter mode (the back of a room). */
const AXIS_FONT_PX = { normal: 12, presenter: 17 } as const;
const ANGLE_TICKS = [15, 30, 45, 90, 180, 360];
const MIN_CHART_HEIGHT = 60;

type Axis3 = 'x' | 'y' | 'z';
const ORDINALS = ['1st', '2nd', '3rd'] as const;

function axisLetters(scene: Scene): [Axis3, Axis3, Axis3] {
  const o = scene.order.toLowerCase();
  return [o[0] as Axis3, o[1] as Axis3, o[2] as Axis3];
}

/** Colours of the three angles: the axis colours; a proper-Euler order's repeated axis gets a lighter tint. */
function angleColors(scene: Scene): [string, string, string] {
  const [a, b, c] = axisLetters(scene);
  return [AXIS_CSS[a], AXIS_CSS[b], c === a ? tint(AXIS_CSS[c], 0.55) : AXIS_CSS[c]];
}

function tint(hex: string, amount: number): string {
  const n = parseInt(hex.slice(1), 16);
  const mix = (v: number) => Math.round(v + (255 - v) * amount);
  return `rgb(${mix((n >> 16) & 255)}, ${mix((n >> 8) & 255)}, ${mix(n & 255)})`;
}

function keySpan(scene: Scene): uPlot.Range.MinMax {
  const { start, end } = keyRange(scene);
  return [start, end];
}

const fmtDeg = (rad: number) => `${fmt(rad / DEG, 1)}°`;

function swatch(color: string, dashed: boolean): HTMLElement {
  const s = el('span', dashed ? 'plot-swatch plot-swatch-dashed' : 'plot-swatch');
  s.style.setProperty('--swatch', color);
  s.setAttribute('aria-hidden', 'true');
  return s;
}

interface Chart {
  readonly plot: uPlot;
  readonly box: HTMLElement;
  readonly playhead: HTMLElement;
}

export interface PlotsView {
  /** Resolves once both charts have drawn. */
  readonly firstDraw: Promise<void>;
}

export function mountPlots(element: HTMLElement, store: Store, commands: Commands): PlotsView {
  const root = el('div', 'plots');
  const legend = el('p', 'plots-legend');
  const speedFigure = el('figure', 'plot');
  const speedBox = el('div', 'plot-box');
  const eulerFigure = el('figure', 'plot');
  const eulerCaption = el('figcaption', 'plot-caption');
  const eulerBox = el('div', 'plot-box');
  const numbers = el('dl', 'plots-numbers');
  speedFigure.append(speedBox);
  eulerFigure.append(eulerCaption, eulerBox);
  root.append(legend, speedFigure, eulerFigure, numbers);
  element.append(root);

  let resolveFirst!: () => void;
  const firstDraw = new Promise<void>((resolve) => (resolveFirst = resolve));
  let drawn = 0;
  const onFirstDraw = () => {
    if (++drawn === 2) resolveFirst();
  };

  let speed: Chart | null = null;
  let euler: Chart | null = null;
  let builtFor: { scene: Scene; compare: readonly [Method, Method]; order: string; presenter: boolean } | null = null;

  /** The upper plot (speed) leaves the time labels to the lower one, to give its curves the height. */
  function baseOptions(box: HTMLElement, yLabel: string, series: uPlot.Series[], upper: boolean, presenter: boolean): uPlot.Options {
    const px = presenter ? AXIS_FONT_PX.presenter : AXIS_FONT_PX.normal;
    const font = `${px}px system-ui, sans-serif`;
    const rect = box.getBoundingClientRect();
    let firstDrawSeen = false;
    return {
      width: Math.max(120, Math.floor(rect.width)),
      height: Math.max(MIN_CHART_HEIGHT, Math.floor(rect.height)),
      legend: { show: false },
      cursor: { show: false, drag: { x: false, y: false } },
      scales: {
        // Both plots span the key range exactly (the speed samples sit at interval midpoints),
        // so a time is at the same x in both and under the timeline's playhead.
        x: { time: false, range: (): uPlot.Range.MinMax => keySpan(store.get().scene) },
        // Speeds start at zero, so "twice as fast" looks twice as high.
        ...(upper ? { y: { range: (_u: uPlot, _min: number, max: number): uPlot.Range.MinMax => [0, max > 0 ? max * 1.1 : 1] } } : {}),
      },
      axes: [
        {
          stroke: AXIS_STROKE, font, size: upper ? 6 : 2.2 * px, grid: { stroke: GRID_STROKE }, ticks: { stroke: GRID_STROKE, size: upper ? 4 : 6 },
          values: (_u, splits) => splits.map((v) => (upper ? '' : `${v} s`)),
        },
        {
          stroke: AXIS_STROKE, font, size: 3.7 * px, label: yLabel, labelFont: font, labelSize: 1.35 * px, space: 1.35 * px,
          grid: { stroke: GRID_STROKE }, ticks: { stroke: GRID_STROKE }, ...(upper ? {} : { incrs: ANGLE_TICKS }),
        },
      ],
      series: [{}, ...series],
      hooks: {
        draw: [
          () => {
            if (firstDrawSeen) return;
            firstDrawSeen = true;
            onFirstDraw();
          },
        ],
      },
    };
  }

  function makeChart(box: HTMLElement, options: uPlot.Options, data: uPlot.AlignedData): Chart {
    box.replaceChildren();
    const plot = new uPlot(options, data, box);
    const playhead = el('div', 'plot-playhead');
    playhead.setAttribute('aria-hidden', 'true');
    plot.over.append(playhead);
    attachSeeking(plot);
    return { plot, box, playhead };
  }

  function attachSeeking(plot: uPlot): void {
    const over = plot.over;
    let dragging: number | null = null;
    const seekAt = (clientX: number) => {
      const rect = over.getBoundingClientRect();
      const t = plot.posToVal(Math.min(rect.width, Math.max(0, clientX - rect.left)), 'x');
      if (Number.isFinite(t)) commands.seek(t);
    };
    over.addEventListener('pointerdown', (event) => {
      if (event.button !== 0) return;
      dragging = event.pointerId;
      over.setPointerCapture(event.pointerId);
      seekAt(event.clientX);
      event.preventDefault();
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

  function speedData(scene: Scene, methods: readonly [Method, Method]): uPlot.AlignedData {
    const [a, b] = methods.map((m) => angularSpeed(samplePath(scene, m)));
    return [Array.from(a!.times), Array.from(a!.radPerSecond, (v) => v / DEG), Array.from(b!.radPerSecond, (v) => v / DEG)];
  }

  function eulerData(scene: Scene, methods: readonly [Method, Method]): uPlot.AlignedData {
    const times = Array.from(sampleTimes(scene));
    const [a, b] = methods.map((m) => eulerSeries(scene, m));
    return [times, ...a!, ...b!] as uPlot.AlignedData;
  }

  function build(state: AppState): void {
    const scene = state.scene;
    const methods = scene.compare;
    const names = methods.map((m) => METHOD_LABELS[m]) as [string, string];
    const methodSeries: uPlot.Series[] = methods.map((m, i) => ({
      label: `${METHOD_LABELS[m]} |ω|`,
      stroke: METHOD_CSS[m],
      width: 2.5,
      ...(i === 1 ? { dash: SECOND_DASH } : {}),
      points: { show: false },
    }));
    const colors = angleColors(scene);
    const letters = axisLetters(scene);
    const angleSeries: uPlot.Series[] = [0, 1].flatMap((i) =>
      [0, 1, 2].map((k) => ({
        label: `${names[i]}, ${ORDINALS[k]} angle (${letters[k]!.toUpperCase()})`,
        stroke: colors[k]!,
        width: i === 0 ? 2.5 : 2,
        ...(i === 1 ? { dash: SECOND_DASH } : {}),
        points: { show: false },
        spanGaps: false,
      })),
    );
    speed?.plot.destroy();
    euler?.plot.destroy();
    speed = makeChart(speedBox, baseOptions(speedBox, '|ω| (°/s)', methodSeries, true, state.view.presenter), speedData(scene, methods));
    euler = makeChart(eulerBox, baseOptions(eulerBox, 'angle (°)', angleSeries, false, state.view.presenter), eulerData(scene, methods));
    builtFor = { scene, compare: methods, order: `${scene.frame} ${scene.order}`, presenter: state.view.presenter };
    describe(scene, names, colors, letters);
  }

  function refreshData(state: AppState): void {
    const scene = state.scene;
    speed?.plot.setData(speedData(scene, scene.compare));
    euler?.plot.setData(eulerData(scene, scene.compare));
    if (builtFor) builtFor = { ...builtFor, scene };
    describe(scene, scene.compare.map((m) => METHOD_LABELS[m]) as [string, string], angleColors(scene), axisLetters(scene));
  }

  /** Legend, captions and numbers: rebuilt per scene, in words as well as colours. */
  function describe(scene: Scene, names: [string, string], colors: [string, string, string], letters: [Axis3, Axis3, Axis3]): void {
    const [m0, m1] = scene.compare;
    legend.replaceChildren(
      swatch(METHOD_CSS[m0], false), ` ${names[0]} (solid)  `,
      swatch(METHOD_CSS[m1], true), ` ${names[1]} (dashed)`,
    );
    const paths = scene.compare.map((m) => samplePath(scene, m));
    const speeds = paths.map((p) => angularSpeed(p).radPerSecond);
    const range = (s: Float64Array) => `${(Math.min(...s) / DEG).toFixed(0)} to ${(Math.max(...s) / DEG).toFixed(0)} °/s`;
    speedFigure.setAttribute(
      'aria-label',
      `Angular speed against time: ${names[0]} from ${range(speeds[0]!)}, ${names[1]} from ${range(speeds[1]!)}. Click or drag to move the playhead.`,
    );
    eulerCaption.replaceChildren(`Euler angles (${scene.frame} ${scene.order}): `);
    letters.forEach((letter, k) => {
      eulerCaption.append(swatch(colors[k]!, false), ` ${ORDINALS[k]} (${letter.toUpperCase()})  `);
    });
    eulerFigure.setAttribute(
      'aria-label',
      `The three ${scene.order} Euler angles against time for ${names[0]} (solid) and ${names[1]} (dashed). Click or drag to move the playhead.`,
    );

    const lengths = paths.map(pathLength);
    const apart = largestSeparation(paths[0]!, paths[1]!);
    const rows: [string, string, string?][] = [
      [`${names[0]} turns`, fmtDeg(lengths[0]!), METHOD_CSS[m0]],
      [`${names[1]} turns`, fmtDeg(lengths[1]!), METHOD_CSS[m1]],
      ['Geodesic total', fmtDeg(geodesicTotal(scene))],
      ['Most apart', `${fmtDeg(apart.angle)} at ${fmtSeconds(apart.time)}`],
    ];
    numbers.replaceChildren(
      ...rows.map(([term, value, color]) => {
        const row = el('div', 'plots-number');
        const dt = el('dt', undefined, term);
        if (color) dt.style.color = color;
        row.append(dt, el('dd', undefined, value));
        return row;
      }),
    );
  }

  let lastTime = NaN;
  function movePlayhead(time: number): void {
    lastTime = time;
    for (const chart of [speed, euler]) {
      if (!chart) continue;
      const x = chart.plot.valToPos(time, 'x');
      chart.playhead.style.transform = `translateX(${x.toFixed(1)}px)`;
    }
    element.setAttribute(
      'aria-label',
      `Plots: angular speed and Euler angles against time for ${METHOD_LABELS[store.get().scene.compare[0]]} and ${METHOD_LABELS[store.get().scene.compare[1]]}; playhead at t = ${fmtSeconds(time)}`,
    );
  }

  function render(state: AppState): void {
    const scene = state.scene;
    const built = builtFor;
    const sameSeries =
      built !== null &&
      built.compare[0] === scene.compare[0] &&
      built.compare[1] === scene.compare[1] &&
      built.order === `${scene.frame} ${scene.order}` &&
      built.presenter === state.view.presenter;
    if (!sameSeries) build(state);
    else if (built.scene !== scene) refreshData(state);
    else if (state.time === lastTime) return;
    movePlayhead(state.time);
  }

  const resize = new ResizeObserver(() => {
    for (const chart of [speed, euler]) {
      if (!chart) continue;
      const rect = chart.box.getBoundingClientRect();
      const width = Math.max(120, Math.floor(rect.width));
      const height = Math.max(MIN_CHART_HEIGHT, Math.floor(rect.height));
      if (width !== chart.plot.width || height !== chart.plot.height) chart.plot.setSize({ width, height });
    }
    movePlayhead(store.get().time);
  });
  resize.observe(speedBox);
  resize.observe(eulerBox);

  render(store.get());
  store.subscribe((state) => render(state));
  return { firstDraw };
}
