// The lesson format's parser and serializer (src/lessons/doc/), in the one place the
// authoring uses them: a teacher's draft, a file and a link are all read through here.
import { parseLessonDocument, serializeLessonDocument } from '../doc/parse';
import { REGISTRY } from '../doc/registry';
import type { DocumentError, LessonDocument } from '../doc/document';
import type { Lesson } from '../types';

export type ParsedLesson = { ok: true; lesson: Lesson; document: LessonDocument } | { ok: false; errors: readonly DocumentError[] };

/** Reads a document's text; never throws (a lesson from a link or a file is untrusted input). */
export function parseDocument(text: string, file: string): ParsedLesson {
  try {
    return parseLessonDocument(text, file) as ParsedLesson;
  } catch (error) {
    return { ok: false, errors: [{ file, line: 1, field: 'document', message: `could not be read (${error instanceof Error ? error.message : String(error)})` }] };
  }
}

export function serializeDocument(document: LessonDocument): string {
  return serializeLessonDocument(document);
}

/** A figure the editor's picker offers: its name, one line on what it shows, and the directive it inserts. */
export interface FigureChoice {
  readonly name: string;
  readonly description: string;
  /** What follows `::: figure ` in the text. */
  readonly directive: string;
}

/** The generic figures of the registry (docs/lesson-format.md, "Figures"), with parameters a teacher can change. */
const GENERIC_FIGURES: readonly FigureChoice[] = [
  { name: 'tex-readout', description: 'a formula filled from the scene at the playhead (here the quaternion)', directive: 'tex-readout tex="q = {quatTex(q, 3)}" label="The quaternion at the playhead"' },
  { name: 'scene-table', description: 'the keys as a table, one row per key', directive: 'scene-table columns=time,euler,quaternion caption="The keys"' },
  { name: 'slider', description: 'a slider for the playhead over the keys\' time range', directive: 'slider label="Time"' },
];

let choices: readonly FigureChoice[] | null = null;

/** The registry's figures: the generic ones first, then each built-in lesson's own (no parameters). */
export function figureChoices(): readonly FigureChoice[] {
  choices ??= [
    ...GENERIC_FIGURES.filter((f) => REGISTRY.figures.has(f.name)),
    ...[...REGISTRY.figures.keys()]
      .filter((name) => !GENERIC_FIGURES.some((f) => f.name === name))
      .map((name) => ({ name, description: 'a figure of a built-in lesson, as it shows there', directive: name })),
  ];
  return choices;
}
