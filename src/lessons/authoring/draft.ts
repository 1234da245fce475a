// What the lesson editor edits: a lesson document (docs/lesson-format.md) in the parts a
// teacher fills in — title and id, the text in Markdown, the views, the steps, the preset
// (the scene the editor started from), and a task built from a template with ranges. The
// draft becomes the document's text (the header written by the format's serializer, the text
// as the teacher typed it), which the format's parser checks and compiles; errors come back
// with the line and field they name, so the editor shows each next to its control.
import { t } from '../../i18n';
import type { Scene } from '../../model/scene';
import { sceneToInput, type SceneInput } from '../../model/sceneInput';
import type { ViewId } from '../types';
import type { DocStep, DocTask, DocumentError, LessonDocument } from '../doc/document';
import { documentErrorText, fieldText } from '../doc/problem';
import { serializeDocument } from './documents';
import { buildTask, type TaskChoice } from './taskTemplates';

export interface LessonDraft {
  readonly id: string;
  readonly title: string;
  /** The text in the format's Markdown (with $…$ TeX and ::: figure lines). */
  readonly text: string;
  readonly views: readonly ViewId[];
  readonly steps: readonly DocStep[];
  readonly preset: SceneInput;
  /** The task built from a template … */
  readonly choice: TaskChoice | null;
  /** … or one written by hand in a file, kept as it is. */
  readonly customTask: DocTask | null;
}

/** A view's name in the editor's view picker, in the page's language. */
export function viewName(view: ViewId): string {
  return t('authoring.view', { view });
}
/** The format's `short` (at most 12 characters) from the title. */
const SHORT = 12;

function shortOf(title: string): string {
  const first = title.trim().split(/\s+/)[0] ?? '';
  return (first.length > 0 ? first : t('authoring.short')).slice(0, SHORT);
}

/** The preset a lesson starts from: the scene on show, each key as it was made (Euler angles as entered, or its quaternion). */
export function presetOf(scene: Scene, time: number): SceneInput {
  const input = sceneToInput(scene, time);
  return {
    ...input,
    keyframes: input.keyframes.map(({ time: t, euler, q }, i) => (scene.keyframes[i]!.derived ? { time: t, q } : { time: t, euler })),
  };
}

/** The document a draft stands for, its text left out (the teacher's Markdown is kept as typed). */
export function draftDocument(draft: LessonDraft): LessonDocument {
  const task = draft.customTask ?? (draft.choice ? buildTask(draft.choice) : { prompt: '', withhold: [], rounds: 1 });
  return {
    id: draft.id,
    title: draft.title,
    short: shortOf(draft.title),
    // No slides of the lecture: the kicker says "A teacher's lesson" by itself.
    slides: '',
    views: draft.views,
    preset: draft.preset,
    steps: draft.steps,
    task,
    text: [],
  };
}

/** The text of the draft's document, and the line its Markdown starts on (1-based). */
export function draftText(draft: LessonDraft): { text: string; textLine: number } {
  const header = serializeDocument(draftDocument(draft)).replace(/\s+$/, '');
  const head = `${header}\n\n`;
  return { text: `${head}${draft.text.replace(/\s+$/, '')}\n`, textLine: head.split('\n').length };
}

/** The header and the Markdown of a document's text: the Markdown follows the second `---` line. */
export function splitDocumentText(text: string): { header: string; body: string } {
  const lines = text.replace(/\r\n?/g, '\n').split('\n');
  const close = lines[0] === '---' ? lines.indexOf('---', 1) : -1;
  if (close < 0) return { header: '', body: text };
  return { header: lines.slice(0, close + 1).join('\n'), body: lines.slice(close + 1).join('\n').replace(/^\n+/, '') };
}

/** A draft to edit a document again; the task stays a template choice when the editor built it. */
export function draftFromDocument(document: LessonDocument, text: string, choice?: TaskChoice): LessonDraft {
  return {
    id: document.id,
    title: document.title,
    text: splitDocumentText(text).body,
    views: document.views,
    steps: document.steps,
    preset: document.preset,
    choice: choice ?? null,
    customTask: choice ? null : document.task,
  };
}

/** Which part of the editor an error of the document belongs to. */
export type DraftPart = 'id' | 'title' | 'text' | 'views' | 'steps' | 'preset' | 'task';

export function partOf(error: DocumentError, textLine: number): DraftPart {
  const root = error.field.split(/[.[]/)[0] ?? '';
  if (root === 'id' || root === 'title' || root === 'views' || root === 'steps' || root === 'preset' || root === 'task') return root;
  if (root === 'short') return 'title';
  if (root === 'text' || error.line >= textLine) return 'text';
  return 'text';
}

/** The error in words for the part it belongs to: Markdown lines counted from the text's first line (the checker's message as it gives it). */
export function errorText(error: DocumentError, textLine: number): string {
  const inText = partOf(error, textLine) === 'text' && error.line >= textLine;
  const line = inText ? error.line - textLine + 1 : error.line;
  return t('authoring.errorAt', { where: inText ? 'text' : 'document', line, field: fieldText(error.field), message: documentErrorText(error) });
}
