// The language menu in the header: a labelled select of the languages the app speaks, each
// named in itself. Choosing one hands the page over to it (src/app/language.ts, via main.ts).
import { getLocale, isLocale, LOCALE_NAMES, LOCALES, t, type Locale } from '../i18n';

export function mountLanguageMenu(container: HTMLElement, onChoose: (locale: Locale) => void): HTMLSelectElement {
  const wrap = document.createElement('div');
  wrap.className = 'language-menu';
  const label = document.createElement('label');
  label.htmlFor = 'language-select';
  // The select shows the language by its own name; its label is for assistive technology.
  label.className = 'visually-hidden';
  label.textContent = t('header.language');
  const select = document.createElement('select');
  select.id = 'language-select';
  select.dataset.testid = 'language-select';
  select.title = t('header.language');
  for (const locale of LOCALES) {
    const option = document.createElement('option');
    option.value = locale;
    option.lang = locale;
    option.textContent = LOCALE_NAMES[locale];
    select.append(option);
  }
  select.value = getLocale();
  select.addEventListener('change', () => {
    if (isLocale(select.value)) onChoose(select.value);
  });
  wrap.append(label, select);
  container.prepend(wrap);
  return select;
}
