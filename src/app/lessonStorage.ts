// A teacher's own lessons (and the lessons a student opened from links and files), kept in
// this browser's local storage under the app's own versioned key. The record's shape and its
// checks are src/lessons/authoring/savedLessons.ts; this adapter only reads and writes the text.
import { localStore, readItem, writeItem } from './storage';

export const LESSONS_KEY = 'gimbal-lab.lessons.v1';

export interface LessonStorage {
  read(): string | null;
  /** False when the storage refused (full, or unavailable): the lessons stay in memory for this visit. */
  write(record: string): boolean;
  /** Forgets every kept lesson (window.gimbalLab.reset). */
  forget(): void;
}

export function lessonStorage(storage: Storage | null = localStore()): LessonStorage {
  return {
    read: () => readItem(storage, LESSONS_KEY),
    write: (record) => writeItem(storage, LESSONS_KEY, record),
    forget() {
      try {
        storage?.removeItem(LESSONS_KEY);
      } catch {
        // Unavailable storage holds nothing to forget.
      }
    },
  };
}
