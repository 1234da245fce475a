// A small SVG plot for a lesson figure: one or more curves over time or over a parameter, the
// y range from 0 (or its least value) to its largest with both ends labelled, optional
// vertical marks (keys), and the numbers it is drawn from as a table under a "The numbers"
// disclosure, so a screen reader (or a student who wants the values) still reaches them. The
// picture is an img named by the caption; the table carries the same numbers a table figure did.
import { t } from '../../i18n';
import { dataTable, el, setText, svg } from '../../dom/el';
import { fmt } from '../../text/format';

export interface PlotSeries {
  /** CSS classes of the curve (e.g. 'svg-curve svg-slerp'). */
  readonly className: string;
  readonly points: readonly (readonly [number, number])[];
  /** Dots at these points (e.g. the table's rows) as well as the line. */
  readonly dots?: boolean;
  /** Drawn dashed (a second series over the first). */
  readonly dashed?: boolean;
  /** Dots only, no line through them. */
  readonly dotsOnly?: boolean;
}

export interface PlotMark {
  readonly x: number;
  readonly label: string;
}

export interface PlotData {
  readonly series: readonly PlotSeries[];
  readonly marks?: readonly PlotMark[];
  /** The x range; the series' own if absent. */
  readonly xRange?: readonly [number, number];
  /** Labels at the two ends of the x axis (left out where marks are drawn: the marks name the places). */
  readonly xEnds: readonly [string, string];
  /** The caption: what the plot shows, in words with its main numbers. */
  readonly caption: string;
  /** The table's rows (first cell a row header), or a one-cell note. */
  readonly rows: readonly (readonly string[])[];
}

export interface SmallPlot {
  readonly element: HTMLElement;
  draw(data: PlotData): void;
}

const W = 300;
const H = 156;
const PAD_L = 44;
const PAD_R = 10;
const PAD_T = 20;
const PAD_B = 36;

let plots = 0;

export interface SmallPlotOptions {
  /** What the x axis is, under it (short: it must fit the plot's width). */
  readonly axisLabel: string;
  /** The y values' unit, after the top label. */
  readonly unit: string;
  /** The series in words with their line style (a legend above the plot). */
  readonly legend: readonly { readonly className: string; readonly label: string; readonly dashed?: boolean }[];
  readonly tableCaption: string;
  readonly columns: readonly string[];
  readonly className?: string;
}

export function smallPlot(options: SmallPlotOptions): SmallPlot {
  const id = ++plots;
  const element = el('figure', `lesson-figure small-plot ${options.className ?? ''}`.trim());
  const caption = el('figcaption');
  caption.id = `small-plot-caption-${id}`;
  const picture = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg small-plot-svg', role: 'img', 'aria-labelledby': caption.id });
  const marks = svg('g');
  const curves = svg('g');
  // The top value sits above the plot, from the y axis rightwards: a wide number never runs off the left edge.
  const top = svg('text', { x: PAD_L - 6, y: PAD_T - 6, 'text-anchor': 'start', class: 'svg-label svg-small' });
  const bottom = svg('text', { x: PAD_L - 4, y: H - PAD_B + 4, 'text-anchor': 'end', class: 'svg-label svg-small' });
  const left = svg('text', { x: PAD_L, y: H - PAD_B + 14, 'text-anchor': 'middle', class: 'svg-label svg-small' });
  const right = svg('text', { x: W - PAD_R - 6, y: H - PAD_B + 14, 'text-anchor': 'middle', class: 'svg-label svg-small' });
  const axisLabel = svg('text', { x: (PAD_L + W - PAD_R) / 2, y: H - 5, 'text-anchor': 'middle', class: 'svg-label svg-small' });
  axisLabel.textContent = options.axisLabel;
  picture.append(
    svg('line', { x1: PAD_L, y1: H - PAD_B, x2: W - PAD_R, y2: H - PAD_B, class: 'svg-axis' }),
    svg('line', { x1: PAD_L, y1: PAD_T, x2: PAD_L, y2: H - PAD_B, class: 'svg-axis' }),
    svg('line', { x1: PAD_L - 3, y1: PAD_T, x2: W - PAD_R, y2: PAD_T, class: 'svg-grid' }),
    marks, curves, top, bottom, left, right, axisLabel,
  );
  const numbers = el('details', 'small-plot-numbers');
  numbers.append(el('summary', undefined, t('figure.numbers')));
  const table = dataTable(options.tableCaption, options.columns);
  numbers.append(table.element);
  // The legend is words beside a line sample, so it needs no colour to be read; the picture is named by the caption.
  const legend = el('p', 'small-plot-legend');
  legend.setAttribute('aria-hidden', 'true');
  for (const item of options.legend) {
    const sample = svg('svg', { viewBox: '0 0 24 8', width: 24, height: 8, class: 'small-plot-sample' });
    const line = svg('line', { x1: 1, y1: 4, x2: 23, y2: 4, class: item.className });
    if (item.dashed) line.setAttribute('stroke-dasharray', '6 4');
    sample.append(line);
    const entry = el('span', 'small-plot-entry');
    entry.append(sample, document.createTextNode(item.label));
    legend.append(entry);
  }
  element.append(legend, picture, caption, numbers);

  return {
    element,
    draw(data) {
      const all = data.series.flatMap((s) => s.points);
      const [x0, x1] = data.xRange ?? [Math.min(...all.map((p) => p[0])), Math.max(...all.map((p) => p[0]))];
      const yMin = Math.min(0, ...all.map((p) => p[1]));
      const yMax = Math.max(yMin + 1e-6, ...all.map((p) => p[1]));
      const gx = (x: number) => PAD_L + ((x - x0) / (x1 - x0 || 1)) * (W - PAD_L - PAD_R);
      const gy = (y: number) => H - PAD_B - ((y - yMin) / (yMax - yMin)) * (H - PAD_T - PAD_B);
      curves.replaceChildren(
        ...data.series.flatMap((s) => {
          const line = svg('polyline', { class: s.className, fill: 'none', points: s.points.map(([x, y]) => `${gx(x).toFixed(1)},${gy(y).toFixed(1)}`).join(' ') });
          if (s.dashed) line.setAttribute('stroke-dasharray', '6 4');
          const dots = s.dots || s.dotsOnly ? s.points.map(([x, y]) => svg('circle', { cx: gx(x).toFixed(1), cy: gy(y).toFixed(1), r: 3.2, class: `${s.className} small-plot-dot` })) : [];
          return s.dotsOnly ? dots : [line, ...dots];
        }),
      );
      marks.replaceChildren(
        ...(data.marks ?? []).map((m) => {
          const g = svg('g');
          const line = svg('line', { x1: gx(m.x), x2: gx(m.x), y1: PAD_T, y2: H - PAD_B, class: 'svg-grid' });
          const label = svg('text', { x: gx(m.x), y: H - PAD_B + 14, 'text-anchor': 'middle', class: 'svg-label svg-small' });
          label.textContent = m.label;
          g.append(line, label);
          return g;
        }),
      );
      setText(top, `${fmt(yMax, yMax < 10 ? 2 : 0)}${options.unit}`);
      setText(bottom, `${fmt(yMin, 0)}`);
      const marked = (data.marks ?? []).length > 0;
      setText(left, marked ? '' : data.xEnds[0]);
      setText(right, marked ? '' : data.xEnds[1]);
      setText(caption, data.caption);
      table.setRows(data.rows);
    },
  };
}
