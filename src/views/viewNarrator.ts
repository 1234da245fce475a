// A view in words on the page (the sentences are in src/text/viewText.ts): a hidden region
// that holds the view's short description, brought up to date once the state has settled —
// never while playing, so playback is not a flood of words — and a Describe button that
// shows (and says) the full description. Four views changing at once would be four
// paragraphs after every seek, so only one view speaks: the one the student last focused or
// touched (the rig at first) has its region polite, the others keep theirs current but
// silent (aria-live off; still read when a screen reader browses into the view). An alert
// (a pass near the lock) has a polite region of its own and is said at once, also while
// playing. The view calls update(state) whenever it may have changed; the words are
// rebuilt only after SETTLE_MS without a change, and changed only when they differ.
import { button, el, setText } from '../dom/el';
import type { AppState } from '../model/store';
import { t } from '../i18n';
import { isWithheld, type WithheldFact } from '../model/lessonSession';
import { describeWords, type ViewName } from '../text/viewText';

/** Quiet time (ms) after the last change before the view's words are read out. */
export const SETTLE_MS = 700;
/** While playing, an open full description follows the state at most this often (ms); it is not a live region. */
const PLAYING_REFRESH_MS = 1000;

export interface Narration {
  /** The short description, said when the state settles. */
  live(state: AppState): string;
  /** The full description, on demand. */
  full(state: AppState): string;
  /** Words to say at once, even while playing (a pass near the lock), or null. */
  alert?(state: AppState): string | null;
  /** Whether an open question holds the words back: then they change at once, not once settled. */
  held?(state: AppState): boolean;
}

/** What a view says while the open question asks for something its description would state. */
export const HELD_WORDS = t('view.heldWords');

/** The narration, or — while a lesson's open question asks for one of `holds` — the words that say it waits. */
export function withholding(narration: Narration, holds: readonly WithheldFact[]): Narration {
  const held = (state: AppState) => holds.some((fact) => isWithheld(state.session, fact));
  return {
    live: (state) => (held(state) ? HELD_WORDS : narration.live(state)),
    full: (state) => (held(state) ? HELD_WORDS : narration.full(state)),
    ...(narration.alert ? { alert: (state: AppState) => (held(state) ? null : narration.alert!(state)) } : {}),
    held,
  };
}

/** Space between the full description and a toolbar under it, and the least height it keeps, px. */
const TOOLBAR_GAP_PX = 6;
const MIN_PANEL_PX = 48;

let nextId = 0;
/** The narrator whose changes are spoken. */
let speaking: ViewNarrator | null = null;
/** Every narrator, and the one that spoke first (a fresh page's speaker). */
const narrators: ViewNarrator[] = [];
let firstSpeaker: ViewNarrator | null = null;

/** Who waits for every view's words to be written (window.gimbalLab.settled). */
const settleWaiters: (() => void)[] = [];
/** Whether some view's words wait for the state to settle. */
export const narrationPending = (): boolean => narrators.some((narrator) => narrator.pending);
/** Wakes the waiters once no view's words wait for the state to settle. */
function wakeWhenSettled(): void {
  if (!narrationPending()) for (const resolve of settleWaiters.splice(0)) resolve();
}

/**
 * Resolves once no view's words wait to be written: every settle timer that a change started has
 * fired (each view's words are then those of the state it last drew). For window.gimbalLab.settled.
 */
export function narrationSettled(): Promise<void> {
  if (!narrationPending()) return Promise.resolve();
  return new Promise((resolve) => settleWaiters.push(resolve));
}

/**
 * Writes at once every view's words that wait for the state to settle, as their settle timers
 * would (window.gimbalLab.settled({ wordsNow: true })).
 */
export function settleNarrationNow(): void {
  for (const narrator of narrators) narrator.settleNow();
}

/**
 * Every view's words as on a fresh page (window.gimbalLab.reset): full descriptions closed,
 * nothing pending, the first speaker speaking; the next update writes the words in place
 * without announcing them, as at start-up.
 */
export function resetNarrators(): void {
  for (const narrator of narrators) narrator.reset();
  firstSpeaker?.speakNow();
  wakeWhenSettled();
}

export class ViewNarrator {
  /** The Describe button; the view puts it in its toolbar or overlay. */
  readonly toggle: HTMLButtonElement;
  private readonly region = el('div', 'visually-hidden view-live');
  private readonly alertRegion: HTMLElement | null = null;
  private readonly panel = el('section', 'view-description');
  private readonly text = el('p', 'view-description-text');
  private latest: AppState | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private refreshed = 0;
  private said = '';

  /** Whether the words wait for the state to settle (a settle timer is running). */
  get pending(): boolean {
    return this.timer !== null;
  }

  private readonly narration: Narration;

  /** `holds`: what the view's words state, held back while a lesson's open question asks for it. */
  constructor(host: HTMLElement, view: ViewName, narration: Narration, holds: readonly WithheldFact[], speaksFirst = false) {
    this.narration = withholding(narration, holds);
    const words = describeWords(view);
    this.region.setAttribute('aria-live', 'off');
    this.region.setAttribute('aria-atomic', 'true');
    if (narration.alert) {
      this.alertRegion = el('div', 'visually-hidden view-alert');
      this.alertRegion.setAttribute('aria-live', 'polite');
      host.append(this.alertRegion);
    }
    if (speaksFirst || speaking === null) {
      this.speak();
      firstSpeaker = this;
    }
    narrators.push(this);
    // The view the student works in is the one that speaks (capture: toolbars stop pointer events).
    host.addEventListener('focusin', () => this.speak());
    host.addEventListener('pointerdown', () => this.speak(), { capture: true });
    const id = `view-description-${++nextId}`;
    this.panel.id = id;
    this.panel.hidden = true;
    this.panel.tabIndex = 0;
    this.panel.setAttribute('aria-label', words.region);
    this.panel.append(this.text);
    // Scrolling or selecting the words must not turn the view's camera.
    for (const type of ['pointerdown', 'wheel', 'dblclick'] as const) this.panel.addEventListener(type, (event) => event.stopPropagation());
    this.toggle = button(words.text, () => this.setOpen(this.panel.hidden !== false), { className: 'view-describe', label: words.label });
    this.toggle.setAttribute('aria-expanded', 'false');
    this.toggle.setAttribute('aria-controls', id);
    this.toggle.addEventListener('pointerdown', (event) => event.stopPropagation());
    host.append(this.region, this.panel);
  }

  /** The state may have changed: schedule the words (or, while playing, only the alerts). */
  update(state: AppState): void {
    if (state === this.latest) return;
    const first = this.latest === null;
    this.latest = state;
    const alert = this.narration.alert?.(state) ?? null;
    if (alert && this.alertRegion) setText(this.alertRegion, alert);
    if (first) {
      // The words that are true at start-up, in place without being announced as a change.
      this.said = this.narration.live(state);
      this.region.textContent = this.said;
      return;
    }
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    // A question just opened (or its numbers were just put in): words written for the state
    // before must not stay on show until the next settle, so the held words come at once.
    if (this.narration.held?.(state)) {
      this.settle();
      return;
    }
    if (state.playing) {
      wakeWhenSettled();
      this.refreshWhilePlaying();
      return;
    }
    this.timer = setTimeout(() => this.settle(), SETTLE_MS);
  }

  /** Something the words depend on changed outside the state (the stage's layout): say them again once settled. */
  refresh(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = this.latest?.playing ? null : setTimeout(() => this.settle(), SETTLE_MS);
    wakeWhenSettled();
  }

  /** The words now, if they wait for the state to settle (what the settle timer does when it fires). */
  settleNow(): void {
    if (this.timer === null) return;
    clearTimeout(this.timer);
    this.settle();
  }

  private settle(): void {
    this.timer = null;
    this.writeSettled();
    wakeWhenSettled();
  }

  private writeSettled(): void {
    const state = this.latest;
    if (!state) return;
    const text = this.narration.live(state);
    if (text !== this.said) this.say(text);
    if (this.panel.hidden) return;
    setText(this.text, this.narration.full(state));
    this.fitAboveToolbar();
  }

  private refreshWhilePlaying(): void {
    const now = performance.now();
    if (this.panel.hidden || !this.latest || now - this.refreshed < PLAYING_REFRESH_MS) return;
    this.refreshed = now;
    setText(this.text, this.narration.full(this.latest));
  }

  /** With the button in a toolbar at the foot of the view, the words end above it, so the toolbar stays usable. */
  private fitAboveToolbar(): void {
    const bar = this.toggle.closest('.view-toolbar');
    if (!bar) return;
    const room = bar.getBoundingClientRect().top - this.panel.getBoundingClientRect().top - TOOLBAR_GAP_PX;
    this.panel.style.maxHeight = `${Math.max(MIN_PANEL_PX, Math.floor(room))}px`;
  }

  reset(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    this.latest = null;
    this.refreshed = 0;
    if (this.alertRegion) this.alertRegion.textContent = '';
    this.panel.hidden = true;
    this.panel.style.maxHeight = '';
    this.toggle.setAttribute('aria-expanded', 'false');
  }

  speakNow(): void {
    this.speak();
  }

  /** Makes this view the one whose changes are spoken. */
  private speak(): void {
    if (speaking === this) return;
    speaking?.region.setAttribute('aria-live', 'off');
    speaking = this;
    this.region.setAttribute('aria-live', 'polite');
  }

  private say(text: string): void {
    this.said = text;
    setText(this.region, text);
  }

  private setOpen(open: boolean): void {
    this.panel.hidden = !open;
    this.toggle.setAttribute('aria-expanded', String(open));
    if (!open || !this.latest) return;
    const full = this.narration.full(this.latest);
    setText(this.text, full);
    this.fitAboveToolbar();
    // Said once when asked for, so a student need not move to the words to hear them.
    this.speak();
    this.say(full);
  }
}
