// @vitest-environment happy-dom
// The words inside the lessons' figures come from the catalogues: every figure of every lesson,
// built in Spanish on its lesson's preset and walked through the lesson's steps, its sliders'
// ends and its buttons (./figureWalk.ts, which figurePseudo.test.ts walks in en-XA), says no
// English word (its text, its formulas' \text{…}, its names and value texts). English words are those of the English catalogue that no Spanish message
// or lesson uses, and the small words any English sentence has. The same walk in English
// finds them, so the check can fail.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import en from '../../../src/i18n/messages/en.json';
import { catalogue, setLocale } from '../../../src/i18n';
import { EULER_ORDERS, isProperEuler, type EulerFrame } from '../../../src/math';
import { sketchOf, sketchText } from '../../../src/lessons/figures/rigSketch';
import { figureTexts, FILES, prepareTex, wordsOf, type FigureText } from './figureWalk';

/** Words that no Spanish text uses: the English catalogue's, less the Spanish catalogue's and lessons' (names such as SLERP, Euler). */
const SPANISH = new Set([
  ...Object.values(catalogue('es')).flatMap(wordsOf),
  ...FILES.filter((f) => f.file.endsWith('.es.md')).flatMap((f) => wordsOf(f.text)),
]);
const ENGLISH_ONLY = new Set(Object.values(en).flatMap(wordsOf).filter((w) => w.length >= 3 && !SPANISH.has(w)));
const SMALL_WORDS = new Set(['the', 'and', 'of', 'is', 'are', 'at', 'to', 'by', 'it', 'its', 'on', 'in', 'from', 'with', 'about', 'along', 'one', 'two', 'key', 'keys', 'turn', 'turns', 'ring', 'rings', 'off', 'show', 'take', 'when', 'where', 'which', 'what']);

const english = (text: string): string[] => [...new Set(wordsOf(text).filter((w) => ENGLISH_ONLY.has(w) || SMALL_WORDS.has(w)))];

let spanish: FigureText[] = [];
let english_: FigureText[] = [];

// Every figure typeset and walked twice: slow on a loaded machine, so given room (no speed is asserted).
beforeAll(async () => {
  await prepareTex();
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
