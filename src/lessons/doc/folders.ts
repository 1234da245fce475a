// The check of both lesson folders, as the build runs it: the catalogue (documents/, each
// with its own order, and the translations beside them, each against its base document) and
// the templates the authoring offers (templates/, references into the catalogue, with their
// translations beside them too: the words of a task the editor builds in another language). Returns
// "file:line: field: message" lines; none when all is well.
import { loadLaterMessages } from '../../i18n';
import { fileError, readCatalogue, type LessonFile } from './check';
import { lessonProblem } from './problem';
import { checkTranslations, splitLessonFiles } from './locale';
import { REGISTRY } from './registry';
import { errorLine } from './schema';

// The check says its errors in English, the checker's lessonFile.* messages among them: in the
// build (a module runner with the app's split catalogues) they are in the English catalogue's later
// part, loaded before the check can run.
await loadLaterMessages(['en']);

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
    if (known.has(d.id)) errors.push(fileError('src/lessons/templates', 1, 'id', lessonProblem('lessonFile.templateId', { id: d.id })));
  }
  if (catalogue.documents.length === 0 && catalogue.errors.length === 0) errors.push(fileError('src/lessons/documents', 1, 'file', lessonProblem('lessonFile.noDocuments')));
  return errors.map(errorLine);
}
