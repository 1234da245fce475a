// The page's first script. It chooses the language (src/app/locale.ts: the link, the last
// choice, the browser), fetches that language's catalogue when it is not English, and only
// then loads the app (main.ts), so every string, even one a module builds as it loads, is in
// the page's language, and a page in English carries no other language's words.
import { applyLocale, chooseLocale } from './app/locale';
import { loadCatalogue } from './i18n';

const locale = chooseLocale();
try {
  await loadCatalogue(locale);
  applyLocale(locale);
} catch {
  // The catalogue could not be fetched (offline before it was ever cached): the page speaks English.
  applyLocale('en');
}
await import('./main');
