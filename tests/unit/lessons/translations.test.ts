// The lessons' translations (docs/lesson-format.md, "Lessons in other languages"): every
// <id>.<locale>.md reads clean against its base document and holds only words (the same
// figures, steps, fields, hints and formulas; the base's data); its template asks the base's
// numbers for every seed; a bad translation fails with its file, line and field; the catalogue
// in a language takes each lesson's translation and falls back to the base document.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import fc from 'fast-check';
import { afterEach, describe, expect, it } from 'vitest';
import { getLocale, setLocale } from '../../../src/i18n';
import { readCatalogue } from '../../../src/lessons/doc/check';
import { refText } from '../../../src/lessons/doc/compile';
import { kindTemplates, type DocBlock, type DocTemplate, type LessonDocument } from '../../../src/lessons/doc/document';
import { checkPlaceholders, namesIn } from '../../../src/lessons/doc/expr';
import { checkLessonFolders } from '../../../src/lessons/doc/folders';
import { buildLibrary } from '../../../src/lessons/doc/library';
import { checkTranslations, readTranslation, splitLessonFiles, TRANSLATION_LOCALES } from '../../../src/lessons/doc/locale';
import { REGISTRY } from '../../../src/lessons/doc/registry';
import { errorLine } from '../../../src/lessons/doc/schema';
import { judge } from '../../../src/lessons/judge';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText, splitInlineMath } from '../../../src/lessons/text';
import katex from 'katex';

const ROOT = resolve(__dirname, '../../..');
const folder = (name: string) =>
  readdirSync(join(ROOT, name))
    .filter((n) => n.endsWith('.md'))
    .sort()
    .map((n) => ({ file: `${name}/${n}`, text: readFileSync(join(ROOT, name, n), 'utf8') }));
const FILES = folder('src/lessons/documents');
const TEMPLATES = folder('src/lessons/templates');
const { bases, translations } = splitLessonFiles(FILES);
const BASES = readCatalogue(bases, REGISTRY).documents;
const names = { ...REGISTRY, lessons: new Set(BASES.map((d) => d.id)) };
const baseOf = (id: string) => BASES.find((d) => d.id === id)!;

/**
 * The library of the real folders in `locale`, built once for each locale and page language it is
 * asked in (a build takes 50–100 ms; the tests below read it, none changes it).
 */
const libraries = new Map<string, ReturnType<typeof buildLibrary>>();
function libraryIn(locale: string): ReturnType<typeof buildLibrary> {
  const key = `${locale} ${getLocale()}`;
  let library = libraries.get(key);
  if (!library) libraries.set(key, (library = buildLibrary(FILES, locale)));
  return library;
}

function translated(file: { file: string; text: string; id: string; locale: string }): LessonDocument {
  const result = readTranslation(file.text, file.file, file.locale, baseOf(file.id), names, { trial: false });
  if (!result.ok) throw new Error(result.errors.map(errorLine).join('\n'));
  return result.document;
}

/** A task's templates: its one template, or its kinds (round by round), each kind's variants in turn. */
const templatesOf = (doc: LessonDocument): readonly DocTemplate[] => (doc.task.template ? [doc.task.template] : (doc.task.kinds ?? []).flatMap(kindTemplates));
const figureNames = (blocks: readonly DocBlock[]) => blocks.flatMap((b) => (b.kind === 'figure' ? [b.name] : []));
const spanish = translations.filter((t) => t.locale === 'es');

afterEach(() => setLocale('en'));

describe('the translations', () => {
  it('are into languages the app speaks, each of a lesson of the catalogue', () => {
    expect(TRANSLATION_LOCALES).toEqual(['es']);
    for (const t of translations) {
      expect(TRANSLATION_LOCALES, t.file).toContain(t.locale);
      expect(BASES.map((d) => d.id), t.file).toContain(t.id);
    }
  });

  it('cover every lesson in Spanish', () => {
    expect(spanish.map((t) => t.id).sort()).toEqual(BASES.map((d) => d.id).sort());
  });

  it.each(spanish.map((t) => [t.file, t] as const))('%s: only words; the data, figures, steps and placeholders are the base document\'s', (_, t) => {
    const base = baseOf(t.id);
    const doc = translated(t);
    // Data from the base.
    expect(doc.preset).toEqual(base.preset);
    expect(doc.views).toEqual(base.views);
    expect(doc.order).toBe(base.order);
    expect(doc.steps.map(({ caption: _c, ...s }) => s)).toEqual(base.steps.map(({ caption: _c, ...s }) => s));
    expect({ ...doc.task, prompt: '', template: undefined, kinds: undefined }).toEqual({ ...base.task, prompt: '', template: undefined, kinds: undefined });
    expect(figureNames(doc.text)).toEqual(figureNames(base.text));
    // Words of its own.
    expect(doc.title).not.toBe(base.title);
    expect(doc.task.prompt).not.toBe(base.task.prompt);
    doc.steps.forEach((s, i) => expect(s.caption).not.toBe(base.steps[i]!.caption));
    expect(blocksToText(doc.text.filter((b) => b.kind === 'p'))).not.toEqual(blocksToText(base.text.filter((b) => b.kind === 'p')));
    const own = templatesOf(doc);
    const theirs = templatesOf(base);
    expect(own.length).toBe(theirs.length);
    own.forEach((template, i) => {
      const b = theirs[i]!;
      // Everything but the words is the base's; the words are its own.
      const { question: _q, fields: _f, hints: _h, working: _w, explanation: _e, comment: _c, mistakes: _m, lists: _l, ...data } = template;
      const { question: _bq, fields: _bf, hints: _bh, working: _bw, explanation: _be, comment: _bc, mistakes: _bm, lists: _bl, ...baseData } = b;
      expect(data).toEqual(baseData);
      // Lists built by the draw: the base's names, as many items, the same `when`; only their texts are words.
      const listShape = (lists: DocTemplate['lists']) => lists?.map(([name, items]) => [name, items.map((i) => i.when ?? true)]);
      expect(listShape(template.lists)).toEqual(listShape(b.lists));
      expect(template.question).not.toBe(b.question);
      expect(template.explanation).not.toBe(b.explanation);
      expect(template.hints.filter((h, k) => h === b.hints[k])).toEqual([]);
      expect(template.comment === undefined).toBe(b.comment === undefined);
      if (b.comment !== undefined) expect(template.comment).not.toBe(b.comment);
      const shape = (f: DocTemplate['fields'][number]) => ({
        ...f,
        label: '',
        ...(f.kind === 'choice' ? { options: f.options.map((o) => o.value) } : {}),
        ...(f.kind === 'choice' && f.optionsEach ? { optionsEach: { ...f.optionsEach, label: '' } } : {}),
      });
      expect(template.fields.map(shape)).toEqual(b.fields.map(shape));
      expect(template.hints.length).toBe(b.hints.length);
      expect(template.working?.length).toBe(b.working?.length);
      expect(template.mistakes?.map(({ feedback: _fb, ...m }) => m)).toEqual(b.mistakes?.map(({ feedback: _fb, ...m }) => m));
      // The params, the round, the lists, and what each sets.
      const known = new Set([...b.params.map(([n]) => n), 'round', ...(b.lists ?? []).map(([n]) => n), 'item', 'index']);
      const given = new Set([...known, ...(b.given ?? []).map(([n]) => n)]);
      const listTexts = (template.lists ?? []).flatMap(([, items]) => items.map((i) => i.text));
      for (const text of [template.question, template.explanation, ...template.hints, ...(template.working ?? []), ...(template.mistakes ?? []).map((m) => m.feedback), ...listTexts]) {
        for (const e of checkPlaceholders(text)) for (const n of namesIn(e)) expect(known, text).toContain(n);
      }
      for (const e of checkPlaceholders(template.comment ?? '')) for (const n of namesIn(e)) expect(given, template.comment).toContain(n);
    });
  });
});

describe('the Spanish lessons typeset', () => {
  it('every formula, inline and displayed, with its translated \\text{…}, in KaTeX without a warning', () => {
    const warnings: string[] = [];
    for (const t of spanish) {
      for (const b of translated(t).text) {
        const texts = b.kind === 'p' ? [b.text] : b.kind === 'list' ? b.items : [];
        const tex = b.kind === 'math' ? [b.tex] : texts.flatMap((x) => splitInlineMath(x).filter((_, i) => i % 2 === 1));
        for (const x of tex) katex.renderToString(x, { throwOnError: true, strict: (code: string) => (warnings.push(`${t.file}: ${code}: ${x}`), 'ignore') });
      }
    }
    expect(warnings).toEqual([]);
  });
});

describe('a translated template', () => {
  const templated = spanish.filter((t) => templatesOf(baseOf(t.id)).length > 0);

  it('exists: every lesson whose task is a template (or kinds of them) asks in Spanish', () => {
    expect(templated.map((t) => t.id).sort()).toEqual(BASES.filter((d) => templatesOf(d).length > 0).map((d) => d.id).sort());
    expect(templated.map((t) => t.id)).toEqual(expect.arrayContaining(['gimbal-lock', 'tweening', 'nlerp', 'quaternion-algebra', 'double-cover', 'lock-everywhere', 'axis-angle', 'euler-order', 'sphere', 'slerp-vs-euler', 'quaternion-rotation', 'composition', 'quaternion-matrix']));
  });

  it.each(templated.map((t) => [t.id] as const))('%s: every kind of question writes Spanish, not English', (id) => {
    setLocale('es');
    const lesson = libraryIn('es').lessons.find((l) => l.id === id)!;
    for (let seed = 1; seed <= 40; seed++) {
      for (const round of [0, 1, 2, 3]) {
        const c = lesson.task.make(questionRandom(seed, lesson.id), round);
        const labels = c.fields.flatMap((f) => [f.label, ...(f.kind === 'choice' ? f.options.map((o) => o.label) : [])]);
        const text = [blocksToText(c.question), c.explanation, ...c.hints, blocksToText(c.working ?? []), ...c.mistakes.map((m) => m.feedback), ...labels].join(' ');
        expect(text).not.toMatch(/\b(the|and|of|is|are|turns?|body|intrinsic|extrinsic|about|with|what|how|where|along|key)\b/);
      }
    }
  });

  it.each(templated.map((t) => [t.file, t] as const))('%s asks the base\'s numbers and answers for every seed, in its own words', (_, t) => {
    setLocale('es');
    const es = libraryIn('es').lessons.find((l) => l.id === t.id)!;
    const en = libraryIn('en').lessons.find((l) => l.id === t.id)!;
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 2 ** 31 - 1 }), fc.nat({ max: 9 }), (seed, round) => {
        const mine = es.task.make(questionRandom(seed, es.id), round);
        const theirs = en.task.make(questionRandom(seed, en.id), round);
        expect(mine.solutions).toEqual(theirs.solutions);
        expect(mine.mistakes.map((m) => m.answer)).toEqual(theirs.mistakes.map((m) => m.answer));
        expect(mine.situation).toEqual(theirs.situation);
        expect(mine.reveal).toEqual(theirs.reveal);
        expect(mine.fields.map((f) => f.id)).toEqual(theirs.fields.map((f) => f.id));
        expect(mine.hints.length).toBe(theirs.hints.length);
        expect(blocksToText(mine.question)).not.toBe(blocksToText(theirs.question));
        expect(judge(mine, mine.solutions[0]!).correct).toBe(true);
        for (const m of mine.mistakes) expect(judge(mine, m.answer).correct).toBe(false);
      }),
      { numRuns: 300 },
    );
  });

  it('gimbal-lock: names the frame in Spanish and writes no English', () => {
    setLocale('es');
    const lesson = libraryIn('es').lessons.find((l) => l.id === 'gimbal-lock')!;
    for (let seed = 1; seed <= 60; seed++) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 0);
      const text = [blocksToText(c.question), c.explanation, ...c.hints, blocksToText(c.working ?? []), ...c.mistakes.map((m) => m.feedback)].join(' ');
      expect(text).toMatch(/ (intrínseco|extrínseco) con a = /);
      expect(text).not.toMatch(/\b(the|and|intrinsic|extrinsic|survives|swap)\b/);
    }
  });
});

describe('several-keys in Spanish', () => {
  it('says its segments with decimal commas and ";", and comments on a wrong axis in Spanish', () => {
    setLocale('es');
    const lesson = libraryIn('es').lessons.find((l) => l.id === 'several-keys')!;
    for (let seed = 1; seed <= 40; seed++) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 0);
      expect(blocksToText(c.question)).toMatch(/^Desde el reposo: \d+° alrededor del eje [xyz] en [\d,]+ s; luego \d+° alrededor del eje [xyz] del cuerpo en [\d,]+ s; luego /);
      expect(blocksToText(c.question)).not.toMatch(/\d\.\d/);
      const s = c.solutions[0]!;
      const wrongAxis = judge(c, { ...s, change: (s.change as number) + 7, axis: s.axis === 'changes' ? 'stays' : 'changes' });
      expect(wrongAxis.feedback).toContain('Sobre el eje: un giro alrededor de un eje propio del cuerpo');
      expect(wrongAxis.feedback).not.toMatch(/\b(the|about|axis|body)\b/);
      expect(judge(c, { ...s, change: (s.change as number) + 7 }).feedback).not.toContain('Sobre el eje');
    }
  });
});

describe('placeholders in Spanish', () => {
  it('write numbers with a decimal comma, trailing zeros dropped, and lists of them with semicolons', async () => {
    const { fillPlaceholders, quatValue, vecValue } = await import('../../../src/lessons/doc/expr');
    const { quat, vec3 } = await import('../../../src/math');
    const vars = new Map([['u', 0.7], ['n', 3], ['q', quatValue(quat(0.5, 0.5, -0.5, 0.5))], ['v', vecValue(vec3(1.25, 0, -2))]] as const);
    const text = 'u = {u}, n = {n}, q = {q}, v = {v}, {num(u, 2)}, {degText(-12.5, 1)}';
    expect(fillPlaceholders(text, { vars: new Map(vars) })).toBe('u = 0.7, n = 3, q = (0.5, 0.5, −0.5, 0.5), v = (1.25, 0, −2), 0.7, −12.5°');
    setLocale('es');
    expect(fillPlaceholders(text, { vars: new Map(vars) })).toBe('u = 0,7, n = 3, q = (0,5; 0,5; −0,5; 0,5), v = (1,25; 0; −2), 0,7, −12,5°');
    // quatText and vecText too: "(0,866, −0,5, 0, 0)" would be ambiguous.
    expect(fillPlaceholders('{quatText(q, 2)} {vecText(v, 1)}', { vars: new Map(vars) })).toBe('(0,5; 0,5; −0,5; 0,5) (1,3; 0; −2)');
    setLocale('en');
    expect(fillPlaceholders('{quatText(q, 2)} {vecText(v, 1)}', { vars: new Map(vars) })).toBe('(0.5, 0.5, −0.5, 0.5) (1.3, 0, −2)');
  });
});

describe('the catalogue in a language', () => {
  it('takes each lesson\'s translation, numbers and titles its references in that language', () => {
    setLocale('es');
    const library = libraryIn('es');
    expect(library.lessons.map((l) => l.id)).toEqual(BASES.map((d) => d.id));
    expect(library.lessons.find((l) => l.id === 'gimbal-lock')!.title).toBe('Bloqueo de cardán');
    const n = library.lessons.findIndex((l) => l.id === 'gimbal-lock') + 1;
    expect(library.ref('gimbal-lock')).toEqual({ number: n, title: 'Bloqueo de cardán' });
    const withRef = library.lessons.flatMap((l) => l.text).map((b) => (b.kind === 'p' ? b.text : b.kind === 'list' ? b.items.join(' ') : ''));
    const composition = library.lessons.find((l) => l.id === 'composition')!;
    const rotation = library.lessons.findIndex((l) => l.id === 'quaternion-rotation') + 1;
    expect(blocksToText(composition.text)).toContain(`(lección ${rotation})`);
    expect(withRef.join(' ')).not.toMatch(/\blesson\b/);
    // A reference without a label of its own reads in the page's language, with the title shown there.
    const name = refText(library.ref);
    expect(name('gimbal-lock', '')).toBe(`lección ${n}: Bloqueo de cardán`);
  });

  it('falls back to the base document, lesson by lesson, where a translation is missing', () => {
    const without = FILES.filter((f) => !f.file.endsWith('/gimbal-lock.es.md'));
    const library = buildLibrary(without, 'es');
    expect(library.lessons.find((l) => l.id === 'gimbal-lock')!.title).toBe('Gimbal lock');
    expect(library.lessons.find((l) => l.id === 'tweening')!.title).not.toBe(baseOf('tweening').title);
  });

  it('in English, and in the pseudo-locale, is the base documents', () => {
    for (const locale of ['en', 'en-XA']) {
      expect(libraryIn(locale).lessons.map((l) => l.title)).toEqual(BASES.map((d) => d.title));
    }
  });
});

/**
 * The build's check of one translation (gimbal-lock.es.md unless named) edited, against the
 * catalogue's base documents: the errors it gives. The folder check (checkLessonFolders) runs
 * this for each translation beside the rest of the folders, which read clean (the last test
 * here); so each edit is checked on its own file, not the whole folder again.
 */
function check(edit: (text: string) => string, file = 'src/lessons/documents/gimbal-lock.es.md'): string[] {
  return checkFiles(FILES.filter((f) => f.file === file).map((f) => ({ ...f, text: edit(f.text) })));
}
/** The check of translation files beside the catalogue's base documents, as the folder check runs it. */
const checkFiles = (files: readonly { file: string; text: string }[]): string[] => checkTranslations(splitLessonFiles(files).translations, BASES, bases, names).map(errorLine);
const GIMBAL = FILES.find((f) => f.file.endsWith('/gimbal-lock.es.md'))!.text;
const lineOf = (needle: string) => GIMBAL.split('\n').findIndex((l) => l.includes(needle)) + 1;
const AT = 'src/lessons/documents/gimbal-lock.es.md';

describe('a translation that does not fit its base fails the build, naming the file, line and field', () => {
  it('a figure the base does not have', () => {
    expect(check((t) => t.replace('::: figure lock-matrix', '::: figure lock-table'))).toEqual([
      `${AT}:${lineOf('::: figure lock-matrix')}: text: the figure lock-table is not the base document's figure 1, lock-matrix: a translation keeps the figures in their order`,
    ]);
    expect(check((t) => `${t}\n::: figure lock-matrix\n`)[0]).toMatch(new RegExp(`^${AT}:\\d+: text: the figure lock-matrix is not in the base document \\(it has \\d+ figures?\\)$`));
    expect(check((t) => t.replace('::: figure lock-rig-sketch', ''))[0]).toMatch(/: text: the figure lock-rig-sketch of the base document is missing/);
  });

  it('the folder check, as the build runs it, gives the same errors as the check of the edited file alone', () => {
    const edit = (t: string) => t.replace('    hints:\n', '    hints:\n      - Una pista más.\n');
    const alone = check(edit);
    expect(alone).toEqual([`${AT}:${lineOf('    hints:') + 1}: task.template.hints: the base document has 3 hints, this translation 4`]);
    expect(checkLessonFolders(FILES.map((f) => (f.file === AT ? { ...f, text: edit(f.text) } : f)), TEMPLATES)).toEqual(alone);
  });

  it('a step more than the base has, or a time of its own', () => {
    expect(check((t) => t.replace('steps:\n', 'steps:\n  - caption: Una más.\n'))).toEqual([`${AT}:${lineOf('steps:') + 1}: steps: the base document has 3 steps, this translation 4`]);
    expect(check((t) => t.replace('  - caption: "Tres anillos', '  - time: 1\n    caption: "Tres anillos'))[0]).toBe(
      `${AT}:${lineOf('  - caption: "Tres anillos')}: steps[0].time: unknown field "time"; expected caption`,
    );
  });

  it('a hint more or less than the base has', () => {
    expect(check((t) => t.replace('    hints:\n', '    hints:\n      - Una pista más.\n'))).toEqual([
      `${AT}:${lineOf('    hints:') + 1}: task.template.hints: the base document has 3 hints, this translation 4`,
    ]);
  });

  it('a placeholder the base does not have', () => {
    expect(check((t) => t.replace('c = {degText(c, 0)}: bloqueado', 'c = {degText(gamma, 0)}: bloqueado'))).toEqual([
      `${AT}:${lineOf('    question:')}: task.template.question: the placeholder uses gamma, which the base document's template does not have (its params: ${baseOf('gimbal-lock').task.template!.params.map(([n]) => n).join(', ')}, round)`,
    ]);
  });

  it('data of its own: a field id, an option value, the preset', () => {
    expect(check((t) => t.replace('      - { id: value, label: Su valor }', '      - { id: amount, label: Su valor }'))[0]).toMatch(
      new RegExp(`^${AT}:${lineOf('id: value, label: Su valor')}: task.template.fields\\[1\\].id: the base document's field 2 is value`),
    );
    expect(check((t) => t.replace('{ value: a-c, label: a − c }', '{ value: a_c, label: a − c }'))[0]).toMatch(/task\.template\.fields\[0\]\.options\[1\]\.value: the base document's option 2 is a-c/);
    expect(check((t) => t.replace('short: Bloqueo', 'short: Bloqueo\npreset: { order: XYZ }'))[0]).toMatch(/: preset: unknown field "preset"/);
  });

  it('TeX changed (only \\text{…} may be translated)', () => {
    expect(check((t) => t.replace('\\qquad \\theta = a + c', '\\qquad \\theta = a - c'))).toEqual([
      `${AT}:${lineOf('$$')}: text: display formula 1 is not the base document's: TeX stays as it is (only the words in \\text{…} are translated)`,
    ]);
  });

  it('a language the app does not speak, a lesson that does not exist, a wrong id or locale in the header', () => {
    const extra = (file: string) => checkFiles([{ file, text: GIMBAL }]);
    expect(extra('src/lessons/documents/gimbal-lock.fr.md')).toEqual([
      'src/lessons/documents/gimbal-lock.fr.md:1: file: fr is not a language lessons are translated into (es; add it to src/i18n first)',
    ]);
    expect(extra('src/lessons/documents/nowhere.es.md')).toEqual(['src/lessons/documents/nowhere.es.md:1: file: there is no base document nowhere.md for this translation']);
    expect(check((t) => t.replace('locale: es', 'locale: fr'))).toEqual([`${AT}:${lineOf('locale: es')}: locale: the file is a translation into es: locale: es`]);
  });

  it('a template\'s words that fail for a seed (the build tries 20)', () => {
    const errors = check((t) => t.replace('{degText(a, 0)}, b =', '{degText(a, frame)}, b ='));
    expect(errors[0]).toMatch(new RegExp(`^${AT}:${lineOf('    question:')}: task.template.question: .*degText.*\\(seed 1\\)$`));
  });
});

describe('reading a translation never throws', () => {
  const edit = fc.record({ at: fc.nat(), cut: fc.nat({ max: 40 }), insert: fc.constantFrom('', '\n', ': ', '- ', '$', '$$', '{', '}', '{gamma}', '::: figure lock-table', '<b>', 'time: 1', '  - caption: x\n', '"') });
  it('on mutations of the Spanish documents: each is read or refused with errors naming a line and a field', () => {
    fc.assert(
      fc.property(fc.constantFrom(...spanish), fc.array(edit, { minLength: 1, maxLength: 4 }), (t, edits) => {
        let text = t.text;
        for (const e of edits) {
          const i = e.at % (text.length + 1);
          text = text.slice(0, i) + e.insert + text.slice(i + e.cut);
        }
        const result = readTranslation(text, t.file, t.locale, baseOf(t.id), names, { trial: false });
        if (result.ok) {
          expect(result.document.preset).toEqual(baseOf(t.id).preset);
          expect(figureNames(result.document.text)).toEqual(figureNames(baseOf(t.id).text));
        } else {
          for (const e of result.errors) {
            expect(e.file).toBe(t.file);
            expect(e.line).toBeGreaterThanOrEqual(1);
            expect(e.field.length).toBeGreaterThan(0);
          }
        }
      }),
      { numRuns: 200 },
    );
  });
});

describe('a translation of kinds of question (task.kinds) fits the base kind by kind', () => {
  const FILE = 'src/lessons/documents/axis-angle.es.md';
  const AXIS = FILES.find((f) => f.file === FILE)!.text;
  const at = (needle: string) => AXIS.split('\n').findIndex((l) => l.includes(needle)) + 1;
  const edited = (edit: (text: string) => string) => check(edit, FILE);
  // axis-angle's kinds are templates (no variants).
  const kinds = baseOf('axis-angle').task.kinds! as readonly DocTemplate[];

  it('reads the words of each kind, an alias (the base repeats a kind the same way) included', () => {
    const doc = translated({ ...spanish.find((t) => t.id === 'axis-angle')! });
    const own = doc.task.kinds! as readonly DocTemplate[];
    expect(own).toHaveLength(kinds.length);
    expect(own[1]!.question).toBe(own[0]!.question);
    expect(own[0]!.question).toMatch(/^El cuerpo gira \{d1 > 0/);
    expect(own[2]!.working).toHaveLength(kinds[2]!.working!.length);
    expect(own[2]!.params).toBe(kinds[2]!.params);
  });

  it('the words missing, or a kind more or less than the base has', () => {
    expect(edited((t) => t.slice(0, t.indexOf('  kinds:')) + t.slice(t.indexOf('\n---\n') + 1))).toEqual([
      `${FILE}:${at('  prompt:')}: task: the base document's task has 3 kinds of question: their words (task.kinds, one for each) are missing`,
    ]);
    expect(edited((t) => t.replace('    - *turns\n', ''))).toEqual([`${FILE}:${at('  kinds:') + 1}: task.kinds: the base document has 3 kinds of question, this translation 2`]);
    expect(edited((t) => t.replace('    - *turns\n', '    - *turns\n    - *turns\n'))).toEqual([`${FILE}:${at('  kinds:') + 1}: task.kinds: the base document has 3 kinds of question, this translation 4`]);
    expect(edited((t) => t.replace('  kinds:\n', '  template:\n    question: Hola.\n  kinds:\n'))[0]).toMatch(/: task\.template: unknown field "template"; expected prompt, kinds$/);
  });

  it('a hint more, a placeholder the base does not have, a field out of order: named by kind', () => {
    expect(edited((t) => t.replace('        - "Comprobaciones: R(v)', '        - Una pista más.\n        - "Comprobaciones: R(v)'))).toEqual([
      `${FILE}:${at('Haga primero del eje') - 1}: task.kinds[2].hints: the base document has 3 hints, this translation 4`,
    ]);
    expect(edited((t) => t.replace('aplicado a v = {vecText(v)}', 'aplicado a v = {vecText(w)}'))).toEqual([
      `${FILE}:${at('    - question: >-')}: task.kinds[2].question: the placeholder uses w, which the base document's template does not have (its params: ${kinds[2]!.params.map(([n]) => n).join(', ')}, round)`,
    ]);
    expect(edited((t) => t.replace('        - { id: nx, label: Eje x }\n        - { id: ny, label: Eje y }', '        - { id: ny, label: Eje y }\n        - { id: nx, label: Eje x }'))[0]).toMatch(
      /: task\.kinds\[0\]\.fields\[0\]\.id: the base document's field 1 is nx; a translation keeps the fields in their order$/,
    );
    // A mistake fewer in the aliased kind: both rounds that use it are wrong, each error named once by its first place.
    expect(edited((t) => t.replace(/      mistakes:\n        - feedback: >-\n            Esos son los dos giros[\s\S]*?fijo del mundo"\}\.\n/, '      mistakes: []\n'))[0]).toMatch(
      /: task\.kinds\[0\]\.mistakes: the base document has 1 mistakes, this translation 0$/,
    );
  });

  it('a template\'s words that fail for a seed of their round', () => {
    const errors = edited((t) => t.replace('n = {vecText(n, 4)}, n·v', 'n = {vecText(n, along)}, n·v'));
    expect(errors[0]).toMatch(new RegExp(`^${FILE}:\\d+: task\\.kinds\\[2\\](\\.working\\[0\\])?: .*seed \\d+.*$`));
  });
});

describe('the task templates\' translations (src/lessons/templates/<id>.<locale>.md)', () => {
  it('are checked against their example as a lesson\'s are: a placeholder the example does not have is refused with file, line and field', () => {
    expect(TEMPLATES.some((f) => f.file.endsWith('/lock-combination.es.md'))).toBe(true);
    expect(checkLessonFolders(FILES, TEMPLATES)).toEqual([]);
    const edited = TEMPLATES.map((f) => (f.file.endsWith('/lock-combination.es.md') ? { ...f, text: f.text.replace('c = {degText(c, 0)}: bloqueado', 'c = {degText(c, 0)} {nope}: bloqueado') } : f));
    expect(checkLessonFolders(FILES, edited).join('\n')).toMatch(/src\/lessons\/templates\/lock-combination\.es\.md:\d+: task\.template\.question: /);
  });
});
