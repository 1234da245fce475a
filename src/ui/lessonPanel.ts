// The lessons: one button per lesson in the header's "Lessons" navigation, and the Lesson
// panel: the lesson's text with its own figures first, then its task (./lessons/taskCard.ts),
// the presenter steps and progress. The panel only renders the lesson session the store holds
// (src/model/lessonSession.ts); what the student does goes through the lesson commands
// (src/lessons/sessionCommands.ts). Opening a lesson applies its preset, one undo step; the
// scene the student had is kept in the session as "my scene", one button away.
import { t } from '../i18n';
import { LESSONS, lessonIndex } from '../lessons/catalogue';
import { findLesson } from '../lessons/library';
import { button, el, setText } from '../dom/el';
import { fitFormulas, forgetFormulas, renderBlocks, type PlacedWidget } from '../lessons/text';
import { isWithheld, WITHHELD_TEXT } from '../model/lessonSession';
import { createLessonCommands, type LessonCommands } from '../lessons/sessionCommands';
import type { Lesson, TaskSnapshot } from '../lessons/types';
import type { Commands } from '../model/commands';
import type { Progress } from '../model/progress';
import type { Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { TaskCard } from './lessons/taskCard';
import './lessonPanel.css';
import { panelFrames } from './frameScheduler';

/** While playing, the lesson's widgets redraw at most this often (their formulas are typeset). */
const WIDGET_INTERVAL_MS = 100;

export interface LessonPosition {
  readonly lesson: Lesson | undefined;
  /** 0-based index in LESSONS, or −1 when no lesson of ours is open. */
  readonly index: number;
  readonly step: number;
}

export interface LessonController {
  /** Opens a lesson: applies its preset (undoable) with a fresh seed and shows its panel. */
  open(id: string, step?: number): void;
  /** Next (+1) or previous (−1) step; past the last or first step, the next or previous lesson. */
  go(direction: 1 | -1): void;
  position(): LessonPosition;
  subscribe(listener: (position: LessonPosition) => void): () => void;
  /** The open lesson's task, or null when no lesson is open. */
  task(): TaskSnapshot | null;
  /** Ids of the lessons whose task is done (kept in this browser). */
  completed(): string[];
  /** Brings the Lesson panel to the front. */
  showPanel(): void;
  /** The lesson session's commands. */
  readonly commands: LessonCommands;
}

export interface LessonDeps {
  readonly store: Store;
  readonly commands: Commands;
  readonly nav: HTMLElement;
  readonly panel: HTMLElement;
  readonly progress: Progress;
  /** Brings the Lesson panel to the front (selects its tab). */
  showPanel(): void;
  /** The scene names a lesson id that is not one of ours (a link, setScene): say so. */
  onUnknownLesson?(id: string): void;
  /** Brings up the concept check (offered before the first lesson and after the last). */
  offerCheck?(): void;
}

function sameContent(a: Scene, b: Scene): boolean {
  return a.keyframes === b.keyframes && a.order === b.order && a.frame === b.frame && a.compare === b.compare && a.slerpPath === b.slerpPath;
}

/** A step's move of the playhead takes this long (unless motion is reduced): the class sees where it goes. */
const STEP_GLIDE_MS = 700;

/**
 * Moves the playhead to `time` over STEP_GLIDE_MS, eased, so a presenter's step shows the
 * motion between; with reduced motion, or when the student moves it meanwhile, it jumps.
 */
let glides = 0;

function glideTo(store: Store, commands: Commands, time: number): void {
  // A newer step's move replaces one still under way.
  const glide = ++glides;
  const from = store.get().time;
  if (matchMedia('(prefers-reduced-motion: reduce)').matches || from === time) {
    commands.seek(time);
    return;
  }
  const start = performance.now();
  let expected = from;
  const frame = (now: number) => {
    if (glide !== glides || store.get().time !== expected || store.get().playing) return;
    const k = Math.min(1, (now - start) / STEP_GLIDE_MS);
    const eased = k < 0.5 ? 2 * k * k : 1 - (-2 * k + 2) ** 2 / 2;
    expected = k === 1 ? time : from + (time - from) * eased;
    commands.seek(expected);
    expected = store.get().time;
    if (k < 1) requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

/** The header's "Lessons" navigation: one button per lesson, the current one marked, ✓ when done. */
class LessonNav {
  private readonly buttons: { button: HTMLButtonElement; done: HTMLElement; lesson: Lesson; number: number }[];

  constructor(nav: HTMLElement, private readonly progress: Progress, open: (id: string) => void) {
    this.buttons = LESSONS.map((lesson, i) => {
      const done = el('span', 'lesson-done');
      done.setAttribute('aria-hidden', 'true');
      const b = button('', () => open(lesson.id), { className: 'lesson-link', title: t('lesson.opened', { name: t('lesson.name', { n: i + 1 }), title: lesson.title }) });
      b.dataset.lesson = lesson.id;
      // The full title shows where the lessons fold into a menu (phones, tablets); the header row has room for a word.
      b.append(el('span', 'lesson-number', String(i + 1)), el('span', 'lesson-short', lesson.short), el('span', 'lesson-full', lesson.title), done);
      return { button: b, done, lesson, number: i + 1 };
    });
    nav.replaceChildren(...this.buttons.map((b) => b.button));
  }

  render(current: string): void {
    for (const { button: b, done, lesson, number } of this.buttons) {
      const isDone = this.progress.isDone(lesson.id);
      setText(done, isDone ? '✓' : '');
      // The visible label, then the full title: the name contains what is seen (WCAG 2.5.3).
      b.setAttribute('aria-label', `${number} ${lesson.short} — ${lesson.title}${isDone ? ' (done)' : ''}`);
      if (lesson.id === current) b.setAttribute('aria-current', 'true');
      else b.removeAttribute('aria-current');
    }
  }
}

class LessonPanel implements LessonController {
  private readonly listeners = new Set<(position: LessonPosition) => void>();
  private shownLesson: string | null = null;
  private widgets: PlacedWidget[] = [];
  /** Removes the open lesson's figures from the frame scheduler. */
  private dropWidgets: (() => void) | null = null;
  private readonly article = el('article', 'lesson');
  private readonly footer = el('footer', 'lesson-footer');
  private readonly progressLine = el('p', 'lesson-progress');
  private stepButtons: HTMLButtonElement[] = [];
  private backButton: HTMLButtonElement | null = null;
  private readonly afterCheck = button(t('lesson.afterCheck'), () => this.deps.offerCheck?.(), { className: 'lesson-offer-check' });
  private readonly nav: LessonNav;
  private readonly card: TaskCard;
  readonly commands: LessonCommands;

  constructor(private readonly deps: LessonDeps) {
    const { store, commands, progress } = deps;
    this.commands = createLessonCommands({
      store, commands, progress, onUnknownLesson: (id) => deps.onUnknownLesson?.(id), moveTo: (time) => glideTo(store, commands, time),
    });
    this.nav = new LessonNav(deps.nav, progress, (id) => this.open(id));
    this.card = new TaskCard(store, this.commands, progress);
    deps.panel.replaceChildren(this.article);
    const reset = button(t('lesson.resetProgress'), () => {
      progress.reset();
      commands.notify(t('lesson.progressReset'));
    });
    this.footer.append(this.progressLine, this.afterCheck, reset);
    progress.subscribe(() => {
      this.nav.render(store.get().session.lesson);
      this.renderProgress();
      this.card.renderStatus();
    });
    store.subscribe((state, previous) => this.sync(state, previous));
    commands.useLessonRules(this.commands.rules);
    this.sync(store.get(), null);
    this.renderProgress();
  }

  position(): LessonPosition {
    const { lesson: id, step } = this.deps.store.get().session;
    return { lesson: findLesson(id), index: lessonIndex(id), step };
  }

  subscribe(listener: (position: LessonPosition) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  task(): TaskSnapshot | null {
    return this.commands.task();
  }

  completed(): string[] {
    return this.commands.completed();
  }

  showPanel(): void {
    this.deps.showPanel();
  }

  open(id: string, step = 0): void {
    this.commands.open(id, step);
    this.showPanel();
  }

  go(direction: 1 | -1): void {
    this.commands.go(direction);
  }

  private announce(): void {
    const at = this.position();
    for (const listener of [...this.listeners]) listener(at);
  }

  private renderProgress(): void {
    const done = this.completed().length;
    setText(this.progressLine, t('lesson.progress', { done, total: LESSONS.length }));
    // After the last lesson: the concept check again, to see what was learned.
    this.afterCheck.hidden = done < LESSONS.length || !this.deps.offerCheck;
  }

  private intro(): void {
    const intro = el('div', 'lesson-intro');
    intro.append(
      el('h2', undefined, t('page.lessonsNav')),
      el('p', undefined, t('lesson.intro', { count: LESSONS.length })),
      button(t('lesson.start', { title: LESSONS[0]!.title }), () => this.open(LESSONS[0]!.id), { className: 'lesson-start' }),
    );
    if (this.deps.offerCheck) {
      intro.append(
        el('p', undefined, t('lesson.checkOffer')),
        button(t('lesson.checkFirst'), () => this.deps.offerCheck?.(), { className: 'lesson-offer-check' }),
      );
    }
    this.article.replaceChildren(intro, this.footer);
  }

  /** The lesson's steps (presenter mode walks them). */
  private stepsSection(lesson: Lesson): HTMLElement {
    const steps = el('section', 'lesson-steps');
    steps.setAttribute('aria-labelledby', 'lesson-steps-title');
    const title = el('h3', undefined, t('lesson.steps'));
    title.id = 'lesson-steps-title';
    const ol = el('ol');
    this.stepButtons = lesson.steps.map((s, i) => {
      const li = el('li');
      const b = button(s.caption, () => this.commands.goToStep(i), { className: 'lesson-step' });
      li.append(b);
      ol.append(li);
      return b;
    });
    steps.append(title, ol);
    return steps;
  }

  private build(lesson: Lesson | undefined): void {
    forgetFormulas(this.article);
    this.dropWidgets?.();
    this.dropWidgets = null;
    this.widgets = [];
    this.stepButtons = [];
    this.backButton = null;
    if (!lesson) {
      this.intro();
      return;
    }
    const head = el('header', 'lesson-head');
    const title = el('h2', 'lesson-title', lesson.title);
    title.id = 'lesson-title';
    // The idea comes first; a teacher (or a student coming back) can go straight to the task.
    const toTask = button(t('lesson.toTask'), () => {
      // Focus first: its own scroll would cut the smooth one short, leaving the heading out of sight.
      this.card.focusFirst();
      this.card.element.scrollIntoView({ block: 'start', behavior: matchMedia('(prefers-reduced-motion: reduce)').matches ? 'auto' : 'smooth' });
    }, { className: 'lesson-to-task' });
    const index = lessonIndex(lesson.id);
    const kicker = index >= 0
      ? t('lesson.kicker', { n: index + 1, total: LESSONS.length, slides: lesson.slides })
      : lesson.slides ? t('lesson.kickerGuestSlides', { slides: lesson.slides }) : t('lesson.kickerGuest');
    head.append(el('p', 'lesson-kicker', kicker), title, toTask);
    const body = el('div', 'lesson-body');
    const { fragment, widgets } = renderBlocks(lesson.text, { commands: this.deps.commands });
    body.append(el('h3', 'lesson-text-title', t('lesson.idea')), fragment);
    this.widgets = widgets;
    const actions = el('div', 'lesson-actions');
    this.backButton = button(t('lesson.back'), () => this.commands.backToMyScene());
    actions.append(this.backButton, button(t('lesson.restart'), () => this.commands.restart(lesson.id)));
    // Teaching order: the idea and its figures first, then the task that asks about it.
    this.article.replaceChildren(head, body, this.card.element, this.stepsSection(lesson), actions, this.footer);
    this.card.render(this.deps.store.get().session);
    // The figures draw with the panels' frames: at most every WIDGET_INTERVAL_MS while playing, not while hidden.
    if (widgets.length > 0) {
      this.dropWidgets = panelFrames(this.deps.store).add(
        body,
        (state, drawn) => {
          if (drawn && state.scene === drawn.scene && state.time === drawn.time && state.playing === drawn.playing && state.session === drawn.session) return;
          for (const w of this.widgets) this.updateWidget(w, state);
        },
        { playingIntervalMs: WIDGET_INTERVAL_MS },
      );
    }
    fitFormulas(body);
  }

  private renderSteps(step: number): void {
    this.stepButtons.forEach((b, i) => {
      if (i === step) b.setAttribute('aria-current', 'step');
      else b.removeAttribute('aria-current');
    });
  }

  private renderBack(state: AppState): void {
    const { myScene } = state.session;
    if (this.backButton) this.backButton.hidden = myScene === null || sameContent(myScene, state.scene);
  }

  /**
   * Draws a figure, or — while the open question asks for something it states — covers it
   * with a note until the answer is checked (it is not drawn meanwhile, so nothing leaks to a
   * screen reader either).
   */
  private updateWidget({ widget, holds }: PlacedWidget, state: AppState): void {
    const held = holds.some((fact) => isWithheld(state.session, fact));
    const element = widget.element;
    if (held !== element.classList.contains('is-held')) {
      element.classList.toggle('is-held', held);
      let note = element.querySelector<HTMLElement>(':scope > .widget-held-note');
      if (held && !note) {
        note = el('p', 'widget-held-note', t('lesson.figureHeld', { withheld: WITHHELD_TEXT }));
        element.prepend(note);
      }
      if (note) note.hidden = !held;
      for (const child of element.children) if (child !== note) (child as HTMLElement).inert = held;
    }
    if (!held) widget.update(state);
  }

  private sync(state: AppState, previous: AppState | null): void {
    const { session } = state;
    const moved = previous === null || session.lesson !== previous.session.lesson || session.step !== previous.session.step;
    if (session.lesson !== this.shownLesson) {
      this.shownLesson = session.lesson;
      this.build(findLesson(session.lesson));
      this.nav.render(session.lesson);
    } else {
      this.card.render(session);
    }
    this.renderSteps(session.step);
    this.renderBack(state);
    if (moved) this.announce();
  }
}

export function mountLessons(deps: LessonDeps): LessonController {
  return new LessonPanel(deps);
}
