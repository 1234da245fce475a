// The walk the figure-word tests share (figureWords.test.ts in Spanish, figurePseudo.test.ts in
// the pseudo-locale en-XA): every figure of every lesson, built in a language on its lesson's
// preset and walked through the lesson's steps, its sliders' ends, a refused entry, its buttons
// and its radios, and what it says at each of them.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { setLocale, type Locale } from '../../../src/i18n';
import { loadTex } from '../../../src/dom/tex';
import { buildLibrary } from '../../../src/lessons/doc/library';
import { createCommands } from '../../../src/model/commands';
import { Store } from '../../../src/model/store';

export const ROOT = resolve(__dirname, '../../..');
const DOCUMENTS = 'src/lessons/documents';
export const FILES = readdirSync(join(ROOT, DOCUMENTS))
  .filter((n) => n.endsWith('.md'))
  .sort()
  .map((n) => ({ file: `${DOCUMENTS}/${n}`, text: readFileSync(join(ROOT, DOCUMENTS, n), 'utf8') }));

export const wordsOf = (text: string): string[] => (text.toLowerCase().match(/\p{L}+/gu) ?? []);

/** Loads KaTeX, so formulas are typeset as on the page (it typesets only in a standards-mode document). */
export async function prepareTex(): Promise<void> {
  Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat', configurable: true });
  await loadTex();
}

/** What a figure says at one moment: all of it (formulas' TeX rendering too), and its words with each formula reduced to its \text{…}. */
export interface FigureText {
  readonly lesson: string;
  readonly figure: number;
  /** Its text (formulas as KaTeX writes them, without their TeX source), and its names and value texts. */
  readonly text: string;
  /** The same with each formula only its \text{…} words: what reads as words, not mathematics. */
  readonly words: string;
}

/** The attributes that say something to a reader: a control's name, a slider's value, a tooltip. */
const SAID_ATTRIBUTES = ['aria-label', 'aria-valuetext', 'title'];

/**
 * Everything a figure says, read in one walk of it as it stands (no copy: the walk looks many
 * times at every figure): its text (formulas as KaTeX writes them, without their TeX source) and
 * its names and value texts; and the same with each formula only its \text{…} words (MathML's
 * <mtext>; KaTeX's visual copy is skipped with the rest of the formula), each text node apart, so
 * a table's cells or a calculator's labels (w, x, y, z) do not run into one word.
 */
function said(element: HTMLElement): { text: string; words: string } {
  let text = '';
  const attributes: string[] = [];
  const wordTexts: string[] = [];
  const wordAttributes: string[] = [];
  const visit = (node: Node, inFormula: boolean): void => {
    if (node.nodeType === Node.TEXT_NODE) {
      const data = (node as Text).data;
      text += data;
      if (!inFormula) wordTexts.push(data);
      return;
    }
    if (node.nodeType !== Node.ELEMENT_NODE) return;
    const e = node as Element;
    // A formula's TeX source.
    if (e.localName === 'annotation') return;
    const own = SAID_ATTRIBUTES.map((name) => e.getAttribute(name) ?? '');
    attributes.push(...own);
    let formula = inFormula;
    if (!inFormula && e.classList.contains('katex')) {
      formula = true;
      wordTexts.push(` ${[...e.querySelectorAll('mtext')].map((m) => m.textContent).join(' ')} `);
    } else if (!inFormula) wordAttributes.push(...own);
    for (const child of e.childNodes) visit(child, formula);
  };
  visit(element, false);
  return { text: [text, ...attributes].join(' '), words: [...wordTexts, ...wordAttributes].join(' ') };
}

/** Each lesson's figures built in `locale` on its preset, and what they say at each step, at their sliders' ends and after their buttons. */
export function figureTexts(locale: Locale): FigureText[] {
  setLocale(locale);
  const out: FigureText[] = [];
  for (const lesson of buildLibrary(FILES, locale).lessons) {
    const store = new Store();
    const commands = createCommands(store);
    commands.setScene(lesson.preset);
    const figures = lesson.text.filter((b) => b.kind === 'figure');
    figures.forEach((block, figure) => {
      const widget = block.make({ commands });
      document.body.replaceChildren(widget.element);
      const texts: string[] = [];
      const words: string[] = [];
      const look = () => {
        widget.update(store.get());
        const now = said(widget.element);
        texts.push(now.text);
        words.push(now.words);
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
      out.push({ lesson: lesson.id, figure, text: texts.join(' '), words: words.join(' ') });
      commands.setScene(lesson.preset);
    });
  }
  return out;
}
