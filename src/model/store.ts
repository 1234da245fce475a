// One store, one playhead. State is immutable; every change goes through a named command.
// Commands that change the scene are undoable; the playhead, playback and view options are
// not part of the history. A gesture (a drag, a held key) is marked explicitly: between
// beginGesture and endGesture every scene change forms one undo step, whatever the clock
// says (the history does not depend on timing). The lesson session (./lessonSession.ts) is a
// slice beside the scene, outside the history. Listeners run after a change, never inside it:
// a listener that changes the store queues that change's notification until every listener
// has seen the first one, so all listeners see the states in the order they happened.
import { t } from '../i18n';
import { emptySession, type LessonSession } from './lessonSession';
import { defaultScene, keyRange, type Scene } from './scene';

/**
 * Work put off while a gesture is open (the address, the saved scene, the sharp frame) waits at
 * most this long after the gesture's last change: a press that moved nothing (a click on a
 * slider sends no change event) or a hand at rest leaves a gesture open without motion.
 */
export const GESTURE_REST_MS = 1000;

export type SphereMode = 'stereographic' | 'ball';

export interface ViewOptions {
  /** Show −q beside every quaternion in the S³ view (the double cover). */
  readonly antipodes: boolean;
  readonly sphereMode: SphereMode;
  readonly presenter: boolean;
}

export interface AppState {
  readonly scene: Scene;
  /** Playhead in seconds, always within the key range. */
  readonly time: number;
  readonly playing: boolean;
  readonly loop: boolean;
  /** Playback rate, 0.25× to 4×. */
  readonly speed: number;
  /** Index of the selected keyframe, or null. */
  readonly selected: number | null;
  readonly view: ViewOptions;
  /** A short message for the status line (announced politely), e.g. "Keyframe 2 deleted". */
  readonly notice: string;
  /** The open lesson and its task (not undoable). */
  readonly session: LessonSession;
}

export interface Change {
  /** What the command was, in words ("Delete keyframe 2"): shown in undo/redo titles. */
  readonly label: string;
}

/** Names an open gesture, so that ending a gesture that was already replaced is harmless. */
export type GestureId = number;

type Listener = (state: AppState, previous: AppState) => void;

const HISTORY_LIMIT = 200;

export const MIN_SPEED = 0.25;
export const MAX_SPEED = 4;

export function initialState(scene: Scene = defaultScene()): AppState {
  return Object.freeze({
    scene,
    time: keyRange(scene).start,
    playing: false,
    loop: true,
    speed: 1,
    selected: null,
    view: Object.freeze({ antipodes: false, sphereMode: 'stereographic', presenter: false }),
    notice: '',
    session: emptySession(),
  });
}

export function clampTime(scene: Scene, time: number): number {
  const { start, end } = keyRange(scene);
  return Math.min(end, Math.max(start, time));
}

export interface HistoryEntry {
  readonly scene: Scene;
  readonly label: string;
}

export class Store {
  private state: AppState;
  private readonly listeners = new Set<Listener>();
  private readonly past: HistoryEntry[] = [];
  private readonly future: HistoryEntry[] = [];
  /** The open gesture, and whether it has already recorded its undo step. */
  private gesture: { id: GestureId; recorded: boolean } | null = null;
  private nextGesture: GestureId = 1;
  /** Changes not yet announced, oldest first, and whether listeners are running now. */
  private readonly queue: [AppState, AppState][] = [];
  private notifying = false;

  constructor(state: AppState = initialState()) {
    this.state = state;
  }

  /** Back to `state` with an empty history, as a fresh page starts (window.gimbalLab.reset). */
  reset(state: AppState = initialState()): void {
    this.past.length = 0;
    this.future.length = 0;
    this.gesture = null;
    this.set(state);
  }

  get(): AppState {
    return this.state;
  }

  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Calls `listener` only when what `selector` picks from the state changes (by identity). */
  select<T>(selector: (state: AppState) => T, listener: (value: T, state: AppState) => void): () => void {
    let last = selector(this.state);
    return this.subscribe((state) => {
      const value = selector(state);
      if (Object.is(value, last)) return;
      last = value;
      listener(value, state);
    });
  }

  /** Replaces the scene as one undoable step. The playhead is clamped into the new key range. */
  commitScene(scene: Scene, change: Change, extra: Partial<Omit<AppState, 'scene'>> = {}): void {
    const before = this.state.scene;
    if (scene === before && Object.keys(extra).length === 0) return;
    if (scene !== before) {
      const merging = this.gesture?.recorded ?? false;
      if (!merging) {
        this.past.push({ scene: before, label: change.label });
        if (this.past.length > HISTORY_LIMIT) this.past.shift();
      }
      if (this.gesture) this.gesture.recorded = true;
      this.future.length = 0;
    }
    this.set({
      ...extra,
      scene,
      time: clampTime(scene, extra.time ?? this.state.time),
      selected: fixSelection(scene, extra.selected === undefined ? this.state.selected : extra.selected),
      notice: extra.notice ?? change.label,
    });
  }

  /**
   * Opens a gesture: the scene changes until endGesture form one undo step. A gesture still
   * open (a pointer that never came up) is closed first.
   */
  beginGesture(): GestureId {
    const id = this.nextGesture++;
    this.gesture = { id, recorded: false };
    return id;
  }

  /** Whether a gesture (a drag, a held key) is open: the picture is moving under the student's hand (see GESTURE_REST_MS). */
  get gestureOpen(): boolean {
    return this.gesture !== null;
  }

  /** Closes the gesture `id`; a no-op if another gesture (or none) is open. */
  endGesture(id: GestureId): void {
    if (this.gesture?.id === id) this.gesture = null;
  }

  /** Transient changes (playhead, playback, selection, view options): not in the history. */
  update(patch: Partial<Omit<AppState, 'scene'>>): void {
    const next = { ...patch };
    if (next.time !== undefined) next.time = clampTime(this.state.scene, next.time);
    if (next.speed !== undefined) next.speed = Math.min(MAX_SPEED, Math.max(MIN_SPEED, next.speed));
    if (next.selected !== undefined) next.selected = fixSelection(this.state.scene, next.selected);
    this.set(next);
  }

  /** The undo and redo steps, oldest first (handed over when the page reloads in another language). */
  steps(): { readonly past: readonly HistoryEntry[]; readonly future: readonly HistoryEntry[] } {
    return { past: [...this.past], future: [...this.future] };
  }

  /** Puts back the undo and redo steps `history` gave (at start-up, before anything changed). */
  restoreHistory(past: readonly HistoryEntry[], future: readonly HistoryEntry[]): void {
    this.past.splice(0, this.past.length, ...past.slice(-HISTORY_LIMIT));
    this.future.splice(0, this.future.length, ...future.slice(-HISTORY_LIMIT));
  }

  canUndo(): boolean {
    return this.past.length > 0;
  }

  canRedo(): boolean {
    return this.future.length > 0;
  }

  undoLabel(): string | undefined {
    return this.past[this.past.length - 1]?.label;
  }

  redoLabel(): string | undefined {
    return this.future[this.future.length - 1]?.label;
  }

  undo(): boolean {
    const entry = this.past.pop();
    if (!entry) return false;
    this.future.push({ scene: this.state.scene, label: entry.label });
    this.gesture = null;
    this.restore(entry.scene, t('history.undone', { label: entry.label }));
    return true;
  }

  redo(): boolean {
    const entry = this.future.pop();
    if (!entry) return false;
    this.past.push({ scene: this.state.scene, label: entry.label });
    this.gesture = null;
    this.restore(entry.scene, t('history.redone', { label: entry.label }));
    return true;
  }

  private restore(scene: Scene, notice: string): void {
    this.set({
      scene,
      time: clampTime(scene, this.state.time),
      selected: fixSelection(scene, this.state.selected),
      notice,
    });
  }

  private set(patch: Partial<AppState>): void {
    const previous = this.state;
    const next: AppState = Object.freeze({ ...previous, ...patch });
    if (shallowEqual(next, previous)) return;
    this.state = next;
    this.queue.push([next, previous]);
    if (this.notifying) return;
    this.notifying = true;
    try {
      for (let change = this.queue.shift(); change; change = this.queue.shift()) {
        for (const listener of [...this.listeners]) listener(change[0], change[1]);
      }
    } finally {
      this.notifying = false;
      this.queue.length = 0;
    }
  }
}

function fixSelection(scene: Scene, selected: number | null): number | null {
  if (selected === null) return null;
  return Number.isInteger(selected) && selected >= 0 && selected < scene.keyframes.length ? selected : null;
}

function shallowEqual(a: AppState, b: AppState): boolean {
  return (Object.keys(a) as (keyof AppState)[]).every((k) => Object.is(a[k], b[k]));
}
