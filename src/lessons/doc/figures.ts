// The figure registry's generic figures (docs/lesson-format.md): a TeX readout filled from the
// scene at the playhead, the scene's keys as a table, and a playhead slider. Each declares
// what it holds back while a question asks for it; a document may add holds, never remove
// one. The lessons' own figures are registered beside these in ./registry.ts.
import { t } from '../../i18n';
import { toMatrix } from '../../math';
import type { WithheldFact } from '../../model/lessonSession';
import { gimbalAt } from '../../model/sampling';
import { keyRange, type Scene } from '../../model/scene';
import type { AppState } from '../../model/store';
import { dataTable, el } from '../../dom/el';
import { TexSlot } from '../../dom/tex';
import { currentQuat } from '../format';
import type { LessonWidget, WidgetContext } from '../types';
import { checkPlaceholders, fillPlaceholders, formatValue, matValue, namesIn, quatValue, vecValue, type Value } from './expr';
import { errorPart, lessonProblem, problemWords, type LessonProblem } from './problem';

export interface FigureSpec {
  /** Parameters the figure takes (besides `holds`, which every figure takes). */
  readonly params: readonly string[];
  /** What the figure states, given its parameters: held back while an open question asks for one of these. */
  holds(params: Readonly<Record<string, string>>): readonly WithheldFact[];
  /** A problem with the parameters, or null. */
  check?(params: Readonly<Record<string, string>>): LessonProblem | null;
  make(context: WidgetContext, params: Readonly<Record<string, string>>): LessonWidget;
}

/** A lesson's own figure: no parameters, fixed holds. */
export function fixedFigure(make: (context: WidgetContext) => LessonWidget, holds: readonly WithheldFact[]): FigureSpec {
  return { params: [], holds: () => holds, make: (context) => make(context) };
}

/** The names a TeX readout may use, and what each one states. */
const READOUT_NAMES: Readonly<Record<string, WithheldFact | null>> = {
  t: null,
  u: null,
  order: null,
  frame: null,
  q: 'quaternion',
  keys: 'quaternion',
  m: 'matrix',
  euler: 'euler-angles',
};

function readoutScope(state: AppState): Map<string, Value> {
  const { scene, time } = state;
  const q = currentQuat(state);
  const keys = scene.keyframes;
  let i = 0;
  while (i < keys.length - 2 && time > keys[i + 1]!.time) i++;
  const a = keys[i]!, b = keys[i + 1] ?? a;
  const u = b.time > a.time ? Math.min(1, Math.max(0, (time - a.time) / (b.time - a.time))) : 0;
  return new Map<string, Value>([
    ['t', time],
    ['u', u],
    ['order', scene.order],
    ['frame', scene.frame],
    ['q', quatValue(q)],
    ['m', matValue(toMatrix(q))],
    ['euler', vecValue({ x: gimbalAt(scene, time).angles[0], y: gimbalAt(scene, time).angles[1], z: gimbalAt(scene, time).angles[2] })],
    ['keys', keys.map((k) => quatValue(k.q))],
  ]);
}

const texReadout: FigureSpec = {
  params: ['tex', 'label'],
  check(params) {
    if (!params.tex) return lessonProblem('lessonFile.figure.texNeeded');
    try {
      for (const e of checkPlaceholders(params.tex)) {
        for (const name of namesIn(e)) if (!(name in READOUT_NAMES)) return lessonProblem('lessonFile.figure.texName', { name, names: Object.keys(READOUT_NAMES).join(', ') });
      }
    } catch (error) {
      return lessonProblem('lessonFile.figure.texError', {}, { detail: errorPart(error) });
    }
    return null;
  },
  holds(params) {
    const facts = new Set<WithheldFact>(['interpolation']);
    try {
      for (const e of checkPlaceholders(params.tex ?? '')) for (const name of namesIn(e)) {
        const fact = READOUT_NAMES[name];
        if (fact) facts.add(fact);
      }
    } catch {
      // A readout that does not parse is refused by check(); it holds the most it could state.
      facts.add('quaternion').add('matrix').add('euler-angles');
    }
    return [...facts];
  },
  make(_context, params) {
    const element = el('figure', 'lesson-figure');
    const slot = new TexSlot(true);
    element.append(slot.element);
    if (params.label) element.append(el('figcaption', undefined, params.label));
    let shown = '';
    return {
      element,
      update(state) {
        let tex: string;
        try {
          tex = fillPlaceholders(params.tex ?? '', { vars: readoutScope(state) });
        } catch (error) {
          // The problem in the page's language, as TeX's text.
          tex = `\\text{${problemWords(errorPart(error)).replace(/[\\{}$&#^_%~]/g, ' ')}}`;
        }
        if (tex === shown) return;
        shown = tex;
        slot.set(tex);
      },
    };
  },
};

const TABLE_COLUMNS = ['time', 'euler', 'quaternion', 'matrix'] as const;

const sceneTableFigure: FigureSpec = {
  params: ['columns', 'caption'],
  check(params) {
    const columns = (params.columns ?? 'time,euler').split(',');
    const bad = columns.find((c) => !(TABLE_COLUMNS as readonly string[]).includes(c));
    return bad === undefined ? null : lessonProblem('lessonFile.figure.column', { column: bad, columns: TABLE_COLUMNS.join(', ') });
  },
  holds(params) {
    const columns = (params.columns ?? 'time,euler').split(',');
    return [...(columns.includes('quaternion') ? ['quaternion' as const] : []), ...(columns.includes('matrix') ? ['matrix' as const] : [])];
  },
  make(_context, params) {
    const columns = (params.columns ?? 'time,euler').split(',');
    const heads: Record<string, string> = { time: t('figure.table.time'), euler: t('figure.table.euler'), quaternion: t('figure.table.quaternion'), matrix: t('figure.table.matrix') };
    const table = dataTable(params.caption || t('figure.table.keys'), [t('figure.key'), ...columns.map((c) => heads[c]!)]);
    const element = el('figure', 'lesson-figure');
    element.append(table.element);
    let shown: Scene | null = null;
    return {
      element,
      update(state) {
        if (state.scene === shown) return;
        shown = state.scene;
        table.setRows(
          state.scene.keyframes.map((k, i) => [
            String(i + 1),
            ...columns.map((c) =>
              c === 'time' ? formatValue(k.time) : c === 'euler' ? formatValue(vecValue({ x: k.euler[0], y: k.euler[1], z: k.euler[2] }))
              : c === 'quaternion' ? formatValue(quatValue(k.q)) : formatValue(matValue(toMatrix(k.q))),
            ),
          ]),
        );
      },
    };
  },
};

let sliders = 0;

const slider: FigureSpec = {
  params: ['label'],
  holds: () => [],
  make(context, params) {
    const element = el('figure', 'lesson-figure');
    const id = `lesson-slider-${++sliders}`;
    const label = el('label', undefined, params.label || t('figure.slider.playhead'));
    label.htmlFor = id;
    const input = el('input');
    input.type = 'range';
    input.id = id;
    input.step = '0.01';
    const out = el('output');
    out.htmlFor.add(id);
    input.addEventListener('input', () => context.commands.seek(Number(input.value)));
    element.append(label, input, out);
    let shown = '';
    return {
      element,
      update(state) {
        const { start, end } = keyRange(state.scene);
        const key = `${start}:${end}:${state.time}`;
        if (key === shown) return;
        shown = key;
        input.min = String(start);
        input.max = String(end);
        input.value = String(state.time);
        const text = t('units.seconds', { value: formatValue(state.time) });
        input.setAttribute('aria-valuetext', text);
        out.textContent = text;
      },
    };
  },
};

export const GENERIC_FIGURES: Readonly<Record<string, FigureSpec>> = {
  'tex-readout': texReadout,
  'scene-table': sceneTableFigure,
  slider,
};
