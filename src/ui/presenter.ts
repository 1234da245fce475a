// Presenter mode: a projector layout (large type, editing panels hidden, the current lesson's
// views maximised) with a caption bar. "P" or the header button toggles it; in it, PageDown /
// PageUp (what presentation clickers send) and →/← go to the next or previous step or
// lesson, and Escape leaves. "Full screen" asks the browser, which may refuse. The lesson's
// task can stand beside the views ("Task", on by default on wide screens), so a class can
// predict before the teacher presses Check.
import { onReset } from '../dom/resetHooks';
import { t } from '../i18n';
import { LESSONS } from '../lessons/catalogue';
import { button, el, setText } from '../dom/el';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { isFreeForShortcut, isTextEntry, ownsPageKeys } from './keyboard';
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
  /** The header's Presenter mode button (./presenterToggle.ts, built with the first screen). */
  readonly toggle: HTMLButtonElement;
  /** The page header: the presenter bar goes inside it. */
  readonly header: HTMLElement;
  /** main#app: the caption strip goes above the views. */
  readonly app: HTMLElement;
}

/** The presenter bar in the header: previous/next, where we are, full screen, leave. */
function presenterBar(lessons: LessonController, leave: () => void, toggleFullScreen: () => void) {
  const bar = el('div', 'presenter-bar');
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', t('presenter.controls'));
  const previous = button(t('presenter.previous'), () => lessons.go(-1), { className: 'presenter-prev' });
  previous.setAttribute('aria-keyshortcuts', 'PageUp ArrowLeft');
  const next = button(t('presenter.next'), () => lessons.go(1), { className: 'presenter-next' });
  next.setAttribute('aria-keyshortcuts', 'PageDown ArrowRight');
  const where = el('p', 'presenter-where');
  const fullScreen = button(t('presenter.fullScreen'), toggleFullScreen, { className: 'presenter-fullscreen', pressed: false });
  // Short on screen, so the lesson's title fits; the full name for assistive technology.
  const leaveButton = button(t('presenter.leave'), leave, { className: 'presenter-leave', label: t('presenter.leaveLabel') });
  leaveButton.setAttribute('aria-keyshortcuts', 'Escape');
  bar.append(previous, where, next, taskToggle(lessons), fullScreen, leaveButton);
  bar.hidden = true;
  return { bar, previous, next, where, fullScreen };
}

/** "Task": the lesson's task beside the views, or not. */
function taskToggle(lessons: LessonController): HTMLButtonElement {
  const root = document.documentElement;
  const initially = () => window.innerWidth >= TASK_COLUMN_MIN_WIDTH_PX;
  let shown = initially();
  const toggle = button(t('presenter.task'), () => {
    shown = !shown;
    render();
    if (shown) lessons.showPanel();
  }, { className: 'presenter-task-toggle', label: t('presenter.taskLabel') });
  const render = () => {
    root.classList.toggle(PRESENTER_TASK_CLASS, shown);
    toggle.setAttribute('aria-pressed', String(shown));
  };
  render();
  onReset(() => {
    shown = initially();
    render();
  });
  return toggle;
}

/**
 * The browser's full screen, which it may refuse: said quietly in the status line. `presenting`
 * says whether presenter mode is still on: one left while the browser was granting full screen
 * leaves it again.
 */
async function toggleFullScreen(root: HTMLElement, commands: Commands, presenting: () => boolean): Promise<void> {
  try {
    if (document.fullscreenElement) await document.exitFullscreen();
    else if (root.requestFullscreen) {
      await root.requestFullscreen();
      if (!presenting() && document.fullscreenElement) await document.exitFullscreen().catch(() => undefined);
    } else commands.notify(t('presenter.noFullScreen'));
  } catch {
    // The browser said no (no user gesture, a policy, an iframe).
    commands.notify(t('presenter.fullScreenRefused'));
  }
}

/**
 * The clicker keys, in the capture phase on window: they run before the timeline's page-wide
 * arrow keys, which then see the event handled (defaultPrevented) and leave it alone.
 */
function listenForKeys(store: Store, lessons: LessonController, setPresenter: (on: boolean) => void): void {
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
      // A clicker's Page keys always step (also from an answer field); arrows only when no control owns them.
      const free = event.key.startsWith('Page') ? !ownsPageKeys(event.target) : isFreeForShortcut(event);
      if (!free) return;
      event.preventDefault();
      lessons.go(forward ? 1 : -1);
    },
    { capture: true },
  );
}

export function mountPresenter({ store, commands, lessons, toggle, header, app }: PresenterDeps): void {
  const root = document.documentElement;
  const setPresenter = (on: boolean) => commands.setView({ presenter: on });
  const { bar, previous, next, where, fullScreen } = presenterBar(lessons, () => setPresenter(false), () => void toggleFullScreen(root, commands, () => store.get().view.presenter));
  header.append(bar);
  const caption = el('p', 'presenter-caption');
  caption.setAttribute('aria-live', 'polite');
  caption.hidden = true;
  app.prepend(caption);
  document.addEventListener('fullscreenchange', () => {
    fullScreen.setAttribute('aria-pressed', String(document.fullscreenElement !== null));
    setText(fullScreen, document.fullscreenElement ? t('presenter.exitFullScreen') : t('presenter.fullScreen'));
  });

  const renderCaption = (at: LessonPosition) => {
    const views = at.lesson ? at.lesson.views : ALL_VIEWS;
    root.dataset.presenterViews = views.join(' ');
    root.dataset.presenterCount = String(views.length);
    if (!at.lesson) {
      setText(where, t('presenter.noLesson'));
      setText(caption, t('presenter.startHint'));
      previous.disabled = true;
      next.disabled = false;
      return;
    }
    const stepCount = at.lesson.steps.length;
    setText(where, at.index < 0 ? at.lesson.title : `${at.index + 1}/${LESSONS.length} ${at.lesson.title}`);
    setText(caption, t('presenter.step', { n: at.step + 1, total: stepCount, caption: at.lesson.steps[at.step]?.caption ?? '' }));
    previous.disabled = at.index <= 0 && at.step === 0;
    next.disabled = (at.index < 0 || at.index === LESSONS.length - 1) && at.step === stepCount - 1;
  };
  lessons.subscribe(renderCaption);
  renderCaption(lessons.position());

  let shown: boolean | null = null;
  const render = (on: boolean) => {
    if (on === shown) return;
    const wasOn = shown === true;
    shown = on;
    root.classList.toggle(PRESENTER_CLASS, on);
    bar.hidden = !on;
    caption.hidden = !on;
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
  listenForKeys(store, lessons, setPresenter);
}
