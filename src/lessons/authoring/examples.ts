// The example lessons a teacher may start from in the editor: the template documents of
// src/lessons/templates/ (one per kind of question, docs/lesson-format.md), bundled as text.
const FILES = import.meta.glob<string>('../templates/*.md', { query: '?raw', import: 'default', eager: true });

export interface ExampleLesson {
  readonly file: string;
  readonly text: string;
  /** The document's title, read from its header for the picker. */
  readonly title: string;
}

export const EXAMPLE_LESSONS: readonly ExampleLesson[] = Object.freeze(
  Object.entries(FILES)
    .map(([path, text]) => ({ file: `src/lessons/templates/${path.split('/').pop()}`, text, title: /^title:\s*(.+)$/m.exec(text)?.[1]?.trim() ?? path }))
    .sort((a, b) => a.file.localeCompare(b.file)),
);
