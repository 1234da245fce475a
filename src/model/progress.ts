// Which lessons' tasks the student has completed, remembered in this browser only.
// The storage key carries a version; anything unreadable under it counts as fresh progress.
export const PROGRESS_KEY = 'gimbal-lab.progress.v1';
/** Lesson ids are slugs; more entries than this means the stored value is not ours. */
const MAX_ENTRIES = 200;
const LESSON_ID = /^[a-z0-9-]{1,40}$/;

export interface Progress {
  isDone(id: string): boolean;
  done(): readonly string[];
  markDone(id: string): void;
  reset(): void;
  subscribe(listener: () => void): () => void;
}

/** Parses a stored value; returns [] for anything that is not a version-1 progress record. */
export function parseProgress(raw: string | null): string[] {
  if (raw === null) return [];
  try {
    const value: unknown = JSON.parse(raw);
    if (typeof value !== 'object' || value === null || (value as { version?: unknown }).version !== 1) return [];
    const done = (value as { done?: unknown }).done;
    if (!Array.isArray(done) || done.length > MAX_ENTRIES) return [];
    return [...new Set(done.filter((id): id is string => typeof id === 'string' && LESSON_ID.test(id)))];
  } catch {
    return [];
  }
}

/** Storage may be missing or refuse writes (private mode, quota): progress then lives in memory. */
export function createProgress(storage: Storage | null = safeLocalStorage()): Progress {
  let read: string | null = null;
  try {
    read = storage?.getItem(PROGRESS_KEY) ?? null;
  } catch {
    read = null;
  }
  const done = new Set(parseProgress(read));
  const listeners = new Set<() => void>();

  const save = () => {
    try {
      storage?.setItem(PROGRESS_KEY, JSON.stringify({ version: 1, done: [...done] }));
    } catch {
      // Not saved; the in-memory progress still holds for this visit.
    }
    for (const listener of [...listeners]) listener();
  };

  return {
    isDone: (id) => done.has(id),
    done: () => [...done],
    markDone(id) {
      if (!LESSON_ID.test(id) || done.has(id)) return;
      done.add(id);
      save();
    },
    reset() {
      done.clear();
      save();
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}

function safeLocalStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}
