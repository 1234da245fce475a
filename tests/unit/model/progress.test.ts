import { describe, expect, it } from 'vitest';
import { createProgress, parseProgress, progressRecord } from '../../../src/model/progress';

describe('lesson progress', () => {
  it('marks lessons done once, tells listeners, and saves the record after each change', () => {
    const saved: string[] = [];
    const progress = createProgress([], (record) => saved.push(record));
    let heard = 0;
    progress.subscribe(() => heard++);
    progress.markDone('gimbal-lock');
    progress.markDone('gimbal-lock');
    expect(progress.isDone('gimbal-lock')).toBe(true);
    expect(progress.done()).toEqual(['gimbal-lock']);
    expect(heard).toBe(1);
    expect(parseProgress(saved.at(-1)!)).toEqual(['gimbal-lock']);
    progress.reset();
    expect(progress.done()).toEqual([]);
    expect(parseProgress(saved.at(-1)!)).toEqual([]);
  });

  it('refuses ids that are not lesson slugs', () => {
    const progress = createProgress();
    progress.markDone('<script>');
    progress.markDone('');
    expect(progress.done()).toEqual([]);
  });

  it('reads only version-1 records of slugs, and nothing from anything else', () => {
    expect(parseProgress(progressRecord(['a', 'b', 'a']))).toEqual(['a', 'b']);
    expect(parseProgress(null)).toEqual([]);
    for (const raw of ['', '{', '{"version":2,"done":["a"]}', '{"version":1,"done":"a"}', JSON.stringify({ version: 1, done: Array(201).fill('a') })]) {
      expect(parseProgress(raw)).toEqual([]);
    }
    expect(parseProgress('{"version":1,"done":["ok","NOT OK",3]}')).toEqual(['ok']);
  });
});
