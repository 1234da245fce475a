// The lesson session's named commands: open a lesson (its preset, one undo step), restart it,
// submit an answer (the reveal is one undo step), ask for a hint, the next question, go to a
// presenter step. Each computes the new session with ./session.ts and puts it in the store
// together with any scene change, so every panel sees one consistent change. The lesson panel
// and presenter mode only render what the store holds.
import { t } from '../i18n';
import { LESSONS } from './catalogue';
import { findLesson, isBuiltIn, lessonName, neighbourLesson } from './library';
import {
  challengeFor, closeSession, moreHints, nextQuestion, openSession, submitAnswer, taskSnapshot, type OpenOptions,
} from './session';
import { nextSeed } from './random';
import type { Answer, Lesson, TaskSnapshot } from './types';
import type { SceneInput } from '../model/sceneInput';
import type { Commands } from '../model/commands';
import type { LessonRules, LessonSession } from '../model/lessonSession';
import type { Progress } from '../model/progress';
import type { Store } from '../model/store';

export interface LessonCommands {
  /** Opens a lesson with its preset (undoable): the question left open there, else a fresh one. */
  open(id: string, step?: number): void;
  /** Opens the lesson afresh: its preset, a new question, attempts and streak at zero. */
  restart(id: string): void;
  submit(answer: Answer): void;
  nextQuestion(): void;
  moreHints(): void;
  goToStep(step: number): void;
  /** Next (+1) or previous (−1) step; past the last or first step, the next or previous lesson. */
  go(direction: 1 | -1): void;
  /** Brings back the scene the student had before the lessons' presets (the lesson stays open). */
  backToMyScene(): void;
  task(): TaskSnapshot | null;
  completed(): string[];
  /** What setScene's and links' lesson fields do (installed with commands.useLessonRules). */
  readonly rules: LessonRules;
}

export interface LessonCommandDeps {
  readonly store: Store;
  readonly commands: Commands;
  readonly progress: Progress;
  /** A scene named a lesson id that is not one of ours. */
  onUnknownLesson?(id: string): void;
  /** Moves the playhead to a step's time (the UI animates it); by default it jumps there. */
  moveTo?(time: number): void;
}

function withLinkSeed(session: LessonSession): LessonSession {
  const linkSeed = session.phase === 'answered' ? nextSeed(session.seed) : session.seed;
  return linkSeed === session.linkSeed ? session : Object.freeze({ ...session, linkSeed });
}

export function createLessonCommands({ store, commands, progress, onUnknownLesson, moveTo = commands.seek }: LessonCommandDeps): LessonCommands {
  const session = () => store.get().session;
  const openLesson = () => findLesson(session().lesson);
  const put = (next: LessonSession) => commands.setSession(withLinkSeed(next));

  const openWith = (lesson: Lesson, options: OpenOptions): void => {
    const before = store.get();
    const opened = openSession(before.session, lesson, options);
    const myScene = before.scene === before.session.lessonScene ? before.session.myScene : before.scene;
    const situation = rules.situation(before.session, opened) as SceneInput | undefined;
    commands.setScene(
      // The question's scene, at the step's moment (a presenter's step 1 starts at its own time).
      { ...lesson.preset, ...situation, time: lesson.steps[opened.step]?.time ?? lesson.preset.time },
      t('lesson.opened', { name: lessonName(lesson), title: lesson.title }),
      (scene) => withLinkSeed(Object.freeze({ ...opened, myScene, lessonScene: scene })),
    );
    // Each lesson's own view options; those it does not set go back to the defaults.
    commands.setView({ antipodes: false, sphereMode: 'stereographic', ...lesson.view });
  };

  const rules: LessonRules = {
    situation(before, after) {
      const lesson = findLesson(after.lesson);
      if (!lesson || after.phase !== 'asking') return undefined;
      if (before.lesson === after.lesson && before.seed === after.seed && before.round === after.round) return undefined;
      return challengeFor(lesson, after.seed, after.round).situation;
    },
    apply(current, input) {
      const id = input.lesson ?? current.lesson;
      if (id === '') return withLinkSeed(closeSession(current));
      const lesson = findLesson(id);
      if (!lesson) {
        onUnknownLesson?.(id);
        return withLinkSeed(closeSession(current));
      }
      const same = id === current.lesson;
      if (same && (input.seed === undefined || input.seed === current.seed)) return current;
      const seed = input.seed;
      return withLinkSeed(openSession(current, lesson, {
        ...(seed !== undefined ? { seed, answeredBefore: progress.wasAnswered(id, seed) } : {}),
        step: same ? current.step : 0,
      }));
    },
  };

  const lessonCommands: LessonCommands = {
    rules,
    open(id, step = 0) {
      const lesson = findLesson(id);
      if (!lesson) throw new RangeError(`no lesson with id ${JSON.stringify(id)}`);
      openWith(lesson, { step });
    },
    restart(id) {
      const lesson = findLesson(id);
      if (!lesson) throw new RangeError(`no lesson with id ${JSON.stringify(id)}`);
      openWith(lesson, { restart: true });
    },
    submit(answer) {
      const lesson = openLesson();
      if (!lesson) return;
      const asked = session();
      const { session: next, final, justDone } = submitAnswer(asked, lesson, answer);
      if (next === asked) return;
      progress.markAnswered(lesson.id, asked.seed);
      const { reveal, revealView } = challengeFor(lesson, asked.seed, asked.round);
      if (final && reveal) {
        commands.setScene(reveal, t('lesson.answerShown', { name: lessonName(lesson) }), (scene) =>
          withLinkSeed(Object.freeze({ ...next, lessonScene: scene })),
        );
      } else {
        put(next);
      }
      if (final && revealView) commands.setView(revealView);
      if (!justDone) return;
      const everDone = progress.isDone(lesson.id);
      progress.markDone(lesson.id);
      if (!everDone) commands.notify(t('lesson.done', { name: lessonName(lesson), title: lesson.title }));
    },
    nextQuestion() {
      const lesson = openLesson();
      if (!lesson || session().phase !== 'answered') return;
      const next = nextQuestion(session(), lesson);
      const situation = rules.situation(session(), next);
      if (situation === undefined) put(next);
      else commands.setScene(situation, t('lesson.nextQuestion', { name: lessonName(lesson) }), (scene) => withLinkSeed(Object.freeze({ ...next, lessonScene: scene })));
    },
    moreHints() {
      const lesson = openLesson();
      if (lesson) put(moreHints(session(), lesson));
    },
    goToStep(step) {
      const lesson = openLesson();
      const target = lesson?.steps[step];
      if (!target) return;
      commands.pause();
      put(Object.freeze({ ...session(), step }));
      const { order, frame } = store.get().scene;
      if (target.order && (target.order !== order || (target.frame ?? frame) !== frame)) commands.setOrder(target.order, target.frame ?? frame);
      moveTo(target.time);
    },
    go(direction) {
      const lesson = openLesson();
      if (!lesson) {
        if (direction > 0) lessonCommands.open(LESSONS[0]!.id);
        return;
      }
      const target = session().step + direction;
      if (target >= 0 && target < lesson.steps.length) {
        lessonCommands.goToStep(target);
        return;
      }
      const next = neighbourLesson(lesson.id, direction);
      if (next) lessonCommands.open(next.id, direction > 0 ? 0 : next.steps.length - 1);
    },
    backToMyScene() {
      const { myScene } = session();
      if (!myScene) return;
      commands.replaceScene(myScene, t('lesson.back'), { playing: false, session: Object.freeze({ ...session(), lessonScene: null }) });
    },
    task: () => taskSnapshot(session()),
    completed: () => progress.done().filter((id) => isBuiltIn(id)),
  };
  return lessonCommands;
}
