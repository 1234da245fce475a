// The lesson file checker's problems are codes with values: each broken document below is
// refused with the same file, line and field path as ever and its English message (what the
// build and the API say), and the same problem said in Spanish (what a teacher who opens,
// pastes or writes a lesson in Spanish reads) has no English word in it; what it quotes from
// the file (a field name, an expression, a text) stays as written.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import en from '../../../src/i18n/messages/en.json';
import { catalogue, setLocale, type MessageKey } from '../../../src/i18n';
import type { DocumentError } from '../../../src/lessons/doc/document';
import { evaluateText, ExprError, fillPlaceholders, parseExpr, quatValue, vecValue, type Value } from '../../../src/lessons/doc/expr';
import { parseLessonDocument } from '../../../src/lessons/doc/parse';
import { documentErrorLine, documentErrorText, fieldText, problemWords, type ProblemPart } from '../../../src/lessons/doc/problem';
import { errorLine } from '../../../src/lessons/doc/schema';
import { errorText, partOf } from '../../../src/lessons/authoring/draft';
import { FUNCTION_NAMES } from '../../../src/lessons/doc/expr';
import { REGISTRY } from '../../../src/lessons/doc/registry';
import { readTranslation } from '../../../src/lessons/doc/locale';

afterEach(() => setLocale('en'));

const wordsOf = (text: string): string[] => text.toLowerCase().match(/\p{L}+/gu) ?? [];
/** The checker's own English words (its lessonFile.* and json.* messages), less those any Spanish message also writes (names: each, given, tex-readout). */
const SPANISH = new Set(Object.values(catalogue('es')).flatMap(wordsOf));
const ENGLISH_ONLY = new Set(
  Object.entries(en)
    .filter(([key]) => key.startsWith('lessonFile.'))
    .flatMap(([, message]) => wordsOf(message.replace(/\{[a-zA-Z]+, select,|\{[a-zA-Z]+, plural,| [A-Za-z]+ \{|=0 \{/g, ' ')))
    .filter((w) => w.length >= 3 && !SPANISH.has(w)),
);
/** Names the checker quotes as the file and the code write them: the header's fields, functions, figures, table columns. */
const NAMES = new Set([
  ...['id', 'order', 'title', 'short', 'slides', 'views', 'preset', 'view', 'steps', 'task', 'time', 'euler', 'quaternion', 'matrix'],
  ...FUNCTION_NAMES.map((n) => n.toLowerCase()),
  ...[...REGISTRY.figures.keys()].flatMap(wordsOf),
]);
const englishIn = (text: string): string[] => [...new Set(wordsOf(text).filter((w) => ENGLISH_ONLY.has(w) && !NAMES.has(w)))];

const GIMBAL = readFileSync(resolve(__dirname, '../../../src/lessons/documents/gimbal-lock.md'), 'utf8');
const lineOf = (needle: string) => GIMBAL.split('\n').findIndex((l) => l.includes(needle)) + 1;
const TEXT_END = GIMBAL.split('\n').length;
/** The first line of the paragraph that holds the line `needle` is on: where a block's errors are placed. */
const paragraphOf = (needle: string) => {
  const lines = GIMBAL.split('\n');
  let i = lineOf(needle) - 1;
  while (i > 0 && lines[i - 1]!.trim() !== '' && lines[i - 1]!.trim() !== '---') i--;
  return i + 1;
};

/** The keys a problem and its parts use, outermost first. */
function keysOf(part: ProblemPart): string[] {
  if (!('key' in part)) return [];
  return [part.key, ...Object.values(part.parts ?? {}).flatMap(keysOf)];
}

type Case = {
  readonly what: string;
  readonly edit: (text: string) => string;
  readonly line: number;
  readonly field: string;
  /** Keys the problem must use (the outer one first, then any of its parts'). */
  readonly keys: readonly MessageKey[];
  readonly english: string | RegExp;
  readonly spanish: RegExp;
};

const swap = (from: string, to: string) => (text: string) => {
  if (!text.includes(from)) throw new Error(`the document no longer holds ${from}`);
  return text.replace(from, to);
};
const append = (block: string) => (text: string) => `${text.trimEnd()}\n\n${block}\n`;

const CASES: readonly Case[] = [
  { what: 'a step time that is not a number', edit: swap('    time: 1.5', '    time: soon'), line: lineOf('    time: 1.5'), field: 'steps[1].time', keys: ['lessonFile.notNumber'], english: 'must be a number, got "soon"', spanish: /^debe ser un número, no "soon"$/ },
  { what: 'an unknown field', edit: swap('short: Lock', 'short: Lock\nshrt: L'), line: lineOf('short: Lock') + 1, field: 'shrt', keys: ['lessonFile.unknownField'], english: /^unknown field "shrt"; expected id, title, short/, spanish: /^campo desconocido "shrt"; se esperaba id, title, short/ },
  { what: 'a missing field', edit: swap('slides: slides 14–15\n', ''), line: 2, field: 'header', keys: ['lessonFile.missingField'], english: 'the field slides is missing', spanish: /^falta el campo slides$/ },
  { what: 'a title too long', edit: swap('title: Gimbal lock', `title: ${'Gimbal '.repeat(14)}`), line: lineOf('title: Gimbal lock'), field: 'title', keys: ['lessonFile.tooLong'], english: 'is 97 characters long; at most 80', spanish: /^tiene 97 caracteres; como mucho 80$/ },
  { what: 'HTML in a caption', edit: swap('"Three rings', '"<b>Three</b> rings'), line: lineOf('"Three rings'), field: 'steps[0].caption', keys: ['lessonFile.html'], english: 'HTML is not allowed in a lesson (found “<b”)', spanish: /^una lección no admite HTML \(hay “<b”\)$/ },
  { what: 'TeX that could link', edit: swap('$\\beta = \\pi/2$', '$\\href{javascript:alert(1)}{x}$'), line: paragraphOf('$\\beta = \\pi/2$'), field: 'text', keys: ['lessonFile.badTex'], english: 'the TeX command \\href is not allowed in a lesson', spanish: /^una lección no admite la orden de TeX \\href$/ },
  { what: 'too many rounds', edit: swap('  rounds: 3', '  rounds: 50'), line: lineOf('  rounds: 3'), field: 'task.rounds', keys: ['lessonFile.range'], english: 'must lie from 1 to 10, got 50', spanish: /^debe estar entre 1 y 10, no 50$/ },
  { what: 'rounds that are not whole', edit: swap('  rounds: 3', '  rounds: 2.5'), line: lineOf('  rounds: 3'), field: 'task.rounds', keys: ['lessonFile.whole'], english: 'must be a whole number, got 2.5', spanish: /^debe ser un número entero, no 2,5$/ },
  { what: 'a view that is none', edit: swap('views: [ gimbal, stage ]', 'views: [ gimbal, stagee ]'), line: lineOf('views: ['), field: 'views[1]', keys: ['lessonFile.notOneOf'], english: '"stagee" is not a view; expected one of gimbal, sphere, stage, plots', spanish: /^"stagee" no es una vista; se esperaba uno de estos: gimbal, sphere, stage, plots$/ },
  { what: 'a view named twice', edit: swap('views: [ gimbal, stage ]', 'views: [ gimbal, gimbal ]'), line: lineOf('views: ['), field: 'views[1]', keys: ['lessonFile.viewTwice'], english: 'the view gimbal is named twice', spanish: /^la vista gimbal aparece dos veces$/ },
  { what: 'no views', edit: swap('views: [ gimbal, stage ]', 'views: []'), line: lineOf('views: ['), field: 'views', keys: ['lessonFile.listLength'], english: 'must hold 1 to 4 items, got 0', spanish: /^debe tener de 1 a 4 elementos, no 0$/ },
  { what: 'a step past the keys', edit: swap('    time: 2\n', '    time: 5\n'), line: lineOf('    time: 2') , field: 'steps[2].time', keys: ['lessonFile.stepTime'], english: "must lie within the preset's keys, 0 to 2 s, got 5", spanish: /^debe estar dentro de las claves de la escena inicial, de 0 a 2 s, no 5$/ },
  { what: 'an expression that ends too early', edit: swap('a: sign() * int(1, 17) * 5', 'a: sign() * int(1, 17) *'), line: lineOf('      a: sign()'), field: 'task.template.params.a', keys: ['lessonFile.quoted', 'lessonFile.expr.early'], english: '“sign() * int(1, 17) *”: ends too early', spanish: /^“sign\(\) \* int\(1, 17\) \*”: termina antes de tiempo$/ },
  { what: 'an unknown function', edit: swap('c: sign() * int(2, 17) * 5', 'c: sgn() * int(2, 17) * 5'), line: lineOf('      c: sign()'), field: 'task.template.params.c', keys: ['lessonFile.quoted', 'lessonFile.expr.unknownFunction'], english: '“sgn() * int(2, 17) * 5”: “sgn” is not a known function', spanish: /: “sgn” no es una función conocida$/ },
  { what: 'an expression that fails when drawn', edit: swap('frame: pick(["intrinsic", "extrinsic"])', 'frame: pick(90)'), line: lineOf('      frame: pick('), field: 'task.template.params.frame', keys: ['lessonFile.withSeed', 'lessonFile.quoted', 'lessonFile.expr.needs', 'lessonFile.type'], english: '“pick(90)”: pick needs a list, got a number (seed 1)', spanish: /^“pick\(90\)”: pick necesita una lista, no un número \(semilla 1\)$/ },
  { what: 'a constraint no draw meets', edit: swap('- abs(abs(a) - abs(c)) >= 10', '- a > 1000'), line: lineOf('- abs(abs(a)'), field: 'task.template.where[0]', keys: ['lessonFile.withSeed', 'lessonFile.quoted', 'lessonFile.template.noDraw'], english: '“a > 1000”: no draw satisfied it in 200 tries (seed 1)', spanish: /^“a > 1000”: ningún sorteo lo cumplió en 200 intentos \(semilla 1\)$/ },
  { what: 'a constraint that is a number', edit: swap('- abs(abs(a) - abs(c)) >= 10', '- a + 1'), line: lineOf('- abs(abs(a)'), field: 'task.template.where[0]', keys: ['lessonFile.withSeed', 'lessonFile.template.boolean', 'lessonFile.type'], english: 'must be true or false, got a number (seed 1)', spanish: /^debe ser true o false, no un número \(semilla 1\)$/ },
  { what: 'a brace without its placeholder', edit: swap('c = {degText(c, 0)}: locked', 'c = degText(c, 0)}: locked'), line: lineOf('    question: >-'), field: 'task.template.question', keys: ['lessonFile.expr.placeholderClose'], english: 'a “}” without its “{” (write }} for a brace)', spanish: /^una “\}” sin su “\{” \(escriba \}\} para una llave\)$/ },
  { what: 'a tolerance below zero', edit: swap('tolerance: 0.5, period: 360', 'tolerance: -1, period: 360'), line: lineOf('tolerance: 0.5, period: 360'), field: 'task.template.fields[1].tolerance', keys: ['lessonFile.range'], english: 'must lie from 0 to 1000000, got -1', spanish: /^debe estar entre 0 y 1000000, no -1$/ },
  { what: 'a lesson id that is none', edit: swap('id: gimbal-lock', 'id: Gimbal Lock'), line: lineOf('id: gimbal-lock'), field: 'id', keys: ['lessonFile.lessonId'], english: '"Gimbal Lock" is not a lesson id (1 to 40 of a–z, 0–9 and -)', spanish: /^"Gimbal Lock" no es un id de lección \(de 1 a 40 de a–z, 0–9 y -\)$/ },
  { what: 'a figure that is none', edit: append('::: figure nope'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.noFigure'], english: /^there is no figure called "nope"; known: tex-readout, scene-table, slider/, spanish: /^no hay ninguna figura llamada "nope"; las conocidas: tex-readout, scene-table, slider/ },
  { what: 'a figure parameter it does not take', edit: append('::: figure scene-table colums=time'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.figureParam'], english: 'the figure scene-table takes no parameter colums (it takes columns, caption)', spanish: /^la figura scene-table no tiene ningún parámetro colums \(tiene columns, caption\)$/ },
  { what: 'a table column that is none', edit: append('::: figure scene-table columns=time,speed'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.figure.column'], english: 'scene-table: “speed” is not a column (use time, euler, quaternion, matrix)', spanish: /^scene-table: “speed” no es una columna \(use time, euler, quaternion, matrix\)$/ },
  { what: 'a readout without TeX', edit: append('::: figure tex-readout label=x'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.figure.texNeeded'], english: 'tex-readout needs tex="…" (TeX with {expression} placeholders)', spanish: /^tex-readout necesita tex="…" \(TeX con marcadores \{expresión\}\)$/ },
  { what: 'a readout of a name it does not know', edit: append('::: figure tex-readout tex="{speed}"'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.figure.texName'], english: /^tex-readout: “speed” is not known here \(use t, u, order/, spanish: /^tex-readout: “speed” no se conoce aquí \(use t, u, order/ },
  { what: 'a figure directive without a name', edit: append('::: figure'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.text.figureName'], english: 'a figure directive needs the figure’s name: ::: figure <name> key=value …', spanish: /^una directiva de figura necesita el nombre de la figura: ::: figure <nombre> clave=valor …$/ },
  { what: 'a figure parameter without its value', edit: append('::: figure slider label'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.text.paramValue'], english: 'parameter label needs a value: label=value', spanish: /^el parámetro label necesita un valor: label=valor$/ },
  { what: 'a display formula never closed', edit: append('$$\nx^2'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.text.displayOpen'], english: 'a display formula opened with $$ is not closed with $$', spanish: /^una fórmula destacada abierta con \$\$ no se cierra con \$\$$/ },
  { what: 'a reference that is none', edit: append('See [the lock](lesson:no-such-lesson).'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.noLesson'], english: '[](lesson:no-such-lesson): there is no lesson "no-such-lesson"', spanish: /^\[\]\(lesson:no-such-lesson\): no hay ninguna lección "no-such-lesson"$/ },
  { what: 'a reference badly written', edit: append('See [the lock](lesson:Gimbal).'), line: TEXT_END + 1, field: 'text', keys: ['lessonFile.badRef'], english: '“](lesson:Gimbal)” is not a lesson reference: write [](lesson:some-id)', spanish: /^“\]\(lesson:Gimbal\)” no es una referencia a una lección: escriba \[\]\(lesson:un-id\)$/ },
  { what: 'a key given twice', edit: swap('short: Lock', 'short: Lock\nshort: L'), line: lineOf('short: Lock') + 1, field: 'header', keys: ['lessonFile.yaml'], english: /^YAML: a key is given twice in one mapping$/, spanish: /^YAML: una clave aparece dos veces en el mismo mapa$/ },
  { what: 'a tab that indents', edit: swap('  order: XYZ', '\torder: XYZ'), line: lineOf('  order: XYZ'), field: 'header', keys: ['lessonFile.yaml'], english: /^YAML: /, spanish: /^YAML: / },
  { what: 'a flow list never closed', edit: swap('title: Gimbal lock', 'title: [Gimbal lock'), line: lineOf('title: Gimbal lock') + 1, field: 'header', keys: ['lessonFile.yaml'], english: /^YAML: /, spanish: /^YAML: / },
  { what: 'no header', edit: () => 'Just text.', line: 1, field: 'header', keys: ['lessonFile.noStart'], english: 'a lesson document starts with a line "---", then its header', spanish: /^un documento de lección empieza con una línea "---" y después su encabezado$/ },
  { what: 'a header never closed', edit: (t) => t.replace(/\n---\n/, '\n'), line: 1, field: 'header', keys: ['lessonFile.headerOpen'], english: 'the header is not closed by a line "---"', spanish: /^el encabezado no se cierra con una línea "---"$/ },
  { what: 'no text', edit: (t) => t.slice(0, t.indexOf('\n---\n') + 5), line: GIMBAL.slice(0, GIMBAL.indexOf('\n---\n') + 5).split('\n').length, field: 'text', keys: ['lessonFile.noText'], english: 'the lesson has no text after the header', spanish: /^la lección no tiene texto después del encabezado$/ },
];

/** The first error of the document `edit` makes of gimbal-lock's. */
function firstError(edit: (text: string) => string): DocumentError {
  const result = parseLessonDocument(edit(GIMBAL), 'gimbal-lock.md');
  if (result.ok) throw new Error('the document was read');
  return result.errors[0]!;
}

describe('the lesson file checker’s problems, in English and in Spanish', () => {
  it.each(CASES.map((c) => [c.what, c] as const))('%s: a code with values, its place kept', (_what, c) => {
    const error = firstError(c.edit);
    expect({ file: error.file, line: error.line, field: error.field }).toEqual({ file: 'gimbal-lock.md', line: c.line, field: c.field });
    expect(error.problem).toBeDefined();
    const keys = keysOf(error.problem!);
    expect(keys.slice(0, c.keys.length)).toEqual(c.keys);
    // English: what the build prints and the API says, as before.
    if (typeof c.english === 'string') expect(error.message).toBe(c.english);
    else expect(error.message).toMatch(c.english);
    expect(errorLine(error)).toBe(`gimbal-lock.md:${c.line}: ${c.field}: ${error.message}`);
    expect(documentErrorText(error)).toBe(error.message);
    // Spanish, beside the control: the same place, no English word.
    setLocale('es');
    const spanish = documentErrorText(error);
    expect(spanish).toMatch(c.spanish);
    expect(englishIn(spanish)).toEqual([]);
    expect(documentErrorLine(error)).toBe(`gimbal-lock.md:${c.line}: ${fieldText(c.field)}: ${spanish}`);
  });

  it('names the parts of a document that are not header fields in the page’s language, and a field path as written', () => {
    setLocale('es');
    expect(['header', 'text', 'file', 'document'].map(fieldText)).toEqual(['encabezado', 'texto', 'archivo', 'documento']);
    expect(fieldText('task.kinds[0].lists.steps[1].when')).toBe('task.kinds[0].lists.steps[1].when');
  });

  it('is pseudo-localised in en-XA, but for what it quotes from the file', () => {
    const error = firstError(swap('    time: 1.5', '    time: soon'));
    setLocale('en-XA');
    const words = documentErrorText(error);
    expect(words).toMatch(/^\[.*"soon"\]$/);
    expect(words.replace('"soon"', '')).not.toMatch(/[A-Za-z]{2}/);
  });

  it('is said in Spanish in the lesson editor, beside the part it belongs to', () => {
    const error = firstError(swap('    time: 1.5', '    time: soon'));
    expect(partOf(error, 1000)).toBe('steps');
    setLocale('es');
    expect(errorText(error, 1000)).toContain('steps[1].time: debe ser un número, no "soon"');
  });
});

describe('a translation’s problems, in English for the build and in Spanish', () => {
  const base = parseLessonDocument(GIMBAL, 'gimbal-lock.md');
  const spanish = readFileSync(resolve(__dirname, '../../../src/lessons/documents/gimbal-lock.es.md'), 'utf8');
  const cases: [string, (text: string) => string, string, MessageKey, string, RegExp][] = [
    ['a step missing', (t) => t.replace(/\n  - caption: "Clave 2[^\n]*/, ''), 'steps', 'lessonFile.translation.count', 'the base document has 3 steps, this translation 2', /^el documento base tiene 3 pasos, esta traducción 2$/],
    ['another locale', (t) => t.replace('locale: es', 'locale: fr'), 'locale', 'lessonFile.translation.locale', 'the file is a translation into es: locale: es', /^el archivo es una traducción a es: locale: es$/],
  ];
  it.each(cases)('%s', (_what, edit, field, key, english, inSpanish) => {
    if (!base.ok) throw new Error('the base does not read');
    const text = edit(spanish);
    expect(text).not.toBe(spanish);
    const result = readTranslation(text, 'gimbal-lock.es.md', 'es', base.document, REGISTRY, { trial: false });
    expect(result.ok).toBe(false);
    if (result.ok) return;
    const error = result.errors.find((e) => e.problem?.key === key)!;
    expect(error).toMatchObject({ file: 'gimbal-lock.es.md', field, message: english });
    setLocale('es');
    expect(documentErrorText(error)).toMatch(inSpanish);
    expect(englishIn(documentErrorText(error))).toEqual([]);
  });
});

/** Throws `run` and returns its ExprError. */
function exprError(run: () => unknown): ExprError {
  try {
    run();
  } catch (error) {
    if (error instanceof ExprError) return error;
    throw error;
  }
  throw new Error('no error');
}

const vars = new Map<string, Value>([['q', quatValue({ w: 1, x: 0, y: 0, z: 0 })], ['v', vecValue({ x: 1, y: 0, z: 0 })], ['list', [1, 2, 3]], ['word', 'XYZ']]);
const ev = (text: string) => () => evaluateText(text, { vars });

const EXPRESSIONS: readonly [string, () => unknown, MessageKey, string][] = [
  ['a string not closed', () => parseExpr('"abc'), 'lessonFile.expr.stringOpen', 'a string is not closed'],
  ['a character that is none', () => parseExpr('1 # 2'), 'lessonFile.expr.badChar', '“#” is not part of an expression'],
  ['nothing', () => parseExpr('  '), 'lessonFile.expr.empty', 'empty'],
  ['a bracket missing', () => parseExpr('(1 + 2'), 'lessonFile.expr.expected', '“)” expected at the end'],
  ['a bracket missing before', () => parseExpr('[1, 2 3]'), 'lessonFile.expr.expected', '“]” expected before “3”'],
  ['text left over', () => parseExpr('1 2'), 'lessonFile.expr.leftOver', 'something is left over at “2”'],
  ['a component name missing', () => parseExpr('q.'), 'lessonFile.expr.componentName', 'a component name (x, y, z or w) expected after “.”'],
  ['too long', () => parseExpr('1+'.repeat(300) + '1'), 'lessonFile.expr.long', 'longer than 400 characters'],
  ['too few arguments', ev('atan2(1)'), 'lessonFile.expr.arity', '“atan2(1)”: atan2 takes 2 arguments, got 1'],
  ['an argument too many', ev('sin(1, 2)'), 'lessonFile.expr.arity', '“sin(1, 2)”: sin takes 1 argument, got 2'],
  ['a range of arguments', ev('round(1, 2, 3)'), 'lessonFile.expr.arity', '“round(1, 2, 3)”: round takes 1 to 2 arguments, got 3'],
  ['a random draw outside params', ev('int(1, 3)'), 'lessonFile.expr.random', '“int(1, 3)”: int draws a random number: only a template\'s params may use it'],
  ['a name not defined', ev('nope + 1'), 'lessonFile.expr.undefined', '“nope + 1”: “nope” is not defined here'],
  ['an operator on the wrong types', ev('q + v'), 'lessonFile.expr.operands', '“q + v”: “+” does not apply to a quaternion and a vector'],
  ['an index out of range', ev('list[5]'), 'lessonFile.expr.indexRange', '“list[5]”: index 5 is outside 0…2'],
  ['an index that is not whole', ev('list[0.5]'), 'lessonFile.expr.indexWhole', '“list[0.5]”: an index must be a whole number, got 0.5'],
  ['an index that is text', ev('list["a"]'), 'lessonFile.expr.needs', '“list["a"]”: an index needs a number, got a string'],
  ['a component that is none', ev('q.u'), 'lessonFile.expr.notComponent', '“q.u”: “.u” is not a component (x, y, z or w)'],
  ['a vector\'s w', ev('v.w'), 'lessonFile.expr.noComponent', '“v.w”: a vector has no component .w'],
  ['an order that is none', ev('isProper("XYW")'), 'lessonFile.expr.notOrder', '“isProper("XYW")”: isProper: “XYW” is not an Euler order'],
  ['a frame that is none', ev('lockAxes("XYZ", "inner")'), 'lessonFile.expr.notFrame', '“lockAxes("XYZ", "inner")”: lockAxes: the frame must be "intrinsic" or "extrinsic", got “inner”'],
  ['the zero quaternion', ev('inv(quat(0, 0, 0, 0))'), 'lessonFile.expr.zero', '“inv(quat(0, 0, 0, 0))”: inv of the zero quaternion'],
  ['the zero vector', ev('normalize(vec(0, 0, 0))'), 'lessonFile.expr.zero', '“normalize(vec(0, 0, 0))”: normalize of the zero vector'],
  ['a division by zero', ev('1 / 0'), 'lessonFile.expr.infinite', '“1 / 0”: has no finite value'],
  ['a not on a number', ev('!1'), 'lessonFile.expr.needs', '“!1”: “!” needs true or false, got a number'],
  ['a quaternion where a matrix goes', ev('entry(q, 1, 1)'), 'lessonFile.expr.needs', '“entry(q, 1, 1)”: entry needs a matrix, got a quaternion'],
  ['an entry past the matrix', ev('entry(matrix(q), 4, 1)'), 'lessonFile.expr.entry', '“entry(matrix(q), 4, 1)”: entry(m, row, column) counts rows and columns from 1 to 3'],
  ['a sort of mixed values', ev('sort([1, "a"])'), 'lessonFile.expr.sort', '“sort([1, "a"])”: sort needs a list of numbers or a list of strings'],
  ['an answer outside given', ev('answer("x")'), 'lessonFile.expr.answerOnly', '“answer("x")”: answer(id) reads the submitted answer: only given, canonical and comment may use it'],
  ['a placeholder not closed', () => fillPlaceholders('a = {1 + 2', { vars }), 'lessonFile.expr.placeholderOpen', 'a “{” placeholder is not closed (write {{ for a brace)'],
  ['each inside a text', () => fillPlaceholders('{each list} x', { vars }), 'lessonFile.expr.eachStart', '{each list}: {each …} stands only at the start of a list item (in a question or a working step)'],
];

describe('the expression language’s problems, in English and in Spanish', () => {
  it.each(EXPRESSIONS)('%s', (_what, run, key, english) => {
    const error = exprError(run);
    expect(keysOf(error.problem)).toContain(key);
    expect(error.message).toBe(english);
    setLocale('es');
    const spanish = problemWords(error.problem);
    expect(spanish).not.toBe(english);
    expect(englishIn(spanish)).toEqual([]);
  });
});

describe('every lessonFile message', () => {
  /** Values for any message: a word for a select's `other`, a number for a plural. */
  const sample = (message: string): Record<string, string | number> =>
    Object.fromEntries([...message.matchAll(/\{([a-zA-Z]+)(?:, (plural|select))?/g)].map(([, name, kind]) => [name!, kind === 'plural' ? 2 : kind === 'select' ? 'zzz' : '7']));

  it('is said in Spanish with no English word, and differs from English where it holds words', async () => {
    const { t } = await import('../../../src/i18n');
    const keys = Object.keys(en).filter((key) => key.startsWith('lessonFile.')) as MessageKey[];
    expect(keys.length).toBeGreaterThan(120);
    setLocale('es');
    const found = keys.flatMap((key) => {
      const words = t(key, sample((en as Record<string, string>)[key]!));
      const english = englishIn(words);
      return english.length ? [`${key}: ${english.join(', ')}`] : [];
    });
    expect(found).toEqual([]);
  });

  it('finds English words when the Spanish catalogue is not used (the check can fail)', () => {
    const error = firstError(swap('    time: 1.5', '    time: soon'));
    expect(englishIn(documentErrorText(error))).toContain('must');
  });
});

