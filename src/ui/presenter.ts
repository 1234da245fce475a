// Presenter mode: a projector layout (large type, editing panels hidden, the current lesson's
// views maximised) with a caption bar. "P" or the header button toggles it; in it, PageDown /
// PageUp (what presentation clickers send) and →/← go to the next or previous step or
// lesson, and Escape leaves. "Full screen" asks the browser, which may refuse. The lesson's
// task can stand beside the views ("Task", on by default on wide screens), so a class can
// predict before the teacher presses Check.
import { LESSONS } from '../lessons/catalogue';
import { el, setText } from '../dom/el';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { isFreeForShortcut, isTextEntry } from './keyboard';
import type { LessonController, LessonPosition } from './lessonPanel';
import './presenter.css';

/** The class on <html> that switches the layout (presenter.css). */
export const PRESENTER_CLASS = 'presenter';
/** The class on <html> that shows the lesson's task beside the views in presenter mode. */
export const PRESENTER_TASK_CLASS = 'presenter-task';
/** From this width the task column leaves the views large enough; below it, it starts hidden. */
const TASK_COLUMN_MIN_WIDTH_PX = 1600;
const ALL_VIEWS = ['gimbal', 'sphere', 'stage', 'plots'] as const;

export interface PresenterDeps {
  readonly store: Store;
  readonly commands: Commands;
  readonly lessons: LessonController;
  /** #header-actions: the Presenter mode button goes here. */
  readonly actions: HTMLElement;
  /** The page header: the presenter bar goes inside it. */
  readonly header: HTMLElement;
  /** main#app: the caption strip goes above the views. */
  readonly app: HTMLElement;
}

export function mountPresenter({ store, commands, lessons, actions, header, app }: PresenterDeps): void {
  const root = document.documentElement;
  const toggle = el('button', 'presenter-toggle', 'Presenter mode');
  toggle.type = 'button';
  toggle.title = 'Presenter mode (P)';
  toggle.setAttribute('aria-keyshortcuts', 'P');
  toggle.setAttribute('aria-pressed', 'false');
  toggle.addEventListener('click', () => setPresenter(!store.get().view.presenter));
  actions.append(toggle);

  const bar = el('div', 'presenter-bar');
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', 'Presenter controls');
  const previous = el('button', 'presenter-prev', '◀ Previous');
  previous.type = 'button';
  previous.setAttribute('aria-keyshortcuts', 'PageUp ArrowLeft');
  previous.addEventListener('click', () => lessons.go(-1));
  const next = el('button', 'presenter-next', 'Next ▶');
  next.type = 'button';
  next.setAttribute('aria-keyshortcuts', 'PageDown ArrowRight');
  next.addEventListener('click', () => lessons.go(1));
  const where = el('p', 'presenter-where');
  const text = el('p', 'presenter-caption');
  text.setAttribute('aria-live', 'polite');
  text.hidden = true;
  app.prepend(text);
  const fullScreen = el('button', 'presenter-fullscreen', 'Full screen');
  fullScreen.type = 'button';
  fullScreen.setAttribute('aria-pressed', 'false');
  fullScreen.addEventListener('click', () => void toggleFullScreen());
  const leave = el('button', 'presenter-leave', 'Leave');
  leave.type = 'button';
  // Short on screen, so the lesson's title fits; the full name for assistive technology.
  leave.setAttribute('aria-label', 'Leave presenter mode');
  leave.setAttribute('aria-keyshortcuts', 'Escape');
  leave.addEventListener('click', () => setPresenter(false));
  const task = el('button', 'presenter-task-toggle', 'Task');
  task.type = 'button';
  task.setAttribute('aria-label', 'Show the lesson\'s task beside the views');
  let taskShown = window.innerWidth >= TASK_COLUMN_MIN_WIDTH_PX;
  const renderTask = () => {
    root.classList.toggle(PRESENTER_TASK_CLASS, taskShown);
    task.setAttribute('aria-pressed', String(taskShown));
  };
  task.addEventListener('click', () => {
    taskShown = !taskShown;
    renderTask();
    if (taskShown) lessons.showPanel();
  });
  renderTask();
  bar.append(previous, where, next, task, fullScreen, leave);
  bar.hidden = true;
  header.append(bar);

  function setPresenter(on: boolean): void {
    commands.setView({ presenter: on });
  }

  async function toggleFullScreen(): Promise<void> {
    try {
      if (document.fullscreenElement) await document.exitFullscreen();
      else if (root.requestFullscreen) await root.requestFullscreen();
      else commands.notify('This browser has no full-screen mode; use its own (often F11).');
    } catch {
      // The browser said no (no user gesture, a policy, an iframe): say so, quietly.
      commands.notify('The browser did not allow full screen; its own full-screen key (often F11) works too.');
    }
  }
  document.addEventListener('fullscreenchange', () => {
    fullScreen.setAttribute('aria-pressed', String(document.fullscreenElement !== null));
    setText(fullScreen, document.fullscreenElement ? 'Exit full screen' : 'Full screen');
  });

  const showViews = (views: readonly string[]) => {
    root.dataset.presenterViews = views.join(' ');
    root.dataset.presenterCount = String(views.length);
  };
  const renderCaption = (at: LessonPosition) => {
    if (!at.lesson) {
      setText(where, 'No lesson open');
      setText(text, 'Press Next (or Page Down) to start lesson 1.');
      showViews(ALL_VIEWS);
      previous.disabled = true;
      next.disabled = false;
      return;
    }
    const stepCount = at.lesson.steps.length;
    setText(where, `${at.index + 1}/${LESSONS.length} ${at.lesson.title}`);
    setText(text, `Step ${at.step + 1} of ${stepCount}: ${at.lesson.steps[at.step]?.caption ?? ''}`);
    showViews(at.lesson.views);
    previous.disabled = at.index === 0 && at.step === 0;
    next.disabled = at.index === LESSONS.length - 1 && at.step === stepCount - 1;
  };
  lessons.subscribe(renderCaption);
  renderCaption(lessons.position());

  let shown: boolean | null = null;
  const render = (on: boolean) => {
    if (on === shown) return;
    const wasOn = shown === true;
    shown = on;
    root.classList.toggle(PRESENTER_CLASS, on);
    toggle.setAttribute('aria-pressed', String(on));
    bar.hidden = !on;
    text.hidden = !on;
    if (on) {
      renderCaption(lessons.position());
      lessons.showPanel();
      next.focus();
    } else if (wasOn) {
      if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
      toggle.focus();
    }
  };
  store.subscribe((state) => render(state.view.presenter));
  render(store.get().view.presenter);

  // Capture phase on window: runs before the timeline's page-wide arrow keys, which then see
  // the event handled (defaultPrevented) and leave it alone.
  window.addEventListener(
    'keydown',
    (event) => {
      if (event.altKey || event.ctrlKey || event.metaKey) return;
      const on = store.get().view.presenter;
      if ((event.key === 'p' || event.key === 'P') && !isTextEntry(event.target) && !event.repeat) {
        event.preventDefault();
        setPresenter(!on);
        return;
      }
      if (!on) return;
      if (event.key === 'Escape' && !isTextEntry(event.target)) {
        event.preventDefault();
        setPresenter(false);
        return;
      }
      const forward = event.key === 'PageDown' || event.key === 'ArrowRight';
      const back = event.key === 'PageUp' || event.key === 'ArrowLeft';
      if (!forward && !back) return;
      // A clicker's Page keys always step (unless typing); arrows only when no control owns them.
      const free = event.key.startsWith('Page') ? !isTextEntry(event.target) : isFreeForShortcut(event);
      if (!free) return;
      event.preventDefault();
      lessons.go(forward ? 1 : -1);
    },
    { capture: true },
  );
}
