// Everything that needs the lessons' content, in a chunk of its own (the fourteen lessons'
// texts, figures and questions are not needed for the first frame): the Lesson panel and the
// header's navigation, presenter mode, and the small screens' view switcher. main.ts loads it
// right after start-up; window.gimbalLab.ready waits for it.
import { mountLessons, type LessonController, type LessonDeps } from './lessonPanel';
import { mountPresenter, type PresenterDeps } from './presenter';
import { mountViewSwitcher } from './smallScreens';

export function mountLessonUi(deps: LessonDeps & Omit<PresenterDeps, 'lessons'> & { readonly views: HTMLElement }): LessonController {
  const lessons = mountLessons(deps);
  mountViewSwitcher(deps.views, lessons);
  mountPresenter({ ...deps, lessons });
  return lessons;
}
