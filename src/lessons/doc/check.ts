// Reading a folder of lesson documents as a catalogue: each file read and checked, ids
// unique, each with its own `order:`, sorted by it. Used by the catalogue at run time and
// by the build's check (build/lessonCheckPlugin.ts), which fails the build on any error.
import type { DocumentError, LessonDocument } from './document';
import { readLessonDocument, type RegistryNames } from './schema';
import { englishWords, lessonProblem, type LessonProblem } from './problem';

/** An error of `file` at `line` on `field`: the problem, its English words the message. */
export const fileError = (file: string, line: number, field: string, problem: LessonProblem): DocumentError => ({ file, line, field, message: englishWords(problem), problem });

export interface LessonFile {
  readonly file: string;
  readonly text: string;
}

/** The ids the files declare (read without parsing, so references between them can be checked). */
export function declaredIds(files: readonly LessonFile[]): Set<string> {
  return new Set(files.flatMap((f) => /^id:\s*([a-z0-9-]{1,40})\s*$/m.exec(f.text)?.[1] ?? []));
}

/** The documents of a catalogue folder in teaching order, or the errors found. */
export function readCatalogue(
  files: readonly LessonFile[],
  names: RegistryNames,
  options: { needOrder?: boolean; known?: ReadonlySet<string>; trial?: boolean } = {},
): { documents: LessonDocument[]; errors: DocumentError[] } {
  const lessons = new Set([...declaredIds(files), ...(options.known ?? [])]);
  const errors: DocumentError[] = [];
  const read: { file: string; document: LessonDocument }[] = [];
  for (const f of files) {
    const result = readLessonDocument(f.text, f.file, { ...names, lessons }, { trial: options.trial ?? true });
    if (result.ok) read.push({ file: f.file, document: result.document });
    else errors.push(...result.errors);
  }
  const lineOf = (text: string, key: string) => Math.max(1, text.split('\n').findIndex((l) => l.startsWith(`${key}:`)) + 1);
  const textOf = (file: string) => files.find((f) => f.file === file)!.text;
  for (const [i, { file, document }] of read.entries()) {
    const twin = read.findIndex((r) => r.document.id === document.id);
    if (twin !== i) errors.push(fileError(file, lineOf(textOf(file), 'id'), 'id', lessonProblem('lessonFile.duplicateId', { id: document.id, file: read[twin]!.file })));
    if (options.needOrder !== false) {
      if (document.order === undefined) errors.push(fileError(file, 2, 'order', lessonProblem('lessonFile.needsOrder')));
      const same = read.findIndex((r) => r.document.order !== undefined && r.document.order === document.order);
      if (document.order !== undefined && same !== i) {
        errors.push(fileError(file, lineOf(textOf(file), 'order'), 'order', lessonProblem('lessonFile.sameOrder', { order: document.order, file: read[same]!.file })));
      }
    }
  }
  const documents = read.map((r) => r.document).sort((a, b) => (a.order ?? Infinity) - (b.order ?? Infinity));
  return { documents, errors };
}
