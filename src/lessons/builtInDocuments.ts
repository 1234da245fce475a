// The built-in lessons' documents in the page's language, as data: the build reads and checks
// them (build/lessonDocumentsPlugin.ts), so the page only loads its own language's and
// compiles them (./catalogue.ts). main.ts loads them before the chunks that use the catalogue.
import type { LessonDocument } from './doc/document';

const LANGUAGES: Readonly<Record<string, () => Promise<{ default: readonly LessonDocument[] }>>> = {
  en: () => import('virtual:lesson-documents/en'),
  es: () => import('virtual:lesson-documents/es'),
};

let loaded: readonly LessonDocument[] | null = null;
let loading: Promise<void> | null = null;

/** Loads the documents in `locale` (English where the lessons have no translation), once. */
export function loadBuiltInDocuments(locale: string): Promise<void> {
  loading ??= (LANGUAGES[locale] ?? LANGUAGES.en!)().then(({ default: documents }) => {
    loaded = documents;
  });
  return loading;
}

/** The documents loadBuiltInDocuments() loaded; throws before. */
export function builtInDocuments(): readonly LessonDocument[] {
  if (!loaded) throw new Error('the built-in lessons are read before loadBuiltInDocuments() loaded them');
  return loaded;
}
