// Numbers the locale's way: written with Intl (a decimal comma in Spanish, a true minus, never
// "−0"), and read from what a student types without ever guessing at grouping.
import { afterEach, describe, expect, it } from 'vitest';
import { decimalMark, formatDecimal, normalizeNumerals, setLocale } from '../../../src/i18n';
import { evaluate, ExpressionError } from '../../../src/lessons/expression';
import { parseNumber } from '../../../src/dom/numberField';
import { fieldNumber, fmt, fmtSeconds, texNum, texVec, textVec } from '../../../src/text/format';
import { vec3 } from '../../../src/math';

afterEach(() => setLocale('en'));

describe('writing numbers', () => {
  it('in English: a decimal point, a true minus, no "−0"', () => {
    expect(fmt(0.5)).toBe('0.50');
    expect(fmt(-1.25, 1)).toBe('−1.3');
    expect(fmt(-0.001, 2)).toBe('0.00');
    expect(fmt(12345.678, 1)).toBe('12345.7');
    expect(fmtSeconds(1.2)).toBe('1.20 s');
    expect(fieldNumber(-0.5, 3)).toBe('-0.5');
    expect(texNum(0.5, 2)).toBe('0.50');
    expect(textVec(vec3(0.5, -0.5, 1))).toBe('(0.50, −0.50, 1.00)');
  });
  it('in Spanish: a decimal comma, semicolons between the numbers of a list, {,} in TeX', () => {
    setLocale('es');
    expect(decimalMark()).toBe(',');
    expect(fmt(0.5)).toBe('0,50');
    expect(fmt(-1.25, 1)).toBe('−1,3');
    expect(formatDecimal(-0.0001, 3)).toBe('0,000');
    expect(fmt(12345.678, 1)).toBe('12345,7');
    expect(fmtSeconds(1.2)).toBe('1,20 s');
    expect(fieldNumber(-0.5, 3)).toBe('-0,5');
    expect(texNum(0.5, 2)).toBe('0{,}50');
    expect(textVec(vec3(0.5, -0.5, 1))).toBe('(0,50; −0,50; 1,00)');
    expect(texVec(vec3(0.5, 0, 1), 1)).toBe('(0{,}5;\\ 0{,}0;\\ 1{,}0)');
  });
  it('in the pseudo-locale as in English', () => {
    setLocale('en-XA');
    expect(fmt(0.5)).toBe('0.50');
  });
});

describe('reading numbers', () => {
  it('in English a decimal comma is refused with a message that shows the point', () => {
    const read = normalizeNumerals('1,5');
    expect(read.ok).toBe(false);
    expect(!read.ok && read.error).toContain('1.5');
    expect(parseNumber('1,5')).toMatchObject({ ok: false });
    expect(() => evaluate('1,5')).toThrow(/decimal mark as a point, 1\.5/);
    expect(evaluate('1.5')).toBe(1.5);
  });
  it('in Spanish "1,5" is 1.5, in a field and in an expression, and a lone point still reads', () => {
    setLocale('es');
    expect(parseNumber('1,5')).toEqual({ ok: true, value: 1.5 });
    expect(parseNumber('−0,25 °', { unit: '°' })).toEqual({ ok: true, value: -0.25 });
    expect(evaluate('-0,25')).toBe(-0.25);
    expect(evaluate('2*0,5 + sqrt(2)/2')).toBeCloseTo(1 + Math.SQRT1_2, 12);
    expect(evaluate('0.5')).toBe(0.5);
    expect(evaluate('1,500')).toBe(1.5);
    // What a field shows reads back as the same number.
    expect(parseNumber(fieldNumber(0.125, 3))).toEqual({ ok: true, value: 0.125 });
  });
  it.each([
    ['en', '1.234,5'], ['en', '1,234.5'], ['en', '1,500'], ['en', '1.2.3'], ['es', '1.234,5'], ['es', '1.500'], ['es', '1,2,3'],
  ] as const)('%s refuses grouping in %s rather than guess', (locale, text) => {
    setLocale(locale);
    expect(normalizeNumerals(text).ok).toBe(false);
    expect(parseNumber(text).ok).toBe(false);
    expect(() => evaluate(text)).toThrow(ExpressionError);
  });
  it('says in Spanish how to write an ambiguous point', () => {
    setLocale('es');
    const read = normalizeNumerals('1.500');
    expect(!read.ok && read.error).toMatch(/1,5.*1500/);
  });
});
