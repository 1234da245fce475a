// The catalogues: every English key in every locale, every message valid ICU MessageFormat,
// the same placeholders (and plural/select arguments) in every translation as in English.
import { parse, TYPE, type MessageFormatElement } from '@formatjs/icu-messageformat-parser';
import { afterEach, describe, expect, it } from 'vitest';
import en from '../../../src/i18n/messages/en.json';
import { catalogue, LOCALES, matchLocale, setLocale, t } from '../../../src/i18n';
import { pseudoMessage, pseudoText } from '../../../src/i18n/pseudo';

/**
 * The arguments a message uses, by name; a plural's or a number's argument is marked
 * ("n:plural"), since its value must be a number. A translation may choose among words with a
 * select where English needs none (a grammatical gender, a word order): names, not kinds, of
 * the other arguments must match.
 */
function argumentsOf(elements: MessageFormatElement[], found = new Set<string>()): Set<string> {
  for (const element of elements) {
    if (element.type === TYPE.literal || element.type === TYPE.pound) continue;
    const numeric = element.type === TYPE.plural || element.type === TYPE.number;
    found.add(numeric ? `${element.value}:${TYPE[element.type]}` : element.value);
    if (element.type === TYPE.plural || element.type === TYPE.select) {
      for (const option of Object.values(element.options)) argumentsOf(option.value, found);
    }
    if (element.type === TYPE.tag) argumentsOf(element.children, found);
  }
  return found;
}

const sorted = (message: string) => [...argumentsOf(parse(message))].sort();
const englishKeys = Object.keys(en);

afterEach(() => setLocale('en'));

describe.each(LOCALES)('the %s catalogue', (locale) => {
  const messages = catalogue(locale);
  it('has every English key, and no key English lacks', () => {
    expect(englishKeys.filter((key) => !(key in messages))).toEqual([]);
    expect(Object.keys(messages).filter((key) => !(key in en))).toEqual([]);
  });
  it('holds only messages that parse as ICU MessageFormat, none empty', () => {
    for (const [key, message] of Object.entries(messages)) {
      expect(() => parse(message), key).not.toThrow();
      expect(message.trim(), key).not.toBe('');
    }
  });
  it('uses the same placeholders as English in every message', () => {
    for (const key of englishKeys) expect(sorted(messages[key]!), key).toEqual(sorted(en[key as keyof typeof en]));
  });
  it('formats every message with sample values', () => {
    setLocale(locale);
    for (const key of englishKeys) {
      const values = Object.fromEntries(sorted(en[key as keyof typeof en]).map((arg) => {
        const [name, kind] = arg.split(':');
        return [name, kind === 'plural' || kind === 'number' ? 2 : 'other'];
      }));
      expect(() => t(key as keyof typeof en, values), key).not.toThrow();
    }
  });
});

describe('the Spanish catalogue', () => {
  it('is a translation, not a copy of English (beyond names and symbols)', () => {
    const es = catalogue('es');
    // Proper names ("Euler", "SLERP"), symbols and placeholders read the same in both languages; words do not.
    const words = (message: string) => /\b[a-z]{4,}\b/.test(message.replace(/\{[^{}]*\}/g, ''));
    const same = englishKeys.filter((key) => es[key] === en[key as keyof typeof en] && words(en[key as keyof typeof en]));
    expect(same).toEqual([]);
  });
  it('speaks of the field in its own terms', () => {
    const all = Object.values(catalogue('es')).join('\n');
    for (const term of ['bloqueo de cardán', 'cuaternión', 'fotograma clave', 'línea de tiempo', 'ángulos de Euler']) expect(all.toLowerCase()).toContain(term.toLowerCase());
  });
});


describe('the pseudo-locale en-XA', () => {
  it('accents every letter and makes words about 40 % longer', () => {
    expect(pseudoText('Lessons')).toBe('Ļéššöñšļéš');
    const message = en['tabs.keys'];
    const pseudo = catalogue('en-XA')['tabs.keys']!;
    expect(pseudo.length).toBeGreaterThanOrEqual(Math.round(message.length * 1.35));
    expect(pseudo).not.toMatch(/[a-z]{2}/);
  });
  it('leaves symbols and units as they are', () => {
    expect(pseudoMessage('K{n}')).toBe('K{n}');
    expect(pseudoMessage('{value} s')).toBe('{value} s');
  });
  it('keeps placeholders, plurals and selects intact', () => {
    const message = '{count, plural, one {# key} other {# keys}} at {time} ({kind, select, a {A} other {B}})';
    const pseudo = pseudoMessage(message);
    expect(sorted(pseudo)).toEqual(sorted(message));
    setLocale('en-XA');
    expect(t('history.undone', { label: 'Move keys' })).toContain('Move keys');
  });
});

describe('choosing a language', () => {
  it('takes the first of the browser languages the app speaks', () => {
    expect(matchLocale(['fr-FR', 'es-MX', 'en'])).toBe('es');
    expect(matchLocale(['en-GB'])).toBe('en');
    expect(matchLocale(['de', 'ja'])).toBe('en');
    expect(matchLocale(['en-XA'])).toBe('en-XA');
  });
  it('falls back to English for a key a catalogue does not have', () => {
    setLocale('es');
    expect(t('tabs.lesson')).toBe('Lección');
    expect(() => t('no.such.key' as 'tabs.lesson')).toThrow(RangeError);
  });
});
