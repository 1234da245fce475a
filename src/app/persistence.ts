// The student's work survives a reload: the scene and playhead are saved to local storage
// (a versioned record, written at most every SAVE_DELAY_MS) and restored at start-up when
// the URL carries no scene of its own. Old, corrupt or foreign records are ignored.
import { sceneToInput } from '../model/sceneInput';
import type { Store } from '../model/store';
import { localStore, readItem, writeItem } from './storage';

export const STORAGE_KEY = 'gimbal-lab:scene';
/** Bump when the record's shape changes; older records are then ignored, not misread. */
export const STORAGE_VERSION = 1;
/** Saving is deferred so a drag writes once, not sixty times a second. */
const SAVE_DELAY_MS = 400;

/** The saved scene (setScene input, still to be validated), or null when there is none usable. Never throws. */
export function loadSavedScene(storage: Storage | null = localStore()): unknown {
  try {
    const text = readItem(storage, STORAGE_KEY);
    if (!text) return null;
    const record: unknown = JSON.parse(text);
    if (typeof record !== 'object' || record === null) return null;
    const { version, scene } = record as { version?: unknown; scene?: unknown };
    return version === STORAGE_VERSION && typeof scene === 'object' && scene !== null ? scene : null;
  } catch {
    return null;
  }
}

export function startSaving(store: Store, storage: Storage | null = localStore(), target: EventTarget = window): void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  const save = () => {
    timer = null;
    const { scene, time } = store.get();
    // Full or unavailable storage: the URL hash still holds the scene.
    writeItem(storage, STORAGE_KEY, JSON.stringify({ version: STORAGE_VERSION, scene: sceneToInput(scene, time) }));
  };
  store.subscribe((state, previous) => {
    if (state.scene === previous.scene && (state.playing || state.time === previous.time)) return;
    if (timer === null) timer = setTimeout(save, SAVE_DELAY_MS);
  });
  target.addEventListener('pagehide', () => {
    if (timer !== null) {
      clearTimeout(timer);
      save();
    }
  });
}
