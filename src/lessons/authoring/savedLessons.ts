// The lessons kept in this browser: a teacher's own (written in the editor, or opened from a
// file to edit) and those a student opened from a link or a file. One versioned record
// (schema SAVED_LESSONS_VERSION) holds them all; each lesson is kept as its document's text,
// the lesson format being the one truth, with what the editor needs to edit its task again.
// Reading never throws: a record that is not ours, or entries that are broken, are left out.
import { t } from '../../i18n';
import { MAX_UNPACKED_CHARS } from '../lessonLink';
import { MAX_ROUNDS, MIN_ROUNDS, rangeProblem, templateById, type TaskChoice } from './taskTemplates';

export const SAVED_LESSONS_VERSION = 1;
/** At most this many lessons are kept: beyond it a new one asks the teacher to delete one first. */
export const MAX_SAVED_LESSONS = 100;

/** 'mine': written or edited here; 'opened': opened from a link or a file (a student's). */
export type LessonOrigin = 'mine' | 'opened';

export interface SavedLesson {
  readonly id: string;
  readonly title: string;
  /** The lesson document (docs/lesson-format.md). */
  readonly text: string;
  readonly origin: LessonOrigin;
  /** When it was saved, in ms since 1970 (for the list's order). */
  readonly savedAt: number;
  /** The template the task was built from, when the editor built it. */
  readonly task?: TaskChoice;
}

const ID = /^[a-z0-9-]{1,40}$/;

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** The template choice stored with a lesson, checked, or undefined when it is not a usable one. */
export function readTaskChoice(value: unknown): TaskChoice | undefined {
  if (!isRecord(value) || typeof value.template !== 'string' || typeof value.variant !== 'string') return undefined;
  const template = templateById(value.template);
  if (!template || !isRecord(value.ranges)) return undefined;
  const rounds = value.rounds;
  if (typeof rounds !== 'number' || !Number.isInteger(rounds) || rounds < MIN_ROUNDS || rounds > MAX_ROUNDS) return undefined;
  if (template.variant && !template.variant.choices.some((c) => c.value === value.variant)) return undefined;
  const ranges: Record<string, readonly [number, number]> = {};
  for (const spec of template.ranges) {
    // A range the kind gained after the lesson was kept (q v q̄'s vector) is the document's own, as the lesson was built with.
    const range = (value.ranges as Record<string, unknown>)[spec.id] ?? [spec.min, spec.max];
    if (!Array.isArray(range) || range.length !== 2 || typeof range[0] !== 'number' || typeof range[1] !== 'number') return undefined;
    if (rangeProblem(spec, [range[0], range[1]]) !== null) return undefined;
    ranges[spec.id] = [range[0], range[1]];
  }
  return { template: template.id, ranges, variant: value.variant, rounds };
}

function readEntry(value: unknown): SavedLesson | null {
  if (!isRecord(value)) return null;
  const { id, title, text, origin, savedAt } = value;
  if (typeof id !== 'string' || !ID.test(id) || typeof title !== 'string' || title.length > 200) return null;
  if (typeof text !== 'string' || text.length > MAX_UNPACKED_CHARS) return null;
  if (origin !== 'mine' && origin !== 'opened') return null;
  if (typeof savedAt !== 'number' || !Number.isFinite(savedAt)) return null;
  const task = readTaskChoice(value.task);
  return Object.freeze({ id, title, text, origin, savedAt, ...(task ? { task } : {}) });
}

/** The lessons a stored record holds (newest first, one per id); [] for anything unreadable. */
export function parseSavedLessons(raw: string | null): SavedLesson[] {
  if (raw === null) return [];
  let record: unknown;
  try {
    record = JSON.parse(raw);
  } catch {
    return [];
  }
  if (!isRecord(record) || record.version !== SAVED_LESSONS_VERSION || !Array.isArray(record.lessons)) return [];
  const seen = new Set<string>();
  const lessons: SavedLesson[] = [];
  for (const value of record.lessons.slice(0, MAX_SAVED_LESSONS)) {
    const entry = readEntry(value);
    if (!entry || seen.has(entry.id)) continue;
    seen.add(entry.id);
    lessons.push(entry);
  }
  return lessons.sort((a, b) => b.savedAt - a.savedAt);
}

export function serializeSavedLessons(lessons: readonly SavedLesson[]): string {
  return JSON.stringify({ version: SAVED_LESSONS_VERSION, lessons });
}

/** The list with `lesson` kept (replacing the one of the same id), or an error when the list is full. */
export function keepLesson(lessons: readonly SavedLesson[], lesson: SavedLesson): { ok: true; lessons: SavedLesson[] } | { ok: false; error: string } {
  const rest = lessons.filter((l) => l.id !== lesson.id);
  if (rest.length >= MAX_SAVED_LESSONS) return { ok: false, error: t('authoring.full', { max: MAX_SAVED_LESSONS }) };
  return { ok: true, lessons: [Object.freeze({ ...lesson }), ...rest] };
}

export function dropLesson(lessons: readonly SavedLesson[], id: string): SavedLesson[] {
  return lessons.filter((l) => l.id !== id);
}

/** An id not yet used by `taken`: `base`, else `base-2`, `base-3`, … (kept within 40 characters). */
export function freeId(base: string, taken: (id: string) => boolean): string {
  const stem = base.slice(0, 36).replace(/-+$/, '') || 'lesson';
  if (!taken(stem)) return stem;
  for (let i = 2; ; i++) {
    const id = `${stem}-${i}`;
    if (!taken(id)) return id;
  }
}

/** A lesson id from a title: lower case letters, digits and hyphens. */
export function slugOf(title: string): string {
  const slug = title
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 40)
    .replace(/-+$/, '');
  return slug || 'my-lesson';
}
