// Lesson progress kept in this browser's local storage, under a versioned key; anything
// unreadable under it counts as fresh progress, and storage that refuses writes leaves the
// progress in memory for this visit.
import { createProgress, parseAnswered, parseProgress, type Progress } from '../model/progress';
import { localStore, readItem, writeItem } from './storage';

export const PROGRESS_KEY = 'gimbal-lab.progress.v1';

export function storedProgress(storage: Storage | null = localStore()): Progress {
  const raw = readItem(storage, PROGRESS_KEY);
  return createProgress(parseProgress(raw), (record) => writeItem(storage, PROGRESS_KEY, record), parseAnswered(raw));
}

/** Forgets the stored progress (window.gimbalLab.reset). */
export function forgetProgress(storage: Storage | null = localStore()): void {
  try {
    storage?.removeItem(PROGRESS_KEY);
  } catch {
    // Unavailable storage holds nothing to forget.
  }
}
