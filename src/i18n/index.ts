// The app's words in every language: one catalogue of ICU MessageFormat messages per locale
// (./messages/<locale>.json, formatted by FormatJS's intl-messageformat, so plurals, numbers
// and selects follow the locale's own rules), the current locale, and numbers written and
// read the locale's way. A key missing from a catalogue falls back to English (the unit test
// tests/unit/i18n/catalogue.test.ts keeps every catalogue complete). Pure: the locale is
// chosen by src/app/language.ts before anything is drawn. See docs/i18n.md.
// In the app each catalogue comes in two parts (./parts.ts): the build gives this module only
// the first screen's messages of every language (build/messagesPlugin.ts), and the rest is
// loaded right after start-up by laterMessages(). Outside Vite (the end-to-end specs' helpers
// in Node) these imports are the whole files.
import { IntlMessageFormat } from 'intl-messageformat';
import type englishCatalogue from './messages/en.json';
import enFirst from './messages/en.json' with { type: 'json' };
import esFirst from './messages/es.json' with { type: 'json' };
import { partOf } from './parts';
import { pseudoCatalogue } from './pseudo';

export type MessageKey = keyof typeof englishCatalogue;
export type MessageValues = Readonly<Record<string, string | number>>;

/** Every language the app speaks; en-XA is the pseudo-locale made from English, for tests. */
export const LOCALES = ['en', 'es', 'en-XA'] as const;
export type Locale = (typeof LOCALES)[number];
export const DEFAULT_LOCALE: Locale = 'en';

/** Each language's name in itself, for the language menu. */
export const LOCALE_NAMES: Readonly<Record<Locale, string>> = { en: 'English', es: 'Español', 'en-XA': '[Þšéûðö]' };

type Written = Exclude<Locale, 'en-XA'>;
/** The messages of each written catalogue loaded so far: the first part, then the later one too. */
const CATALOGUES: Readonly<Record<Written, Record<string, string>>> = { en: { ...(enFirst as Record<string, string>) }, es: { ...(esFirst as Record<string, string>) } };
const en = CATALOGUES.en as Readonly<Record<string, string>>;
const LATER: Readonly<Record<Written, () => Promise<{ default: Readonly<Record<string, string>> }>>> = {
  en: () => import('virtual:messages/en/later'),
  es: () => import('virtual:messages/es/later'),
};
const laterLoaded = new Map<Written, Promise<void>>();
let pseudo: Record<string, string> | null = null;

/** Loads the later part of `locales`' catalogues (once each). */
export function loadLaterMessages(locales: readonly Written[]): Promise<void> {
  return Promise.all(
    locales.map((locale) => {
      let loading = laterLoaded.get(locale);
      if (!loading) {
        loading = LATER[locale]().then(({ default: messages }) => {
          Object.assign(CATALOGUES[locale], messages);
          if (locale === 'en') pseudo = null;
        });
        laterLoaded.set(locale, loading);
      }
      return loading;
    }),
  ).then(() => undefined);
}

/**
 * Resolves once the page's language can say every message (the later part of its catalogue is
 * in, and English's, which the API's errors are written in): what a chunk loaded after
 * start-up waits for before it runs. Starts the loading on first call.
 */
export function laterMessages(): Promise<void> {
  return loadLaterMessages(current === 'es' ? ['es', 'en'] : ['en']);
}

let current: Locale = DEFAULT_LOCALE;
/** A message compiled once per locale; a message with no ICU syntax at all is its own text. */
const compiled = new Map<string, IntlMessageFormat | string>();

// Start-up speed: every IntlMessageFormat asks Intl which locales it supports (slow, and the
// answer never changes) and builds its own number, date and plural formatters. One answer per
// locale and one set of formatters for all messages make the first screen's few hundred
// messages cheap; what they format is the same.
const resolveLocaleOnce = IntlMessageFormat.resolveLocale;
const resolvedLocales = new Map<string, Intl.Locale | undefined>();
IntlMessageFormat.resolveLocale = (locales) => {
  const id = String(locales);
  if (!resolvedLocales.has(id)) resolvedLocales.set(id, resolveLocaleOnce(locales));
  return resolvedLocales.get(id);
};
function memoized<A extends unknown[], R>(make: (...args: A) => R): (...args: A) => R {
  const made = new Map<string, R>();
  return (...args) => {
    const id = JSON.stringify(args);
    let value = made.get(id);
    if (value === undefined) made.set(id, (value = make(...args)));
    return value;
  };
}
const formatters = {
  getNumberFormat: memoized((...args: ConstructorParameters<typeof Intl.NumberFormat>) => new Intl.NumberFormat(...args)),
  getDateTimeFormat: memoized((...args: ConstructorParameters<typeof Intl.DateTimeFormat>) => new Intl.DateTimeFormat(...args)),
  getPluralRules: memoized((...args: ConstructorParameters<typeof Intl.PluralRules>) => new Intl.PluralRules(...args)),
};
/** Text ICU MessageFormat reads as itself: no arguments, no quoting, no tags. */
const PLAIN = /^[^{}'<]*$/;

export function isLocale(value: unknown): value is Locale {
  return typeof value === 'string' && (LOCALES as readonly string[]).includes(value);
}

/** The first of the browser's languages (navigator.languages) the app speaks, else English. */
export function matchLocale(preferred: readonly string[]): Locale {
  for (const tag of preferred) {
    if (isLocale(tag)) return tag;
    const base = tag.toLowerCase().split('-')[0];
    const found = LOCALES.find((l) => l.toLowerCase() === base);
    if (found) return found;
  }
  return DEFAULT_LOCALE;
}

export function setLocale(locale: Locale): void {
  if (!isLocale(locale)) throw new RangeError(`unknown locale “${String(locale)}”`);
  if (locale === current) return;
  current = locale;
  compiled.clear();
  numberFormats.clear();
}

export function getLocale(): Locale {
  return current;
}

/** The catalogue of a locale, as written (en-XA generated from English). */
export function catalogue(locale: Locale): Readonly<Record<string, string>> {
  if (locale === 'en-XA') return (pseudo ??= pseudoCatalogue(en));
  return CATALOGUES[locale];
}

/** The locale whose number conventions a locale uses (the pseudo-locale writes numbers as English does). */
export function numberLocale(locale: Locale = current): string {
  return locale === 'en-XA' ? 'en' : locale;
}

/** The message `key` in the current language, its placeholders filled from `values`. */
export function t(key: MessageKey, values?: MessageValues): string {
  let format = compiled.get(key);
  if (!format) {
    const own = catalogue(current)[key];
    const source = own ?? en[key];
    if (source === undefined) throw new RangeError(partOf(key) === 'later' ? `message “${key}” asked for before laterMessages() loaded it` : `no message “${key}”`);
    format = PLAIN.test(source) ? source : new IntlMessageFormat(source, own === undefined ? 'en' : numberLocale(), undefined, { formatters });
    compiled.set(key, format);
  }
  if (typeof format === 'string') return format;
  return String(format.format(values as Record<string, string | number> | undefined));
}

const english = new Map<string, IntlMessageFormat>();

/**
 * The message `key` in English whatever the page's language: the words of the RangeErrors and
 * TypeErrors the API throws (a contract, in English), whose codes the page then says in its own
 * language with t().
 */
export function tEnglish(key: MessageKey, values?: MessageValues): string {
  let format = english.get(key);
  if (!format) {
    const source = en[key];
    if (source === undefined) throw new RangeError(`no English message “${key}” (yet)`);
    format = new IntlMessageFormat(source, 'en');
    english.set(key, format);
  }
  return String(format.format(values as Record<string, string | number> | undefined));
}

/**
 * Message values as the page's language writes them: a value the code wrote as JavaScript
 * does ("1.5", "-0.25") takes the locale's decimal mark ("1,5" in Spanish); the rest is as given.
 */
export function localDecimals(values: MessageValues): Record<string, string | number> {
  const comma = decimalMark() === ',';
  return Object.fromEntries(
    Object.entries(values).map(([name, value]) => [name, comma && typeof value === 'string' && /^-?\d+\.\d+(e[-+]?\d+)?$/.test(value) ? value.replace('.', ',') : value]),
  );
}

const numberFormats = new Map<string, Intl.NumberFormat>();

/** `value` with exactly `digits` decimals in the current locale, no grouping, a true minus “−”, never “−0”. */
export function formatDecimal(value: number, digits: number): string {
  const id = String(digits);
  let format = numberFormats.get(id);
  if (!format) {
    format = new Intl.NumberFormat(numberLocale(), { minimumFractionDigits: digits, maximumFractionDigits: digits, useGrouping: false });
    numberFormats.set(id, format);
  }
  const text = format.format(value === 0 ? 0 : value);
  return Number(value.toFixed(digits)) === 0 ? format.format(0) : text.replace(/^[-\u2212]/, '−');
}

/** `value` as the locale writes it, with as many decimals as it needs (at most `maxDigits`), no grouping. */
export function formatNumber(value: number, maxDigits = 6): string {
  return new Intl.NumberFormat(numberLocale(), { maximumFractionDigits: maxDigits, useGrouping: false }).format(value).replace(/^-/, '−');
}

/** Each locale's decimal mark, found once: questions ask for it for every number they write. */
const decimalMarks = new Map<Locale, '.' | ','>();

/** The current locale's decimal mark: "." or ",". */
export function decimalMark(locale: Locale = current): '.' | ',' {
  let mark = decimalMarks.get(locale);
  if (mark === undefined) {
    const part = new Intl.NumberFormat(numberLocale(locale)).formatToParts(1.5).find((p) => p.type === 'decimal');
    mark = part?.value === ',' ? ',' : '.';
    decimalMarks.set(locale, mark);
  }
  return mark;
}

/** Between the numbers of a list such as (0.5, 0.5, 0.5): a comma, or a semicolon where the comma is the decimal mark. */
export function listSeparator(): string {
  return decimalMark() === ',' ? ';' : ',';
}

export type NumeralResult = { readonly ok: true; readonly text: string } | { readonly ok: false; readonly error: string };

/**
 * Rewrites every numeral a student typed in `text` with a decimal point, the way the current
 * locale writes it, never guessing: a decimal comma is read in a locale that uses one (in
 * Spanish "1,5" is 1.5); in English "1,5" is refused with a message saying how to write it;
 * anything that looks like thousands grouping ("1.234,5", "1,500", in Spanish "1.500") is
 * refused rather than guessed.
 */
export function normalizeNumerals(text: string): NumeralResult {
  const comma = decimalMark() === ',';
  let error: string | null = null;
  const out = text.replace(/\d[\d.,]*|[.,]\d[\d.,]*/g, (run) => {
    if (error !== null) return run;
    const marks = run.replace(/\d/g, '');
    if (marks.length === 0) return run;
    const point = run.replace(/,/g, '.');
    if (marks.length > 1) {
      error = t('number.grouping', { text: run });
      return run;
    }
    const grouped = /^\d{1,3}[.,]\d{3}$/.test(run);
    if (marks === ',') {
      if (comma) return point;
      error = grouped ? t('number.grouping', { text: run }) : t('number.decimalPoint', { text: run, example: point });
      return run;
    }
    if (comma && grouped) error = t('number.ambiguousPoint', { text: run, decimal: run.replace('.', ','), whole: run.replace('.', '') });
    return run;
  });
  return error === null ? { ok: true, text: out } : { ok: false, error };
}
