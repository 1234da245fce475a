// A task template (docs/lesson-format.md) made into a question maker: draw the params in
// order from the question's random stream, reject draws that break a `where` constraint (a
// bounded number of times, then a clear error), and fill the question, fields, solutions,
// mistakes, hints, working, explanation and scenes from them. Only the expression language
// of ./expr.ts is evaluated; never eval.
import { distinctMistakes, matches } from '../judge';
import type { Random } from '../random';
import type { Answer, AnswerField, Challenge, Mistake, TextBlock } from '../types';
import type { SceneInput } from '../../model/sceneInput';
import { kindTemplates, type DocExpr, type DocKind, type DocSceneTemplate, type DocSceneValue, type DocTemplate } from './document';
import type { Quat } from '../../math';
import { eachExpr, evaluateExpr, ExprError, fillPlaceholders, formatValue, namesIn, parseExprCached, quatValue, splitPlaceholders, typePart, type Expr, type Scope, type Value } from './expr';
import { parseBlocks } from './markdown';
import type { MessageKey, MessageValues } from '../../i18n';
import { englishWords, lessonProblem, type LessonProblem, type ProblemPart } from './problem';

export const DEFAULT_TRIES = 200;

/** A problem in a template, with the field it is about (e.g. "params.b", "solutions[0].value"); its message "field: problem" in English. */
export class TemplateError extends Error {
  constructor(readonly field: string, readonly problem: LessonProblem, options?: { cause?: unknown }) {
    super(`${field}: ${englishWords(problem)}`, options);
  }
}

/** A TemplateError on `field` of the catalogue's `key` with `values` (and parts). */
const templateError = (field: string, key: MessageKey, values?: MessageValues, parts?: Readonly<Record<string, ProblemPart>>, options?: { cause?: unknown }): TemplateError =>
  new TemplateError(field, lessonProblem(key, values, parts), options);

/** An expression's problem, quoting the expression. */
const quoting = (text: string, problem: LessonProblem): LessonProblem => lessonProblem('lessonFile.quoted', { text: text.slice(0, 60) }, { detail: problem });

function exprOf(field: string, text: string): Expr {
  try {
    return parseExprCached(text);
  } catch (error) {
    if (error instanceof ExprError) throw new TemplateError(field, quoting(text, error.problem));
    throw error;
  }
}

/** Runs f; an expression's error becomes a TemplateError on `field` that quotes the expression (when given). */
function run<T>(field: string, f: () => T, text?: string): T {
  try {
    return f();
  } catch (error) {
    if (error instanceof ExprError) throw new TemplateError(field, text === undefined ? error.problem : quoting(text, error.problem), { cause: error });
    throw error;
  }
}

function value(field: string, e: DocExpr, scope: Scope): Value {
  if (typeof e === 'number') return e;
  return run(field, () => evaluateExpr(exprOf(field, e), scope), e);
}

function fill(field: string, text: string, scope: Scope): string {
  return run(field, () => fillPlaceholders(text, scope));
}

/** Text with placeholders, as question blocks (paragraphs, formulas, lists). */
function blocks(field: string, text: string, scope: Scope): TextBlock[] {
  return parseBlocks(text, { figures: false }).blocks.map((b): TextBlock => {
    if (b.kind === 'p') return { kind: 'p', text: fill(field, b.text, scope) };
    if (b.kind === 'math') return { kind: 'math', tex: fill(field, b.tex, scope) };
    if (b.kind === 'list') return { kind: 'list', items: b.items.flatMap((item) => listItems(field, item, scope)) };
    throw templateError(field, 'lessonFile.template.figure');
  });
}

// ---- Lists built by the draw (docs/lesson-format.md, "Lists built by the draw") ----

/** The names `each` sets for every element: the element and its place (from 0). */
export const EACH_NAMES = ['item', 'index'] as const;

/** The elements of an `each` expression, each with the scope its texts and expressions see (`item`, `index`). */
function eachScopes(field: string, text: string, scope: Scope): Scope[] {
  const list = value(field, text, scope);
  if (!Array.isArray(list)) throw new TemplateError(field, quoting(text, lessonProblem('lessonFile.template.eachList', {}, { got: typePart(list) })));
  return (list as readonly Value[]).map((item, index) => ({ ...scope, vars: new Map([...scope.vars, ['item', item], ['index', index]]) }));
}

/** A list item of a question or working step: itself filled, or, when it starts with {each list}, one item per element. */
function listItems(field: string, item: string, scope: Scope): string[] {
  const parts = run(field, () => splitPlaceholders(item));
  const first = parts[0];
  const list = first && 'expr' in first ? eachExpr(first.expr) : null;
  if (list === null) return [fill(field, item, scope)];
  const rest = item.slice(item.indexOf('}') + 1).replace(/^\s+/, '');
  // The list's expression holds no brace: `{each lines}`, the rest of the item is the text for each element.
  return eachScopes(field, list, scope).map((s) => fill(field, rest, s));
}

/** The template's lists, built in order after the params: each item whose `when` holds, filled. */
function buildLists(template: DocTemplate, scope: Scope & { vars: Map<string, Value> }): void {
  for (const [name, items] of template.lists ?? []) {
    const built = items.flatMap((item, i) => {
      const field = `lists.${name}[${i}]`;
      if (item.when !== undefined) {
        const w = value(`${field}.when`, item.when, scope);
        if (typeof w !== 'boolean') throw templateError(`${field}.when`, 'lessonFile.template.boolean', {}, { got: typePart(w) });
        if (!w) return [];
      }
      return [fill(`${field}.text`, item.text, scope)];
    });
    scope.vars.set(name, built);
  }
}

/** The options of a choice field built from a list. */
function eachOptions(field: string, spec: { each: string; value: string; label: string }, scope: Scope): { value: string; label: string }[] {
  const options = eachScopes(`${field}.each`, spec.each, scope).map((s) => {
    const v = value(`${field}.value`, spec.value, s);
    if (typeof v !== 'string' && typeof v !== 'number') throw templateError(`${field}.value`, 'lessonFile.template.optionValue', {}, { got: typePart(v) });
    return { value: formatValue(v), label: fill(`${field}.label`, spec.label, s) };
  });
  if (options.length < 2 || options.length > 12) throw templateError(`${field}.each`, 'lessonFile.template.optionCount', { count: options.length });
  if (new Set(options.map((o) => o.value)).size !== options.length) throw templateError(`${field}.value`, 'lessonFile.template.sameValue');
  return options;
}

// ---- end of lists built by the draw ----

function answerOf(field: string, given: Readonly<Record<string, DocExpr>>, fields: readonly AnswerField[], scope: Scope): Answer {
  const out: Record<string, number | string> = {};
  for (const [id, e] of Object.entries(given)) {
    const f = fields.find((x) => x.id === id);
    // A field this question does not ask (its `when` is false) takes no answer.
    if (!f) continue;
    const v = value(`${field}.${id}`, e, scope);
    if (f?.kind === 'choice') {
      if (typeof v !== 'string' || !f.options.some((o) => o.value === v)) {
        const got: ProblemPart = typeof v === 'string' ? { text: JSON.stringify(v) } : typePart(v);
        throw templateError(`${field}.${id}`, 'lessonFile.template.notOption', { options: f.options.map((o) => o.value).join(', ') }, { got });
      }
      out[id] = v;
    } else {
      if (typeof v !== 'number') throw templateError(`${field}.${id}`, 'lessonFile.template.number', {}, { got: typePart(v) });
      out[id] = v;
    }
  }
  return out;
}

/** A scene value computed: "=expr" strings evaluated, quaternions as {w, x, y, z}, vectors as [x, y, z]. */
function sceneValue(field: string, v: DocSceneValue, scope: Scope): unknown {
  if (typeof v === 'string' && v.startsWith('=')) return plain(value(field, v.slice(1), scope));
  if (Array.isArray(v)) return v.map((x, i) => sceneValue(`${field}[${i}]`, x, scope));
  if (typeof v === 'object' && v !== null) {
    return Object.fromEntries(Object.entries(v as DocSceneTemplate).map(([k, x]) => [k, sceneValue(`${field}.${k}`, x, scope)]));
  }
  return v;
}

function plain(v: Value): unknown {
  if (Array.isArray(v)) return v.map(plain);
  if (typeof v === 'object' && v !== null) {
    const o = v as { kind: string; v?: { x: number; y: number; z: number }; q?: { w: number; x: number; y: number; z: number }; m?: readonly number[] };
    if (o.kind === 'vec') return [o.v!.x, o.v!.y, o.v!.z];
    if (o.kind === 'quat') return { w: o.q!.w, x: o.q!.x, y: o.q!.y, z: o.q!.z };
    return [...o.m!];
  }
  return v;
}

/**
 * The params of one question: drawn in order, redrawn while a constraint fails. Each `where`
 * is checked as soon as every name it uses is drawn, so later params never see a draw that
 * is already refused (e.g. a division by sin φ with φ = 0).
 */
export function drawParams(template: DocTemplate, random: Random, base: ReadonlyMap<string, Value> = new Map()): Map<string, Value> {
  const params = template.params.map(([name, text]) => [name, exprOf(`params.${name}`, text)] as const);
  const where = (template.where ?? []).map((text, i) => exprOf(`where[${i}]`, text));
  const names = new Set(params.map(([name]) => name));
  // The index of the param after which each constraint can be checked (-1: before any).
  const after = where.map((e) => Math.max(-1, ...[...namesIn(e)].filter((n) => names.has(n)).map((n) => params.findIndex(([p]) => p === n))));
  const tries = template.tries ?? DEFAULT_TRIES;
  let failed = -1;
  const holds = (i: number, vars: Map<string, Value>): boolean => {
    const ok = run(`where[${i}]`, () => evaluateExpr(where[i]!, { vars }), template.where![i]);
    if (typeof ok !== 'boolean') throw templateError(`where[${i}]`, 'lessonFile.template.boolean', {}, { got: typePart(ok) });
    return ok;
  };
  for (let attempt = 0; attempt < tries; attempt++) {
    const vars = new Map<string, Value>(base);
    const scope: Scope = { vars, random };
    failed = where.findIndex((_, i) => after[i] === -1 && !holds(i, vars));
    for (let k = 0; k < params.length && failed < 0; k++) {
      const [name, e] = params[k]!;
      vars.set(name, run(`params.${name}`, () => evaluateExpr(e, scope), template.params[k]![1]));
      failed = where.findIndex((_, i) => after[i] === k && !holds(i, vars));
    }
    if (failed < 0) return vars;
  }
  throw new TemplateError(`where[${failed}]`, quoting(template.where![failed]!, lessonProblem('lessonFile.template.noDraw', { tries })));
}

/** The names `given` computes from a submitted answer, over the params; null when one has no value for it (an empty or zero answer). */
function givenScope(template: DocTemplate, vars: ReadonlyMap<string, Value>, answer: Answer): Scope | null {
  const scope = { vars: new Map(vars), answer };
  for (const [name, text] of template.given ?? []) {
    try {
      scope.vars.set(name, evaluateExpr(exprOf(`given.${name}`, text), scope));
    } catch (error) {
      if (error instanceof ExprError) return null;
      throw error;
    }
  }
  return scope;
}

/** The answer as `canonical` makes it: the first rule whose `when` holds. A rule with no value for this answer (an expression that fails on it) does not hold. */
function canonicalOf(template: DocTemplate, vars: ReadonlyMap<string, Value>, fields: readonly AnswerField[], raw: Answer): Answer {
  const scope = givenScope(template, vars, raw);
  if (!scope) return raw;
  const attempt = <T>(f: () => T): T | null => {
    try {
      return f();
    } catch (error) {
      if (error instanceof TemplateError && error.cause instanceof ExprError) return null;
      throw error;
    }
  };
  for (const [i, rule] of (template.canonical ?? []).entries()) {
    if (rule.when !== undefined) {
      const w = attempt(() => value(`canonical[${i}].when`, rule.when!, scope));
      if (w === null) continue;
      if (typeof w !== 'boolean') throw templateError(`canonical[${i}].when`, 'lessonFile.template.boolean', {}, { got: typePart(w) });
      if (!w) continue;
    }
    const answer = attempt(() => answerOf(`canonical[${i}].answer`, rule.answer, fields, scope));
    if (answer) return { ...raw, ...answer };
  }
  return raw;
}

/** The fields this question asks (those whose `when` holds), with their labels filled (a label may name the question's numbers). */
function fieldsOf(template: DocTemplate, scope: Scope): AnswerField[] {
  return template.fields.flatMap((f, i): AnswerField[] => {
    const { when, ...field } = f;
    if (when !== undefined) {
      const asked = value(`fields[${i}].when`, when, scope);
      if (typeof asked !== 'boolean') throw templateError(`fields[${i}].when`, 'lessonFile.template.boolean', {}, { got: typePart(asked) });
      if (!asked) return [];
    }
    const label = fill(`fields[${i}].label`, field.label, scope);
    if (field.kind === 'number') return [{ ...field, label }];
    const { optionsEach, ...choice } = field;
    if (optionsEach) return [{ ...choice, label, options: eachOptions(`fields[${i}].options`, optionsEach, scope) }];
    return [{ ...choice, label, options: field.options.map((o, k) => ({ value: o.value, label: fill(`fields[${i}].options[${k}].label`, o.label, scope) })) }];
  });
}

/** The names every template of a lesson may use besides its params: `keys`, the preset's keys as quaternions. */
export type TemplateBase = ReadonlyMap<string, Value>;

/** The question maker of a template. */
export function templateMaker(template: DocTemplate, base: TemplateBase = new Map()): (random: Random, round: number) => Challenge {
  return (random, round) => {
    const vars = drawParams(template, random, base);
    vars.set('round', round);
    const scope: Scope & { vars: Map<string, Value> } = { vars };
    buildLists(template, scope);
    const fields = fieldsOf(template, scope);
    if (fields.length === 0) throw templateError('fields', 'lessonFile.template.noField');
    // A solution that coincides with an earlier one for these numbers (a second form that only differs sometimes) is dropped.
    const solutions = template.solutions
      .map((s, i) => answerOf(`solutions[${i}]`, s, fields, scope))
      .filter((s, i, all) => !all.slice(0, i).some((t) => matches(fields, s, t)));
    const mistakes: Mistake[] = (template.mistakes ?? []).flatMap((m, i) => (m.each !== undefined ? eachScopes(`mistakes[${i}].each`, m.each, scope) : [scope]).flatMap((scope) => {
      if (m.when !== undefined) {
        const w = value(`mistakes[${i}].when`, m.when, scope);
        if (typeof w !== 'boolean') throw templateError(`mistakes[${i}].when`, 'lessonFile.template.boolean', {}, { got: typePart(w) });
        if (!w) return [];
      }
      const answer = answerOf(`mistakes[${i}].answer`, m.answer, fields, scope);
      // A mistake about fields this question does not ask is no mistake here.
      if (Object.keys(answer).length === 0) return [];
      const feedback = fill(`mistakes[${i}].feedback`, m.feedback, scope);
      return [{ answer, feedback, ...(m.name ? { misconception: m.name } : {}) }];
    }));
    const scene = (field: string, t: DocSceneTemplate | undefined): SceneInput | undefined =>
      t === undefined ? undefined : (sceneValue(field, t, scope) as SceneInput);
    const situation = scene('situation', template.situation);
    const reveal = scene('reveal', template.reveal);
    const comment = template.comment;
    return {
      question: blocks('question', template.question, scope),
      fields,
      solutions,
      mistakes: distinctMistakes(fields, solutions, mistakes),
      ...(template.canonical ? { canonical: (answer: Answer) => canonicalOf(template, vars, fields, answer) } : {}),
      ...(comment !== undefined
        ? {
            comment: (answer: Answer) => {
              const given = givenScope(template, vars, answer);
              if (!given) return '';
              try {
                return fillPlaceholders(comment, given);
              } catch (error) {
                if (error instanceof ExprError) return '';
                throw error;
              }
            },
          }
        : {}),
      explanation: fill('explanation', template.explanation, scope),
      hints: template.hints.map((h, i) => fill(`hints[${i}]`, h, scope)),
      ...(template.working ? { working: template.working.flatMap((w, i) => blocks(`working[${i}]`, w, scope)) } : {}),
      ...(situation ? { situation } : {}),
      ...(reveal ? { reveal } : {}),
      ...(template.revealView ? { revealView: template.revealView } : {}),
      ...(template.withhold ? { withhold: template.withhold } : {}),
    };
  };
}

/** The question maker of a task with several kinds of question: round k asks kind k, the last kind for any round past the list. */
export function kindsMaker(kinds: readonly DocKind[], base: TemplateBase = new Map()): (random: Random, round: number) => Challenge {
  if (kinds.length === 0) throw new RangeError('a task needs at least one kind of question');
  // A kind with variants draws which one it asks first, from the question's own random stream.
  const makers = kinds.map((k) => {
    const variants = kindTemplates(k).map((t) => templateMaker(t, base));
    return variants.length === 1 ? variants[0]! : (random: Random, round: number) => random.pick(variants)(random, round);
  });
  return (random, round) => makers[Math.max(0, Math.min(round, makers.length - 1))]!(random, round);
}

/** What a lesson's templates may use besides their params: `keys`, the preset's keys as quaternions. */
export function templateBase(keys: readonly Quat[]): TemplateBase {
  return new Map<string, Value>([['keys', keys.map(quatValue)]]);
}

/** The params of a question as text (for tests and the authoring preview). */
export const paramsText = (vars: ReadonlyMap<string, Value>): string => [...vars].map(([k, v]) => `${k} = ${formatValue(v)}`).join(', ');
