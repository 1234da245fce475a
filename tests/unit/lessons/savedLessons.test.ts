// The lessons kept in this browser: the record reads back what was written, broken records
// and entries are left out (never thrown), the list is bounded, and ids never collide.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  dropLesson, freeId, keepLesson, MAX_SAVED_LESSONS, parseSavedLessons, readTaskChoice, SAVED_LESSONS_VERSION, serializeSavedLessons, slugOf,
  type SavedLesson,
} from '../../../src/lessons/authoring/savedLessons';
import { defaultChoice } from '../../../src/lessons/authoring/taskTemplates';
import { lessonStorage, LESSONS_KEY } from '../../../src/app/lessonStorage';

const lesson = (id: string, savedAt = 1, origin: SavedLesson['origin'] = 'mine'): SavedLesson => ({
  id, title: `Title of ${id}`, text: `---\nid: ${id}\n---\nText.\n`, origin, savedAt, task: defaultChoice('slerp-weights'),
});

function memoryStorage(): Storage {
  const map = new Map<string, string>();
  return {
    get length() { return map.size; },
    clear: () => map.clear(),
    getItem: (k) => map.get(k) ?? null,
    key: (i) => [...map.keys()][i] ?? null,
    removeItem: (k) => void map.delete(k),
    setItem: (k, v) => void map.set(k, v),
  };
}

describe('the kept lessons', () => {
  it('read back as written, newest first', () => {
    const lessons = [lesson('a', 1), lesson('b', 3, 'opened'), lesson('c', 2)];
    expect(parseSavedLessons(serializeSavedLessons(lessons)).map((l) => l.id)).toEqual(['b', 'c', 'a']);
    expect(parseSavedLessons(serializeSavedLessons(lessons))[0]).toEqual(lessons[1]);
  });

  it('are kept under the app\'s own key with the schema version, and forgotten', () => {
    const storage = memoryStorage();
    const kept = lessonStorage(storage);
    expect(kept.write(serializeSavedLessons([lesson('a')]))).toBe(true);
    expect(JSON.parse(storage.getItem(LESSONS_KEY)!).version).toBe(SAVED_LESSONS_VERSION);
    expect(parseSavedLessons(kept.read())).toHaveLength(1);
    kept.forget();
    expect(kept.read()).toBeNull();
  });

  it.each([
    ['nothing', null],
    ['not JSON', '{oops'],
    ['another version', JSON.stringify({ version: 99, lessons: [lesson('a')] })],
    ['no list', JSON.stringify({ version: SAVED_LESSONS_VERSION, lessons: 'a' })],
    ['an array', '[]'],
  ])('read as none from %s', (_name, raw) => {
    expect(parseSavedLessons(raw)).toEqual([]);
  });

  it('leave out broken entries and repeated ids, keep the rest', () => {
    const raw = JSON.stringify({
      version: SAVED_LESSONS_VERSION,
      lessons: [lesson('good'), { ...lesson('Bad Id') }, { ...lesson('x'), origin: 'stolen' }, { ...lesson('y'), text: 5 }, lesson('good', 9), null],
    });
    expect(parseSavedLessons(raw).map((l) => l.id)).toEqual(['good']);
  });

  it('drop a stored task choice whose ranges or rounds are out of bounds', () => {
    expect(readTaskChoice(defaultChoice('euler-at-time'))).toEqual(defaultChoice('euler-at-time'));
    expect(readTaskChoice({ ...defaultChoice('euler-at-time'), rounds: 99 })).toBeUndefined();
    expect(readTaskChoice({ ...defaultChoice('euler-at-time'), ranges: { angle: [-999, 0], time: [1, 2] } })).toBeUndefined();
    expect(readTaskChoice({ ...defaultChoice('euler-at-time'), template: 'nope' })).toBeUndefined();
    expect(readTaskChoice({ ...defaultChoice('euler-at-time'), ranges: { angle: 'wide', time: [1, 2] } })).toBeUndefined();
  });

  it('read a choice kept before its kind had a range as the document\'s own range (q v q̄\'s vector), still a template to edit', () => {
    const kept = { template: 'quaternion-product', ranges: { component: [-3, 3], angle: [30, 150] }, variant: 'sandwich', rounds: 2 };
    expect(readTaskChoice(kept)).toEqual({ ...kept, ranges: { ...kept.ranges, vector: [-2, 2] } });
    expect(defaultChoice('quaternion-product').ranges.vector).toEqual([-2, 2]);
  });

  it('never throw on any stored text (fuzz)', () => {
    fc.assert(fc.property(fc.oneof(fc.string(), fc.json()), (raw) => {
      expect(Array.isArray(parseSavedLessons(raw))).toBe(true);
    }));
  });

  it(`hold at most ${MAX_SAVED_LESSONS}, replacing a lesson of the same id`, () => {
    let list: SavedLesson[] = [];
    for (let i = 0; i < MAX_SAVED_LESSONS; i++) {
      const kept = keepLesson(list, lesson(`l${i}`, i));
      if (!kept.ok) throw new Error(kept.error);
      list = kept.lessons;
    }
    expect(keepLesson(list, lesson('one-more'))).toMatchObject({ ok: false, error: expect.stringMatching(/at most 100 lessons/) });
    const replaced = keepLesson(list, { ...lesson('l5'), title: 'New title' });
    expect(replaced.ok && replaced.lessons.filter((l) => l.id === 'l5').map((l) => l.title)).toEqual(['New title']);
    expect(dropLesson(list, 'l5')).toHaveLength(MAX_SAVED_LESSONS - 1);
  });

  it('find a free id and make ids from titles', () => {
    const taken = new Set(['my-lesson', 'my-lesson-2']);
    expect(freeId('my-lesson', (id) => taken.has(id))).toBe('my-lesson-3');
    expect(freeId('fresh', (id) => taken.has(id))).toBe('fresh');
    expect(slugOf('Quaternions: ½ the angle — Übung!')).toBe('quaternions-1-2-the-angle-ubung');
    expect(slugOf('!!!')).toBe('my-lesson');
    expect(slugOf('x'.repeat(60))).toHaveLength(40);
  });
});
