// The example documents the authoring offers (src/lessons/templates/*.md): one per kind of
// question the lesson editor builds a task from (authoring/taskTemplates.ts fills in their
// ranges). Their text, id and title; open one with parseLessonDocument. The build checks
// them with the catalogue (build/lessonCheckPlugin.ts).
const FILES = import.meta.glob<string>('./templates/*.md', { query: '?raw', import: 'default', eager: true });

export interface TemplateFile {
  readonly id: string;
  readonly title: string;
  /** The whole document, as a teacher would edit it. */
  readonly text: string;
}

/** A translation beside an example (`<id>.<locale>.md`): the words of its task in that language. */
const TRANSLATED = /\/([a-z0-9-]+)\.([a-z]{2}(?:-[A-Z]{2})?)\.md$/;

export const TEMPLATE_FILES: readonly TemplateFile[] = Object.freeze(
  Object.entries(FILES)
    .filter(([path]) => !TRANSLATED.test(path))
    .map(([, text]) => ({
      id: /^id:\s*(.+)$/m.exec(text)?.[1]?.trim() ?? '',
      title: /^title:\s*(.+)$/m.exec(text)?.[1]?.trim() ?? '',
      text,
    }))
    .sort((a, b) => a.id.localeCompare(b.id)),
);

/** The translation of the example `id` into `locale` (its file's path and text), if there is one. */
export function templateTranslation(id: string, locale: string): { file: string; text: string } | undefined {
  const found = Object.entries(FILES).find(([path]) => {
    const m = TRANSLATED.exec(path);
    return m?.[1] === id && m[2] === locale;
  });
  return found && { file: `src/lessons/templates/${id}.${locale}.md`, text: found[1] };
}
