// A catalogue built from lesson files: read and checked (./check.ts), compiled in teaching
// order with references by id resolved to computed numbers. The app's catalogue gives it the
// bundled folder (src/lessons/catalogue.ts); tests outside Vite give it the files from disk.
import type { Lesson } from '../types';
import { readCatalogue, type LessonFile } from './check';
import { compileLessonDocument, type LessonRef } from './compile';
import type { LessonDocument } from './document';
import { REGISTRY } from './registry';
import { errorLine } from './schema';

export interface Library {
  readonly documents: readonly LessonDocument[];
  readonly lessons: readonly Lesson[];
  /** Number (1-based rank) and title of a lesson, for references by id. */
  readonly ref: LessonRef;
}

/**
 * The catalogue of `files`; throws with every error (file:line: field: message) if one is bad.
 * Templates are not tried here: the build's check (and the unit tests) did that for these files.
 */
export function buildLibrary(files: readonly LessonFile[]): Library {
  const { documents, errors } = readCatalogue(files, REGISTRY, { trial: false });
  if (errors.length > 0) throw new Error(`The lesson documents have errors:\n${errors.map(errorLine).join('\n')}`);
  const ref: LessonRef = (id) => {
    const i = documents.findIndex((d) => d.id === id);
    return i < 0 ? undefined : { number: i + 1, title: documents[i]!.title };
  };
  const lessons = documents.map((d) => compileLessonDocument(d, REGISTRY, ref));
  return { documents: Object.freeze(documents), lessons: Object.freeze(lessons), ref };
}
