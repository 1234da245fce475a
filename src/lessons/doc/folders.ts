// The check of both lesson folders, as the build runs it: the catalogue (documents/, each
// with its own order, and the translations beside them, each against its base document) and
// the templates the authoring offers (templates/, references into the catalogue, with their
// translations beside them too: the words of a task the editor builds in another language). Returns
// "file:line: field: message" lines; none when all is well.
import { readCatalogue, type LessonFile } from './check';
import { checkTranslations, splitLessonFiles } from './locale';
import { REGISTRY } from './registry';
import { errorLine } from './schema';

export function checkLessonFolders(documents: readonly LessonFile[], templates: readonly LessonFile[]): string[] {
  const { bases, translations } = splitLessonFiles(documents);
  const catalogue = readCatalogue(bases, REGISTRY);
  const known = new Set(catalogue.documents.map((d) => d.id));
  const split = splitLessonFiles(templates);
  const examples = readCatalogue(split.bases, REGISTRY, { needOrder: false, known });
  const errors = [
    ...catalogue.errors, ...checkTranslations(translations, catalogue.documents, bases, { ...REGISTRY, lessons: known }), ...examples.errors,
    ...checkTranslations(split.translations, examples.documents, split.bases, { ...REGISTRY, lessons: known }),
  ];
  for (const d of examples.documents) {
    if (known.has(d.id)) errors.push({ file: 'src/lessons/templates', line: 1, field: 'id', message: `the template ${d.id} has a built-in lesson's id` });
  }
  if (catalogue.documents.length === 0 && catalogue.errors.length === 0) errors.push({ file: 'src/lessons/documents', line: 1, field: 'file', message: 'no lesson documents' });
  return errors.map(errorLine);
}
