// What a lesson is: a short text with figures of its own, a preset scene the views switch to,
// steps a presenter walks through, and a task: questions with fresh numbers that the student
// answers with a prediction, checked when submitted (see ./judge.ts and src/ui/lessonPanel.ts).
import type { EulerFrame, EulerOrder } from '../math';
import type { Commands } from '../model/commands';
import type { TaskPhase, TaskVerdict, WithheldFact } from '../model/lessonSession';
import type { AppState, ViewOptions } from '../model/store';
import type { SceneInput } from '../model/sceneInput';
import type { Random } from './random';

/** A widget that lives inside the lesson text, beside the paragraph it explains. */
export interface LessonWidget {
  readonly element: HTMLElement;
  /** Called after store changes (throttled while playing); must be cheap when nothing changed. */
  update(state: AppState): void;
}

export interface WidgetContext {
  /** Widgets may offer a control of their own (e.g. the SLERP path); it goes through commands. */
  readonly commands: Commands;
}

/**
 * Text blocks. Strings are the project's own; `$…$` inside a paragraph is inline TeX, a
 * 'math' block is display TeX (both typeset with KaTeX, see ./text.ts); a 'figure' is one
 * of the lesson's own widgets, placed where the text refers to it.
 */
export type Block =
  | { readonly kind: 'p'; readonly text: string }
  | { readonly kind: 'math'; readonly tex: string }
  | { readonly kind: 'list'; readonly items: readonly string[] }
  | {
      readonly kind: 'figure';
      readonly make: (context: WidgetContext) => LessonWidget;
      /** What the figure states: it is held back while the open question asks for one of these. */
      readonly holds: readonly WithheldFact[];
    };

/** The blocks a question may use: text and formulas, no widgets. */
export type TextBlock = Exclude<Block, { kind: 'figure' }>;

export const p = (text: string): TextBlock => ({ kind: 'p', text });
export const math = (tex: string): TextBlock => ({ kind: 'math', tex });
export const list = (...items: string[]): TextBlock => ({ kind: 'list', items });
export const figure = (make: (context: WidgetContext) => LessonWidget, holds: readonly WithheldFact[] = []): FigureBlock => ({ kind: 'figure', make, holds });

export type ViewId = 'gimbal' | 'sphere' | 'stage' | 'plots';

/** One slide of the lesson in presenter mode: a caption, and where the playhead goes. */
export interface Step {
  readonly caption: string;
  readonly time: number;
  /** The Euler order (and frame) the rig shows at this step, when the caption is about another order. */
  readonly order?: EulerOrder;
  readonly frame?: EulerFrame;
}

/** A number the student types (a decimal, or an expression such as sqrt(2)/2; see ./expression.ts). */
export interface NumberField {
  readonly kind: 'number';
  readonly id: string;
  /** The field's accessible name and visible label. */
  readonly label: string;
  readonly unit?: string;
  /** How far from an accepted value an answer may be and still count. */
  readonly tolerance: number;
  /** Values equal modulo this period count as the same (360 for angles in degrees). */
  readonly period?: number;
}

/** One option out of a few (radio buttons, or a list box for many). */
export interface ChoiceField {
  readonly kind: 'choice';
  readonly id: string;
  readonly label: string;
  readonly options: readonly { readonly value: string; readonly label: string }[];
}

export type AnswerField = NumberField | ChoiceField;

/** A submitted answer: numbers for number fields, option values for choices, by field id. */
export type Answer = Readonly<Record<string, number | string>>;

/** A typical wrong answer, recognised and explained (the feedback never states the right value). */
export interface Mistake {
  readonly answer: Answer;
  readonly feedback: string;
  /** The misconception it stands for (a short name), reported with the verdict. */
  readonly misconception?: string;
}

/** One question with its own numbers. */
export interface Challenge {
  readonly question: readonly TextBlock[];
  readonly fields: readonly AnswerField[];
  /** Accepted answers (each number within its field's tolerance); the first is the canonical one. */
  readonly solutions: readonly Answer[];
  /** Typical wrong answers the checker recognises. */
  readonly mistakes: readonly Mistake[];
  /** Brings an answer to the solutions' form before comparing (e.g. a unit axis); the identity if absent. */
  readonly canonical?: (answer: Answer) => Answer;
  /** Said after a wrong answer, about that answer (e.g. what it does instead); never the right value. */
  readonly comment?: (answer: Answer) => string;
  /** Why the right answer is right, said after a correct answer (in words, without the value). */
  readonly explanation: string;
  /** Escalating hints: first what to look at, then which control or formula to use. */
  readonly hints: readonly string[];
  /** The scene the question is asked in (e.g. the rig in the question's pose), applied when it is asked. */
  readonly situation?: SceneInput;
  /** What the app shows after a submission, right or wrong: a scene (the lesson id is kept). */
  readonly reveal?: SceneInput;
  /** View options switched on with the reveal (e.g. the −q antipodes). */
  readonly revealView?: Partial<ViewOptions>;
  /** What this question asks for: panels and figures hold these back while it is open. */
  readonly withhold?: readonly WithheldFact[];
  /** The worked solution's steps with this question's numbers, shown after the second wrong try. */
  readonly working?: readonly TextBlock[];
}

export interface Task {
  /** What every question of the task asks, in one sentence. */
  readonly prompt: string;
  /** What its questions ask for: panels and figures that state one of these hold it back while a question is open. */
  readonly withhold: readonly WithheldFact[];
  /** Correct answers in a row, each on a fresh question, that complete the task. */
  readonly rounds: number;
  /** The question drawn from `random` (fresh per attempt); `round` = right answers in a row so far. */
  make(random: Random, round: number): Challenge;
}

/** Makes a question of a built-in lesson (named in its document's task as `generator:`); gets the lesson's preset. */
export type Generator = (random: Random, round: number, preset: Preset) => Challenge;

/** A lesson's own figure: its widget factory and what it states (held back while a question asks for one of these). */
export type FigureBlock = Extract<Block, { kind: 'figure' }>;

/**
 * The TypeScript side of a built-in lesson, by name: figures its document places with
 * "::: figure <name>", question makers its task names with `generator:`.
 */
export interface LessonParts {
  readonly figures: Readonly<Record<string, FigureBlock>>;
  readonly generators?: Readonly<Record<string, Generator>>;
}

/** A preset is a complete scene (order, frame, keys, methods, path, time); lesson and seed are set on opening. */
export type Preset = Required<Omit<SceneInput, 'lesson' | 'seed'>>;

export interface Lesson {
  /** Slug used in scene.lesson and the URL; matches /^[a-z0-9-]{1,40}$/. */
  readonly id: string;
  readonly title: string;
  /** A word or two for the header navigation. */
  readonly short: string;
  /** The lecture slides the lesson follows, for the kicker ("slides 13–15"). */
  readonly slides: string;
  readonly text: readonly Block[];
  readonly preset: Preset;
  /** The views that matter for this lesson (one or two): presenter mode maximises these. */
  readonly views: readonly ViewId[];
  readonly steps: readonly Step[];
  readonly task: Task;
  /** View options the lesson switches on when it opens (e.g. the −q antipodes). */
  readonly view?: Partial<ViewOptions>;
}

/** What window.gimbalLab.getState().task reports about the open lesson's task. */
export interface TaskSnapshot {
  readonly lesson: string;
  /** Completed since the lesson (or its seed) was last opened. */
  readonly done: boolean;
  /** What the student was last told: the verdict on the last answer, or what to do next. */
  readonly feedback: string;
  /** 1 for the first question since the lesson opened, then 2, 3, … */
  readonly attempt: number;
  /** Right answers in a row so far, and how many the task needs. */
  readonly streak: number;
  readonly rounds: number;
  /** The current question in plain text (TeX kept between $ signs). */
  readonly question: string;
  /** 'asking' until the answer is right or wrong twice, then 'answered' until the next question. */
  readonly phase: TaskPhase;
  /** The last verdict: 'retry' after a first wrong answer, 'wrong' after the second, 'right'. */
  readonly verdict: TaskVerdict;
  /** Wrong tries on this question so far. */
  readonly tries: number;
  /** After the second wrong try, the worked solution (plain text, TeX between $ signs); else ''. */
  readonly solution: string;
  /** The question was answered before in this browser (a replayed seed): it does not count. */
  readonly practice: boolean;
  /** The seed of the question on show. */
  readonly seed: number;
}
