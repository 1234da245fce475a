// Keeps the page's address in step with the scene: opens the scene a link carries at
// start-up (or when a link is pasted into this tab), then writes every change into the hash
// with history.replaceState (no history entries), at most every HASH_UPDATE_MS. The hash's
// format is src/model/urlState.ts.
import type { Commands } from '../model/commands';
import { defaultScene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { encodeScene, sceneFromHash } from '../model/urlState';

/** The hash follows changes at most this often, so playback does not flood the history API. */
export const HASH_UPDATE_MS = 250;

export interface UrlSync {
  /** The link to the current scene, as it would be shared. */
  link(): string;
}

/**
 * Opens the scene in the page's hash (if any), then keeps the hash current with
 * history.replaceState (no history entries); `onBadLink` is told when a hash cannot be read.
 */
export function mountUrlSync(store: Store, commands: Commands, onBadLink: (message: string) => void): UrlSync {
  const hashOf = (state: AppState) => `#${encodeScene(state.scene, state.time)}`;
  let written = '';

  const write = () => {
    const hash = hashOf(store.get());
    if (hash === written && location.hash === hash) return;
    written = hash;
    history.replaceState(history.state, '', hash);
  };

  /** At start-up the store already holds the default scene; later, a bad link resets to it. */
  const open = (hash: string, atStart: boolean) => {
    if (hash === '' || hash === '#') return;
    // A plain fragment such as the skip link's #side names an element, not a scene.
    if (document.getElementById(hash.slice(1)) !== null) return;
    // A reload: the saved scene (model/persistence.ts) is already this one; no new undo step.
    if (hash === hashOf(store.get())) return;
    const result = sceneFromHash(hash);
    if (result.ok) {
      commands.replaceScene(result.scene, 'Open shared link', { time: result.time, playing: false });
      return;
    }
    if (!atStart) commands.replaceScene(defaultScene(), 'Open the default scene', { playing: false });
    onBadLink(`This link could not be opened (${result.error}), so the default scene is shown instead.`);
  };

  open(location.hash, true);
  write();

  let timer: ReturnType<typeof setTimeout> | null = null;
  let lastWrite = 0;
  store.subscribe((state, previous) => {
    if (state.scene === previous.scene && state.time === previous.time) return;
    if (timer !== null) return;
    const wait = Math.max(0, lastWrite + HASH_UPDATE_MS - Date.now());
    timer = setTimeout(() => {
      timer = null;
      lastWrite = Date.now();
      write();
    }, wait);
  });

  window.addEventListener('hashchange', () => {
    // Our own writes use replaceState (no event); this is a link pasted or typed in this tab.
    if (location.hash === hashOf(store.get())) return;
    open(location.hash, false);
    write();
  });

  return { link: () => `${location.href.split('#')[0]}${hashOf(store.get())}` };
}
