// Switching language (the choice at start-up is src/app/locale.ts) reloads the page, so every
// string is drawn anew in the new language, and hands the scene, its undo history, the lesson
// session and the panel on show over to the new page (session storage), so nothing is lost;
// a part of the page with work of its own (the lesson editor) hands it over too (handoffPart).
import { getLocale, isLocale, type Locale } from '../i18n';
import { LANGUAGE_KEY } from './locale';
import { emptySession, type LessonSession } from '../model/lessonSession';
import { applySceneInput, sceneToInput } from '../model/sceneInput';
import { defaultScene, type Scene } from '../model/scene';
import type { AppState, HistoryEntry, Store } from '../model/store';
import { stateHash } from '../model/urlState';
import { localStore, readItem, writeItem } from './storage';

export const HANDOFF_KEY = 'gimbal-lab:language-handoff';

function sessionStore(): Storage | null {
  try {
    return typeof sessionStorage === 'undefined' ? null : sessionStorage;
  } catch {
    return null;
  }
}

type SceneRecord = ReturnType<typeof sceneToInput>;
interface Handoff {
  readonly state: Omit<AppState, 'scene' | 'session' | 'notice'> & { readonly scene: SceneRecord };
  readonly session: Omit<LessonSession, 'myScene' | 'lessonScene'> & { readonly myScene: SceneRecord | null; readonly lessonScene: SceneRecord | null };
  readonly past: readonly { scene: SceneRecord; label: string }[];
  readonly future: readonly { scene: SceneRecord; label: string }[];
  readonly tab: string;
}

/** The parts handed over besides the state: each one's storage key and what it gives at the switch. */
const parts = new Map<string, () => unknown>();

/**
 * A part of the page that a language switch hands over under its own name (the lesson editor's
 * draft, as typed): `give` is asked at the switch (null: nothing to hand over), and `take`, on
 * the new page, returns what it gave once (then forgets it), or null.
 */
export function handoffPart(name: string): { give(part: () => unknown): void; take(): unknown } {
  const key = `${HANDOFF_KEY}:${name}`;
  return {
    give: (part) => void parts.set(key, part),
    take: () => {
      const storage = sessionStore();
      const text = readItem(storage, key);
      if (text === null) return null;
      try {
        storage?.removeItem(key);
        return JSON.parse(text) as unknown;
      } catch {
        return null;
      }
    },
  };
}

const record = (scene: Scene): SceneRecord => sceneToInput(scene, 0);
const sceneOf = (input: unknown): Scene => applySceneInput(input, defaultScene(), 0).scene;
const entries = (list: readonly { scene: SceneRecord; label: string }[]): HistoryEntry[] =>
  list.map((e) => ({ scene: sceneOf(e.scene), label: String(e.label) }));

/**
 * Remembers `locale`, puts it in the link, hands the state over and reloads the page in it.
 * `tab` is the side panel on show, opened again after the reload.
 */
export function switchLocale(locale: Locale, store: Store, tab: string): void {
  if (!isLocale(locale) || locale === getLocale()) return;
  writeItem(localStore(), LANGUAGE_KEY, locale);
  const { scene, session, notice: _notice, ...rest } = store.get();
  const { past, future } = store.steps();
  const handoff: Handoff = {
    state: { ...rest, playing: false, scene: record(scene) },
    session: { ...session, myScene: session.myScene && record(session.myScene), lessonScene: session.lessonScene && record(session.lessonScene) },
    past: past.map((e) => ({ scene: record(e.scene), label: e.label })),
    future: future.map((e) => ({ scene: record(e.scene), label: e.label })),
    tab,
  };
  writeItem(sessionStore(), HANDOFF_KEY, JSON.stringify(handoff));
  for (const [key, part] of parts) {
    const given = part();
    if (given !== null && given !== undefined) writeItem(sessionStore(), key, JSON.stringify(given));
  }
  // The hash of the state on show, not the address bar's: that is written a moment after each change,
  // and a stale one (a key added just before the switch) would open over the handed-over scene.
  history.replaceState(history.state, '', `#${stateHash(store.get(), locale)}`);
  location.reload();
}

/**
 * The state a language switch handed over (read once, then forgotten), or null: the scene,
 * playhead, view options, the lesson session, the undo history and the tab on show.
 */
export function takeHandoff(): { state: AppState; past: HistoryEntry[]; future: HistoryEntry[]; tab: string } | null {
  const storage = sessionStore();
  const text = readItem(storage, HANDOFF_KEY);
  if (text === null) return null;
  try {
    storage?.removeItem(HANDOFF_KEY);
    const handoff = JSON.parse(text) as Handoff;
    const session: LessonSession = {
      ...emptySession(),
      ...handoff.session,
      // "Answer, then press Check" was said in the old language; the task card says nothing until a verdict.
      ...(handoff.session.verdict === 'none' ? { feedback: '' } : {}),
      myScene: handoff.session.myScene && sceneOf(handoff.session.myScene),
      lessonScene: handoff.session.lessonScene && sceneOf(handoff.session.lessonScene),
    };
    const state: AppState = Object.freeze({ ...handoff.state, scene: sceneOf(handoff.state.scene), notice: '', session });
    return { state, past: entries(handoff.past), future: entries(handoff.future), tab: String(handoff.tab) };
  } catch {
    return null;
  }
}
