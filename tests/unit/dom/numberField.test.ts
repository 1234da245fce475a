import { describe, expect, it } from 'vitest';
import { parseNumber, refusal } from '../../../src/dom/numberField';

const DEGREES = { unit: '°', empty: 'Enter an angle in degrees, for example 45.' };

describe('typed angles', () => {
  it.each([
    ['45', 45], ['-12.5', -12.5], ['−30', -30], ['+7', 7], ['.5', 0.5], ['1e2', 100], [' 90° ', 90], ['3.', 3],
  ])('reads %j as %d degrees', (text, value) => {
    expect(parseNumber(text, DEGREES)).toEqual({ ok: true, value });
  });

  it.each([
    ['', /Enter an angle/], ['   ', /Enter an angle/], ['abc', /not a number/], ['12abc', /not a number/],
    ['Infinity', /not a finite number/], ['NaN', /not a number/], ['0x10', /not a number/], ['1e999', /too large/],
  ])('refuses %j with a message', (text, message) => {
    const parsed = parseNumber(text, DEGREES);
    expect(parsed.ok).toBe(false);
    if (!parsed.ok) expect(parsed.error).toMatch(message);
  });
});

describe('number fields', () => {
  it('ask for a number when empty, and name what is not one', () => {
    expect(parseNumber('')).toEqual({ ok: false, error: 'Enter a number.' });
    expect(parseNumber('soon')).toEqual({ ok: false, error: '“soon” is not a number.' });
    expect(parseNumber('1e400')).toEqual({ ok: false, error: '1e400 is too large: it is not a finite number.' });
    expect(parseNumber(' 2.5 s', { unit: 's' })).toEqual({ ok: true, value: 2.5 });
  });

  it('show a command’s refusal as a sentence, and rethrow anything that is not a refusal', () => {
    expect(refusal(new RangeError('time must lie within ±1000000, got 2000000'))).toBe('Time must lie within ±1000000, got 2000000.');
    expect(refusal(new TypeError('Done.'))).toBe('Done.');
    expect(() => refusal(new Error('a bug'))).toThrow('a bug');
  });
});
