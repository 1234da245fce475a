import { describe, expect, it, vi } from 'vitest';
import { loadSavedScene, startSaving, STORAGE_KEY, STORAGE_VERSION } from '../../../src/app/persistence';
import { sceneToInput } from '../../../src/model/sceneInput';
import { GESTURE_REST_MS, initialState, Store } from '../../../src/model/store';
import { sceneOf } from '../scenes';

/** An in-memory Storage; `refuse` makes writes throw as a full or locked storage does. */
function memoryStorage(refuse = false): Storage {
  const data = new Map<string, string>();
  return {
    get length() { return data.size; },
    clear: () => data.clear(),
    getItem: (key) => data.get(key) ?? null,
    key: (i) => [...data.keys()][i] ?? null,
    removeItem: (key) => void data.delete(key),
    setItem: (key, value) => {
      if (refuse) throw new DOMException('full', 'QuotaExceededError');
      data.set(key, String(value));
    },
  };
}

describe('the saved scene', () => {
  const scene = sceneOf([[0, [0, 0, 0]], [2, [90, 60, 0]]]);

  it('is written shortly after a change (once for a burst) and read back as setScene input', () => {
    vi.useFakeTimers();
    const storage = memoryStorage();
    const store = new Store(initialState(scene));
    startSaving(store, storage, new EventTarget());
    store.update({ time: 0.5 });
    store.update({ time: 0.75 });
    expect(storage.getItem(STORAGE_KEY)).toBeNull();
    vi.advanceTimersByTime(1000);
    expect(loadSavedScene(storage)).toEqual({ ...sceneToInput(scene, 0.75), lesson: '', seed: 0 });
    vi.useRealTimers();
  });

  it('waits while a gesture moves the scene, and is written once it ends or rests', () => {
    vi.useFakeTimers();
    const storage = memoryStorage();
    const store = new Store(initialState(scene));
    startSaving(store, storage, new EventTarget());
    const gesture = store.beginGesture();
    for (let step = 1; step <= 10; step++) {
      store.update({ time: step / 10 });
      vi.advanceTimersByTime(200);
    }
    expect(storage.getItem(STORAGE_KEY)).toBeNull();
    store.endGesture(gesture);
    vi.advanceTimersByTime(1000);
    expect(loadSavedScene(storage)).toMatchObject({ time: 1 });
    // A gesture left open with nothing moving (a press that changed nothing) does not hold the save back for long.
    store.beginGesture();
    store.update({ time: 1.5 });
    vi.advanceTimersByTime(GESTURE_REST_MS + 1000);
    expect(loadSavedScene(storage)).toMatchObject({ time: 1.5 });
    vi.useRealTimers();
  });

  it('is written at once when the page is hidden', () => {
    const storage = memoryStorage();
    const target = new EventTarget();
    const store = new Store(initialState(scene));
    startSaving(store, storage, target);
    store.update({ time: 1 });
    target.dispatchEvent(new Event('pagehide'));
    expect(loadSavedScene(storage)).toMatchObject({ time: 1 });
  });

  it('ignores missing, corrupt, foreign and old records, and survives a storage that refuses', () => {
    const storage = memoryStorage();
    expect(loadSavedScene(storage)).toBeNull();
    expect(loadSavedScene(null)).toBeNull();
    for (const text of ['{', 'null', '[]', '{"version":0,"scene":{}}', `{"version":${STORAGE_VERSION},"scene":3}`]) {
      storage.setItem(STORAGE_KEY, text);
      expect(loadSavedScene(storage)).toBeNull();
    }
    const store = new Store(initialState(scene));
    const target = new EventTarget();
    startSaving(store, memoryStorage(true), target);
    store.update({ time: 1 });
    expect(() => target.dispatchEvent(new Event('pagehide'))).not.toThrow();
  });
});
