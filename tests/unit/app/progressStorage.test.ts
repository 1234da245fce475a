import { describe, expect, it } from 'vitest';
import { PROGRESS_KEY, storedProgress } from '../../../src/app/progressStorage';

describe('progress in local storage', () => {
  it('survives a reload through the same storage', () => {
    const data = new Map<string, string>();
    const storage = { getItem: (k: string) => data.get(k) ?? null, setItem: (k: string, v: string) => void data.set(k, v) } as Storage;
    storedProgress(storage).markDone('sphere');
    expect(data.get(PROGRESS_KEY)).toBeDefined();
    expect(storedProgress(storage).isDone('sphere')).toBe(true);
  });

  it('keeps progress in memory when storage refuses, and starts fresh when there is none', () => {
    const refusing = { getItem: () => { throw new Error('denied'); }, setItem: () => { throw new Error('denied'); } } as unknown as Storage;
    const progress = storedProgress(refusing);
    progress.markDone('sphere');
    expect(progress.isDone('sphere')).toBe(true);
    expect(storedProgress(null).done()).toEqual([]);
  });
});
