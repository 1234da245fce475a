// @vitest-environment happy-dom
// The lessons kept in this browser are not compiled at start-up: mounting the authoring reads
// only the record, and each kept lesson is compiled when the library is first asked for it
// (once), so start-up does not grow with how many lessons a teacher keeps; a broken one is
// still refused, and compiled at most once.
import { describe, expect, it, vi } from 'vitest';
import { TEMPLATE_FILES } from '../../../src/lessons/templateLibrary';
import { serializeSavedLessons, type SavedLesson } from '../../../src/lessons/authoring/savedLessons';
import { createCommands } from '../../../src/model/commands';
import { initialState, Store } from '../../../src/model/store';

const parses = vi.hoisted(() => ({ count: 0 }));
vi.mock('../../../src/lessons/authoring/documents', async (importOriginal) => {
  const actual = await importOriginal<typeof import('../../../src/lessons/authoring/documents')>();
  return { ...actual, parseDocument: (text: string, file: string) => (parses.count++, actual.parseDocument(text, file)) };
});

const { mountAuthoring } = await import('../../../src/ui/authoring/authoring');
const { clearGuestLessons, findLesson, setGuestSource } = await import('../../../src/lessons/library');

function kept(count: number): SavedLesson[] {
  const text = TEMPLATE_FILES.find((f) => f.id === 'lock-combination')!.text;
  const lessons: SavedLesson[] = Array.from({ length: count }, (_, i) => ({
    id: `kept-${i}`, title: `Kept ${i}`, text: text.replace(/^id: .*$/m, `id: kept-${i}`), origin: 'mine', savedAt: 1000 + i,
  }));
  lessons.push({ id: 'broken', title: 'Broken', text: '---\nid: broken\ntitle: 5\n---\nText\n', origin: 'mine', savedAt: 1 });
  return lessons;
}

describe('the kept lessons', () => {
  it('are not compiled at start-up, each is compiled when first looked up, and a broken one is refused', () => {
    clearGuestLessons();
    const record = serializeSavedLessons(kept(60));
    const store = new Store(initialState());
    parses.count = 0;
    mountAuthoring({ store, commands: createCommands(store), panel: document.createElement('div'), storage: { read: () => record, write: () => true, forget: () => undefined }, linkAtStart: null });
    expect(parses.count).toBe(0);
    const lesson = findLesson('kept-7');
    expect(lesson?.title).toBe('Which combination survives a lock');
    expect(parses.count).toBe(1);
    expect(findLesson('kept-7')).toBe(lesson);
    expect(findLesson('broken')).toBeUndefined();
    expect(findLesson('broken')).toBeUndefined();
    expect(findLesson('not-kept')).toBeUndefined();
    // The broken one was tried once; the one that is not kept was never parsed.
    expect(parses.count).toBe(2);
    setGuestSource(null);
    clearGuestLessons();
  });
});
