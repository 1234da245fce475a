// The `lang=` part of a link (src/model/urlState.ts), read on its own: the language is chosen
// from it before anything else of the app is loaded (src/app/locale.ts). Pure.

/** A language tag as a link may carry it (`lang=es`); whether the app speaks it is for src/app/locale.ts. */
export const LANG_TAG = /^[A-Za-z]{2,3}(?:-[A-Za-z0-9]{2,8})?$/;

/** The `lang=` a hash carries, or '' (never throws; a malformed tag is ''). */
export function langFromHash(hash: string): string {
  const match = /(?:^#?|&)lang=([^&]*)/.exec(typeof hash === 'string' ? hash : '');
  const tag = match ? match[1]! : '';
  return LANG_TAG.test(tag) ? tag : '';
}

/** `hash` with its `lang=` set to `lang` (added when it has none; a hash with no scene stays without one). */
export function withLang(hash: string, lang: string): string {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!/(?:^|&)v=/.test(raw)) return raw === '' ? '' : `#${raw}`;
  const kept = raw.split('&').filter((part) => !part.startsWith('lang='));
  return `#${[...kept, `lang=${lang}`].join('&')}`;
}
