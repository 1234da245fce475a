// The lessons: one button per lesson in the header's "Lessons" navigation, and the Lesson
// panel: the task first (./lessons/taskCard.ts, so it is on screen when a lesson opens), then
// the text with the lesson's own figures, the presenter steps and progress. Opening a lesson
// draws a fresh question seed; setScene({ seed }) or a link's seed= asks that seed's question
// (and the count of attempts restarts).
//
// Opening a lesson applies its preset through commands.setScene, one undo step; a scene the
// student made is kept as "my scene" and can be brought back with one button.
import { LESSONS, lessonById, lessonIndex } from '../lessons/catalogue';
import { button, el, setText } from '../dom/el';
import { freshSeed } from '../lessons/random';
import { fitFormulas, forgetFormulas, renderBlocks } from '../lessons/text';
import type { Lesson, LessonWidget, TaskSnapshot } from '../lessons/types';
import type { Commands } from '../model/commands';
import type { Progress } from '../model/progress';
import type { Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { TaskCard } from './lessons/taskCard';
import './lessonPanel.css';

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
}

function sameContent(a: Scene, b: Scene): boolean {
  return a.keyframes === b.keyframes && a.order === b.order && a.frame === b.frame && a.compare === b.compare && a.slerpPath === b.slerpPath;
}

/** The header's "Lessons" navigation: one button per lesson, the current one marked, ✓ when done. */
class LessonNav {
  private readonly buttons: { button: HTMLButtonElement; done: HTMLElement; lesson: Lesson; number: number }[];

  constructor(nav: HTMLElement, private readonly progress: Progress, open: (id: string) => void) {
    this.buttons = LESSONS.map((lesson, i) => {
      const done = el('span', 'lesson-done');
      done.setAttribute('aria-hidden', 'true');
      const b = button('', () => open(lesson.id), { className: 'lesson-link', title: `Lesson ${i + 1}: ${lesson.title}` });
      b.dataset.lesson = lesson.id;
      b.append(el('span', 'lesson-number', String(i + 1)), el('span', 'lesson-short', lesson.short), done);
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
  private step = 0;
  /** The scene a preset (or a task's reveal) produced, until the student changes it. */
  private untouchedPreset: Scene | null = null;
  private myScene: Scene | null = null;
  private shownLesson: string | null = null;
  private widgets: LessonWidget[] = [];
  private widgetTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly article = el('article', 'lesson');
  private readonly footer = el('footer', 'lesson-footer');
  private readonly progressLine = el('p', 'lesson-progress');
  private stepButtons: HTMLButtonElement[] = [];
  private backButton: HTMLButtonElement | null = null;
  private readonly nav: LessonNav;
  private readonly card: TaskCard;

  constructor(private readonly deps: LessonDeps) {
    const { store, commands, progress } = deps;
    this.nav = new LessonNav(deps.nav, progress, (id) => this.open(id));
    this.card = new TaskCard(store, commands, progress, () => (this.untouchedPreset = store.get().scene));
    deps.panel.replaceChildren(this.article);
    const reset = button('Reset progress', () => {
      progress.reset();
      commands.notify('Lesson progress reset');
    });
    this.footer.append(this.progressLine, reset);
    progress.subscribe(() => {
      this.nav.render(store.get().scene.lesson);
      this.renderProgress();
      this.card.renderStatus();
    });
    store.subscribe((state, previous) => this.sync(state, previous));
    this.sync(store.get(), null);
    this.renderProgress();
  }

  position(): LessonPosition {
    const id = this.deps.store.get().scene.lesson;
    return { lesson: lessonById(id), index: lessonIndex(id), step: this.step };
  }

  subscribe(listener: (position: LessonPosition) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  task(): TaskSnapshot | null {
    return this.card.snapshot();
  }

  completed(): string[] {
    return this.deps.progress.done().filter((id) => lessonById(id) !== undefined);
  }

  showPanel(): void {
    this.deps.showPanel();
  }

  private announce(): void {
    const at = this.position();
    for (const listener of [...this.listeners]) listener(at);
  }

  private renderProgress(): void {
    setText(this.progressLine, `${this.completed().length} of ${LESSONS.length} lessons done (kept in this browser).`);
  }

  private intro(): void {
    this.card.stop();
    const intro = el('div', 'lesson-intro');
    intro.append(
      el('h2', undefined, 'Lessons'),
      el('p', undefined, `${LESSONS.length} short lessons follow the lecture "Animation and Quaternions", from keyframes to SQUAD. Each switches the views to a scene of its own and asks questions with fresh numbers: predict, press Check, and the app shows what happens and why. Pick one in the header, or start with the first.`),
      button(`Start lesson 1: ${LESSONS[0]!.title}`, () => this.open(LESSONS[0]!.id), { className: 'lesson-start' }),
    );
    this.article.replaceChildren(intro, this.footer);
  }

  /** The lesson's steps (presenter mode walks them). */
  private stepsSection(lesson: Lesson): HTMLElement {
    const steps = el('section', 'lesson-steps');
    steps.setAttribute('aria-labelledby', 'lesson-steps-title');
    const title = el('h3', undefined, 'Steps');
    title.id = 'lesson-steps-title';
    const ol = el('ol');
    this.stepButtons = lesson.steps.map((s, i) => {
      const li = el('li');
      const b = button(s.caption, () => this.goToStep(i), { className: 'lesson-step' });
      li.append(b);
      ol.append(li);
      return b;
    });
    steps.append(title, ol);
    return steps;
  }

  private build(lesson: Lesson | undefined): void {
    forgetFormulas(this.article);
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
    head.append(el('p', 'lesson-kicker', `Lesson ${lessonIndex(lesson.id) + 1} of ${LESSONS.length} · ${lesson.slides}`), title);
    const body = el('div', 'lesson-body');
    const { fragment, widgets } = renderBlocks(lesson.text, { commands: this.deps.commands });
    body.append(el('h3', 'lesson-text-title', 'The idea'), fragment);
    this.widgets = widgets;
    const actions = el('div', 'lesson-actions');
    this.backButton = button('Back to my scene', () => this.backToMyScene());
    actions.append(this.backButton, button('Restart this lesson', () => this.open(lesson.id)));
    // The task first, so it is on screen when the lesson opens.
    this.article.replaceChildren(head, this.card.element, body, this.stepsSection(lesson), actions, this.footer);
    const state = this.deps.store.get();
    this.card.start(lesson, state.scene.seed);
    for (const w of this.widgets) w.update(state);
    fitFormulas(body);
  }

  private renderSteps(): void {
    this.stepButtons.forEach((b, i) => {
      if (i === this.step) b.setAttribute('aria-current', 'step');
      else b.removeAttribute('aria-current');
    });
  }

  private renderBack(state: AppState): void {
    if (this.backButton) this.backButton.hidden = this.myScene === null || sameContent(this.myScene, state.scene);
  }

  private updateWidgets(state: AppState): void {
    if (this.widgets.length === 0) return;
    if (!state.playing) {
      for (const w of this.widgets) w.update(state);
      return;
    }
    if (this.widgetTimer !== null) return;
    this.widgetTimer = setTimeout(() => {
      this.widgetTimer = null;
      const now = this.deps.store.get();
      for (const w of this.widgets) w.update(now);
    }, WIDGET_INTERVAL_MS);
  }

  private goToStep(i: number): void {
    const target = this.position().lesson?.steps[i];
    if (!target) return;
    this.step = i;
    this.deps.commands.pause();
    this.deps.commands.seek(target.time);
    this.renderSteps();
    this.announce();
  }

  private backToMyScene(): void {
    if (!this.myScene) return;
    const { lesson, seed } = this.deps.store.get().scene;
    // The lesson and its questions stay; only the keys, order and methods come back.
    this.deps.commands.replaceScene(Object.freeze({ ...this.myScene, lesson, seed }), 'Back to my scene', { playing: false });
    this.untouchedPreset = null;
  }

  private sync(state: AppState, previous: AppState | null): void {
    if (state.scene.lesson !== this.shownLesson) {
      this.shownLesson = state.scene.lesson;
      if (previous !== null && previous.scene.lesson !== state.scene.lesson) this.step = 0;
      const lesson = lessonById(this.shownLesson);
      if (!lesson && this.shownLesson !== '') this.deps.onUnknownLesson?.(this.shownLesson);
      this.build(lesson);
      this.renderSteps();
      this.nav.render(state.scene.lesson);
      this.announce();
    } else {
      // A new seed (setScene, a link): the same lesson asks its questions from the start.
      this.card.seedChanged(state.scene.seed);
    }
    if (previous === null || state.scene !== previous.scene || state.time !== previous.time || state.playing !== previous.playing) {
      this.updateWidgets(state);
    }
    this.renderBack(state);
  }

  open(id: string, at = 0): void {
    const lesson = lessonById(id);
    if (!lesson) throw new RangeError(`no lesson with id ${JSON.stringify(id)}`);
    const { store, commands } = this.deps;
    const before = store.get().scene;
    if (before !== this.untouchedPreset) this.myScene = before;
    const first = Math.min(Math.max(0, at), lesson.steps.length - 1);
    // Opening (or restarting) builds the panel afresh, even for the lesson already open.
    this.shownLesson = null;
    commands.setScene(
      { ...lesson.preset, time: lesson.steps[first]?.time ?? lesson.preset.time, lesson: lesson.id, seed: freshSeed() },
      `Lesson ${lessonIndex(id) + 1}: ${lesson.title}`,
    );
    // The store's listeners (sync above) reset the step when the lesson changed; set it after.
    this.step = first;
    this.untouchedPreset = store.get().scene;
    // Each lesson's own view options; those it does not set go back to the defaults.
    commands.setView({ antipodes: false, sphereMode: 'stereographic', ...lesson.view });
    this.showPanel();
    this.renderSteps();
    this.renderBack(store.get());
    this.announce();
  }

  go(direction: 1 | -1): void {
    const { lesson, index } = this.position();
    if (!lesson) {
      if (direction > 0) this.open(LESSONS[0]!.id);
      return;
    }
    const target = this.step + direction;
    if (target >= 0 && target < lesson.steps.length) {
      this.goToStep(target);
      return;
    }
    const next = LESSONS[index + direction];
    if (next) this.open(next.id, direction > 0 ? 0 : next.steps.length - 1);
  }
}

export function mountLessons(deps: LessonDeps): LessonController {
  return new LessonPanel(deps);
}
