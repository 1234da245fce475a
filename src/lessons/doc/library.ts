// A catalogue built from lesson files: read and checked (./check.ts), each lesson in the
// language asked for where it has a translation (./locale.ts) and in its base document's words
// where not, compiled in teaching order with references by id resolved to computed numbers and
// the titles shown. The app's catalogue gives it the bundled folder (src/lessons/catalogue.ts);
// tests outside Vite give it the files from disk.
import { DEFAULT_LOCALE } from '../../i18n';
import type { Lesson } from '../types';
import { readCatalogue, type LessonFile } from './check';
import { compileLessonDocument, type LessonRef } from './compile';
import type { DocumentError, LessonDocument } from './document';
import { readTranslation, splitLessonFiles } from './locale';
import { REGISTRY } from './registry';
import { errorLine } from './schema';

export interface Library {
  /** The documents in the library's language, in teaching order. */
  readonly documents: readonly LessonDocument[];
  readonly lessons: readonly Lesson[];
  /** Number (1-based rank) and title of a lesson, for references by id. */
  readonly ref: LessonRef;
}

/**
 * The catalogue of `files` in `locale` (each lesson falling back to its base document); throws
 * with every error (file:line: field: message) if one is bad. Templates are not tried here: the
 * build's check (and the unit tests) did that for these files.
 */
export function buildLibrary(files: readonly LessonFile[], locale: string = DEFAULT_LOCALE): Library {
  return compileLibrary(readLibrary(files, locale));
}

/**
 * The documents of `files` in `locale`, read, checked and in teaching order, as plain data
 * (the build reads the built-in ones this way once, so the page only compiles them:
 * build/lessonDocumentsPlugin.ts); throws with every error if one is bad.
 */
export function readLibrary(files: readonly LessonFile[], locale: string = DEFAULT_LOCALE): LessonDocument[] {
  const { bases, translations } = splitLessonFiles(files);
  const read = readCatalogue(bases, REGISTRY, { trial: false });
  const errors: DocumentError[] = [...read.errors];
  const lessons = new Set(read.documents.map((d) => d.id));
  const documents = read.documents.map((base) => {
    const translation = translations.find((t) => t.id === base.id && t.locale === locale);
    if (!translation) return base;
    const result = readTranslation(translation.text, translation.file, locale, base, { ...REGISTRY, lessons }, { trial: false });
    if (result.ok) return result.document;
    errors.push(...result.errors);
    return base;
  });
  if (errors.length > 0) throw new Error(`The lesson documents have errors:\n${errors.map(errorLine).join('\n')}`);
  return documents;
}

/** The library of documents already read and checked (readLibrary), in teaching order: compiled, references resolved. */
export function compileLibrary(documents: readonly LessonDocument[]): Library {
  const ref: LessonRef = (id) => {
    const i = documents.findIndex((d) => d.id === id);
    return i < 0 ? undefined : { number: i + 1, title: documents[i]!.title };
  };
  const compiled = documents.map((d) => compileLessonDocument(d, REGISTRY, ref));
  return { documents: Object.freeze([...documents]), lessons: Object.freeze(compiled), ref };
}
