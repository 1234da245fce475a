// Controls for small screens, shown by the stylesheet's media queries only (styles.css):
// a view switcher (on a phone one view at a time; the views not shown are display:none, so
// the render host skips them), and a button that folds the header's lessons into a menu.
// On a desktop both are hidden and change nothing. Both are on the first screen (main.ts),
// so a phone's first frame already shows one view under its switcher.
import { button, el } from '../dom/el';
import { onReset } from '../dom/resetHooks';
import { t } from '../i18n';
import type { ViewId } from '../lessons/types';
import type { LessonController } from './lessonPanel';

const VIEWS: readonly ViewId[] = ['gimbal', 'sphere', 'stage', 'plots'];

export interface ViewSwitcher {
  /** From now on, opening a lesson shows its first view (the lessons' chunk, once it is in). */
  follow(lessons: LessonController): void;
}

/** The view switcher, placed before the views, showing the rig. */
export function mountViewSwitcher(views: HTMLElement): ViewSwitcher {
  const bar = el('div', 'view-switcher');
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', t('views.switcher'));
  const buttons = VIEWS.map((id) => {
    const b = button(t('views.switch', { view: id }), () => show(id), { pressed: false, title: t('views.switchTitle', { view: id }) });
    b.dataset.view = id;
    return b;
  });
  bar.append(...buttons);
  views.before(bar);

  function show(id: ViewId): void {
    views.dataset.shown = id;
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.dataset.view === id));
  }
  show('gimbal');

  // With a lesson open a phone puts the lesson right after its view (styles.css, .lesson-open);
  // a lesson opened later starts at its title, just below the view.
  let lesson: string | undefined;
  let started = false;
  onReset(() => {
    lesson = undefined;
    started = false;
    views.parentElement?.classList.remove('lesson-open');
    show('gimbal');
  });
  return {
    follow(lessons) {
      lessons.subscribe((at) => {
        if (at.lesson?.id === lesson) return;
        lesson = at.lesson?.id;
        views.parentElement?.classList.toggle('lesson-open', lesson !== undefined);
        const first = at.lesson?.views[0];
        if (first) show(first);
        if (started && lesson !== undefined && getComputedStyle(views).position === 'sticky') {
          requestAnimationFrame(() => document.getElementById('lesson-title')?.scrollIntoView({ block: 'start' }));
        }
        started = true;
      });
    },
  };
}

/** A "Lessons" button that folds the lessons' navigation into a menu on a narrow header. */
export function mountLessonsMenu(header: HTMLElement, nav: HTMLElement): void {
  const toggle = button(t('page.lessonsNav'), () => setOpen(!header.classList.contains('lessons-open')), {
    className: 'lessons-menu-toggle',
  });
  toggle.setAttribute('aria-expanded', 'false');
  toggle.setAttribute('aria-controls', nav.id);
  const mark = el('span', undefined, '▾');
  mark.setAttribute('aria-hidden', 'true');
  toggle.append(mark);
  nav.before(toggle);

  function setOpen(open: boolean): void {
    header.classList.toggle('lessons-open', open);
    toggle.setAttribute('aria-expanded', String(open));
  }
  onReset(() => setOpen(false));
  // Picking a lesson closes the menu; so do a press outside the header and Escape inside it.
  nav.addEventListener('click', (event) => {
    if ((event.target as Element).closest('button')) setOpen(false);
  });
  document.addEventListener('pointerdown', (event) => {
    if (header.classList.contains('lessons-open') && !header.contains(event.target as Node)) setOpen(false);
  });
  header.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || !header.classList.contains('lessons-open')) return;
    event.stopPropagation();
    setOpen(false);
    toggle.focus();
  });
}
