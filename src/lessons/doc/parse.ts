// parseLessonDocument: a lesson from a file or a link (untrusted), read, checked and
// compiled, or refused with errors naming the file, line and field. Never throws.
import { catalogueRef, DOCUMENTS } from '../catalogue';
import type { Lesson } from '../types';
import { compileLessonDocument } from './compile';
import type { DocumentError, LessonDocument } from './document';
import { REGISTRY } from './registry';
import { readLessonDocument, serializeLessonDocument } from './schema';
import { englishWords, errorPart, lessonProblem } from './problem';

export type ParseResult =
  | { readonly ok: true; readonly lesson: Lesson; readonly document: LessonDocument }
  | { readonly ok: false; readonly errors: readonly DocumentError[] };

export function parseLessonDocument(text: unknown, file = 'lesson.md'): ParseResult {
  try {
    const lessons = new Set(DOCUMENTS.map((d) => d.id));
    // A lesson may refer to itself; its number is not known outside the catalogue.
    const own = typeof text === 'string' ? /^id:\s*([a-z0-9-]{1,40})\s*$/m.exec(text)?.[1] : undefined;
    if (own) lessons.add(own);
    const read = readLessonDocument(text, file, { ...REGISTRY, lessons });
    if (!read.ok) return read;
    const { document } = read;
    const ref = (id: string) => catalogueRef(id) ?? (id === document.id ? { number: 0, title: document.title } : undefined);
    return { ok: true, lesson: compileLessonDocument(document, REGISTRY, ref), document };
  } catch (error) {
    // Nothing should get here; if it does, the lesson is refused, never the page broken.
    const problem = lessonProblem('lessonFile.unreadable', {}, { detail: errorPart(error) });
    return { ok: false, errors: [{ file, line: 1, field: 'file', message: englishWords(problem), problem }] };
  }
}

export { serializeLessonDocument };
