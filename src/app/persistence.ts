// The student's work survives a reload: the scene and playhead are saved to local storage
// (a versioned record, written at most every SAVE_DELAY_MS) and restored at start-up when
// the URL carries no scene of its own. Old, corrupt or foreign records are ignored.
import { sceneToInput } from '../model/sceneInput';
import { GESTURE_REST_MS, type Store } from '../model/store';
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

/** Forgets the saved scene (window.gimbalLab.reset). */
export function forgetSavedScene(storage: Storage | null = localStore()): void {
  try {
    storage?.removeItem(STORAGE_KEY);
  } catch {
    // Unavailable storage holds nothing to forget.
  }
}

export interface Saving {
  /** Forgets the saved scene, and does not save the change that comes next (a reset's). */
  forget(): void;
}

export function startSaving(store: Store, storage: Storage | null = localStore(), target: EventTarget = window): Saving {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let skipNext = false;
  let lastChange = 0;
  const save = () => {
    timer = null;
    // Not in the middle of a drag or a held key (writing storage costs a frame's worth of time
    // there): once it has ended or rested (GESTURE_REST_MS). A page left mid-gesture still saves (pagehide).
    if (store.gestureOpen && Date.now() - lastChange < GESTURE_REST_MS) {
      timer = setTimeout(save, SAVE_DELAY_MS);
      return;
    }
    write();
  };
  const write = () => {
    const { scene, time, session } = store.get();
    // The open lesson and its question's seed come back too (a reload never asks an answered question).
    const saved = { ...sceneToInput(scene, time), lesson: session.lesson, seed: session.linkSeed };
    // Full or unavailable storage: the URL hash still holds the scene.
    writeItem(storage, STORAGE_KEY, JSON.stringify({ version: STORAGE_VERSION, scene: saved }));
  };
  store.subscribe((state, previous) => {
    const lessonMoved = state.session.lesson !== previous.session.lesson || state.session.linkSeed !== previous.session.linkSeed;
    if (!lessonMoved && state.scene === previous.scene && (state.playing || state.time === previous.time)) return;
    if (skipNext) {
      skipNext = false;
      return;
    }
    lastChange = Date.now();
    if (timer === null) timer = setTimeout(save, SAVE_DELAY_MS);
  });
  target.addEventListener('pagehide', () => {
    if (timer !== null) {
      clearTimeout(timer);
      timer = null;
      write();
    }
  });
  return {
    forget() {
      if (timer !== null) clearTimeout(timer);
      timer = null;
      skipNext = true;
      forgetSavedScene(storage);
    },
  };
}
