// Keeps the page's address in step with the scene: opens the scene a link carries at
// start-up (or when a link is pasted into this tab), then writes every change into the hash
// with history.replaceState (no history entries), at most every HASH_UPDATE_MS, in a moment
// between frames, and not during a gesture (a drag writes once it ends). The hash's
// format is src/model/urlState.ts.
import type { Commands } from '../model/commands';
import { GESTURE_REST_MS, type AppState, type Store } from '../model/store';
import { getLocale, isLocale, t, type Locale } from '../i18n';
import { langFromHash, sceneFromHash, stateHash, withLang } from '../model/urlState';

/** The hash follows changes at most this often, so playback does not flood the history API. */
export const HASH_UPDATE_MS = 250;

export interface UrlSync {
  /** The link to the current scene, as it would be shared. */
  link(): string;
  /** Writes the current scene's hash now, dropping a held bad link and a pending write (window.gimbalLab.reset). */
  reset(): void;
}

export interface UrlSyncOptions {
  /** Told, in plain words, when a link cannot be opened or was opened with something left out. */
  readonly onNotice: (message: string) => void;
  /** Hashes another part of the app opens (a lesson link): left alone here. */
  readonly opensElsewhere?: (hash: string) => boolean;
  /** A link pasted into this tab asks for another language the app speaks. */
  readonly onLanguage?: (locale: Locale) => void;
}

/**
 * Opens the scene in the page's hash (if any), then keeps the hash current with
 * history.replaceState (no history entries). A link that cannot be opened stays in the
 * address bar, untouched, until the student changes the scene, so it can be read and mended.
 */
export function mountUrlSync(store: Store, commands: Commands, { onNotice, opensElsewhere, onLanguage }: UrlSyncOptions): UrlSync {
  const hashOf = (state: AppState) => `#${stateHash(state, getLocale())}`;
  let written = '';
  /** The address as it read right after that write (the browser may spell the hash its own way). */
  let writtenAs = '';
  /** A bad link is in the address bar: leave it there until the scene changes. */
  let holding = false;

  const write = () => {
    if (holding) return;
    const hash = hashOf(store.get());
    if (hash === written && location.hash === hash) return;
    written = hash;
    history.replaceState(history.state, '', hash);
    writtenAs = location.hash;
  };

  /** A hash this module opens: not empty, not a plain fragment such as the skip link's #side (an element), not a lesson link. */
  const namesScene = (hash: string) =>
    hash !== '' && hash !== '#' && document.getElementById(hash.slice(1)) === null && !opensElsewhere?.(hash);

  /** At start-up the store already holds the saved or default scene; a bad link keeps the scene on show. */
  const open = (hash: string, atStart: boolean) => {
    if (!namesScene(hash)) return;
    // A reload: the saved scene (app/persistence.ts) is already this one; no new undo step.
    if (withLang(hash, getLocale()) === hashOf(store.get())) return;
    const result = sceneFromHash(hash);
    if (result.ok) {
      commands.replaceScene(result.scene, t('link.openLabel'), { time: result.time, playing: false }, result.session);
      if (result.warnings.length > 0) onNotice(t('link.openedBut', { warnings: result.warnings.join(t('link.warningJoin')) }));
      return;
    }
    holding = true;
    onNotice(t('link.notOpened', { error: result.error, atStart: atStart ? 'yes' : 'no' }));
  };

  /** The address of the last hashchange this tab handled (a lesson link is handled elsewhere, and then written over). */
  let handled = '';
  /**
   * The address holds a link this tab did not write and whose hashchange has not come yet (and no
   * bad link is being held): a scene link, or a lesson link, which the write must not put the old
   * scene over before the lessons see it.
   */
  const pasted = () =>
    writtenAs !== '' && location.hash !== writtenAs && location.hash !== handled && !holding && (namesScene(location.hash) || opensElsewhere?.(location.hash) === true);

  open(location.hash, true);
  write();

  let timer: ReturnType<typeof setTimeout> | null = null;
  let idle: number | null = null;
  let lastWrite = 0;
  let lastChange = 0;
  // The write itself (history.replaceState) is slow in some browsers: it waits for a moment
  // between frames (at most HASH_UPDATE_MS more), so a drag's or playback's frames come first.
  const whenIdle = (run: () => void): number | null =>
    typeof requestIdleCallback === 'function' ? requestIdleCallback(run, { timeout: HASH_UPDATE_MS }) : (run(), null);
  store.subscribe((state, previous) => {
    const lessonMoved = state.session.lesson !== previous.session.lesson || state.session.linkSeed !== previous.session.linkSeed;
    if (!lessonMoved && state.scene === previous.scene && state.time === previous.time) return;
    holding = false;
    // A lesson opened, left or asking a new question is written at once, so a reload right after
    // comes back to it; a drag's steps and playback wait (below). A link pasted and not yet opened
    // is left for its hashchange.
    if (lessonMoved && !pasted()) {
      if (timer !== null) clearTimeout(timer);
      if (idle !== null) cancelIdleCallback(idle);
      timer = idle = null;
      lastWrite = Date.now();
      write();
      return;
    }
    lastChange = Date.now();
    if (timer !== null || idle !== null) return;
    later(Math.max(0, lastWrite + HASH_UPDATE_MS - Date.now()));
  });

  /**
   * The write, `wait` ms from now. Not while a gesture (a drag, a held key) is moving: the
   * address follows once the hand lets go (or rests, GESTURE_REST_MS). (Writing the address costs more than a frame in some
   * browsers — history.replaceState; Chromium also asks for the page's icon again, which is why it is in index.html.)
   */
  function later(wait: number): void {
    timer = setTimeout(() => {
      timer = null;
      if (store.gestureOpen && Date.now() - lastChange < GESTURE_REST_MS) {
        later(HASH_UPDATE_MS);
        return;
      }
      idle = whenIdle(() => {
        idle = null;
        lastWrite = Date.now();
        // A link pasted into this tab since the last write, its hashchange not handled yet: that
        // event opens it (and writes); writing now would put the old scene over the link.
        if (pasted()) return;
        write();
      });
    }, wait);
  }

  window.addEventListener('hashchange', () => {
    handled = location.hash;
    // Our own writes use replaceState (no event); this is a link pasted or typed in this tab.
    if (location.hash === hashOf(store.get())) return;
    // A lesson link stays in the address bar until the lesson it opens changes the scene.
    if (opensElsewhere?.(location.hash)) return;
    const lang = langFromHash(location.hash);
    open(location.hash, false);
    write();
    if (isLocale(lang) && lang !== getLocale()) onLanguage?.(lang);
  });

  return {
    link: () => `${location.href.split('#')[0]}${hashOf(store.get())}`,
    reset() {
      if (timer !== null) clearTimeout(timer);
      if (idle !== null) cancelIdleCallback(idle);
      timer = null;
      idle = null;
      holding = false;
      write();
    },
  };
}
