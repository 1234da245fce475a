// Which lessons' tasks the student has completed, and which questions (lesson, seed) were
// answered in this browser (a link that replays one asks it as practice, so answers cannot be
// farmed by retrying a seed): sets with listeners, and their versioned record. Pure: where the record is kept (local storage) is src/app's business,
// given here as `save`.
/** Lesson ids are slugs; more entries than this means the stored value is not ours. */
const MAX_ENTRIES = 200;
const LESSON_ID = /^[a-z0-9-]{1,40}$/;
/** Answered seeds kept per lesson, newest last: enough to catch a replayed link. */
export const MAX_ANSWERED_PER_LESSON = 100;
const MAX_SEED = 0xffffffff;

export type AnsweredSeeds = Readonly<Record<string, readonly number[]>>;

export interface Progress {
  isDone(id: string): boolean;
  done(): readonly string[];
  markDone(id: string): void;
  /** True when the question of `lesson` under `seed` was answered in this browser. */
  wasAnswered(lesson: string, seed: number): boolean;
  markAnswered(lesson: string, seed: number): void;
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

/** The answered seeds of a stored record; {} for anything unreadable. */
export function parseAnswered(raw: string | null): AnsweredSeeds {
  if (raw === null) return {};
  try {
    const value: unknown = JSON.parse(raw);
    const answered = (value as { answered?: unknown } | null)?.answered;
    if (typeof answered !== 'object' || answered === null || Array.isArray(answered)) return {};
    const out: Record<string, number[]> = {};
    for (const [id, seeds] of Object.entries(answered).slice(0, MAX_ENTRIES)) {
      if (!LESSON_ID.test(id) || !Array.isArray(seeds)) continue;
      out[id] = seeds
        .filter((s): s is number => Number.isInteger(s) && s >= 0 && s <= MAX_SEED)
        .slice(-MAX_ANSWERED_PER_LESSON);
    }
    return out;
  } catch {
    return {};
  }
}

export function progressRecord(done: readonly string[], answered: AnsweredSeeds = {}): string {
  return JSON.stringify({ version: 1, done: [...done], answered });
}

/** Progress starting from `initial`; `save` is called with the record after every change. */
export function createProgress(
  initial: readonly string[] = [],
  save: (record: string) => void = () => undefined,
  initialAnswered: AnsweredSeeds = {},
): Progress {
  const done = new Set(initial);
  const answered = new Map(Object.entries(initialAnswered).map(([id, seeds]) => [id, [...seeds]]));
  const listeners = new Set<() => void>();
  const record = () => progressRecord([...done], Object.fromEntries(answered));
  const changed = () => {
    save(record());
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
    wasAnswered: (lesson, seed) => answered.get(lesson)?.includes(seed) ?? false,
    markAnswered(lesson, seed) {
      if (!LESSON_ID.test(lesson) || !Number.isInteger(seed)) return;
      const seeds = answered.get(lesson) ?? [];
      if (seeds.includes(seed)) return;
      seeds.push(seed);
      if (seeds.length > MAX_ANSWERED_PER_LESSON) seeds.shift();
      answered.set(lesson, seeds);
      save(record());
    },
    reset() {
      done.clear();
      answered.clear();
      changed();
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
