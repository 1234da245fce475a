// @vitest-environment happy-dom
// The words inside the lessons' figures come from the catalogues: every figure of every lesson,
// built in Spanish on its lesson's preset and walked through the lesson's steps, its sliders'
// ends and its buttons, says no English word (its text, its formulas' \text{…}, its names
// and value texts). English words are those of the English catalogue that no Spanish message
// or lesson uses, and the small words any English sentence has. The same walk in English
// finds them, so the check can fail.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import en from '../../../src/i18n/messages/en.json';
import { catalogue, setLocale, type Locale } from '../../../src/i18n';
import { loadTex } from '../../../src/dom/tex';
import { buildLibrary } from '../../../src/lessons/doc/library';
import { createCommands } from '../../../src/model/commands';
import { Store } from '../../../src/model/store';
import { EULER_ORDERS, isProperEuler, type EulerFrame } from '../../../src/math';
import { sketchOf, sketchText } from '../../../src/lessons/figures/rigSketch';

const ROOT = resolve(__dirname, '../../..');
const DOCUMENTS = 'src/lessons/documents';
const FILES = readdirSync(join(ROOT, DOCUMENTS))
  .filter((n) => n.endsWith('.md'))
  .sort()
  .map((n) => ({ file: `${DOCUMENTS}/${n}`, text: readFileSync(join(ROOT, DOCUMENTS, n), 'utf8') }));

const wordsOf = (text: string): string[] => (text.toLowerCase().match(/\p{L}+/gu) ?? []);

/** Words that no Spanish text uses: the English catalogue's, less the Spanish catalogue's and lessons' (names such as SLERP, Euler). */
const SPANISH = new Set([
  ...Object.values(catalogue('es')).flatMap(wordsOf),
  ...FILES.filter((f) => f.file.endsWith('.es.md')).flatMap((f) => wordsOf(f.text)),
]);
const ENGLISH_ONLY = new Set(Object.values(en).flatMap(wordsOf).filter((w) => w.length >= 3 && !SPANISH.has(w)));
const SMALL_WORDS = new Set(['the', 'and', 'of', 'is', 'are', 'at', 'to', 'by', 'it', 'its', 'on', 'in', 'from', 'with', 'about', 'along', 'one', 'two', 'key', 'keys', 'turn', 'turns', 'ring', 'rings', 'off', 'show', 'take', 'when', 'where', 'which', 'what']);

/** Everything a figure says: its text (formulas without their TeX source), and its names and value texts. */
function said(element: HTMLElement): string {
  const copy = element.cloneNode(true) as HTMLElement;
  for (const source of copy.querySelectorAll('annotation')) source.remove();
  const attributes = [copy, ...copy.querySelectorAll('*')].flatMap((node) => ['aria-label', 'aria-valuetext', 'title'].map((name) => node.getAttribute(name) ?? ''));
  return [copy.textContent ?? '', ...attributes].join(' ');
}

/** Each lesson's figures built in `locale` on its preset, and what they say at each step, at their sliders' ends and after their buttons. */
function figureTexts(locale: Locale): { lesson: string; figure: number; text: string }[] {
  setLocale(locale);
  const out: { lesson: string; figure: number; text: string }[] = [];
  for (const lesson of buildLibrary(FILES, locale).lessons) {
    const store = new Store();
    const commands = createCommands(store);
    commands.setScene(lesson.preset);
    const figures = lesson.text.filter((b) => b.kind === 'figure');
    figures.forEach((block, figure) => {
      const widget = block.make({ commands });
      document.body.replaceChildren(widget.element);
      const texts: string[] = [];
      const look = () => {
        widget.update(store.get());
        texts.push(said(widget.element));
      };
      look();
      for (const time of [...lesson.steps.map((s) => s.time), ...store.get().scene.keyframes.map((k) => k.time)]) {
        commands.seek(time);
        look();
      }
      for (const slider of widget.element.querySelectorAll<HTMLInputElement>('input[type="range"]')) {
        for (const end of [slider.min, slider.max]) {
          slider.value = end;
          slider.dispatchEvent(new Event('input'));
          look();
        }
        slider.dispatchEvent(new Event('change'));
      }
      // A field's refusal says its words too (the quaternion calculator's).
      for (const field of widget.element.querySelectorAll<HTMLInputElement>('input[type="text"]')) {
        const kept = field.value;
        field.value = 'x';
        field.dispatchEvent(new Event('input'));
        look();
        field.value = kept;
        field.dispatchEvent(new Event('input'));
      }
      for (const button of widget.element.querySelectorAll<HTMLButtonElement>('button')) {
        button.click();
        look();
      }
      for (const radio of widget.element.querySelectorAll<HTMLInputElement>('input[type="radio"]')) {
        radio.checked = true;
        radio.dispatchEvent(new Event('change'));
        look();
      }
      out.push({ lesson: lesson.id, figure, text: texts.join(' ') });
      commands.setScene(lesson.preset);
    });
  }
  return out;
}

const english = (text: string): string[] => [...new Set(wordsOf(text).filter((w) => ENGLISH_ONLY.has(w) || SMALL_WORDS.has(w)))];

let spanish: { lesson: string; figure: number; text: string }[] = [];
let english_: { lesson: string; figure: number; text: string }[] = [];

// Every figure typeset and walked twice: slow on a loaded machine, so given room (no speed is asserted).
beforeAll(async () => {
  // KaTeX typesets only in a standards-mode document.
  Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat', configurable: true });
  await loadTex();
  spanish = figureTexts('es');
  english_ = figureTexts('en');
  setLocale('en');
}, 300_000);
afterEach(() => setLocale('en'));

describe('the words in the lessons\' figures', () => {
  it('are Spanish in a Spanish lesson: no figure says an English word', () => {
    expect(spanish.length).toBeGreaterThanOrEqual(23);
    const found = spanish.map(({ lesson, figure, text }) => ({ lesson, figure, english: english(text) })).filter((f) => f.english.length > 0);
    expect(found).toEqual([]);
  });

  it('are English in an English lesson, which this check finds (it can fail)', () => {
    expect(english_.length).toBe(spanish.length);
    const quiet = english_.filter(({ text }) => english(text).length === 0).map(({ lesson, figure }) => `${lesson} ${figure}`);
    expect(quiet).toEqual([]);
  });

  it('write numbers with a decimal comma in Spanish', () => {
    const texts = spanish.map((f) => f.text).join(' ');
    expect(texts).toMatch(/\d,\d/);
    expect(texts).not.toMatch(/\d\.\d/);
  });

  it('hold back the lock\'s combination in Spanish as in English: the small rig\'s held words name neither a + c nor a − c', () => {
    setLocale('es');
    for (const order of EULER_ORDERS) for (const frame of ['intrinsic', 'extrinsic'] as EulerFrame[]) {
      const angles = [-75, isProperEuler(order) ? 0 : 90, 40] as const;
      const sketch = sketchOf(angles, order, frame);
      expect(sketch.aligned).toBe(true);
      const held = sketchText(sketch, angles, order, frame, true);
      expect(held).toContain('¿cuál? prediga primero');
      expect(held).not.toMatch(/a [+−] c|−35|−115/);
      expect(english(held)).toEqual([]);
      expect(sketchText(sketch, angles, order, frame)).toMatch(/solo queda a [+−] c/);
    }
  });
});
