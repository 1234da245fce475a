// The Check panel: the concept check before the lessons (skippable) and after
// them, one item at a time with no verdict until the end; then the results; and the teacher's
// class view. The state lives in local storage under a versioned key; the pure logic is
// src/check. main.ts loads this chunk after start-up and mounts it when the tab is first shown.
import { t } from '../../i18n';
import { button, el, setText } from '../../dom/el';
import { ITEMS, ITEM_COUNT, shuffledOptions } from '../../check/items';
import {
  INITIAL_CHECK, answer, cancel, finish, goTo, parseState, setName, skipBefore, snapshot, start, stateJson,
  type CheckPhase, type CheckSnapshot, type CheckState, type InProgress,
} from '../../check/session';
import { freshSeed, seededRandom } from '../../lessons/random';
import { classView } from './classView';
import { itemView } from './itemView';
import { resultsView } from './results';
import './check.css';

export const CHECK_STORAGE_KEY = 'gimbal-lab.check.v1';
/** The class on <html> while a check runs: the views, the timeline and the other panels wait. */
export const CHECK_RUNNING_CLASS = 'check-running';

export interface ConceptCheckDeps {
  /** Opens a lesson (from "Lessons to revisit"). */
  openLesson(id: string): void;
  /** Local storage, or null when there is none (the check then lives for this visit only). */
  storage?: Storage | null;
}

export interface ConceptCheck {
  /** Builds the check's panel into `panel`; returns what takes it down again. */
  mount(panel: HTMLElement): () => void;
  /** What window.gimbalLab.getState().check reports. */
  snapshot(): CheckSnapshot;
  /** Forgets every check and the class view, and clears the stored state (a fresh page's check). */
  reset(): void;
}

function defaultStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

function read(storage: Storage | null): CheckState {
  try {
    return parseState(storage?.getItem(CHECK_STORAGE_KEY) ?? null);
  } catch {
    return parseState(null);
  }
}

/** The option order of slot `slot` in an attempt: fixed by the attempt's seed, so a reload keeps it. */
const optionsFor = (current: InProgress, slot: number) =>
  shuffledOptions(ITEMS[current.form][slot]!, seededRandom((current.seed ^ Math.imul(slot + 1, 0x9e3779b1)) >>> 0));

const PHASE_NAME: Record<CheckPhase, string> = {
  get before() {
    return t('check.before');
  },
  get after() {
    return t('check.after');
  },
};

/** The check's state, its storage and its panel; the panel is built on first show. */
class CheckPanel implements ConceptCheck {
  private state: CheckState;
  private main: HTMLElement | null = null;
  private classBox: HTMLElement | null = null;

  constructor(private readonly deps: ConceptCheckDeps, private readonly storage: Storage | null) {
    this.state = read(storage);
  }

  mount(panel: HTMLElement): () => void {
    const title = el('h2', 'panel-title', t('check.title'));
    const main = el('div', 'check-main');
    const classBox = classView().element;
    this.main = main;
    this.classBox = classBox;
    panel.append(title, main, classBox);
    this.render('none');
    return () => {
      title.remove();
      main.remove();
      this.classBox?.remove();
      this.main = null;
      this.classBox = null;
      document.documentElement.classList.remove(CHECK_RUNNING_CLASS);
    };
  }

  reset(): void {
    this.state = INITIAL_CHECK;
    try {
      this.storage?.removeItem(CHECK_STORAGE_KEY);
    } catch {
      // Storage refused: the fresh state still holds for this visit.
    }
    const fresh = classView().element;
    this.classBox?.replaceWith(fresh);
    if (this.classBox) this.classBox = fresh;
    this.render('none');
  }

  snapshot(): CheckSnapshot {
    return snapshot(this.state);
  }

  private save(): void {
    try {
      this.storage?.setItem(CHECK_STORAGE_KEY, stateJson(this.state));
    } catch {
      // Full or refused storage: the check goes on in memory for this visit.
    }
  }

  private update(next: CheckState, focus: 'item' | 'results' | 'none' = 'none'): void {
    this.state = next;
    this.save();
    this.render(focus);
  }

  private render(focus: 'item' | 'results' | 'none'): void {
    const main = this.main;
    if (!main) return;
    const current = this.state.current;
    // While a check runs the lab waits (check.css): nothing on screen can be set up to answer an item.
    document.documentElement.classList.toggle(CHECK_RUNNING_CLASS, current !== null);
    if (current) {
      const view = this.takingView(current);
      main.replaceChildren(view.element);
      if (focus === 'item') view.focus();
    } else {
      main.replaceChildren(...this.homeView());
      if (focus === 'results') main.querySelector<HTMLElement>('.check-results h3')?.focus();
    }
  }

  /** One item of the check in progress, with its navigation. */
  private takingView(current: InProgress): { element: HTMLElement; focus(): void } {
    const box = el('section', 'check-taking');
    box.setAttribute('aria-label', PHASE_NAME[current.phase]);
    const progress = el('p', 'check-progress');
    const showProgress = (c: InProgress) =>
      setText(progress, t('check.progress', { phase: PHASE_NAME[c.phase], answered: c.answers.filter((a) => a !== null).length, total: ITEM_COUNT }));
    showProgress(current);
    const slot = current.index;
    const view = itemView(ITEMS[current.form][slot]!, { index: slot, total: ITEM_COUNT }, optionsFor(current, slot), current.answers[slot] ?? null, (id) => {
      // Kept without rebuilding the item, so focus stays on the radio button.
      this.state = answer(this.state, id);
      this.save();
      if (this.state.current) showProgress(this.state.current);
    });
    const nav = el('div', 'check-row');
    const previous = button(t('check.previous'), () => this.update(goTo(this.state, slot - 1), 'item'));
    previous.disabled = slot === 0;
    nav.append(previous);
    if (slot < ITEM_COUNT - 1) nav.append(button(t('check.next'), () => this.update(goTo(this.state, slot + 1), 'item')));
    nav.append(
      button(t('check.finish'), () => this.update(finish(this.state), 'results'), { className: 'check-finish' }),
      button(t('check.discard'), () => this.update(cancel(this.state))),
    );
    box.append(progress, view.element, nav);
    return { element: box, focus: view.focus };
  }

  /** Offers the checks that make sense now, then the results so far. */
  private homeView(): HTMLElement[] {
    const { record, skippedBefore } = this.state;
    const offer = el('div', 'check-offer');
    const begin = (phase: CheckPhase) => this.update(start(this.state, phase, freshSeed()), 'item');
    if (!record.before && !record.after && !skippedBefore) {
      offer.append(
        el('p', undefined, t('check.beforeIntro', { count: ITEM_COUNT })),
        rowOf(button(t('check.takeBefore'), () => begin('before')), button(t('check.skipBefore'), () => this.update(skipBefore(this.state)))),
      );
    } else {
      offer.append(
        el('p', undefined, t('check.afterIntro', { before: record.before ? 'yes' : 'no' })),
        rowOf(
          button(record.after ? t('check.retakeAfter') : t('lesson.afterCheck'), () => begin('after')),
          ...(record.before ? [] : [button(t('check.beforeAfterAll'), () => begin('before'))]),
        ),
      );
    }
    if (!record.before && !record.after) return [offer];
    const setNameSilently = (name: string) => {
      // Saved without rebuilding the panel: the change fires on blur, as focus moves to a button.
      this.state = setName(this.state, name);
      this.save();
    };
    return [offer, resultsView({ record, openLesson: this.deps.openLesson, setName: setNameSilently })];
  }
}

export function createConceptCheck(deps: ConceptCheckDeps): ConceptCheck {
  return new CheckPanel(deps, deps.storage === undefined ? defaultStorage() : deps.storage);
}

function rowOf(...buttons: HTMLElement[]): HTMLElement {
  const row = el('div', 'check-row');
  row.append(...buttons);
  return row;
}
