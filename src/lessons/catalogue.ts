// The lessons in teaching order, read from their documents (src/lessons/documents/*.md, the
// format in docs/lesson-format.md): the folder is the list, each document's `order:` its
// place; a lesson's translation <id>.<locale>.md beside it gives its words in the page's
// language (docs/lesson-format.md), read and checked by the build, which gives the page its own
// language's documents as data (./builtInDocuments.ts; the language is fixed for the life of a
// page: src/app/startLanguage.ts chooses it before anything loads). They follow
// the lecture "Animation and Quaternions" slide by slide (each names its slides), with four
// lessons of our own where the lecture leaves an idea implicit: no order escapes the lock,
// composition, the double cover, and NLERP. The build checks every document first (build/lessonCheckPlugin.ts), so a bad one never gets this far.
import type { LessonRef } from './doc/compile';
import type { LessonDocument } from './doc/document';
import { builtInDocuments } from './builtInDocuments';
import { compileLibrary } from './doc/library';
import type { Lesson } from './types';

// The build has read the documents (./builtInDocuments.ts): here they are only compiled.
const library = compileLibrary(builtInDocuments());

/** The built-in lessons' documents in the page's language, in teaching order. */
export const DOCUMENTS: readonly LessonDocument[] = library.documents;

/** Number (1-based rank) and title of a built-in lesson, for references by id. */
export const catalogueRef: LessonRef = library.ref;

export const LESSONS: readonly Lesson[] = library.lessons;

export function lessonById(id: string): Lesson | undefined {
  return LESSONS.find((lesson) => lesson.id === id);
}

export function lessonIndex(id: string): number {
  return LESSONS.findIndex((lesson) => lesson.id === id);
}
