// Chooses the language before any other module runs (main.ts imports this first), so every
// string, even one a module builds as it loads, is in the page's language.
import { applyLocale, chooseLocale } from './locale';

applyLocale(chooseLocale());
