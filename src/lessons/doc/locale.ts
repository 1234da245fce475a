// A lesson in another language (docs/lesson-format.md, "Lessons in other languages"): the file
// <id>.<locale>.md beside the base document <id>.md holds only the words — the title, the short
// name, the slides, the steps' captions, the task's prompt and, for a template (or each of the
// task's kinds), its question, field labels, mistakes' feedback, hints, working, comment and
// explanation — and the text. Everything
// else (the preset, the steps' times, the views, the task's params and expressions, what it
// withholds) is the base document's, so a seed asks the same numbers in every language. The
// words must fit the base: as many steps, hints, mistakes and working steps, the same fields and
// options, the same figures in the same order with the same data, the same display formulas (only
// their \text{…} translated), and placeholders that use only the base's params.
import { DEFAULT_LOCALE, LOCALES } from '../../i18n';
import type { LessonFile } from './check';
import type { DocBlock, DocField, DocKind, DocListItem, DocMistake, DocTemplate, DocumentError, LessonDocument } from './document';
import { checkPlaceholders, namesIn } from './expr';
import { parseBlocks, squash } from './markdown';
import { checkText, LIMITS, presetKeys, readHeader, tryKind, tryTemplate, type Checker, type ReadOptions, type ReadResult, type RegistryNames } from './schema';
import { EACH_NAMES } from './template';
import { englishWords, lessonProblem } from './problem';

/** "gimbal-lock.es.md": a translation's file name, its lesson id and its locale. */
const TRANSLATION_NAME = /^([a-z0-9-]{1,40})\.([a-z]{2,3}(?:-[A-Za-z0-9]{2,8})*)\.md$/;

/** The languages lessons may be translated into: every locale the app speaks but its base language and the generated pseudo-locale. */
export const TRANSLATION_LOCALES: readonly string[] = LOCALES.filter((l) => l !== DEFAULT_LOCALE && l !== 'en-XA');

/** Figure parameters that are words (a readout's label, a table's caption): a translation may change these, and only these. */
const WORD_PARAMS: ReadonlySet<string> = new Set(['label', 'caption']);

export interface TranslationFile extends LessonFile {
  readonly id: string;
  readonly locale: string;
}

/** A folder's files split into base documents (<id>.md) and translations (<id>.<locale>.md). */
export function splitLessonFiles(files: readonly LessonFile[]): { bases: LessonFile[]; translations: TranslationFile[] } {
  const bases: LessonFile[] = [];
  const translations: TranslationFile[] = [];
  for (const f of files) {
    const m = TRANSLATION_NAME.exec(f.file.split('/').pop()!);
    if (m) translations.push({ ...f, id: m[1]!, locale: m[2]! });
    else bases.push(f);
  }
  return { bases, translations };
}

/** TeX as a translation must keep it: the same, but for the words inside \text{…}. */
const texShape = (tex: string): string => squash(tex.replace(/\\text\{[^{}]*\}/g, '\\text{}'));

const figures = (blocks: readonly DocBlock[]) => blocks.flatMap((b, i) => (b.kind === 'figure' ? [{ block: b, index: i }] : []));
const formulas = (blocks: readonly DocBlock[]) => blocks.flatMap((b, i) => (b.kind === 'math' ? [{ block: b, index: i }] : []));

/** The translation's words, as read: each null where the field was wrong (its error is recorded). */
interface Words {
  title: string | null;
  short: string | null;
  slides: string | null;
  captions: (string | null)[];
  prompt: string | null;
  template?: Partial<DocTemplate>;
  /** Each kind's words; a kind with variants has each variant's (lists built by the draw). */
  kinds?: (Partial<DocTemplate> | { variants: Partial<DocTemplate>[] })[];
}

/** A placeholder may use the base's params (and round) only: a translation computes nothing of its own. */
function wordsText(c: Checker, value: unknown, path: readonly (string | number)[], max: number, params: ReadonlySet<string>): string | null {
  const text = c.template(value, path, max);
  if (text === null) return null;
  for (const expr of checkPlaceholders(text)) {
    for (const name of namesIn(expr)) {
      if (!params.has(name)) {
        c.err(path, lessonProblem('lessonFile.translation.placeholder', { name, params: [...params].join(', ') }));
        return null;
      }
    }
  }
  return text;
}

/** `count` items of a list the base has as many of, or an error saying how many. */
function sameCount(c: Checker, value: unknown, path: readonly (string | number)[], count: number, what: string, name = ''): unknown[] | null {
  const list = c.list(value, path, 0, Math.max(count, 50));
  if (list !== null && list.length !== count) {
    c.err(path, lessonProblem('lessonFile.translation.count', { count, what, name, length: list.length }));
    return null;
  }
  return list;
}

function readFields(c: Checker, value: unknown, base: readonly DocField[], path: readonly (string | number)[], known: ReadonlySet<string>): DocField[] | null {
  const raw = sameCount(c, value, path, base.length, 'fields');
  if (raw === null) return null;
  const out: DocField[] = [];
  raw.forEach((f, i) => {
    const b = base[i]!;
    const p = [...path, i];
    const r = c.record(f, p, b.kind === 'choice' ? ['id', 'label', 'options'] : ['id', 'label'], []);
    if (!r) return;
    if (r.id !== b.id) c.err([...p, 'id'], lessonProblem('lessonFile.translation.fieldOrder', { n: i + 1, id: b.id }));
    const label = c.text(r.label, [...p, 'label'], 60);
    if (label === null) return;
    if (b.kind === 'number') {
      out.push({ ...b, label });
      return;
    }
    if (b.optionsEach) {
      // Options built by the draw: only their label is words; each and value are the base's.
      const op = [...p, 'options'];
      const or = c.record(r.options, op, ['each', 'value', 'label'], []);
      if (!or) return;
      if (or.each !== b.optionsEach.each) c.err([...op, 'each'], lessonProblem('lessonFile.translation.sameOptions', { base: b.optionsEach.each }));
      if (or.value !== b.optionsEach.value) c.err([...op, 'value'], lessonProblem('lessonFile.translation.sameOptions', { base: b.optionsEach.value }));
      const words = wordsText(c, or.label, [...op, 'label'], 120, new Set([...known, ...EACH_NAMES]));
      if (words !== null && or.each === b.optionsEach.each && or.value === b.optionsEach.value) out.push({ ...b, label, optionsEach: { ...b.optionsEach, label: words } });
      return;
    }
    const options = sameCount(c, r.options, [...p, 'options'], b.options.length, 'options');
    if (options === null) return;
    const labels = options.map((o, k) => {
      const op = [...p, 'options', k];
      const or = c.record(o, op, ['value', 'label'], []);
      if (!or) return null;
      if (or.value !== b.options[k]!.value) c.err([...op, 'value'], lessonProblem('lessonFile.translation.optionOrder', { n: k + 1, value: b.options[k]!.value }));
      return c.text(or.label, [...op, 'label'], 120);
    });
    if (labels.every((l): l is string => l !== null)) out.push({ ...b, label, options: b.options.map((o, k) => ({ value: o.value, label: labels[k]! })) });
  });
  return out.length === base.length ? out : null;
}

/** A template's words at `path` (task.template, or task.kinds[i]): the base's template `base` in them. */
function readTemplateWords(c: Checker, value: unknown, base: DocTemplate, path: readonly (string | number)[]): Partial<DocTemplate> {
  const optional = [...(base.mistakes ? ['mistakes'] : []), ...(base.working ? ['working'] : []), ...(base.comment !== undefined ? ['comment'] : [])];
  const r = c.record(value, path, ['question', 'fields', 'hints', 'explanation', ...optional, ...(base.lists ? ['lists'] : [])], []);
  if (!r) return {};
  // Besides the params: the base's lists, and what each sets (lists built by the draw).
  const params = new Set([...base.params.map(([name]) => name), 'round', ...(base.lists ?? []).map(([name]) => name), ...(usesEach(base) ? EACH_NAMES : [])]);
  const lists = base.lists ? readListWords(c, r.lists, base.lists, [...path, 'lists'], params) : undefined;
  // The comment speaks of the submitted answer: it may use the base's given names too.
  const givenParams = new Set([...params, ...(base.given ?? []).map(([name]) => name)]);
  const texts = (key: 'hints' | 'working', count: number, what: string) =>
    sameCount(c, r[key], [...path, key], count, what)?.map((h, i) => wordsText(c, h, [...path, key, i], 1000, params));
  const question = wordsText(c, r.question, [...path, 'question'], LIMITS.textChars, params);
  const fields = readFields(c, r.fields, base.fields, [...path, 'fields'], params);
  const hints = texts('hints', base.hints.length, 'hints');
  const working = base.working ? texts('working', base.working.length, 'working') : undefined;
  const explanation = wordsText(c, r.explanation, [...path, 'explanation'], 1000, params);
  const comment = base.comment !== undefined ? wordsText(c, r.comment, [...path, 'comment'], 1000, givenParams) : null;
  const mistakes = base.mistakes
    ? sameCount(c, r.mistakes, [...path, 'mistakes'], base.mistakes.length, 'mistakes')?.map((m, i): DocMistake | null => {
        const p = [...path, 'mistakes', i];
        const mr = c.record(m, p, ['feedback'], []);
        const feedback = mr && wordsText(c, mr.feedback, [...p, 'feedback'], 1000, params);
        return feedback ? { ...base.mistakes![i]!, feedback } : null;
      })
    : undefined;
  const complete = <T>(list: readonly (T | null)[] | undefined): list is T[] => list !== undefined && list.every((x) => x !== null);
  return {
    ...(question !== null ? { question } : {}),
    ...(fields ? { fields } : {}),
    ...(complete(hints) ? { hints } : {}),
    ...(complete(working) ? { working } : {}),
    ...(explanation !== null ? { explanation } : {}),
    ...(comment !== null ? { comment } : {}),
    ...(complete(mistakes) ? { mistakes } : {}),
    ...(lists ? { lists } : {}),
  };
}

// ---- Lists built by the draw (docs/lesson-format.md, "Lists built by the draw") ----

/** Does the base template use each (so that its words may name `item` and `index`)? */
const usesEach = (t: DocTemplate): boolean =>
  /\{\s*each\s/.test(t.question + (t.working ?? []).join('')) || (t.mistakes ?? []).some((m) => m.each !== undefined) || t.fields.some((f) => f.kind === 'choice' && f.optionsEach !== undefined);

/** A template's lists in the translation's words: the base's names in its order, as many items each (their `when` is the base's). */
function readListWords(
  c: Checker,
  value: unknown,
  base: readonly (readonly [string, readonly DocListItem[]])[],
  path: readonly (string | number)[],
  params: ReadonlySet<string>,
): [string, DocListItem[]][] | undefined {
  const r = c.record(value, path, base.map(([name]) => name), []);
  if (!r) return undefined;
  const out: [string, DocListItem[]][] = [];
  for (const [name, items] of base) {
    if (!(name in r)) continue;
    const own = sameCount(c, r[name], [...path, name], items.length, 'list', name);
    const texts = own?.map((t, i) => wordsText(c, t, [...path, name, i], 1000, params));
    if (texts && texts.every((t): t is string => t !== null)) out.push([name, items.map((item, i) => ({ ...item, text: texts[i]! }))]);
  }
  return out.length === base.length ? out : undefined;
}

/** A kind's words: a template's, or `{ variants: [words, …] }` for a kind with variants, as many as the base has. */
function readKindWords(c: Checker, value: unknown, base: DocKind, path: readonly (string | number)[]): Partial<DocTemplate> | { variants: Partial<DocTemplate>[] } {
  if (!('variants' in base)) return readTemplateWords(c, value, base, path);
  const r = c.record(value, path, ['variants'], []);
  const own = r && sameCount(c, r.variants, [...path, 'variants'], base.variants.length, 'variants');
  return { variants: (own ?? []).map((v, j) => readTemplateWords(c, v, base.variants[j]!, [...path, 'variants', j])) };
}

/** The base's kind in the translation's words. */
function kindInWords(kind: DocKind, words: Partial<DocTemplate> | { variants: Partial<DocTemplate>[] } | undefined): DocKind {
  if (!('variants' in kind)) return { ...kind, ...(words as Partial<DocTemplate> | undefined) };
  const own = words && 'variants' in words ? words.variants : [];
  return { variants: kind.variants.map((v, j) => ({ ...v, ...own[j] })) };
}

// ---- end of lists built by the draw ----

function readWords(c: Checker, data: unknown, base: LessonDocument, locale: string): Words | null {
  const r = c.record(data, [], ['id', 'locale', 'title', 'short', 'slides', 'steps', 'task'], []);
  if (!r) return null;
  if (r.id !== base.id) c.err(['id'], lessonProblem('lessonFile.translation.id', { id: base.id }));
  if (r.locale !== locale) c.err(['locale'], lessonProblem('lessonFile.translation.locale', { locale }));
  const captions = (sameCount(c, r.steps, ['steps'], base.steps.length, 'steps') ?? []).map((s, i) => {
    const sr = c.record(s, ['steps', i], ['caption'], []);
    return sr && c.text(sr.caption, ['steps', i, 'caption'], LIMITS.captionChars);
  });
  const task = c.record(r.task, ['task'], ['prompt'], base.task.template ? ['template'] : base.task.kinds ? ['kinds'] : []);
  const prompt = task && c.text(task.prompt, ['task', 'prompt'], LIMITS.promptChars);
  let template: Partial<DocTemplate> | undefined;
  if (task && base.task.template) {
    if (task.template === undefined) c.err(['task'], lessonProblem('lessonFile.translation.template'));
    else template = readTemplateWords(c, task.template, base.task.template, ['task', 'template']);
  }
  let kinds: Words['kinds'];
  if (task && base.task.kinds) {
    const own = base.task.kinds;
    if (task.kinds === undefined) c.err(['task'], lessonProblem('lessonFile.translation.kinds', { count: own.length }));
    else kinds = sameCount(c, task.kinds, ['task', 'kinds'], own.length, 'kinds of question')?.map((k, i) => readKindWords(c, k, own[i]!, ['task', 'kinds', i]));
  }
  return {
    title: c.text(r.title, ['title'], LIMITS.titleChars),
    short: c.text(r.short, ['short'], LIMITS.shortChars),
    slides: c.text(r.slides, ['slides'], LIMITS.slidesChars, { empty: true }),
    captions,
    prompt,
    ...(template ? { template } : {}),
    ...(kinds ? { kinds } : {}),
  };
}

/** The translation's text against the base's: the same figures (data unchanged) and display formulas, in order. */
function compareText(c: Checker, blocks: readonly DocBlock[], lines: readonly number[], bodyLine: number, base: LessonDocument): void {
  const lineOf = (index: number) => bodyLine + (lines[index] ?? lines[lines.length - 1] ?? 0);
  const [own, theirs] = [figures(blocks), figures(base.text)];
  for (let i = 0; i < Math.max(own.length, theirs.length); i++) {
    const mine = own[i];
    const b = theirs[i]?.block as Extract<DocBlock, { kind: 'figure' }> | undefined;
    const at = mine ? lineOf(mine.index) : lineOf(blocks.length - 1);
    if (!b) {
      c.err(['text'], lessonProblem('lessonFile.translation.extraFigure', { name: (mine!.block as { name: string }).name, count: theirs.length }), at);
      continue;
    }
    if (!mine) {
      c.err(['text'], lessonProblem('lessonFile.translation.missingFigure', { name: b.name, n: i + 1 }), at);
      continue;
    }
    const m = mine.block as Extract<DocBlock, { kind: 'figure' }>;
    if (m.name !== b.name) {
      c.err(['text'], lessonProblem('lessonFile.translation.figureOrder', { name: m.name, n: i + 1, base: b.name }), at);
      continue;
    }
    for (const key of new Set([...Object.keys(m.params), ...Object.keys(b.params)])) {
      if (!WORD_PARAMS.has(key) && m.params[key] !== b.params[key]) {
        c.err(['text'], lessonProblem('lessonFile.translation.figureParam', { name: m.name, key, base: JSON.stringify(b.params[key] ?? '') }), at);
      }
    }
  }
  const [ownMath, theirMath] = [formulas(blocks), formulas(base.text)];
  if (ownMath.length !== theirMath.length) {
    c.err(['text'], lessonProblem('lessonFile.translation.formulas', { count: theirMath.length, length: ownMath.length }), bodyLine);
    return;
  }
  ownMath.forEach(({ block, index }, i) => {
    const b = theirMath[i]!.block as { tex: string };
    if (texShape((block as { tex: string }).tex) !== texShape(b.tex)) {
      c.err(['text'], lessonProblem('lessonFile.translation.formula', { n: i + 1 }), lineOf(index));
    }
  });
}

/**
 * The base document in the words of the translation `text` (file `<id>.<locale>.md`), checked
 * against `base`; or the errors found, each naming the translation's file, line and field.
 */
export function readTranslation(
  text: unknown,
  file: string,
  locale: string,
  base: LessonDocument,
  names: RegistryNames,
  options: ReadOptions = {},
): ReadResult {
  const head = readHeader(text, file);
  if (!head.ok) return head;
  const c = head.checker;
  const words = readWords(c, head.data, base, locale);
  const blocks = checkText(c, head.body, head.bodyLine, names);
  if (!words || c.errors.length) return { ok: false, errors: c.errors };
  compareText(c, blocks, parseBlocks(head.body).lines, head.bodyLine, base);
  if (c.errors.length) return { ok: false, errors: c.errors };
  const template = base.task.template && { ...base.task.template, ...words.template };
  const kinds = base.task.kinds?.map((k, i) => kindInWords(k, words.kinds?.[i]));
  if (options.trial ?? true) {
    if (template) tryTemplate(c, template, ['task', 'template'], presetKeys(base.preset), 0);
    kinds?.forEach((k, i) => tryKind(c, k, ['task', 'kinds', i], presetKeys(base.preset), i));
  }
  if (c.errors.length) return { ok: false, errors: c.errors };
  const document: LessonDocument = {
    ...base,
    title: words.title!,
    short: words.short!,
    slides: words.slides!,
    steps: base.steps.map((s, i) => ({ ...s, caption: words.captions[i]! })),
    task: { ...base.task, prompt: words.prompt!, ...(template ? { template } : {}), ...(kinds ? { kinds } : {}) },
    text: blocks,
  };
  return { ok: true, document };
}

/** Every translation checked against its base document (`documents`, as read): the errors found. */
export function checkTranslations(translations: readonly TranslationFile[], documents: readonly LessonDocument[], bases: readonly LessonFile[], names: RegistryNames): DocumentError[] {
  const errors: DocumentError[] = [];
  for (const t of translations) {
    if (!TRANSLATION_LOCALES.includes(t.locale)) {
      const problem = lessonProblem('lessonFile.translation.language', { locale: t.locale, locales: TRANSLATION_LOCALES.join(', ') });
      errors.push({ file: t.file, line: 1, field: 'file', message: englishWords(problem), problem });
      continue;
    }
    const base = documents.find((d) => d.id === t.id);
    if (!base) {
      // A base that failed to read has its own errors already; one that is not there at all is this file's.
      const problem = lessonProblem('lessonFile.translation.noBase', { id: t.id });
      if (!bases.some((b) => b.file.endsWith(`/${t.id}.md`))) errors.push({ file: t.file, line: 1, field: 'file', message: englishWords(problem), problem });
      continue;
    }
    const result = readTranslation(t.text, t.file, t.locale, base, names);
    if (!result.ok) errors.push(...result.errors);
  }
  return errors;
}
