// Which lessons' tasks the student has completed: a set of lesson ids with listeners, and
// its versioned record. Pure: where the record is kept (local storage) is src/app's business,
// given here as `save`.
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

/** Parses a stored record; returns [] for anything that is not a version-1 progress record. */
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

export function progressRecord(done: readonly string[]): string {
  return JSON.stringify({ version: 1, done: [...done] });
}

/** Progress starting from `initial`; `save` is called with the record after every change. */
export function createProgress(initial: readonly string[] = [], save: (record: string) => void = () => undefined): Progress {
  const done = new Set(initial);
  const listeners = new Set<() => void>();
  const changed = () => {
    save(progressRecord([...done]));
    for (const listener of [...listeners]) listener();
  };
  return {
    isDone: (id) => done.has(id),
    done: () => [...done],
    markDone(id) {
      if (!LESSON_ID.test(id) || done.has(id)) return;
      done.add(id);
      changed();
    },
    reset() {
      done.clear();
      changed();
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
