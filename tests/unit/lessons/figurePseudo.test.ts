// @vitest-environment happy-dom
// The pseudo-locale's check of the lessons' figures: every figure of every lesson, built in
// en-XA and walked as figureWords.test.ts walks it in Spanish (./figureWalk.ts), says every word
// pseudo-localised. en-XA accents every letter of the catalogue's text, so a word written in
// plain ASCII letters came from somewhere else: a string that bypassed the catalogue. Symbols
// (one letter: q, w, a, s; a quaternion's terms xi, yj, zk), numbers, TeX (a formula counts by
// its \text{…} words only) and the terms every language writes the same (SLERP, Euler, the
// Euler orders XYZ … ZYZ) are not words to translate. The same walk in English finds the words,
// so the check can fail.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { EULER_ORDERS } from '../../../src/math';
import { figureTexts, prepareTex, type FigureText } from './figureWalk';

/** Names the field writes the same in every language (es.json keeps them too). */
const KEPT_TERMS = new Set<string>(['SLERP', 'SQUAD', 'NLERP', 'LERP', 'Euler', ...EULER_ORDERS]);
/** A symbol, not a word: a quaternion's term (a component and its unit, "xi" in w + xi + yj + zk). */
const SYMBOL = /^[wxyz][ijk]$/;

/** The words a figure says in plain ASCII letters (two or more), less the symbols and kept terms: what no catalogue wrote. */
function plainWords(text: string): string[] {
  return [...new Set(text.match(/[A-Za-z]{2,}/g) ?? [])].filter((w) => !KEPT_TERMS.has(w) && !SYMBOL.test(w));
}

let pseudo: FigureText[] = [];
let english: FigureText[] = [];

// Every figure typeset and walked twice: slow on a loaded machine, so given room (no speed is asserted).
beforeAll(async () => {
  await prepareTex();
  pseudo = figureTexts('en-XA');
  english = figureTexts('en');
  setLocale('en');
}, 300_000);
afterEach(() => setLocale('en'));

describe('the words in the lessons\' figures, in the pseudo-locale', () => {
  it('are all pseudo-localised: no figure says a word in plain ASCII letters', () => {
    expect(pseudo.length).toBeGreaterThanOrEqual(23);
    const found = pseudo.map(({ lesson, figure, words }) => ({ lesson, figure, plain: plainWords(words) })).filter((f) => f.plain.length > 0);
    expect(found).toEqual([]);
  });

  it('are words: each figure says some pseudo-localised word (the walk reads them)', () => {
    const silent = pseudo.filter(({ words }) => !/[\u00c0-\u024f]{3}/.test(words)).map(({ lesson, figure }) => `${lesson} ${figure}`);
    expect(silent).toEqual([]);
  });

  it('are plain in English, which this check finds (it can fail)', () => {
    expect(english.length).toBe(pseudo.length);
    const quiet = english.filter(({ words }) => plainWords(words).length === 0).map(({ lesson, figure }) => `${lesson} ${figure}`);
    expect(quiet).toEqual([]);
  });
});
