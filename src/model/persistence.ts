// The student's work survives a reload: the scene and playhead are saved to local storage
// (a versioned record, written at most every SAVE_DELAY_MS) and restored at start-up when
// the URL carries no scene of its own. Old, corrupt or foreign records are ignored.
import type { Scene } from './scene';
import type { SceneInput } from './sceneInput';
import type { Store } from './store';

export const STORAGE_KEY = 'gimbal-lab:scene';
/** Bump when the record's shape changes; older records are then ignored, not misread. */
export const STORAGE_VERSION = 1;
/** Saving is deferred so a drag writes once, not sixty times a second. */
const SAVE_DELAY_MS = 400;

/** The scene as plain data accepted by setScene (euler and q both kept, so nothing is lost). */
export function sceneToInput(scene: Scene, time: number): Required<SceneInput> {
  return {
    order: scene.order,
    frame: scene.frame,
    compare: [scene.compare[0], scene.compare[1]],
    slerpPath: scene.slerpPath,
    lesson: scene.lesson,
    seed: scene.seed,
    time,
    keyframes: scene.keyframes.map((k) => ({
      time: k.time,
      euler: [k.euler[0], k.euler[1], k.euler[2]],
      q: { w: k.q.w, x: k.q.x, y: k.q.y, z: k.q.z },
    })),
  };
}

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null; // storage switched off, or a sandboxed frame
  }
}

/** The saved scene, or null when there is none or it cannot be used. Never throws. */
export function loadSavedScene(): unknown {
  try {
    const text = storage()?.getItem(STORAGE_KEY);
    if (!text) return null;
    const record: unknown = JSON.parse(text);
    if (typeof record !== 'object' || record === null) return null;
    const { version, scene } = record as { version?: unknown; scene?: unknown };
    return version === STORAGE_VERSION && typeof scene === 'object' && scene !== null ? scene : null;
  } catch {
    return null;
  }
}

export function startSaving(store: Store): void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  const save = () => {
    timer = null;
    const { scene, time } = store.get();
    try {
      storage()?.setItem(STORAGE_KEY, JSON.stringify({ version: STORAGE_VERSION, scene: sceneToInput(scene, time) }));
    } catch {
      /* full or unavailable storage: the URL hash still holds the scene */
    }
  };
  store.subscribe((state, previous) => {
    if (state.scene === previous.scene && (state.playing || state.time === previous.time)) return;
    if (timer === null) timer = setTimeout(save, SAVE_DELAY_MS);
  });
  window.addEventListener('pagehide', () => {
    if (timer !== null) {
      clearTimeout(timer);
      save();
    }
  });
}
