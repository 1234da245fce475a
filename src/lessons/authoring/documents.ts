// The lesson format's parser and serializer (src/lessons/doc/), in the one place the
// authoring uses them: a teacher's draft, a file and a link are all read through here.
import { t, type MessageKey } from '../../i18n';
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
    return { ok: false, errors: [{ file, line: 1, field: 'document', message: t('authoring.unreadable', { error: error instanceof Error ? error.message : String(error) }) }] };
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

/**
 * The generic figures of the registry (docs/lesson-format.md, "Figures"), with parameters a
 * teacher can change: what each shows, and the words it is inserted with, in the page's language
 * (the teacher writes the lesson in it; none of them holds a quotation mark).
 */
const GENERIC_FIGURES: readonly { readonly name: string; readonly description: MessageKey; readonly directive: () => string }[] = [
  { name: 'tex-readout', description: 'authoring.figure.texReadout', directive: () => `tex-readout tex="q = {quatTex(q, 3)}" label="${t('authoring.figure.texReadoutLabel')}"` },
  { name: 'scene-table', description: 'authoring.figure.sceneTable', directive: () => `scene-table columns=time,euler,quaternion caption="${t('authoring.figure.sceneTableCaption')}"` },
  { name: 'slider', description: 'authoring.figure.slider', directive: () => `slider label="${t('authoring.figure.sliderLabel')}"` },
];

/** The registry's figures: the generic ones first, then each built-in lesson's own (no parameters). */
export function figureChoices(): readonly FigureChoice[] {
  return [
    ...GENERIC_FIGURES.filter((f) => REGISTRY.figures.has(f.name)).map((f) => ({ name: f.name, description: t(f.description), directive: f.directive() })),
    ...[...REGISTRY.figures.keys()]
      .filter((name) => !GENERIC_FIGURES.some((f) => f.name === name))
      .map((name) => ({ name, description: t('authoring.figure.builtIn'), directive: name })),
  ];
}
