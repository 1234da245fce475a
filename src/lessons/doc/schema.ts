// Reading a lesson document (docs/lesson-format.md): the YAML header is parsed with the
// `yaml` package (so every node knows its line), every field is checked, and the Markdown
// text is split into blocks. Bad input gives errors naming the file, the line and the
// field; nothing throws. serializeLessonDocument writes a document back as text.
import { Document, isMap, isSeq, LineCounter, parseDocument, visit, type Node as YamlNode } from 'yaml';
import { EULER_ORDERS, type EulerFrame, type EulerOrder, type Quat } from '../../math';
import { WITHHELD_FACTS, type WithheldFact } from '../../model/lessonSession';
import { applySceneInput, type SceneInput } from '../../model/sceneInput';
import { defaultScene, keyRange } from '../../model/scene';
import type { ViewId } from '../types';
import {
  type DocBlock, type DocCanonicalRule, type DocField, type DocKind, type DocListItem, type DocMistake, type DocOptionsEach, type DocSceneTemplate, type DocStep,
  type DocTask, type DocTemplate, type DocumentError, type LessonDocument,
} from './document';
import { checkPlaceholders, ExprError, MAX_EXPR_LENGTH, parseExpr } from './expr';
import type { MessageKey, MessageValues } from '../../i18n';
import { englishWords, errorPart, lessonProblem, type LessonProblem, type ProblemPart } from './problem';
import { LESSON_REF, parseBlocks, refsIn, serializeBlocks } from './markdown';
import { seededRandom } from '../random';
import { matches } from '../judge';
import { EACH_NAMES, templateBase, templateMaker, TemplateError } from './template';

/** What the reader must know of the registries: figure names with their parameters, generator names. */
export interface RegistryNames {
  readonly figures: ReadonlyMap<string, { readonly params: readonly string[]; check?(params: Readonly<Record<string, string>>): LessonProblem | null }>;
  readonly generators: ReadonlySet<string>;
  /** The lesson ids a reference may name; without it references are not checked. */
  readonly lessons?: ReadonlySet<string>;
}

/** Seeds a template is tried with when its document is read: a template that fails for one of them is refused. */
export const TRIAL_SEEDS = 20;

export const LESSON_ID = /^[a-z0-9-]{1,40}$/;
export const FIELD_ID = /^[a-z][a-zA-Z0-9_]{0,30}$/;
const PARAM_NAME = /^[A-Za-z_][A-Za-z0-9_]{0,30}$/;
const MISCONCEPTION = /^[a-z0-9-]{1,40}$/;
/** Names a template gets from the lesson: the round, and the preset's keys. */
const RESERVED = ['round', 'keys'];
export const VIEWS: readonly ViewId[] = ['gimbal', 'sphere', 'stage', 'plots'];

/** Bounds: a document larger than these is surely not a lesson (and could hang a student's page). */
export const LIMITS = {
  documentChars: 200_000,
  blocks: 200,
  textChars: 4000,
  listItems: 30,
  steps: 20,
  captionChars: 400,
  titleChars: 80,
  shortChars: 12,
  slidesChars: 40,
  promptChars: 400,
  params: 40,
  where: 20,
  fields: 8,
  options: 12,
  solutions: 8,
  mistakes: 12,
  hints: 8,
  working: 12,
  figureParamChars: 400,
  rounds: 10,
  tries: 1000,
  canonical: 12,
  kinds: 10,
  // Lists built by the draw: lists per template, variants per kind.
  lists: 8,
  variants: 6,
} as const;

/** Refused in TeX: links, raw HTML, images and macro definitions (KaTeX's trust is off; these are refused before it). */
const BAD_TEX = /\\(?:href|url|html\w*|includegraphics|def|gdef|edef|xdef|let|newcommand|renewcommand|providecommand)\b/;
/** Anything that looks like an HTML tag or comment. */
const HTML = /<[a-zA-Z!/?]/;

type Path = readonly (string | number)[];

export const pathText = (path: Path): string =>
  path.reduce<string>((s, p) => (typeof p === 'number' ? `${s}[${p}]` : s ? `${s}.${p}` : p), '');

/** What a value of the file is, as a problem's part: a text quoted as written, "a list of 3", "nothing", "a mapping", a number. */
function describe(value: unknown): ProblemPart {
  if (typeof value === 'string') return { text: JSON.stringify(value.length > 40 ? value.slice(0, 40) + '…' : value) };
  if (Array.isArray(value)) return lessonProblem('lessonFile.got.list', { count: value.length });
  if (value === null || value === undefined) return lessonProblem('lessonFile.got.nothing');
  return typeof value === 'object' ? lessonProblem('lessonFile.got.mapping') : lessonProblem('lessonFile.got.value', { value: String(value) });
}

/** A problem whose `got` is what the file gives. */
const gotProblem = (key: MessageKey, value: unknown, values: MessageValues = {}, parts: Readonly<Record<string, ProblemPart>> = {}): LessonProblem => lessonProblem(key, values, { ...parts, got: describe(value) });

const isRecord = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

/** The checks, with errors collected and placed on the line of the node they are about. */
export class Checker {
  readonly errors: DocumentError[] = [];
  constructor(
    readonly file: string,
    private readonly doc: Document | null,
    private readonly counter: LineCounter | null,
    /** File line of the header's first line. */
    private readonly offset: number,
  ) {}

  lineOf(path: Path): number {
    if (!this.doc || !this.counter) return this.offset;
    for (let p = path.length; p >= 0; p--) {
      const node = path.length === 0 ? this.doc.contents : (this.doc.getIn(path.slice(0, p), true) as YamlNode | undefined);
      const range = (node as { range?: [number, number, number] } | undefined)?.range;
      if (range) return this.counter.linePos(range[0]).line + this.offset - 1;
      if (p === 0) break;
    }
    return this.offset;
  }

  /** An error on the field at `path` (on `line`, else the line of its node): the problem, its message the problem in English. */
  err(path: Path, problem: LessonProblem, line?: number): void {
    if (this.errors.length >= 100) return;
    this.errors.push({ file: this.file, line: line ?? this.lineOf(path), field: pathText(path) || 'header', message: englishWords(problem), problem });
  }

  record(value: unknown, path: Path, required: readonly string[], optional: readonly string[]): Record<string, unknown> | null {
    if (!isRecord(value)) {
      this.err(path, gotProblem('lessonFile.notMapping', value));
      return null;
    }
    for (const key of Object.keys(value)) {
      if (!required.includes(key) && !optional.includes(key)) {
        this.err([...path, key], lessonProblem('lessonFile.unknownField', { name: JSON.stringify(key), fields: [...required, ...optional].join(', ') }));
      }
    }
    for (const key of required) if (!(key in value)) this.err(path, lessonProblem('lessonFile.missingField', { name: key }));
    return value;
  }

  text(value: unknown, path: Path, max: number, options: { empty?: boolean; tex?: boolean } = {}): string | null {
    if (typeof value === 'number' || typeof value === 'boolean') value = String(value);
    if (typeof value !== 'string') {
      this.err(path, gotProblem('lessonFile.notText', value));
      return null;
    }
    if (!options.empty && value.trim() === '') this.err(path, lessonProblem('lessonFile.empty'));
    else if (value.length > max) this.err(path, lessonProblem('lessonFile.tooLong', { length: value.length, max }));
    else if (!this.safe(value, path, options.tex ?? true)) return null;
    return value;
  }

  /** No HTML, no dangerous TeX, $ signs paired, lesson references well formed. */
  safe(value: string, path: Path, tex: boolean, line?: number): boolean {
    if (HTML.test(value)) {
      this.err(path, lessonProblem('lessonFile.html', { found: HTML.exec(value)![0] }), line);
      return false;
    }
    if (BAD_TEX.test(value)) {
      this.err(path, lessonProblem('lessonFile.badTex', { command: BAD_TEX.exec(value)![0] }), line);
      return false;
    }
    if (tex && (value.split('$').length - 1) % 2 === 1) {
      this.err(path, lessonProblem('lessonFile.openDollar'), line);
      return false;
    }
    for (const m of value.matchAll(/\]\(lesson:([^)\s]*)\)?/g)) {
      if (!LESSON_ID.test(m[1]!) || !m[0].endsWith(')')) {
        this.err(path, lessonProblem('lessonFile.badRef', { ref: m[0].slice(0, 60) }), line);
        return false;
      }
    }
    return true;
  }

  number(value: unknown, path: Path, min: number, max: number, integer = false): number | null {
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      this.err(path, gotProblem('lessonFile.notNumber', value));
      return null;
    }
    if (value < min || value > max) {
      this.err(path, lessonProblem('lessonFile.range', { min, max, value }));
      return null;
    }
    if (integer && !Number.isInteger(value)) {
      this.err(path, lessonProblem('lessonFile.whole', { value }));
      return null;
    }
    return value;
  }

  oneOf<T extends string>(value: unknown, path: Path, options: readonly T[], what: string): T | null {
    if (typeof value !== 'string' || !options.includes(value as T)) {
      this.err(path, gotProblem('lessonFile.notOneOf', value, { what, options: options.join(', ') }));
      return null;
    }
    return value as T;
  }

  list(value: unknown, path: Path, min: number, max: number): unknown[] | null {
    if (!Array.isArray(value)) {
      this.err(path, gotProblem('lessonFile.notList', value));
      return null;
    }
    if (value.length < min || value.length > max) {
      this.err(path, lessonProblem('lessonFile.listLength', { same: min === max ? 'yes' : 'no', min, max, length: value.length }));
      return null;
    }
    return value;
  }

  expr(value: unknown, path: Path): string | number | null {
    if (typeof value === 'number' && Number.isFinite(value)) return value;
    if (typeof value === 'boolean') return String(value);
    if (typeof value !== 'string') {
      this.err(path, gotProblem('lessonFile.notExpr', value));
      return null;
    }
    try {
      parseExpr(value);
      return value;
    } catch (error) {
      this.err(path, lessonProblem('lessonFile.quoted', { text: value.slice(0, 60) }, { detail: errorPart(error) }));
      return null;
    }
  }

  template(value: unknown, path: Path, max: number): string | null {
    const text = this.text(value, path, max);
    if (text === null) return null;
    try {
      checkPlaceholders(text);
    } catch (error) {
      this.err(path, (error as ExprError).problem);
      return null;
    }
    return text;
  }
}

function checkView(c: Checker, value: unknown, path: Path): LessonDocument['view'] | null {
  const r = c.record(value, path, [], ['antipodes', 'sphereMode']);
  if (!r) return null;
  const out: { antipodes?: boolean; sphereMode?: 'stereographic' | 'ball' } = {};
  if ('antipodes' in r) {
    if (typeof r.antipodes !== 'boolean') c.err([...path, 'antipodes'], gotProblem('lessonFile.notBoolean', r.antipodes));
    else out.antipodes = r.antipodes;
  }
  if ('sphereMode' in r) {
    const mode = c.oneOf(r.sphereMode, [...path, 'sphereMode'], ['stereographic', 'ball'] as const, 'sphereMode');
    if (mode) out.sphereMode = mode;
  }
  return out;
}

function checkScene(c: Checker, value: unknown, path: Path, complete: boolean): SceneInput | null {
  const r = c.record(value, path, complete ? ['order', 'frame', 'keyframes', 'compare'] : [], ['order', 'frame', 'keyframes', 'compare', 'slerpPath', 'time']);
  if (!r) return null;
  if (Array.isArray(r.keyframes) && r.keyframes.length > 16) {
    c.err([...path, 'keyframes'], lessonProblem('lessonFile.sceneKeys', { max: 16, count: r.keyframes.length }));
    return null;
  }
  try {
    const { scene, time } = applySceneInput(r, defaultScene(), 0);
    const { start, end } = keyRange(scene);
    if (r.time !== undefined && (time < start || time > end)) c.err([...path, 'time'], lessonProblem('lessonFile.sceneTime', { start, end }));
  } catch (error) {
    // The scene check names the field first ("keyframes[1].time must …"): point at it when it can be found.
    const message = (error as Error).message;
    const head = /^([a-zA-Z]+)(?:\[(\d+)\])?/.exec(message);
    const sub: Path = head && head[1]! in r ? (head[2] !== undefined ? [head[1]!, Number(head[2])] : [head[1]!]) : [];
    c.err([...path, ...sub], lessonProblem('lessonFile.detail', {}, { detail: errorPart(error) }));
    return null;
  }
  return r as SceneInput;
}

/** A scene template: literal values, or "=expression" strings (checked to parse). */
function checkSceneTemplate(c: Checker, value: unknown, path: Path): DocSceneTemplate | null {
  const r = c.record(value, path, [], ['order', 'frame', 'keyframes', 'compare', 'slerpPath', 'time']);
  if (!r) return null;
  let ok = true;
  const walk = (v: unknown, p: Path, depth: number): void => {
    if (depth > 6) {
      c.err(p, lessonProblem('lessonFile.nested'));
      ok = false;
    } else if (typeof v === 'string' && v.startsWith('=')) {
      if (c.expr(v.slice(1), p) === null) ok = false;
    } else if (Array.isArray(v)) {
      if (v.length > 16) {
        c.err(p, lessonProblem('lessonFile.sceneItems', { max: 16 }));
        ok = false;
      } else v.forEach((x, i) => walk(x, [...p, i], depth + 1));
    } else if (isRecord(v)) {
      for (const [k, x] of Object.entries(v)) walk(x, [...p, k], depth + 1);
    } else if (typeof v === 'string') {
      if (v.length > 40) {
        c.err(p, lessonProblem('lessonFile.sceneValueLong'));
        ok = false;
      }
    } else if (typeof v !== 'number' && typeof v !== 'boolean') {
      c.err(p, gotProblem('lessonFile.sceneValue', v));
      ok = false;
    }
  };
  walk(r, path, 0);
  return ok ? (r as DocSceneTemplate) : null;
}

function checkField(c: Checker, value: unknown, path: Path): DocField | null {
  if (!isRecord(value)) {
    c.err(path, gotProblem('lessonFile.fieldMapping', value));
    return null;
  }
  const kind = c.oneOf(value.kind, [...path, 'kind'], ['number', 'choice'] as const, 'fieldKind');
  if (kind === 'number') {
    const r = c.record(value, path, ['kind', 'id', 'label', 'tolerance'], ['unit', 'period', 'when']);
    if (!r) return null;
    const when = fieldWhen(c, r.when, path);
    const id = typeof r.id === 'string' && FIELD_ID.test(r.id) ? r.id : (c.err([...path, 'id'], gotProblem('lessonFile.fieldId', r.id)), null);
    const label = c.template(r.label, [...path, 'label'], 60);
    const tolerance = c.number(r.tolerance, [...path, 'tolerance'], 0, 1e6);
    const unit = r.unit === undefined ? undefined : c.text(r.unit, [...path, 'unit'], 12);
    const period = r.period === undefined ? undefined : c.number(r.period, [...path, 'period'], 1e-9, 1e6);
    if (id === null || label === null || tolerance === null || unit === null || period === null || when === null) return null;
    return { kind, id, label, tolerance, ...(unit !== undefined ? { unit } : {}), ...(period !== undefined ? { period } : {}), ...(when !== undefined ? { when } : {}) };
  }
  if (kind === 'choice') {
    const r = c.record(value, path, ['kind', 'id', 'label', 'options'], ['when']);
    if (!r) return null;
    const when = fieldWhen(c, r.when, path);
    const id = typeof r.id === 'string' && FIELD_ID.test(r.id) ? r.id : (c.err([...path, 'id'], gotProblem('lessonFile.fieldId', r.id)), null);
    const label = c.template(r.label, [...path, 'label'], 60);
    if (isRecord(r.options)) {
      // Options built by the draw: { each, value, label } (lists built by the draw, below).
      const optionsEach = checkOptionsEach(c, r.options, [...path, 'options']);
      if (id === null || label === null || optionsEach === null || when === null) return null;
      return { kind, id, label, options: [], optionsEach, ...(when !== undefined ? { when } : {}) };
    }
    const raw = c.list(r.options, [...path, 'options'], 2, LIMITS.options);
    if (id === null || label === null || raw === null || when === null) return null;
    const options: { value: string; label: string }[] = [];
    raw.forEach((o, i) => {
      const p = [...path, 'options', i];
      const or = c.record(o, p, ['value', 'label'], []);
      if (!or) return;
      const v = c.text(or.value, [...p, 'value'], 40);
      const l = c.template(or.label, [...p, 'label'], 120);
      if (v === null || l === null) return;
      if (options.some((x) => x.value === v)) c.err([...p, 'value'], gotProblem('lessonFile.valueTwice', v));
      else options.push({ value: v, label: l });
    });
    return options.length === raw.length ? { kind, id, label, options, ...(when !== undefined ? { when } : {}) } : null;
  }
  return null;
}

// ---- Lists built by the draw (docs/lesson-format.md, "Lists built by the draw") ----

/** A choice field's `options: { each, value, label }`: one option per element of a list. */
function checkOptionsEach(c: Checker, value: Record<string, unknown>, path: Path): DocOptionsEach | null {
  const r = c.record(value, path, ['each', 'value', 'label'], []);
  if (!r) return null;
  const each = c.expr(r.each, [...path, 'each']);
  const v = c.expr(r.value, [...path, 'value']);
  const label = c.template(r.label, [...path, 'label'], 120);
  if (each === null || v === null || label === null) return null;
  return { each: String(each), value: String(v), label };
}

/** A template's `lists`: an ordered mapping of names to items, each a text or { text, when }. */
function checkLists(c: Checker, value: unknown, path: Path, params: readonly (readonly [string, string])[]): [string, DocListItem[]][] | null {
  if (!isRecord(value)) {
    c.err(path, gotProblem('lessonFile.listsMapping', value));
    return null;
  }
  const out: [string, DocListItem[]][] = [];
  const entries = Object.entries(value);
  if (entries.length > LIMITS.lists) c.err(path, lessonProblem('lessonFile.tooManyLists', { max: LIMITS.lists, count: entries.length }));
  for (const [name, raw] of entries.slice(0, LIMITS.lists)) {
    const p = [...path, name];
    if (!PARAM_NAME.test(name)) c.err(p, gotProblem('lessonFile.notName', name));
    else if ([...RESERVED, ...EACH_NAMES].includes(name)) c.err(p, lessonProblem('lessonFile.reservedName', { name }));
    else if (params.some(([n]) => n === name)) c.err(p, lessonProblem('lessonFile.nameIsParam', { name }));
    const items = c.list(raw, p, 1, LIMITS.listItems) ?? [];
    const read = items.map((item, i): DocListItem | null => {
      if (!isRecord(item)) {
        const text = c.template(item, [...p, i], 1000);
        return text === null ? null : { text };
      }
      const ir = c.record(item, [...p, i], ['text'], ['when']);
      if (!ir) return null;
      const text = c.template(ir.text, [...p, i, 'text'], 1000);
      const when = ir.when === undefined ? undefined : c.expr(ir.when, [...p, i, 'when']);
      if (text === null || when === null) return null;
      return { text, ...(when !== undefined ? { when: String(when) } : {}) };
    });
    if (read.every((x): x is DocListItem => x !== null)) out.push([name, read]);
  }
  return out;
}

/** Does a template use each (in a text, its options or its mistakes)? Then `item` and `index` are each's, not params. */
function usesEach(r: Record<string, unknown>): boolean {
  return /\{\s*each\s/.test(JSON.stringify([r.question, r.working, r.lists])) || JSON.stringify([r.fields, r.mistakes]).includes('"each"');
}

// ---- end of lists built by the draw ----

/** A field's `when`: the expression that says whether a question asks the field (absent: always). */
function fieldWhen(c: Checker, value: unknown, path: Path): string | undefined | null {
  if (value === undefined) return undefined;
  const when = c.expr(value, [...path, 'when']);
  return when === null ? null : String(when);
}

function checkAnswer(c: Checker, value: unknown, path: Path, fields: readonly DocField[]): Record<string, string | number> | null {
  if (!isRecord(value)) {
    c.err(path, gotProblem('lessonFile.answerMapping', value));
    return null;
  }
  const out: Record<string, string | number> = {};
  let ok = true;
  for (const [key, v] of Object.entries(value)) {
    if (!fields.some((f) => f.id === key)) {
      c.err([...path, key], lessonProblem('lessonFile.noSuchField', { name: JSON.stringify(key), fields: fields.map((f) => f.id).join(', ') }));
      ok = false;
      continue;
    }
    const e = c.expr(v, [...path, key]);
    if (e === null) ok = false;
    else out[key] = e;
  }
  return ok ? out : null;
}

/** An ordered mapping of names to expressions (params, given). */
function namedExprs(c: Checker, value: unknown, path: Path): [string, string][] {
  const out: [string, string][] = [];
  if (!isRecord(value)) {
    c.err(path, gotProblem('lessonFile.namesMapping', value));
    return out;
  }
  const entries = Object.entries(value);
  if (entries.length > LIMITS.params) c.err(path, lessonProblem('lessonFile.tooManyNames', { max: LIMITS.params, count: entries.length }));
  for (const [name, v] of entries.slice(0, LIMITS.params)) {
    if (!PARAM_NAME.test(name)) c.err([...path, name], gotProblem('lessonFile.notName', name));
    else if (RESERVED.includes(name)) c.err([...path, name], lessonProblem('lessonFile.reservedName', { name }));
    const e = c.expr(v, [...path, name]);
    if (e !== null) out.push([name, String(e)]);
  }
  return out;
}

function checkTemplate(c: Checker, value: unknown, path: Path): DocTemplate | null {
  const r = c.record(value, path, ['params', 'question', 'fields', 'solutions', 'hints', 'explanation'], [
    'where', 'tries', 'mistakes', 'given', 'canonical', 'comment', 'working', 'situation', 'reveal', 'revealView', 'withhold', 'lists',
  ]);
  if (!r) return null;
  const errorsBefore = c.errors.length;
  const params = namedExprs(c, r.params, [...path, 'params']);
  const lists = r.lists === undefined ? undefined : checkLists(c, r.lists, [...path, 'lists'], params);
  if (usesEach(r)) {
    for (const [name] of params) if ((EACH_NAMES as readonly string[]).includes(name)) c.err([...path, 'params', name], lessonProblem('lessonFile.eachName', { name }));
  }
  const where = r.where === undefined ? undefined : (c.list(r.where, [...path, 'where'], 0, LIMITS.where) ?? []).map((w, i) => c.expr(w, [...path, 'where', i]));
  const tries = r.tries === undefined ? undefined : c.number(r.tries, [...path, 'tries'], 1, LIMITS.tries, true);
  const question = c.template(r.question, [...path, 'question'], LIMITS.textChars);
  const rawFields = c.list(r.fields, [...path, 'fields'], 1, LIMITS.fields) ?? [];
  const fields = rawFields.map((f, i) => checkField(c, f, [...path, 'fields', i])).filter((f): f is DocField => f !== null);
  fields.forEach((f, i) => {
    if (fields.findIndex((g) => g.id === f.id) !== i) c.err([...path, 'fields', i, 'id'], lessonProblem('lessonFile.idTwice', { id: f.id }));
  });
  const solutions = (c.list(r.solutions, [...path, 'solutions'], 1, LIMITS.solutions) ?? []).map((s, i) => {
    const answer = checkAnswer(c, s, [...path, 'solutions', i], fields);
    if (answer) for (const f of fields) if (!(f.id in answer)) c.err([...path, 'solutions', i], lessonProblem('lessonFile.noValueFor', { id: f.id }));
    return answer;
  });
  const mistakes = r.mistakes === undefined ? undefined : (c.list(r.mistakes, [...path, 'mistakes'], 0, LIMITS.mistakes) ?? []).map((m, i): DocMistake | null => {
    const p = [...path, 'mistakes', i];
    const mr = c.record(m, p, ['answer', 'feedback'], ['when', 'name', 'each']);
    if (!mr) return null;
    const answer = checkAnswer(c, mr.answer, [...p, 'answer'], fields);
    const feedback = c.template(mr.feedback, [...p, 'feedback'], 1000);
    const when = mr.when === undefined ? undefined : c.expr(mr.when, [...p, 'when']);
    const each = mr.each === undefined ? undefined : c.expr(mr.each, [...p, 'each']);
    if (each === null) return null;
    const name = mr.name === undefined ? undefined : typeof mr.name === 'string' && MISCONCEPTION.test(mr.name) ? mr.name
      : (c.err([...p, 'name'], gotProblem('lessonFile.misconception', mr.name)), null);
    if (!answer || feedback === null || when === null || name === null) return null;
    return { answer, feedback, ...(when !== undefined ? { when: String(when) } : {}), ...(name !== undefined ? { name } : {}), ...(each !== undefined ? { each: String(each) } : {}) };
  });
  const given = r.given === undefined ? undefined : namedExprs(c, r.given, [...path, 'given']);
  const canonical = r.canonical === undefined ? undefined : (c.list(r.canonical, [...path, 'canonical'], 1, LIMITS.canonical) ?? []).map((rule, i) => {
    const p = [...path, 'canonical', i];
    const rr = c.record(rule, p, ['answer'], ['when']);
    if (!rr) return null;
    const answer = checkAnswer(c, rr.answer, [...p, 'answer'], fields);
    const when = rr.when === undefined ? undefined : c.expr(rr.when, [...p, 'when']);
    if (!answer || when === null) return null;
    return { answer, ...(when !== undefined ? { when: String(when) } : {}) };
  });
  const comment = r.comment === undefined ? undefined : c.template(r.comment, [...path, 'comment'], 1000);
  const texts = (key: string, max: number, min = 0) =>
    (c.list(r[key], [...path, key], min, max) ?? []).map((h, i) => c.template(h, [...path, key, i], 1000));
  const hints = texts('hints', LIMITS.hints, 1);
  const working = r.working === undefined ? undefined : texts('working', LIMITS.working);
  const explanation = c.template(r.explanation, [...path, 'explanation'], 1000);
  const situation = r.situation === undefined ? undefined : checkSceneTemplate(c, r.situation, [...path, 'situation']);
  const reveal = r.reveal === undefined ? undefined : checkSceneTemplate(c, r.reveal, [...path, 'reveal']);
  const revealView = r.revealView === undefined ? undefined : checkView(c, r.revealView, [...path, 'revealView']);
  const withhold = r.withhold === undefined ? undefined : (c.list(r.withhold, [...path, 'withhold'], 1, WITHHELD_FACTS.length) ?? []).map((w, i) =>
    c.oneOf(w, [...path, 'withhold', i], WITHHELD_FACTS, 'withheld'),
  );
  if (c.errors.length > errorsBefore) return null;
  return {
    params,
    ...(where !== undefined ? { where: where as string[] } : {}),
    ...(tries != null ? { tries } : {}),
    question: question!,
    fields,
    solutions: solutions as Record<string, string | number>[],
    ...(mistakes !== undefined ? { mistakes: mistakes as DocMistake[] } : {}),
    ...(given !== undefined ? { given } : {}),
    ...(canonical !== undefined ? { canonical: canonical as DocCanonicalRule[] } : {}),
    ...(comment != null ? { comment } : {}),
    hints: hints as string[],
    ...(working !== undefined ? { working: working as string[] } : {}),
    explanation: explanation!,
    ...(situation ? { situation } : {}),
    ...(reveal ? { reveal } : {}),
    ...(revealView ? { revealView } : {}),
    ...(withhold ? { withhold: withhold as WithheldFact[] } : {}),
    ...(lists ? { lists } : {}),
  };
}

/** "solutions[0].value" → ["solutions", 0, "value"]. */
function fieldPath(field: string): Path {
  return field.split(/[.[\]]+/).filter((p) => p !== '').map((p) => (/^\d+$/.test(p) ? Number(p) : p));
}

/** The preset's keys as quaternions (what a template's `keys` holds). */
export function presetKeys(preset: SceneInput | null): Quat[] {
  if (!preset) return [];
  try {
    return applySceneInput(preset, defaultScene(), 0).scene.keyframes.map((k) => k.q);
  } catch {
    return [];
  }
}

/**
 * Draws the template's question for a few seeds: its expressions must evaluate, its scenes be
 * valid, and its canonical form of each solution must still be accepted.
 */
export function tryTemplate(c: Checker, template: DocTemplate, base: Path, keys: readonly Quat[], round: number): void {
  const make = templateMaker(template, templateBase(keys));
  for (let seed = 1; seed <= TRIAL_SEEDS; seed++) {
    try {
      const challenge = make(seededRandom(seed), round);
      for (const key of ['situation', 'reveal'] as const) {
        const scene = challenge[key];
        if (!scene) continue;
        try {
          applySceneInput(scene, defaultScene(), 0);
        } catch (error) {
          c.err([...base, key], lessonProblem('lessonFile.seed', { seed }, { detail: errorPart(error) }));
          return;
        }
      }
      if (challenge.canonical) {
        const refused = challenge.solutions.findIndex((s) => !challenge.solutions.some((t) => matches(challenge.fields, challenge.canonical!(s), t)));
        if (refused >= 0) {
          c.err([...base, 'canonical'], lessonProblem('lessonFile.canonicalRefuses', { index: refused, seed }));
          return;
        }
      }
      if (challenge.comment) challenge.comment(challenge.solutions[0]!);
    } catch (error) {
      if (error instanceof TemplateError) c.err([...base, ...fieldPath(error.field)], lessonProblem('lessonFile.withSeed', { seed }, { detail: error.problem }));
      else c.err(base, lessonProblem('lessonFile.seed', { seed }, { detail: errorPart(error) }));
      return;
    }
  }
}

/** An entry of `kinds`: a template, or `{ variants: [template, …] }`, one of which each question of its round asks. */
function checkKind(c: Checker, value: unknown, path: Path): DocKind | null {
  if (!isRecord(value) || !('variants' in value)) return checkTemplate(c, value, path);
  const r = c.record(value, path, ['variants'], []);
  const raw = r && c.list(r.variants, [...path, 'variants'], 2, LIMITS.variants);
  if (!raw) return null;
  const variants = raw.map((t, i) => checkTemplate(c, t, [...path, 'variants', i]));
  return variants.every((t): t is DocTemplate => t !== null) ? { variants } : null;
}

/** Tries a kind's template, or each of its variants, with the round that first asks it. */
export function tryKind(c: Checker, kind: DocKind, path: Path, keys: readonly Quat[], round: number): void {
  if ('variants' in kind) kind.variants.forEach((t, j) => tryTemplate(c, t, [...path, 'variants', j], keys, round));
  else tryTemplate(c, kind, path, keys, round);
}

function checkTask(c: Checker, value: unknown, names: RegistryNames, trial: boolean, preset: SceneInput | null): DocTask | null {
  const path = ['task'];
  const r = c.record(value, path, ['prompt', 'withhold', 'rounds'], ['generator', 'template', 'kinds']);
  if (!r) return null;
  const prompt = c.text(r.prompt, [...path, 'prompt'], LIMITS.promptChars);
  const withhold = (c.list(r.withhold, [...path, 'withhold'], 0, WITHHELD_FACTS.length) ?? []).map((w, i) =>
    c.oneOf(w, [...path, 'withhold', i], WITHHELD_FACTS, 'withheld'),
  );
  const rounds = c.number(r.rounds, [...path, 'rounds'], 1, LIMITS.rounds, true);
  let generator: string | undefined;
  let template: DocTemplate | undefined;
  let kinds: DocKind[] | undefined;
  if ([r.generator, r.template, r.kinds].filter((x) => x !== undefined).length !== 1) {
    c.err(path, lessonProblem('lessonFile.taskSource'));
    return null;
  }
  if (r.generator !== undefined) {
    if (typeof r.generator !== 'string' || !names.generators.has(r.generator)) {
      c.err([...path, 'generator'], gotProblem('lessonFile.noGenerator', r.generator, { known: [...names.generators].join(', '), count: names.generators.size }));
      return null;
    }
    generator = r.generator;
  } else if (r.template !== undefined) {
    template = checkTemplate(c, r.template, [...path, 'template']) ?? undefined;
    if (!template) return null;
  } else {
    const raw = c.list(r.kinds, [...path, 'kinds'], 1, LIMITS.kinds);
    if (!raw) return null;
    const checked = raw.map((k, i) => checkKind(c, k, [...path, 'kinds', i]));
    if (checked.some((k) => k === null)) return null;
    kinds = checked as DocKind[];
  }
  if (prompt === null || rounds === null || withhold.includes(null)) return null;
  if (trial) {
    const keys = presetKeys(preset);
    if (template) tryTemplate(c, template, [...path, 'template'], keys, 0);
    // Each kind with the first round that asks it (the last kind also stands for the rounds after it).
    kinds?.forEach((k, i) => tryKind(c, k, [...path, 'kinds', i], keys, i));
  }
  return {
    prompt, withhold: withhold as WithheldFact[], rounds,
    ...(generator ? { generator } : {}), ...(template ? { template } : {}), ...(kinds ? { kinds } : {}),
  };
}

function checkSteps(c: Checker, value: unknown, preset: SceneInput | null): DocStep[] {
  const raw = c.list(value, ['steps'], 1, LIMITS.steps) ?? [];
  const times = preset?.keyframes?.map((k) => k.time) ?? [];
  const [start, end] = times.length ? [Math.min(...times), Math.max(...times)] : [-Infinity, Infinity];
  return raw.flatMap((s, i) => {
    const path = ['steps', i];
    const r = c.record(s, path, ['caption', 'time'], ['order', 'frame']);
    if (!r) return [];
    const caption = c.text(r.caption, [...path, 'caption'], LIMITS.captionChars);
    const time = c.number(r.time, [...path, 'time'], -1e6, 1e6);
    if (time !== null && (time < start || time > end)) c.err([...path, 'time'], lessonProblem('lessonFile.stepTime', { start, end, time }));
    const order = r.order === undefined ? undefined : c.oneOf(r.order, [...path, 'order'], EULER_ORDERS, 'order');
    const frame = r.frame === undefined ? undefined : c.oneOf(r.frame, [...path, 'frame'], ['intrinsic', 'extrinsic'] as const, 'frame');
    if (caption === null || time === null || order === null || frame === null) return [];
    return [{ caption, time, ...(order ? { order: order as EulerOrder } : {}), ...(frame ? { frame: frame as EulerFrame } : {}) }];
  });
}

export function checkText(c: Checker, body: string, firstLine: number, names: RegistryNames): DocBlock[] {
  const { blocks, problems, lines } = parseBlocks(body);
  for (const p of problems) c.err(['text'], p.problem, firstLine + p.line);
  if (blocks.length === 0) c.err(['text'], lessonProblem('lessonFile.noText'), firstLine);
  if (blocks.length > LIMITS.blocks) c.err(['text'], lessonProblem('lessonFile.tooManyBlocks', { max: LIMITS.blocks, count: blocks.length }), firstLine);
  blocks.slice(0, LIMITS.blocks).forEach((b, i) => {
    const line = firstLine + lines[i]!;
    const strings = b.kind === 'p' ? [b.text] : b.kind === 'list' ? b.items : b.kind === 'math' ? [b.tex] : Object.values(b.params);
    for (const s of strings) {
      if (s.length > LIMITS.textChars) c.err(['text'], lessonProblem('lessonFile.blockLong', { length: s.length, max: LIMITS.textChars }), line);
      else c.safe(s, ['text'], b.kind === 'p' || b.kind === 'list', line);
    }
    if (names.lessons && b.kind !== 'math' && b.kind !== 'figure') {
      for (const s of strings) for (const id of refsIn(s)) if (!names.lessons.has(id)) c.err(['text'], lessonProblem('lessonFile.noLesson', { id, quoted: JSON.stringify(id) }), line);
    }
    if (b.kind === 'math' && /(^|\n)\s*\$\$\s*($|\n)/.test(b.tex)) c.err(['text'], lessonProblem('lessonFile.displayDollar'), line);
    if (b.kind === 'list' && b.items.length > LIMITS.listItems) c.err(['text'], lessonProblem('lessonFile.listLong', { max: LIMITS.listItems }), line);
    if (b.kind === 'figure') {
      const figure = names.figures.get(b.name);
      if (!figure) c.err(['text'], lessonProblem('lessonFile.noFigure', { name: JSON.stringify(b.name), known: [...names.figures.keys()].join(', ') }), line);
      else {
        for (const key of Object.keys(b.params)) {
          if (key !== 'holds' && !figure.params.includes(key)) {
            c.err(['text'], lessonProblem('lessonFile.figureParam', { name: b.name, param: key, takes: figure.params.join(', '), count: figure.params.length }), line);
          }
        }
        const problem = figure.check?.(b.params);
        if (problem) c.err(['text'], problem, line);
        if (b.params.holds !== undefined) {
          for (const h of b.params.holds.split(',').filter((x) => x !== '')) {
            if (!(WITHHELD_FACTS as readonly string[]).includes(h)) c.err(['text'], lessonProblem('lessonFile.holds', { got: JSON.stringify(h), facts: WITHHELD_FACTS.join(', ') }), line);
          }
        }
      }
    }
  });
  return blocks;
}

export interface ReadOptions {
  /** Try each template with TRIAL_SEEDS seeds (default true); the built-in catalogue skips it at run time, the build has done it. */
  readonly trial?: boolean;
}

export type ReadResult =
  | { readonly ok: true; readonly document: LessonDocument }
  | { readonly ok: false; readonly errors: readonly DocumentError[] };

/** A document's header read as YAML (with line numbers) and the text after it, or the errors found. */
export type HeaderResult =
  | { readonly ok: true; readonly checker: Checker; readonly data: unknown; readonly body: string; readonly bodyLine: number }
  | { readonly ok: false; readonly errors: readonly DocumentError[] };

/** The YAML problems a header most often has, said in the app's words (the yaml package's own, English, for the rest). */
const YAML_CODES = [
  'DUPLICATE_KEY', 'BAD_INDENT', 'TAB_AS_INDENT', 'MISSING_CHAR', 'BLOCK_AS_IMPLICIT_KEY', 'MULTILINE_IMPLICIT_KEY', 'UNEXPECTED_TOKEN', 'BAD_DQ_ESCAPE',
  'BAD_SCALAR_START', 'RESOURCE_EXHAUSTION', 'BLOCK_IN_FLOW', 'MULTIPLE_DOCS', 'BAD_ALIAS', 'NON_STRING_KEY', 'KEY_OVER_1024_CHARS', 'TAG_RESOLVE_FAILED',
];

/** A YAML error (the yaml package's, with its code and column) as a problem. */
function yamlProblem(error: unknown): LessonProblem {
  const e = error as { code?: string; message?: string; linePos?: readonly { line: number; col: number }[] };
  const message = String(e.message ?? error).split('\n')[0]!.replace(/ at line \d+, column \d+:?$/, '');
  const code = e.code && YAML_CODES.includes(e.code) ? e.code : 'other';
  return lessonProblem('lessonFile.yaml', { code, column: e.linePos?.[0]?.col ?? 0 }, { message: { text: message } });
}

/** Splits a document into its YAML header (parsed, each node knowing its line) and its text. */
export function readHeader(text: unknown, file: string): HeaderResult {
  const fail = (line: number, field: string, problem: LessonProblem): HeaderResult => ({ ok: false, errors: [{ file, line, field, message: englishWords(problem), problem }] });
  if (typeof text !== 'string') return fail(1, 'file', lessonProblem('lessonFile.notDocument'));
  if (text.length > LIMITS.documentChars) return fail(1, 'file', lessonProblem('lessonFile.documentLong', { length: text.length, max: LIMITS.documentChars }));
  const lines = text.replace(/^\uFEFF/, '').split(/\r?\n/);
  if (lines[0]?.trim() !== '---') return fail(1, 'header', lessonProblem('lessonFile.noStart'));
  const close = lines.findIndex((l, i) => i > 0 && l.trim() === '---');
  if (close < 0) return fail(1, 'header', lessonProblem('lessonFile.headerOpen'));
  const header = lines.slice(1, close).join('\n');
  const counter = new LineCounter();
  let doc: Document;
  try {
    doc = parseDocument(header, { lineCounter: counter, prettyErrors: true, uniqueKeys: true, strict: true });
  } catch (error) {
    return fail(2, 'header', yamlProblem(error));
  }
  const c = new Checker(file, doc, counter, 2);
  for (const e of doc.errors) c.err([], yamlProblem(e), (e.linePos?.[0]?.line ?? 1) + 1);
  if (c.errors.length) return { ok: false, errors: c.errors };
  let data: unknown;
  try {
    data = doc.toJS({ maxAliasCount: 50 });
  } catch (error) {
    return fail(2, 'header', yamlProblem(error));
  }
  return { ok: true, checker: c, data, body: lines.slice(close + 1).join('\n'), bodyLine: close + 2 };
}

/** The document in `text`, checked field by field (references to other lessons are checked by the compiler). */
export function readLessonDocument(text: unknown, file: string, names: RegistryNames, options: ReadOptions = {}): ReadResult {
  const head = readHeader(text, file);
  if (!head.ok) return head;
  const { checker: c, data } = head;
  const r = c.record(data, [], ['id', 'title', 'short', 'slides', 'views', 'preset', 'steps', 'task'], ['order', 'view']);
  if (!r) return { ok: false, errors: c.errors };
  const id = typeof r.id === 'string' && LESSON_ID.test(r.id) ? r.id : (c.err(['id'], gotProblem('lessonFile.lessonId', r.id)), null);
  const order = r.order === undefined ? undefined : c.number(r.order, ['order'], 1, 10_000, true);
  const title = c.text(r.title, ['title'], LIMITS.titleChars);
  const short = c.text(r.short, ['short'], LIMITS.shortChars);
  const slides = c.text(r.slides, ['slides'], LIMITS.slidesChars, { empty: true });
  const views = (c.list(r.views, ['views'], 1, 4) ?? []).map((v, i) => c.oneOf(v, ['views', i], VIEWS, 'view'));
  views.forEach((v, i) => {
    if (v && views.indexOf(v) !== i) c.err(['views', i], lessonProblem('lessonFile.viewTwice', { view: v }));
  });
  const preset = checkScene(c, r.preset, ['preset'], true);
  const view = r.view === undefined ? undefined : checkView(c, r.view, ['view']);
  const steps = checkSteps(c, r.steps, preset);
  const task = checkTask(c, r.task, names, options.trial ?? true, preset);
  const blocks = checkText(c, head.body, head.bodyLine, names);
  if (c.errors.length) return { ok: false, errors: c.errors };
  const document: LessonDocument = {
    id: id!,
    ...(order != null ? { order } : {}),
    title: title!,
    short: short!,
    slides: slides!,
    views: views as ViewId[],
    preset: preset!,
    ...(view ? { view } : {}),
    steps,
    task: task!,
    text: blocks,
  };
  return { ok: true, document };
}

/** Errors as the build prints them: "file:line: field: message". */
export const errorLine = (e: DocumentError): string => `${e.file}:${e.line}: ${e.field}: ${e.message}`;

/** The document as text: the header in YAML (short lists and keys on one line), then the Markdown. */
export function serializeLessonDocument(document: LessonDocument): string {
  const { text, ...header } = document;
  const plainTemplate = (t: DocTemplate) => ({
    ...t,
    params: Object.fromEntries(t.params),
    ...(t.given ? { given: Object.fromEntries(t.given) } : {}),
    // Lists built by the draw: written as they are read.
    ...(t.lists ? { lists: Object.fromEntries(t.lists.map(([name, items]) => [name, items.map((i) => (i.when === undefined ? i.text : i))])) } : {}),
    fields: t.fields.map((f) => {
      if (f.kind !== 'choice' || !f.optionsEach) return f;
      const { optionsEach, ...rest } = f;
      return { ...rest, options: optionsEach };
    }),
  });
  const plainKind = (k: DocKind) => ('variants' in k ? { variants: k.variants.map(plainTemplate) } : plainTemplate(k));
  const task = {
    ...header.task,
    ...(header.task.template ? { template: plainTemplate(header.task.template) } : {}),
    ...(header.task.kinds ? { kinds: header.task.kinds.map(plainKind) } : {}),
  };
  const ordered = {
    id: header.id,
    ...(header.order !== undefined ? { order: header.order } : {}),
    title: header.title,
    short: header.short,
    slides: header.slides,
    views: header.views,
    preset: header.preset,
    ...(header.view ? { view: header.view } : {}),
    steps: header.steps,
    task,
  };
  const doc = new Document(ordered, { aliasDuplicateObjects: false });
  visit(doc, {
    Seq(_, node) {
      if (node.items.every((x) => !isMap(x) && !isSeq(x))) node.flow = true;
    },
    Map(_, node, path) {
      // Small mappings in a list (keys, options) read best on one line each.
      const small = node.items.every((pair) => !isMap(pair.value) && !(isSeq(pair.value) && pair.value.items.some((x) => isMap(x) || isSeq(x))));
      if (isSeq(path[path.length - 1]) && small && JSON.stringify(node.toJSON()).length < 72) node.flow = true;
    },
  });
  const head = doc.toString({ lineWidth: 0, defaultStringType: 'PLAIN', defaultKeyType: 'PLAIN' });
  return `---\n${head}---\n${serializeBlocks(text)}\n`;
}

// The reference pattern is shared with the compiler; re-exported for the authoring UI.
export { LESSON_REF, MAX_EXPR_LENGTH };
