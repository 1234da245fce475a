// The task templates a teacher builds a task from in the lesson editor: the five kinds of
// question, each one example document of src/lessons/templates/ (../templateLibrary.ts). A
// kind names the params of its document that draw the fresh numbers — each a range drawn in
// steps, `round(min + step * int(0, n), 6)` — and, when its document asks more than one thing,
// the param that picks which. The editor's builder takes the document's task as written and
// fills in the teacher's ranges (each checked with rangeProblem first) and choice: the task is
// the document's, so the answers, hints and scenes are written once, in the lesson format.
// The words the editor shows of each kind (its name, description, range labels and questions)
// are the catalogue's authoring.tpl.* messages, read in the page's language when shown; the
// task's own words (its prompt, question, fields, hints, feedback) are its document's translation
// into the page's language where there is one (`<id>.<locale>.md` beside it), else English.
import { formatNumber, getLocale, t, type MessageKey } from '../../i18n';
import type { DocTask, DocTemplate, LessonDocument } from '../doc/document';
import { readTranslation } from '../doc/locale';
import { REGISTRY } from '../doc/registry';
import { TEMPLATE_FILES, templateTranslation, type TemplateFile } from '../templateLibrary';
import { parseDocument } from './documents';

/** A range the teacher sets for one kind of fresh number: drawn in steps of `step` from [min, max]. */
export interface RangeSpec {
  readonly id: string;
  readonly label: string;
  readonly unit: string;
  /** The document's range: what the editor starts from. */
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The widest range that still makes a fair question. */
  readonly lowest: number;
  readonly highest: number;
  /** The document's params drawn from this range. */
  readonly params: readonly string[];
  /** The questions (variant values) that use it, when not all do. */
  readonly asks?: readonly string[];
}

export interface VariantSpec {
  readonly label: string;
  /** The document's param that picks what a question asks, `pick([...])` over the choices' values. */
  readonly param: string;
  /** ANY_VARIANT first: the document as written, a different one each question. */
  readonly choices: readonly { readonly value: string; readonly label: string }[];
}

export type Ranges = Readonly<Record<string, readonly [number, number]>>;

/** What the editor keeps of a task built from a template, to edit it again. */
export interface TaskChoice {
  readonly template: TemplateId;
  readonly ranges: Ranges;
  readonly variant: string;
  readonly rounds: number;
}

export interface TaskTemplate {
  readonly id: TemplateId;
  /** The example document's title. */
  readonly title: string;
  /** A short name, for the template picker (the description says the rest). */
  readonly name: string;
  /** One line for the template picker. */
  readonly description: string;
  readonly ranges: readonly RangeSpec[];
  readonly variant?: VariantSpec;
  /** The example document. */
  readonly file: TemplateFile;
}

export const TEMPLATE_IDS = ['euler-at-time', 'lock-combination', 'quaternion-product', 'slerp-weights', 'which-order-locks'] as const;
export type TemplateId = (typeof TEMPLATE_IDS)[number];

export const MIN_ROUNDS = 1;
export const MAX_ROUNDS = 10;
/** The variant that keeps the document's own pick: each question asks one of them. */
export const ANY_VARIANT = 'any';

const literal = (x: number): string => String(Number(x.toFixed(6)));

/** An expression drawing a number from [min, max] in steps of `step`, both ends included. */
export function drawExpression(min: number, max: number, step: number): string {
  const count = Math.max(0, Math.floor((max - min) / step + 1e-9));
  return `round(${literal(min)} + ${literal(step)} * int(0, ${count}), 6)`;
}

const DRAW = /^round\((-?\d+(?:\.\d+)?) \+ (\d+(?:\.\d+)?) \* int\(0, (\d+)\), 6\)$/;

/** The range a draw expression of drawExpression's form stands for, or null for any other expression. */
export function drawRange(expression: string): { min: number; max: number; step: number } | null {
  const m = DRAW.exec(expression.trim());
  if (!m) return null;
  const [min, step, count] = [Number(m[1]), Number(m[2]), Number(m[3])];
  return { min, max: Number((min + step * count).toFixed(6)), step };
}

/** The `params:` of a template document's task, as written (name → expression), read without parsing the whole document. */
function paramsOf(text: string): Map<string, string> {
  const lines = text.split('\n');
  const start = lines.findIndex((l) => /^ {4}params:\s*$/.test(l));
  const params = new Map<string, string>();
  for (const line of lines.slice(start + 1)) {
    if (/^\s*#/.test(line)) continue;
    const m = /^ {6}([A-Za-z_][A-Za-z0-9_]*): (.+)$/.exec(line);
    if (!m) break;
    params.set(m[1]!, m[2]!.replace(/^'(.*)'$/, '$1'));
  }
  return params;
}

/** A kind's words are message keys: the template's fields read them in the page's language. */
type Worded<T, K extends keyof T> = Omit<T, K> & { readonly [P in K & string as `${P}Key`]: MessageKey };

interface KindSpec {
  readonly titleKey: MessageKey;
  readonly nameKey: MessageKey;
  readonly descriptionKey: MessageKey;
  readonly ranges: readonly Worded<Omit<RangeSpec, 'min' | 'max' | 'step'>, 'label'>[];
  readonly variant?: { readonly param: string; readonly choices: readonly Worded<VariantSpec['choices'][number], 'label'>[] };
}

/** `object` with each of `words`' fields a getter of its message (so a test in another language reads that language's). */
function worded<T extends object>(object: T, words: Readonly<Record<string, MessageKey>>): T {
  for (const [field, key] of Object.entries(words)) Object.defineProperty(object, field, { get: () => t(key), enumerable: true });
  return object;
}

const ANY = { value: ANY_VARIANT, labelKey: 'authoring.tpl.any' } as const;

/** What the editor lets a teacher change in each kind's document. */
const KINDS: Readonly<Record<TemplateId, KindSpec>> = {
  'euler-at-time': {
    titleKey: 'authoring.tpl.eulerAtTime',
    nameKey: 'authoring.tpl.eulerAtTime.name',
    descriptionKey: 'authoring.tpl.eulerAtTime.about',
    ranges: [
      { id: 'angle', labelKey: 'authoring.tpl.eulerAtTime.angle', unit: '°', lowest: -180, highest: 180, params: ['kx', 'ky', 'kz'] },
      { id: 'time', labelKey: 'authoring.tpl.eulerAtTime.time', unit: 's', lowest: 0.1, highest: 1.9, params: ['t'] },
    ],
  },
  'lock-combination': {
    titleKey: 'authoring.tpl.lockCombination',
    nameKey: 'authoring.tpl.lockCombination.name',
    descriptionKey: 'authoring.tpl.lockCombination.about',
    ranges: [{ id: 'angle', labelKey: 'authoring.tpl.lockCombination.angle', unit: '°', lowest: -170, highest: 170, params: ['a', 'c'] }],
  },
  'quaternion-product': {
    titleKey: 'authoring.tpl.quaternionProduct',
    nameKey: 'authoring.tpl.quaternionProduct.name',
    descriptionKey: 'authoring.tpl.quaternionProduct.about',
    ranges: [
      { id: 'component', labelKey: 'authoring.tpl.quaternionProduct.component', unit: '', lowest: -9, highest: 9, params: ['aw', 'ax', 'ay', 'az', 'bw', 'bx', 'by', 'bz'], asks: ['product'] },
      { id: 'angle', labelKey: 'authoring.tpl.quaternionProduct.angle', unit: '°', lowest: -180, highest: 180, params: ['angle'], asks: ['sandwich', 'matrix'] },
      { id: 'vector', labelKey: 'authoring.tpl.quaternionProduct.vector', unit: '', lowest: -9, highest: 9, params: ['v1', 'v2', 'v3'], asks: ['sandwich'] },
    ],
    variant: {
      param: 'ask',
      choices: [
        ANY,
        { value: 'product', labelKey: 'authoring.tpl.quaternionProduct.product' },
        { value: 'sandwich', labelKey: 'authoring.tpl.quaternionProduct.sandwich' },
        { value: 'matrix', labelKey: 'authoring.tpl.quaternionProduct.matrix' },
      ],
    },
  },
  'slerp-weights': {
    titleKey: 'authoring.tpl.slerpWeights',
    nameKey: 'authoring.tpl.slerpWeights.name',
    descriptionKey: 'authoring.tpl.slerpWeights.about',
    ranges: [
      { id: 'angle', labelKey: 'authoring.tpl.slerpWeights.angle', unit: '°', lowest: 10, highest: 179, params: ['angle'] },
      { id: 'u', labelKey: 'authoring.tpl.slerpWeights.u', unit: '', lowest: 0.05, highest: 0.95, params: ['u'] },
    ],
    variant: {
      param: 'ask',
      choices: [ANY, { value: 'angle', labelKey: 'authoring.tpl.slerpWeights.askAngle' }, { value: 'weights', labelKey: 'authoring.tpl.slerpWeights.weights' }],
    },
  },
  'which-order-locks': {
    titleKey: 'authoring.tpl.whichOrderLocks',
    nameKey: 'authoring.tpl.whichOrderLocks.name',
    descriptionKey: 'authoring.tpl.whichOrderLocks.about',
    ranges: [{ id: 'angle', labelKey: 'authoring.tpl.whichOrderLocks.angle', unit: '°', lowest: 5, highest: 175, params: ['turn'] }],
  },
};

/** A kind with its document's ranges; throws when the document and the kind disagree (the unit tests read every kind). */
function templateOf(id: TemplateId): TaskTemplate {
  const file = TEMPLATE_FILES.find((f) => f.id === id);
  if (!file) throw new Error(`no example document src/lessons/templates/${id}.md`);
  const kind = KINDS[id];
  const params = paramsOf(file.text);
  const ranges = kind.ranges.map(({ labelKey, ...spec }) => {
    const draws = spec.params.map((name) => drawRange(params.get(name) ?? ''));
    const first = draws[0];
    if (!first || draws.some((d) => !d || d.min !== first.min || d.max !== first.max || d.step !== first.step)) {
      throw new Error(`${id}.md: the params ${spec.params.join(', ')} must each be one draw, round(min + step * int(0, n), 6)`);
    }
    return worded({ ...spec, ...first } as RangeSpec, { label: labelKey });
  });
  let variant: VariantSpec | undefined;
  if (kind.variant) {
    const values = kind.variant.choices.filter((c) => c.value !== ANY_VARIANT).map((c) => JSON.stringify(c.value)).join(', ');
    if (params.get(kind.variant.param) !== `pick([${values}])`) throw new Error(`${id}.md: the param ${kind.variant.param} must be pick([${values}])`);
    const choices = kind.variant.choices.map(({ value, labelKey }) => worded({ value } as VariantSpec['choices'][number], { label: labelKey }));
    variant = worded({ param: kind.variant.param, choices } as unknown as VariantSpec, { label: 'authoring.question' });
  }
  const template = { id, ranges, ...(variant ? { variant } : {}), file } as unknown as TaskTemplate;
  return worded(template, { title: kind.titleKey, name: kind.nameKey, description: kind.descriptionKey });
}

export const TASK_TEMPLATES: readonly TaskTemplate[] = Object.freeze(TEMPLATE_IDS.map(templateOf));

export function templateById(id: string): TaskTemplate | undefined {
  return TASK_TEMPLATES.find((t) => t.id === id);
}

/** Whether a range matters for the question picked (every range does for ANY_VARIANT). */
export function rangeUsed(spec: RangeSpec, variant: string): boolean {
  return !spec.asks || variant === ANY_VARIANT || spec.asks.includes(variant);
}

/**
 * The questions that draw from a range, by their labels, when only some of the kind's questions
 * do (e.g. only "A vector turned: q v q̄" draws v): with "Any of them" the editor shows every
 * range that any question uses, each saying which. Empty when every question uses it.
 */
export function rangeQuestions(template: TaskTemplate, spec: RangeSpec): string[] {
  if (!spec.asks || !template.variant) return [];
  return template.variant.choices.filter((c) => spec.asks!.includes(c.value)).map((c) => c.label);
}

/** Why a range the teacher typed cannot make fair questions, or null when it can (in the page's language). */
export function rangeProblem(spec: RangeSpec, range: readonly [number, number]): string | null {
  const [min, max] = range;
  const unit = spec.unit;
  if (!Number.isFinite(min) || !Number.isFinite(max)) return t('authoring.range.notNumbers');
  if (min < spec.lowest || max > spec.highest) return t('authoring.range.within', { lowest: formatNumber(spec.lowest), highest: formatNumber(spec.highest), unit });
  if (min > max) return t('authoring.range.order');
  if (max - min < spec.step) return t('authoring.range.room', { step: formatNumber(spec.step), unit });
  return null;
}

/**
 * An example document in the page's language: its translation read over it where there is one
 * (its words: title, captions, task, text), with the text a teacher edits; else as written.
 */
export function exampleInPageLanguage(file: TemplateFile): { document: LessonDocument; text: string } | null {
  const parsed = parseDocument(file.text, `src/lessons/templates/${file.id}.md`);
  if (!parsed.ok) return null;
  const locale = getLocale();
  const translation = templateTranslation(file.id, locale);
  const translated = translation && readTranslation(translation.text, translation.file, locale, parsed.document, REGISTRY, { trial: false });
  return translated && translated.ok ? { document: translated.document, text: translation.text } : { document: parsed.document, text: file.text };
}

const tasks = new Map<string, DocTask>();

/** The example document's task as written, in the page's language where it is translated (parsed once per language, when first needed). */
function documentTask(template: TaskTemplate): DocTask {
  const locale = getLocale();
  const key = `${template.id} ${locale}`;
  let task = tasks.get(key);
  if (!task) {
    const parsed = parseDocument(template.file.text, `src/lessons/templates/${template.id}.md`);
    if (!parsed.ok || !parsed.document.task.template) throw new Error(`the example document ${template.id}.md does not read as a template task`);
    task = parsed.document.task;
    const translation = templateTranslation(template.id, locale);
    // The build checked the translation against its base; one that does not read keeps the base's words.
    const translated = translation && readTranslation(translation.text, translation.file, locale, parsed.document, REGISTRY, { trial: false });
    if (translated && translated.ok) task = translated.document.task;
    tasks.set(key, task);
  }
  return task;
}

/** The default choice for a template: its document's ranges, its own pick of questions, and its rounds unless given. */
export function defaultChoice(id: TemplateId, rounds?: number): TaskChoice {
  const template = templateById(id)!;
  return {
    template: id,
    ranges: Object.fromEntries(template.ranges.map((r) => [r.id, [r.min, r.max] as const])),
    variant: template.variant ? ANY_VARIANT : '',
    rounds: rounds ?? documentTask(template).rounds,
  };
}

/** The task of the lesson format for a choice (ranges already checked): the document's task with the choice filled in. */
export function buildTask(choice: TaskChoice): DocTask {
  const template = templateById(choice.template)!;
  const task = documentTask(template);
  const fill = new Map<string, string>();
  for (const spec of template.ranges) {
    const [min, max] = choice.ranges[spec.id] ?? [spec.min, spec.max];
    for (const name of spec.params) fill.set(name, drawExpression(min, max, spec.step));
  }
  const variant = template.variant;
  if (variant && choice.variant !== ANY_VARIANT && variant.choices.some((c) => c.value === choice.variant)) fill.set(variant.param, JSON.stringify(choice.variant));
  const written = task.template!;
  const filled: DocTemplate = { ...written, params: written.params.map(([name, e]) => [name, fill.get(name) ?? e] as const) };
  return { ...task, rounds: Math.min(MAX_ROUNDS, Math.max(MIN_ROUNDS, Math.round(choice.rounds))), template: filled };
}
