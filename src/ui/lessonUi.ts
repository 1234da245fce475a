// Everything that needs the lessons' content, in a chunk of its own (the fourteen lessons'
// texts, figures and questions are not needed for the first frame): the Lesson panel and the
// header's navigation and presenter mode; the small screens' view switcher follows them. main.ts loads it
// right after start-up; window.gimbalLab.ready waits for it.
import { mountAuthoring, type Authoring, type AuthoringDeps, type LessonStore } from './authoring/authoring';
import { mountLessons, type LessonController, type LessonDeps } from './lessonPanel';
import { mountPresenter, type PresenterDeps } from './presenter';
import type { ViewSwitcher } from './smallScreens';

export interface LessonUiDeps extends LessonDeps, Omit<PresenterDeps, 'lessons'> {
  /** The small screens' view switcher (on the first screen): opening a lesson shows its first view. */
  readonly viewSwitcher: ViewSwitcher;
  /** Where a teacher's lessons are kept (local storage). */
  readonly lessonStorage: LessonStore;
  /** The page's hash at start-up when it was a lesson or collection link. */
  readonly linkAtStart: string | null;
  /** The lesson editor's work, handed over across a language switch. */
  readonly editorHandoff?: AuthoringDeps['handoff'];
}

export function mountLessonUi(deps: LessonUiDeps): { lessons: LessonController; authoring: Authoring } {
  // The kept lessons are registered before the Lesson panel reads the saved scene's lesson.
  const authoring = mountAuthoring({ store: deps.store, commands: deps.commands, panel: deps.panel, storage: deps.lessonStorage, linkAtStart: deps.linkAtStart, handoff: deps.editorHandoff });
  const lessons = mountLessons(deps);
  authoring.attach(lessons);
  deps.viewSwitcher.follow(lessons);
  mountPresenter({ ...deps, lessons });
  return { lessons, authoring };
}
