// A collection: several lesson documents in order, shared as one link or one file
// (`*.lessons.json`) and opened as a list the student walks through. The file is JSON:
//
//   { "format": "gimbal-lab-collection", "version": 1, "title": "Week 3", "lessons": ["---\nid: …", …] }
//
// Each lesson is a document's text, checked by the lesson format's parser when it is opened.
// Reading never throws; sizes and counts are bounded (it is untrusted input). Its problems are
// said in the page's language (authoring.collection.*), what they quote as the file has it.
import { t } from '../../i18n';
import { problemWords } from '../../text/importProblem';
import { jsonSyntaxError } from '../../text/jsonSyntax';
import { MAX_UNPACKED_CHARS } from '../lessonLink';

export const COLLECTION_FORMAT = 'gimbal-lab-collection';
export const COLLECTION_VERSION = 1;
export const MAX_COLLECTION_LESSONS = 20;
export const MAX_COLLECTION_TITLE = 80;
export const COLLECTION_EXTENSION = '.lessons.json';
export const LESSON_EXTENSION = '.lesson.md';

export interface Collection {
  readonly title: string;
  readonly lessons: readonly string[];
}

export type CollectionResult = { ok: true; collection: Collection } | { ok: false; error: string };

export function serializeCollection(collection: Collection): string {
  return `${JSON.stringify({ format: COLLECTION_FORMAT, version: COLLECTION_VERSION, title: collection.title, lessons: collection.lessons }, null, 2)}\n`;
}

export function parseCollection(text: string): CollectionResult {
  if (text.length > MAX_UNPACKED_CHARS) return { ok: false, error: t('authoring.collection.tooLong', { length: text.length, max: MAX_UNPACKED_CHARS }) };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    // Where and why in the app's words (the engine's message is English only and differs by browser).
    const syntax = text.trim() === '' ? null : jsonSyntaxError(text);
    return { ok: false, error: syntax ? t('authoring.collection.notJson', { line: syntax.line, column: syntax.column, detail: problemWords(syntax.problem, true) }) : t('authoring.collection.empty') };
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return { ok: false, error: t('authoring.collection.notObject') };
  const record = value as Record<string, unknown>;
  if (record.format !== COLLECTION_FORMAT) return { ok: false, error: t('authoring.collection.format', { format: COLLECTION_FORMAT }) };
  if (record.version !== COLLECTION_VERSION) return { ok: false, error: t('authoring.collection.version', { version: String(record.version).slice(0, 10), supported: COLLECTION_VERSION }) };
  const title = record.title;
  if (typeof title !== 'string' || title.trim() === '' || title.length > MAX_COLLECTION_TITLE) return { ok: false, error: t('authoring.collection.title', { max: MAX_COLLECTION_TITLE }) };
  const lessons = record.lessons;
  if (!Array.isArray(lessons) || lessons.length === 0) return { ok: false, error: t('authoring.collection.lessons') };
  if (lessons.length > MAX_COLLECTION_LESSONS) return { ok: false, error: t('authoring.collection.tooMany', { count: lessons.length, max: MAX_COLLECTION_LESSONS }) };
  const bad = lessons.findIndex((l) => typeof l !== 'string');
  if (bad >= 0) return { ok: false, error: t('authoring.collection.notText', { index: bad }) };
  const extra = Object.keys(record).find((k) => !['format', 'version', 'title', 'lessons'].includes(k));
  if (extra !== undefined) return { ok: false, error: t('authoring.collection.unknownField', { field: extra.slice(0, 30) }) };
  return { ok: true, collection: { title: title.trim(), lessons: lessons as string[] } };
}

/** A file's name from a lesson id or a title: letters, digits and hyphens. */
export function fileStem(text: string): string {
  return text.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-+|-+$/g, '').slice(0, 40) || 'lesson';
}
