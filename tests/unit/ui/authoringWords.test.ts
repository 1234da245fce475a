// @vitest-environment happy-dom
// The lesson editor and "My lessons" say no English word in Spanish: both built in Spanish and
// walked through what a teacher does (a new lesson, its steps, every task template and question,
// refused rounds and ranges, a step without a caption, each example loaded, a kept lesson
// deleted and brought back)
// say only Spanish, in their text, names, descriptions and options; and every authoring.*
// message of the Spanish catalogue (the banner's, the collection's and the links' too) holds
// no English word. English words are those of the English catalogue that no Spanish message or
// lesson uses, and the small words any English sentence has (as in figureWords.test.ts). The
// same walk in English finds them, so the check can fail. (The lesson file checker's own
// messages are not the editor's.) A task built from a template asks in Spanish too.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { parse, TYPE, type MessageFormatElement } from '@formatjs/icu-messageformat-parser';
import en from '../../../src/i18n/messages/en.json';
import { catalogue, setLocale, type Locale } from '../../../src/i18n';
import { loadTex } from '../../../src/dom/tex';
import { figureChoices } from '../../../src/lessons/authoring/documents';
import { parseCollection } from '../../../src/lessons/authoring/collection';
import type { SavedLesson } from '../../../src/lessons/authoring/savedLessons';
import { defaultChoice, TASK_TEMPLATES } from '../../../src/lessons/authoring/taskTemplates';
import { draftText, presetOf, type LessonDraft } from '../../../src/lessons/authoring/draft';
import { defaultScene } from '../../../src/model/scene';
import { parseDocument } from '../../../src/lessons/authoring/documents';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import { createCommands } from '../../../src/model/commands';
import { Store } from '../../../src/model/store';
import { LessonEditor } from '../../../src/ui/authoring/lessonEditor';
import { MyLessonsList } from '../../../src/ui/authoring/myLessonsList';

// happy-dom has no Option constructor: the editor's selects build their options with it.
if (typeof globalThis.Option !== 'function') {
  Object.assign(globalThis, {
    Option: function Option(text = '', value = text) {
      const option = document.createElement('option');
      option.textContent = text;
      option.value = value;
      return option;
    },
  });
}

// …nor an output's htmlFor token list: a slider figure in a loaded example's preview names its input with it.
if (typeof (document.createElement('output') as HTMLOutputElement).htmlFor?.add !== 'function') {
  Object.defineProperty(Object.getPrototypeOf(document.createElement('output')), 'htmlFor', {
    configurable: true,
    get(this: HTMLElement) {
      return { add: (id: string) => this.setAttribute('for', id) };
    },
  });
}

const ROOT = resolve(__dirname, '../../..');
const DOCUMENTS = 'src/lessons/documents';
const SPANISH_LESSONS = readdirSync(join(ROOT, DOCUMENTS)).filter((n) => n.endsWith('.es.md')).map((n) => readFileSync(join(ROOT, DOCUMENTS, n), 'utf8'));

const wordsOf = (text: string): string[] => (text.toLowerCase().match(/\p{L}+/gu) ?? []);
const SPANISH = new Set([...Object.values(catalogue('es')).flatMap(wordsOf), ...SPANISH_LESSONS.flatMap(wordsOf)]);
const ENGLISH_ONLY = new Set(Object.values(en).flatMap(wordsOf).filter((w) => w.length >= 3 && !SPANISH.has(w)));
const SMALL_WORDS = new Set(['the', 'and', 'of', 'is', 'are', 'at', 'to', 'by', 'it', 'its', 'on', 'in', 'from', 'with', 'about', 'one', 'two', 'key', 'keys', 'turn', 'when', 'where', 'which', 'what']);
/** A message's own words: its literal text, in every branch of its plurals and selects (not its placeholders' names). */
function literals(elements: MessageFormatElement[]): string {
  return elements
    .map((e) => (e.type === TYPE.literal ? e.value : e.type === TYPE.plural || e.type === TYPE.select ? Object.values(e.options).map((o) => literals(o.value)).join(' ') : ' '))
    .join('');
}
const english = (text: string): string[] => [...new Set(wordsOf(text).filter((w) => ENGLISH_ONLY.has(w) || SMALL_WORDS.has(w)))];

/** Everything an element says: its text (formulas without their TeX source), its options, names, descriptions and titles. */
function said(element: HTMLElement): string {
  const copy = element.cloneNode(true) as HTMLElement;
  for (const source of copy.querySelectorAll('annotation')) source.remove();
  // The lesson file checker's own message is said as the checker gives it: only where it points is the editor's.
  for (const error of copy.querySelectorAll('.editor-error')) {
    error.textContent = (error.textContent ?? '').replace(/^((?:línea|line) \d+ (?:del documento|del texto|of the document|of the text)), .*$/, '$1');
  }
  const nodes = [copy, ...copy.querySelectorAll('*')];
  const attributes = nodes.flatMap((node) => ['aria-label', 'aria-valuetext', 'title', 'placeholder'].map((name) => node.getAttribute(name) ?? ''));
  // The figures' names (tex-readout, scene-table, …) are the lesson format's words, written as they are in any language.
  const names = new RegExp(figureChoices().map((c) => c.name.replace(/[-]/g, '\\-')).join('|'), 'g');
  // Each text node apart: one element's last word and the next one's first are two words.
  const walker = document.createTreeWalker(copy, NodeFilter.SHOW_TEXT);
  const texts: string[] = [];
  for (let node = walker.nextNode(); node; node = walker.nextNode()) texts.push(node.textContent ?? '');
  // A reference names a built-in lesson by its title in the language the built-in lessons were loaded in (English in the unit tests; the page's own in the app).
  return [...texts, ...attributes].join(' ').replace(names, ' ').replace(/\((?:lección|lesson) \d+: [^)]*\)/g, ' ');
}

const select = (element: HTMLElement, label: string): HTMLSelectElement => {
  const id = [...element.querySelectorAll('label')].find((l) => l.textContent === label)?.htmlFor;
  const found = id ? element.querySelector<HTMLSelectElement>(`#${id}`) : null;
  if (!found) throw new Error(`no select “${label}”`);
  return found;
};
const control = <T extends HTMLElement>(element: HTMLElement, label: string): T => {
  const id = [...element.querySelectorAll('label')].find((l) => l.textContent === label)?.htmlFor;
  return element.querySelector<T>(`#${id}`)!;
};
const type = (input: HTMLInputElement, value: string) => {
  input.value = value;
  input.dispatchEvent(new Event('input'));
};

/** What the editor says, built in `locale` and walked through a teacher's work. */
function editorText(locale: Locale): string {
  setLocale(locale);
  const store = new Store();
  const commands = createCommands(store);
  const editor = new LessonEditor(store, commands, {
    save: () => undefined, tryAsStudent: () => undefined, shareLink: async () => null, download: () => undefined, print: () => undefined, close: () => undefined,
  });
  const root = editor.element;
  document.body.replaceChildren(root);
  const texts: string[] = [];
  const look = () => texts.push(said(root));
  editor.startNew(() => false);
  root.hidden = false;
  // The preview follows the typing after a pause: checked at once here.
  const check = () => (editor as unknown as { check(): void }).check();
  type(root.querySelector<HTMLInputElement>('input[type="text"][maxlength="80"]')!, 'Mi lección');
  check();
  // A title, a step without its caption, then two steps, so the draft reads (the checker's own messages are not the editor's).
  const record = [...root.querySelectorAll('button')].find((b) => b.textContent === (locale === 'es' ? 'Grabar el paso' : 'Record step'))!;
  record.click();
  look();
  const caption = root.querySelector<HTMLInputElement>('input[type="text"][maxlength="400"]')!;
  for (const [words, time] of [['uno', 0], ['dos', 1]] as const) {
    commands.seek(time);
    caption.value = words;
    record.click();
  }
  check();
  look();
  const templates = select(root, locale === 'es' ? 'Plantilla de tarea' : 'Task template');
  for (const option of [...templates.options]) {
    templates.value = option.value;
    templates.dispatchEvent(new Event('change'));
    look();
    const question = select(root, locale === 'es' ? 'Pregunta' : 'Question');
    for (const choice of [...question.options]) {
      question.value = choice.value;
      question.dispatchEvent(new Event('change'));
      look();
    }
    // Each range refused every way it can be, then the rounds.
    for (const group of root.querySelectorAll<HTMLElement>('fieldset.editor-range')) {
      const [min, max] = [...group.querySelectorAll<HTMLInputElement>('input[type="number"]')] as [HTMLInputElement, HTMLInputElement];
      const kept = [min.value, max.value];
      for (const [lo, hi] of [['', '1'], ['-999', '999'], ['5', '1'], ['1', '1']]) {
        type(min, lo!);
        type(max, hi!);
        look();
      }
      type(min, kept[0]!);
      type(max, kept[1]!);
    }
    const rounds = control<HTMLInputElement>(root, locale === 'es' ? 'Rondas (respuestas correctas seguidas)' : 'Rounds (right answers in a row)');
    type(rounds, '0');
    look();
    type(rounds, '3');
  }
  // Each example loaded: its text, steps and task in the page's language too (its translation).
  const examples = select(root, locale === 'es' ? 'O empiece desde una lección de ejemplo' : 'Or start from an example lesson');
  const load = [...root.querySelectorAll('button')].find((b) => b.textContent === (locale === 'es' ? 'Cargar el ejemplo' : 'Load example'))!;
  for (const option of [...examples.options]) {
    examples.value = option.value;
    load.click();
    check();
    look();
  }
  return texts.join(' ');
}

/** What "My lessons" says with a kept lesson and an opened one, one of them deleted and brought back. */
function listText(locale: Locale): string {
  setLocale(locale);
  const kept: SavedLesson[] = [
    { id: 'mia', title: 'Mía', text: '', origin: 'mine', savedAt: 2 },
    { id: 'abierta', title: 'Abierta', text: '', origin: 'opened', savedAt: 1 },
  ];
  const list = new MyLessonsList({
    newLesson: () => undefined, open: () => undefined, edit: () => undefined, duplicate: () => undefined,
    remove: (id) => kept.find((l) => l.id === id) ?? null, restore: () => undefined,
    openFile: async () => ({ ok: false, error: '' }), shareCollection: async () => null, downloadCollection: () => undefined,
  });
  document.body.replaceChildren(list.element);
  const texts: string[] = [];
  const look = () => texts.push(said(list.element));
  list.render([]);
  look();
  list.render(kept);
  look();
  const buttons = () => [...list.element.querySelectorAll('button')];
  buttons().find((b) => b.getAttribute('aria-label')?.endsWith('Mía') && b === b.parentElement?.lastElementChild)!.click();
  look();
  list.element.querySelector<HTMLButtonElement>('.my-lesson-confirm button')!.click();
  look();
  list.element.querySelector<HTMLButtonElement>('.editor-status button')!.click();
  look();
  return texts.join(' ');
}

let spanish = { editor: '', list: '' };
let english_ = { editor: '', list: '' };

beforeAll(async () => {
  // KaTeX typesets only in a standards-mode document.
  Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat', configurable: true });
  await loadTex();
  spanish = { editor: editorText('es'), list: listText('es') };
  english_ = { editor: editorText('en'), list: listText('en') };
  setLocale('en');
}, 120_000);
afterEach(() => setLocale('en'));

describe('the lesson editor and My lessons in Spanish', () => {
  it('the editor, walked through a lesson and every template, says no English word', () => {
    expect(spanish.editor).toContain('Plantilla de tarea');
    expect(spanish.editor).toContain('Manténgalo entre');
    expect(english(spanish.editor)).toEqual([]);
  });

  it('My lessons, with kept and opened lessons, one deleted and brought back, says no English word', () => {
    expect(spanish.list).toContain('ha vuelto');
    expect(english(spanish.list)).toEqual([]);
  });

  it('every authoring message, and the collection file\'s problems, are Spanish', () => {
    const es = catalogue('es');
    const found = Object.keys(en).filter((key) => key.startsWith('authoring.')).map((key) => ({ key, english: english(literals(parse(es[key] ?? ''))) })).filter((m) => m.english.length > 0);
    expect(found).toEqual([]);
    setLocale('es');
    const problems = ['{', '[]', '{"format":"x"}', JSON.stringify({ format: 'gimbal-lab-collection', version: 1, title: 'T', lessons: [] })].map((text) => parseCollection(text));
    for (const problem of problems) {
      expect(problem.ok).toBe(false);
      if (!problem.ok) expect(english(problem.error.replace(/\([^)]*JSON[^)]*\)|"[^"]*"/g, ' '))).toEqual([]);
    }
  });

  it('a task built from any template asks in Spanish: its prompt, questions, fields, hints, working and explanation, for every question it can ask', () => {
    const asked = (locale: Locale) => {
      setLocale(locale);
      const texts: string[] = [];
      for (const template of TASK_TEMPLATES) {
        const variants = template.variant ? template.variant.choices.map((c) => c.value) : [''];
        for (const variant of variants) {
          const draft: LessonDraft = {
            id: 'mia', title: 'Mía', text: 'Texto.', views: ['gimbal'], steps: [{ caption: 'Uno', time: 0 }], preset: presetOf(defaultScene(), 0),
            choice: { ...defaultChoice(template.id), variant }, customTask: null,
          };
          const parsed = parseDocument(draftText(draft).text, 'mia.lesson.md');
          if (!parsed.ok) throw new Error(parsed.errors.map((e) => `${e.field}: ${e.message}`).join('\n'));
          const task = parsed.lesson.task;
          for (let seed = 1; seed <= 6; seed++) {
            const c = task.make(questionRandom(seed, 'mia'), 0);
            texts.push(task.prompt, blocksToText(c.question), ...c.fields.flatMap((f) => [f.label, ...(f.kind === 'choice' ? f.options.map((o) => o.label) : [])]));
            texts.push(...c.hints, c.explanation, ...c.mistakes.map((m) => m.feedback), blocksToText(c.working ?? []));
          }
        }
      }
      return texts.join(' ');
    };
    const spanish = asked('es');
    expect(spanish).toContain('¿Cuál es el producto de Hamilton a b?');
    expect(english(spanish)).toEqual([]);
    // Numbers the Spanish way: a decimal comma, never a point.
    expect(spanish).toMatch(/\d,\d/);
    expect(spanish.match(/\d\.\d+/g) ?? []).toEqual([]);
    expect(english(asked('en')).length).toBeGreaterThan(20);
  });

  it('in English the same walk finds English words, so the check can fail', () => {
    expect(english(english_.editor).length).toBeGreaterThan(20);
    expect(english(english_.list).length).toBeGreaterThan(5);
  });
});
