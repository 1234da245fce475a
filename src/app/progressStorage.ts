// Lesson progress kept in this browser's local storage, under a versioned key; anything
// unreadable under it counts as fresh progress, and storage that refuses writes leaves the
// progress in memory for this visit.
import { createProgress, parseProgress, type Progress } from '../model/progress';
import { localStore, readItem, writeItem } from './storage';

export const PROGRESS_KEY = 'gimbal-lab.progress.v1';

export function storedProgress(storage: Storage | null = localStore()): Progress {
  return createProgress(parseProgress(readItem(storage, PROGRESS_KEY)), (record) => writeItem(storage, PROGRESS_KEY, record));
}
