// The lessons: one button per lesson in the header's "Lessons" navigation, and the Lesson
// panel: the task first (so it is on screen when a lesson opens), then the text with the
// lesson's own figures, the presenter steps and progress.
//
// A task is a small state machine owned here. Each question comes from the lesson
// (task.make) with numbers drawn from (scene seed, lesson); the student commits a prediction
// and presses Check; only then is it judged (lessons/judge.ts), the verdict shown, and the
// lesson's reveal applied to the scene together with the next seed (random.ts, nextSeed), so
// "Next question" has fresh numbers and no reload or undo brings an answered question back.
// Hints escalate with wrong answers (or on request). The task is done after `rounds` right
// answers in a row. Opening a lesson draws a fresh seed; setScene({ seed }) or a link's seed=
// asks that seed's question (and the count of attempts restarts).
//
// Opening a lesson applies its preset through commands.setScene, one undo step; a scene the
// student made is kept as "my scene" and can be brought back with one button.
import { LESSONS, lessonById, lessonIndex } from '../lessons/catalogue';
import { button, el, setText } from '../dom/el';
import { ExpressionError, evaluate } from '../lessons/expression';
import { judge } from '../lessons/judge';
import { freshSeed, nextSeed, questionRandom } from '../lessons/random';
import { blocksToText, fitFormulas, forgetFormulas, renderBlocks } from '../lessons/text';
import type { Answer, AnswerField, Challenge, Lesson, LessonWidget, TaskSnapshot } from '../lessons/types';
import type { Commands } from '../model/commands';
import type { Progress } from '../model/progress';
import type { Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import './lessonPanel.css';

/** While playing, the lesson's widgets redraw at most this often (their formulas are typeset). */
const WIDGET_INTERVAL_MS = 100;
/** Choices with more options than this are a list box; fewer are radio buttons. */
const MAX_RADIO_OPTIONS = 4;
const ASK = 'Answer, then press Check.';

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
}

function sameContent(a: Scene, b: Scene): boolean {
  return a.keyframes === b.keyframes && a.order === b.order && a.frame === b.frame && a.compare === b.compare && a.slerpPath === b.slerpPath;
}

/** One lesson's task while its panel is open. */
interface TaskRun {
  readonly lesson: Lesson;
  /** The seed of the question on show. */
  seed: number;
  /** After an answer: the seed the scene has moved on to, for the next question. */
  nextSeed: number | null;
  attempt: number;
  streak: number;
  wrong: number;
  hintsShown: number;
  done: boolean;
  phase: 'asking' | 'answered';
  challenge: Challenge;
  feedback: string;
}

interface FieldControl {
  readonly field: AnswerField;
  /** The parsed value, or an error message for the student. */
  read(): { value: number | string } | { error: string };
  setError(message: string): void;
  focus(): void;
  setEnabled(enabled: boolean): void;
  readonly element: HTMLElement;
}

let fieldCounter = 0;

function numberControl(field: Extract<AnswerField, { kind: 'number' }>): FieldControl {
  const id = `task-field-${++fieldCounter}`;
  const wrap = el('div', 'task-field');
  const label = el('label', 'task-label', field.label);
  label.htmlFor = id;
  const input = el('input', 'task-input');
  input.id = id;
  input.type = 'text';
  input.inputMode = 'decimal';
  input.autocomplete = 'off';
  input.spellcheck = false;
  const error = el('p', 'field-error');
  error.id = `${id}-error`;
  input.setAttribute('aria-describedby', error.id);
  const row = el('span', 'task-input-row');
  row.append(input);
  if (field.unit) row.append(el('span', 'task-unit', field.unit));
  wrap.append(label, row, error);
  const setError = (message: string) => {
    setText(error, message);
    input.setAttribute('aria-invalid', String(message !== ''));
  };
  input.addEventListener('input', () => setError(''));
  return {
    field,
    element: wrap,
    read() {
      try {
        return { value: evaluate(input.value) };
      } catch (e) {
        return { error: e instanceof ExpressionError ? e.message : String(e) };
      }
    },
    setError,
    focus: () => input.focus(),
    setEnabled(enabled) {
      input.readOnly = !enabled;
      input.classList.toggle('is-locked', !enabled);
    },
  };
}

function choiceControl(field: Extract<AnswerField, { kind: 'choice' }>): FieldControl {
  const id = `task-field-${++fieldCounter}`;
  const error = el('p', 'field-error');
  error.id = `${id}-error`;
  if (field.options.length > MAX_RADIO_OPTIONS) {
    const wrap = el('div', 'task-field');
    const label = el('label', 'task-label', field.label);
    label.htmlFor = id;
    const select = el('select', 'task-select');
    select.id = id;
    select.setAttribute('aria-describedby', error.id);
    const none = el('option', undefined, 'Choose…');
    none.value = '';
    select.append(none, ...field.options.map((o) => {
      const option = el('option', undefined, o.label);
      option.value = o.value;
      return option;
    }));
    const setError = (message: string) => {
      setText(error, message);
      select.setAttribute('aria-invalid', String(message !== ''));
    };
    select.addEventListener('change', () => setError(''));
    wrap.append(label, select, error);
    return {
      field,
      element: wrap,
      read: () => (select.value === '' ? { error: 'choose one' } : { value: select.value }),
      setError,
      focus: () => select.focus(),
      setEnabled: (enabled) => (select.disabled = !enabled),
    };
  }
  const set = el('fieldset', 'task-choice');
  set.setAttribute('aria-describedby', error.id);
  set.append(el('legend', 'task-label', field.label));
  const radios = field.options.map((o) => {
    const label = el('label', 'task-option');
    const input = el('input');
    input.type = 'radio';
    input.name = id;
    input.value = o.value;
    input.addEventListener('change', () => setText(error, ''));
    label.append(input, document.createTextNode(` ${o.label}`));
    set.append(label);
    return input;
  });
  set.append(error);
  return {
    field,
    element: set,
    read() {
      const chosen = radios.find((r) => r.checked);
      return chosen ? { value: chosen.value } : { error: 'choose one' };
    },
    setError: (message) => setText(error, message),
    focus: () => (radios.find((r) => r.checked) ?? radios[0])?.focus(),
    setEnabled: (enabled) => radios.forEach((r) => (r.disabled = !enabled)),
  };
}

export function mountLessons({ store, commands, nav, panel, progress, showPanel }: LessonDeps): LessonController {
  const listeners = new Set<(position: LessonPosition) => void>();
  let step = 0;
  /** The scene a preset (or a task's reveal) produced, until the student changes it. */
  let untouchedPreset: Scene | null = null;
  let myScene: Scene | null = null;
  let shownLesson: string | null = null;
  let widgets: LessonWidget[] = [];
  let run: TaskRun | null = null;

  const position = (): LessonPosition => {
    const id = store.get().scene.lesson;
    return { lesson: lessonById(id), index: lessonIndex(id), step };
  };
  const announce = () => {
    const at = position();
    for (const listener of [...listeners]) listener(at);
  };
  const completed = () => progress.done().filter((id) => lessonById(id) !== undefined);

  // ---- the navigation ------------------------------------------------------------------
  const buttons = LESSONS.map((lesson, i) => {
    const done = el('span', 'lesson-done');
    done.setAttribute('aria-hidden', 'true');
    const b = button('', () => controller.open(lesson.id), { className: 'lesson-link', title: `Lesson ${i + 1}: ${lesson.title}` });
    b.dataset.lesson = lesson.id;
    b.append(el('span', 'lesson-number', String(i + 1)), el('span', 'lesson-short', lesson.short), done);
    return { button: b, done, lesson, number: i + 1 };
  });
  nav.replaceChildren(...buttons.map((b) => b.button));

  const renderNav = () => {
    const current = store.get().scene.lesson;
    for (const { button: b, done, lesson, number } of buttons) {
      const isDone = progress.isDone(lesson.id);
      setText(done, isDone ? '✓' : '');
      // The visible label, then the full title: the name contains what is seen (WCAG 2.5.3).
      b.setAttribute('aria-label', `${number} ${lesson.short} — ${lesson.title}${isDone ? ' (done)' : ''}`);
      if (lesson.id === current) b.setAttribute('aria-current', 'true');
      else b.removeAttribute('aria-current');
    }
  };

  // ---- the panel -------------------------------------------------------------------------
  const article = el('article', 'lesson');
  panel.replaceChildren(article);
  let stepButtons: HTMLButtonElement[] = [];
  let backButton: HTMLButtonElement | null = null;
  const progressLine = el('p', 'lesson-progress');
  const resetProgress = button('Reset progress', () => {
    progress.reset();
    commands.notify('Lesson progress reset');
  });
  const footer = el('footer', 'lesson-footer');
  footer.append(progressLine, resetProgress);

  const renderProgress = () => {
    setText(progressLine, `${completed().length} of ${LESSONS.length} lessons done (kept in this browser).`);
  };

  // ---- the task --------------------------------------------------------------------------
  const taskSection = el('section', 'lesson-task');
  taskSection.setAttribute('aria-labelledby', 'lesson-task-title');
  const taskHead = el('div', 'task-head');
  const taskTitle = el('h3', 'task-title', 'Your task');
  taskTitle.id = 'lesson-task-title';
  const taskStatus = el('p', 'task-status');
  taskHead.append(taskTitle, taskStatus);
  const taskPrompt = el('p', 'task-prompt');
  const taskQuestion = el('div', 'task-question');
  const form = el('form', 'task-form');
  form.setAttribute('aria-labelledby', 'lesson-task-title');
  form.noValidate = true;
  const fieldsBox = el('div', 'task-fields');
  const checkButton = el('button', 'task-check', 'Check');
  checkButton.type = 'submit';
  const hintButton = button('Hint', () => {
    if (!run) return;
    run.hintsShown = Math.min(run.challenge.hints.length, run.hintsShown + 1);
    renderHints();
  }, { className: 'task-hint' });
  const nextButton = button('Next question', () => nextQuestion(), { className: 'task-next' });
  const actions = el('div', 'task-actions');
  actions.append(checkButton, hintButton, nextButton);
  form.append(fieldsBox, actions);
  const hintList = el('ol', 'task-hints');
  hintList.setAttribute('aria-label', 'Hints');
  const taskFeedback = el('p', 'task-feedback');
  taskFeedback.id = 'lesson-task-feedback';
  taskFeedback.setAttribute('aria-live', 'polite');
  taskSection.append(taskHead, taskPrompt, taskQuestion, form, taskFeedback, hintList);
  let controls: FieldControl[] = [];

  const pose = (lesson: Lesson, seed: number): TaskRun => ({
    lesson, seed, nextSeed: null, attempt: 0, streak: 0, wrong: 0, hintsShown: 0, done: false, phase: 'asking',
    challenge: lesson.task.make(questionRandom(seed, lesson.id), 0), feedback: ASK,
  });

  const renderStatus = () => {
    if (!run) return;
    const { lesson } = run;
    const rounds = lesson.task.rounds;
    const streak = rounds > 1 ? ` · ${run.streak} of ${rounds} right in a row` : '';
    const before = !run.done && progress.isDone(lesson.id) ? ' · done before' : '';
    setText(taskStatus, run.done ? '✓ Done' : `Question ${run.attempt + 1}${streak}${before}`);
    taskStatus.classList.toggle('is-done', run.done);
  };

  const renderHints = () => {
    if (!run) return;
    const shown = run.challenge.hints.slice(0, run.hintsShown);
    hintList.replaceChildren(...shown.map((h, i) => el('li', undefined, `${i === 0 ? 'Look: ' : i === 1 ? 'Try: ' : 'Then: '}${h}`)));
    hintList.hidden = shown.length === 0;
    hintButton.disabled = run.hintsShown >= run.challenge.hints.length || run.phase === 'answered';
  };

  const renderPhase = () => {
    if (!run) return;
    const asking = run.phase === 'asking';
    for (const c of controls) c.setEnabled(asking);
    checkButton.hidden = !asking;
    nextButton.hidden = asking;
    setText(nextButton, run.done ? 'Another question' : 'Next question');
    setText(taskFeedback, asking && run.feedback === ASK ? '' : run.feedback);
    taskFeedback.classList.toggle('is-right', !asking && run.feedback.startsWith('Right'));
    taskFeedback.classList.toggle('is-wrong', !asking && !run.feedback.startsWith('Right'));
    renderStatus();
    renderHints();
  };

  const renderQuestion = () => {
    if (!run) return;
    const { challenge, lesson } = run;
    setText(taskPrompt, lesson.task.prompt);
    forgetFormulas(taskQuestion);
    taskQuestion.replaceChildren(renderBlocks(challenge.question).fragment);
    controls = challenge.fields.map((f) => (f.kind === 'number' ? numberControl(f) : choiceControl(f)));
    fieldsBox.replaceChildren(...controls.map((c) => c.element));
    fitFormulas(taskQuestion);
    renderPhase();
  };

  const submit = () => {
    if (!run || run.phase !== 'asking') return;
    const answer: Record<string, number | string> = {};
    let firstBad: FieldControl | null = null;
    for (const control of controls) {
      const result = control.read();
      if ('error' in result) {
        control.setError(result.error);
        firstBad ??= control;
      } else {
        control.setError('');
        answer[control.field.id] = result.value;
      }
    }
    if (firstBad) {
      firstBad.focus();
      return;
    }
    const current = run;
    const verdict = judge(current.challenge, answer as Answer);
    current.phase = 'answered';
    current.feedback = verdict.feedback;
    if (verdict.correct) {
      current.streak++;
    } else {
      current.streak = 0;
      current.wrong++;
      current.hintsShown = Math.max(current.hintsShown, Math.min(current.wrong, current.challenge.hints.length));
    }
    const justDone = verdict.correct && !current.done && current.streak >= current.lesson.task.rounds;
    if (justDone) current.done = true;
    renderPhase();
    nextButton.focus();
    const { reveal, revealView } = current.challenge;
    current.nextSeed = nextSeed(current.seed);
    commands.setScene({ ...reveal, seed: current.nextSeed }, reveal ? `Lesson ${lessonIndex(current.lesson.id) + 1}: the answer shown` : 'Answer checked');
    if (reveal) untouchedPreset = store.get().scene;
    if (revealView) commands.setView(revealView);
    if (justDone) {
      const everDone = progress.isDone(current.lesson.id);
      progress.markDone(current.lesson.id);
      if (!everDone) commands.notify(`Lesson ${lessonIndex(current.lesson.id) + 1} done: ${current.lesson.title}`);
    }
  };
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    submit();
  });

  function nextQuestion(): void {
    if (!run) return;
    run.seed = run.nextSeed ?? nextSeed(run.seed);
    run.nextSeed = null;
    // An undo may have taken the scene back to the answered question's seed: move it on again.
    if (store.get().scene.seed !== run.seed) commands.setScene({ seed: run.seed }, 'Next question');
    run.attempt++;
    run.phase = 'asking';
    run.feedback = ASK;
    run.challenge = run.lesson.task.make(questionRandom(run.seed, run.lesson.id), run.streak);
    // Hints belong to a question; the escalation (how many show at once) carries over.
    run.hintsShown = Math.min(run.wrong, run.challenge.hints.length);
    renderQuestion();
    controls[0]?.focus();
  }

  // ---- building a lesson -------------------------------------------------------------------
  const build = (lesson: Lesson | undefined) => {
    forgetFormulas(article);
    widgets = [];
    stepButtons = [];
    backButton = null;
    if (!lesson) {
      run = null;
      const intro = el('div', 'lesson-intro');
      intro.append(
        el('h2', undefined, 'Lessons'),
        el('p', undefined, `${LESSONS.length} short lessons follow the lecture "Animation and Quaternions", from keyframes to SQUAD. Each switches the views to a scene of its own and asks questions with fresh numbers: predict, press Check, and the app shows what happens and why. Pick one in the header, or start with the first.`),
      );
      intro.append(button(`Start lesson 1: ${LESSONS[0]!.title}`, () => controller.open(LESSONS[0]!.id), { className: 'lesson-start' }));
      article.replaceChildren(intro, footer);
      return;
    }
    const index = lessonIndex(lesson.id);
    const head = el('header', 'lesson-head');
    const title = el('h2', 'lesson-title', lesson.title);
    title.id = 'lesson-title';
    const kicker = el('p', 'lesson-kicker', `Lesson ${index + 1} of ${LESSONS.length} · ${lesson.slides}`);
    head.append(kicker, title);

    const body = el('div', 'lesson-body');
    const { fragment, widgets: made } = renderBlocks(lesson.text, { commands });
    const textTitle = el('h3', 'lesson-text-title', 'The idea');
    body.append(textTitle, fragment);
    widgets = made;

    const steps = el('section', 'lesson-steps');
    steps.setAttribute('aria-labelledby', 'lesson-steps-title');
    const stepsTitle = el('h3', undefined, 'Steps');
    stepsTitle.id = 'lesson-steps-title';
    const ol = el('ol');
    stepButtons = lesson.steps.map((s, i) => {
      const li = el('li');
      const b = button(s.caption, () => goToStep(i), { className: 'lesson-step' });
      li.append(b);
      ol.append(li);
      return b;
    });
    steps.append(stepsTitle, ol);

    const actionsRow = el('div', 'lesson-actions');
    backButton = button('Back to my scene', backToMyScene);
    actionsRow.append(backButton, button('Restart this lesson', () => controller.open(lesson.id)));

    article.replaceChildren(head, taskSection, body, steps, actionsRow, footer);
    const state = store.get();
    run = pose(lesson, state.scene.seed);
    renderQuestion();
    for (const w of widgets) w.update(state);
    fitFormulas(body);
  };

  const renderSteps = () => {
    stepButtons.forEach((b, i) => {
      if (i === step) b.setAttribute('aria-current', 'step');
      else b.removeAttribute('aria-current');
    });
  };

  const renderBack = (state: AppState) => {
    if (!backButton) return;
    backButton.hidden = myScene === null || sameContent(myScene, state.scene);
  };

  let widgetTimer: ReturnType<typeof setTimeout> | null = null;
  const updateWidgets = (state: AppState) => {
    if (widgets.length === 0) return;
    if (!state.playing) {
      for (const w of widgets) w.update(state);
      return;
    }
    if (widgetTimer !== null) return;
    widgetTimer = setTimeout(() => {
      widgetTimer = null;
      const now = store.get();
      for (const w of widgets) w.update(now);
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
    const { lesson, seed } = store.get().scene;
    // The lesson and its questions stay; only the keys, order and methods come back.
    commands.replaceScene(Object.freeze({ ...myScene, lesson, seed }), 'Back to my scene', { playing: false });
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
    } else if (run && state.scene.seed !== run.seed && state.scene.seed !== run.nextSeed) {
      // A new seed (setScene, a link): the same lesson asks its questions from the start.
      run = pose(run.lesson, state.scene.seed);
      renderQuestion();
    }
    if (previous === null || state.scene !== previous.scene || state.time !== previous.time || state.playing !== previous.playing) {
      updateWidgets(state);
    }
    renderBack(state);
  };

  progress.subscribe(() => {
    renderNav();
    renderProgress();
    renderStatus();
  });

  const controller: LessonController = {
    open(id, at = 0) {
      const lesson = lessonById(id);
      if (!lesson) throw new RangeError(`no lesson with id ${JSON.stringify(id)}`);
      const before = store.get().scene;
      if (before !== untouchedPreset) myScene = before;
      const first = Math.min(Math.max(0, at), lesson.steps.length - 1);
      // Opening (or restarting) builds the panel afresh, even for the lesson already open.
      shownLesson = null;
      commands.setScene(
        { ...lesson.preset, time: lesson.steps[first]?.time ?? lesson.preset.time, lesson: lesson.id, seed: freshSeed() },
        `Lesson ${lessonIndex(id) + 1}: ${lesson.title}`,
      );
      // The store's listeners (sync above) reset the step when the lesson changed; set it after.
      step = first;
      untouchedPreset = store.get().scene;
      // Each lesson's own view options; those it does not set go back to the defaults.
      commands.setView({ antipodes: false, sphereMode: 'stereographic', ...lesson.view });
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
    task() {
      if (!run) return null;
      return {
        lesson: run.lesson.id,
        done: run.done,
        feedback: run.feedback,
        attempt: run.attempt + 1,
        streak: run.streak,
        rounds: run.lesson.task.rounds,
        question: blocksToText(run.challenge.question),
        phase: run.phase,
      };
    },
    completed,
    showPanel,
  };

  store.subscribe((state, previous) => sync(state, previous));
  sync(store.get(), null);
  renderProgress();
  return controller;
}
