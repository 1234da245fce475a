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

export const TEMPLATE_FILES: readonly TemplateFile[] = Object.freeze(
  Object.values(FILES)
    .map((text) => ({
      id: /^id:\s*(.+)$/m.exec(text)?.[1]?.trim() ?? '',
      title: /^title:\s*(.+)$/m.exec(text)?.[1]?.trim() ?? '',
      text,
    }))
    .sort((a, b) => a.id.localeCompare(b.id)),
);
