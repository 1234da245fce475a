// Which language the app speaks: the link's `lang=` first (a shared link keeps its language),
// then the one the student chose last time (local storage), then the browser's languages
// (navigator.languages), else English. `<html lang>` follows. This file imports next to
// nothing, so main.ts can choose the language before any other module of the app is loaded.
import { isLocale, matchLocale, setLocale, type Locale } from '../i18n';
import { langFromHash } from '../model/langTag';
import { localStore, readItem } from './storage';

export const LANGUAGE_KEY = 'gimbal-lab:language';

/** The language to start in, from the link, the last choice, or the browser. */
export function chooseLocale(): Locale {
  const fromLink = langFromHash(location.hash);
  if (isLocale(fromLink)) return fromLink;
  const stored = readItem(localStore(), LANGUAGE_KEY);
  if (isLocale(stored)) return stored;
  return matchLocale(navigator.languages ?? [navigator.language]);
}

/** Speaks `locale` from now on: messages, numbers and `<html lang>`. */
export function applyLocale(locale: Locale): void {
  setLocale(locale);
  document.documentElement.lang = locale;
}
