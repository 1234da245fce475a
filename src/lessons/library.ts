// Every lesson the app can open: the built-in ones of the catalogue, and the guests — lessons
// a teacher wrote in the app, or opened from a file or a link — registered while the page
// runs. The session, the lesson panel and presenter mode look lessons up here. A guest never
// shadows a built-in lesson: an id of the catalogue stays the catalogue's. The lessons kept in
// this browser are a guest source: each is compiled when it is first looked up, so start-up
// does not grow with how many a teacher keeps.
import { lessonById, lessonIndex, LESSONS } from './catalogue';
import type { Lesson } from './types';
import { t } from '../i18n';

const guests = new Map<string, Lesson>();
/** Where a guest not registered yet may come from (the kept lessons), compiled on demand. */
type GuestSource = (id: string) => Lesson | undefined;
let source: GuestSource | null = null;

/** The lesson with this id: a built-in one, else a guest (from the source when first asked for); undefined when there is none. */
export function findLesson(id: string): Lesson | undefined {
  const known = lessonById(id) ?? guests.get(id);
  if (known || id === '' || !source) return known;
  const lesson = source(id);
  if (lesson && lesson.id === id && !isBuiltIn(id)) guests.set(id, lesson);
  return guests.get(id);
}

/** Sets (or, with null, drops) the source of guests looked up before they are registered. */
export function setGuestSource(next: GuestSource | null): void {
  source = next;
}

export function isBuiltIn(id: string): boolean {
  return lessonById(id) !== undefined;
}

/** Registers (or replaces) a guest lesson; refuses an id of the catalogue. */
export function addGuestLesson(lesson: Lesson): void {
  if (isBuiltIn(lesson.id)) throw new RangeError(`the id "${lesson.id}" belongs to a built-in lesson`);
  guests.set(lesson.id, lesson);
}

export function removeGuestLesson(id: string): void {
  guests.delete(id);
}

/** Forgets every guest (window.gimbalLab.reset). */
export function clearGuestLessons(): void {
  guests.clear();
}

/** How a lesson is named in undo steps and notices: "Lesson 3" for ours, "Your lesson" for a guest. */
export function lessonName(lesson: Lesson): string {
  const index = lessonIndex(lesson.id);
  return t('lesson.name', { n: index >= 0 ? index + 1 : 0 });
}

/** The built-in lesson after (+1) or before (−1) this one; none for a guest. */
export function neighbourLesson(id: string, direction: 1 | -1): Lesson | undefined {
  const index = lessonIndex(id);
  return index < 0 ? undefined : LESSONS[index + direction];
}
