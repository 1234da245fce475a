// The lessons: one button per lesson in the header's "Lessons" navigation, and the Lesson
// panel (text, the lesson's live widget, the checked task, the presenter steps, progress).
// Opening a lesson applies its preset through commands.setScene, one undo step; a scene the
// student made is kept as "my scene" and can be brought back with one button.
import { LESSONS, lessonById, lessonIndex } from '../lessons/catalogue';
import { el, setText } from '../dom/el';
import { renderBlocks } from '../lessons/text';
import type { Lesson, LessonWidget, TaskResult } from '../lessons/types';
import type { Commands } from '../model/commands';
import type { Progress } from '../model/progress';
import type { Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import './lessonPanel.css';

/** While playing, the lesson's widget redraws at most this often (its formulas are typeset). */
const WIDGET_INTERVAL_MS = 100;

export interface LessonPosition {
  readonly lesson: Lesson | undefined;
  /** 0-based index in LESSONS, or −1 when no lesson of ours is open. */
  readonly index: number;
  readonly step: number;
}

export interface LessonController {
  /** Opens a lesson: applies its preset (undoable) and shows its panel. */
  open(id: string, step?: number): void;
  /** Next (+1) or previous (−1) step; past the last or first step, the next or previous lesson. */
  go(direction: 1 | -1): void;
  position(): LessonPosition;
  subscribe(listener: (position: LessonPosition) => void): () => void;
}

export interface LessonDeps {
  readonly store: Store;
  readonly commands: Commands;
  readonly nav: HTMLElement;
  readonly panel: HTMLElement;
  readonly progress: Progress;
  /** Brings the Lesson panel to the front (selects its tab). */
  showPanel(): void;
}

function sameContent(a: Scene, b: Scene): boolean {
  return a.keyframes === b.keyframes && a.order === b.order && a.frame === b.frame && a.compare === b.compare && a.slerpPath === b.slerpPath;
}

export function mountLessons({ store, commands, nav, panel, progress, showPanel }: LessonDeps): LessonController {
  const listeners = new Set<(position: LessonPosition) => void>();
  let step = 0;
  /** The scene a preset produced, until the student changes it. */
  let untouchedPreset: Scene | null = null;
  let myScene: Scene | null = null;
  let shownLesson: string | null = null;
  let widget: LessonWidget | null = null;
  let lastResult: TaskResult | null = null;

  const position = (): LessonPosition => {
    const id = store.get().scene.lesson;
    return { lesson: lessonById(id), index: lessonIndex(id), step };
  };
  const announce = () => {
    const at = position();
    for (const listener of [...listeners]) listener(at);
  };

  // ---- the navigation ------------------------------------------------------------------
  const buttons = LESSONS.map((lesson, i) => {
    const button = el('button', 'lesson-link');
    button.type = 'button';
    button.dataset.lesson = lesson.id;
    button.title = `Lesson ${i + 1}: ${lesson.title}`;
    const done = el('span', 'lesson-done');
    button.append(el('span', 'lesson-number', String(i + 1)), document.createTextNode(` ${lesson.short}`), done);
    button.addEventListener('click', () => controller.open(lesson.id));
    return { button, done, lesson, number: i + 1 };
  });
  nav.replaceChildren(...buttons.map((b) => b.button));

  const renderNav = () => {
    const current = store.get().scene.lesson;
    for (const { button, done, lesson, number } of buttons) {
      const isDone = progress.isDone(lesson.id);
      setText(done, isDone ? '✓' : '');
      // The visible label, then the full title: the name contains what is seen (WCAG 2.5.3).
      button.setAttribute('aria-label', `${number} ${lesson.short} — ${lesson.title}${isDone ? ' (done)' : ''}`);
      if (lesson.id === current) button.setAttribute('aria-current', 'true');
      else button.removeAttribute('aria-current');
    }
  };

  // ---- the panel -------------------------------------------------------------------------
  const article = el('article', 'lesson');
  panel.replaceChildren(article);
  let taskStatus: HTMLElement | null = null;
  let taskFeedback: HTMLElement | null = null;
  let stepButtons: HTMLButtonElement[] = [];
  let backButton: HTMLButtonElement | null = null;
  const progressLine = el('p', 'lesson-progress');
  const resetProgress = el('button', undefined, 'Reset progress');
  resetProgress.type = 'button';
  resetProgress.addEventListener('click', () => {
    progress.reset();
    commands.notify('Lesson progress reset');
  });
  const footer = el('footer', 'lesson-footer');
  footer.append(progressLine, resetProgress);

  const renderProgress = () => {
    setText(progressLine, `${progress.done().filter((id) => lessonById(id)).length} of ${LESSONS.length} lessons done (kept in this browser).`);
  };

  const build = (lesson: Lesson | undefined) => {
    widget = null;
    lastResult = null;
    taskStatus = null;
    taskFeedback = null;
    stepButtons = [];
    backButton = null;
    if (!lesson) {
      const intro = el('div', 'lesson-intro');
      intro.append(
        el('h2', undefined, 'Lessons'),
        el('p', undefined, 'Ten short lessons follow the lecture "Animation and Quaternions", from keyframes to SQUAD. Each switches the views to a scene of its own and sets a small task that the app checks. Pick one in the header, or start with the first.'),
      );
      const start = el('button', 'lesson-start', 'Start lesson 1: Keyframes and tweening');
      start.type = 'button';
      start.addEventListener('click', () => controller.open(LESSONS[0]!.id));
      intro.append(start);
      article.replaceChildren(intro, footer);
      return;
    }
    const index = lessonIndex(lesson.id);
    const head = el('header', 'lesson-head');
    const title = el('h2', 'lesson-title', lesson.title);
    title.id = 'lesson-title';
    const actions = el('div', 'lesson-actions');
    backButton = el('button', undefined, 'Back to my scene');
    backButton.type = 'button';
    backButton.addEventListener('click', backToMyScene);
    const restart = el('button', undefined, 'Restart this lesson');
    restart.type = 'button';
    restart.addEventListener('click', () => controller.open(lesson.id));
    actions.append(backButton, restart);
    head.append(el('p', 'lesson-kicker', `Lesson ${index + 1} of ${LESSONS.length}`), title, actions);

    const body = el('div', 'lesson-body');
    body.append(renderBlocks(lesson.text));

    const task = el('section', 'lesson-task');
    task.setAttribute('aria-labelledby', 'lesson-task-title');
    const taskTitle = el('h3', undefined, 'Your task');
    taskTitle.id = 'lesson-task-title';
    taskStatus = el('p', 'task-status');
    taskFeedback = el('p', 'task-feedback');
    taskFeedback.setAttribute('aria-live', 'polite');
    taskFeedback.id = 'lesson-task-feedback';
    task.append(taskTitle, el('p', 'task-prompt', lesson.task.prompt), taskStatus, taskFeedback);

    const steps = el('section', 'lesson-steps');
    steps.setAttribute('aria-labelledby', 'lesson-steps-title');
    const stepsTitle = el('h3', undefined, 'Steps');
    stepsTitle.id = 'lesson-steps-title';
    const ol = el('ol');
    stepButtons = lesson.steps.map((s, i) => {
      const li = el('li');
      const button = el('button', 'lesson-step', s.caption);
      button.type = 'button';
      button.addEventListener('click', () => goToStep(i));
      li.append(button);
      ol.append(li);
      return button;
    });
    steps.append(stepsTitle, ol);

    const parts: HTMLElement[] = [head, body];
    if (lesson.widget) {
      const made = lesson.widget({ commands, recheck: () => check() });
      made.element.classList.add('lesson-widget');
      parts.push(made.element);
      widget = made;
      made.update(store.get());
    }
    parts.push(task, steps, footer);
    article.replaceChildren(...parts);
  };

  const renderSteps = () => {
    stepButtons.forEach((button, i) => {
      if (i === step) button.setAttribute('aria-current', 'step');
      else button.removeAttribute('aria-current');
    });
  };

  const renderBack = (state: AppState) => {
    if (!backButton) return;
    backButton.hidden = myScene === null || sameContent(myScene, state.scene);
  };

  const check = () => {
    const state = store.get();
    const lesson = lessonById(state.scene.lesson);
    if (!lesson || !taskStatus || !taskFeedback) return;
    const result = lesson.task.check(state, widget?.value?.());
    if (lastResult && lastResult.done === result.done && lastResult.feedback === result.feedback) return;
    // Progress is marked when the task becomes done, not again while it stays done (so a reset sticks).
    const justDone = result.done && !(lastResult?.done ?? false);
    lastResult = result;
    const everDone = progress.isDone(lesson.id);
    taskStatus.classList.toggle('is-done', result.done);
    setText(taskStatus, result.done ? '✓ Done' : everDone ? 'Not now (done before)' : 'Not done yet');
    setText(taskFeedback, result.feedback);
    if (justDone && !everDone) {
      progress.markDone(lesson.id);
      // Not from inside a store listener: the other listeners have not seen this state yet.
      const notice = `Lesson ${lessonIndex(lesson.id) + 1} done: ${lesson.title}`;
      queueMicrotask(() => commands.notify(notice));
    }
  };

  let widgetTimer: ReturnType<typeof setTimeout> | null = null;
  const updateWidget = (state: AppState) => {
    if (!widget) return;
    if (!state.playing) {
      widget.update(state);
      return;
    }
    if (widgetTimer !== null) return;
    widgetTimer = setTimeout(() => {
      widgetTimer = null;
      widget?.update(store.get());
    }, WIDGET_INTERVAL_MS);
  };

  const goToStep = (i: number) => {
    const lesson = position().lesson;
    const target = lesson?.steps[i];
    if (!target) return;
    step = i;
    commands.pause();
    commands.seek(target.time);
    renderSteps();
    announce();
  };

  function backToMyScene(): void {
    if (!myScene) return;
    const lesson = store.get().scene.lesson;
    commands.replaceScene(Object.freeze({ ...myScene, lesson }), 'Back to my scene', { playing: false });
    untouchedPreset = null;
  }

  const sync = (state: AppState, previous: AppState | null) => {
    if (state.scene.lesson !== shownLesson) {
      shownLesson = state.scene.lesson;
      if (previous !== null && previous.scene.lesson !== state.scene.lesson) step = 0;
      build(lessonById(shownLesson));
      renderSteps();
      renderNav();
      announce();
    }
    if (previous === null || state.scene !== previous.scene || state.time !== previous.time || state.playing !== previous.playing) {
      updateWidget(state);
    }
    renderBack(state);
    check();
  };

  progress.subscribe(() => {
    renderNav();
    renderProgress();
  });

  const controller: LessonController = {
    open(id, at = 0) {
      const lesson = lessonById(id);
      if (!lesson) throw new RangeError(`no lesson with id ${JSON.stringify(id)}`);
      const before = store.get().scene;
      if (before !== untouchedPreset) myScene = before;
      const first = Math.min(Math.max(0, at), lesson.steps.length - 1);
      commands.setScene(
        { ...lesson.preset, time: lesson.steps[first]?.time ?? lesson.preset.time, lesson: lesson.id },
        `Lesson ${lessonIndex(id) + 1}: ${lesson.title}`,
      );
      // The store's listeners (sync above) reset the step when the lesson changed; set it after.
      step = first;
      untouchedPreset = store.get().scene;
      if (lesson.view) commands.setView(lesson.view);
      showPanel();
      renderSteps();
      renderBack(store.get());
      announce();
    },
    go(direction) {
      const { lesson, index } = position();
      if (!lesson) {
        if (direction > 0) controller.open(LESSONS[0]!.id);
        return;
      }
      const target = step + direction;
      if (target >= 0 && target < lesson.steps.length) {
        goToStep(target);
        return;
      }
      const next = LESSONS[index + direction];
      if (!next) return;
      controller.open(next.id, direction > 0 ? 0 : next.steps.length - 1);
    },
    position,
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };

  store.subscribe((state, previous) => sync(state, previous));
  sync(store.get(), null);
  renderProgress();
  return controller;
}
