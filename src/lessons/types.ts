// What a lesson is: a short text (with formulas), a preset scene the views switch to, steps a
// presenter walks through, and a small task the app checks against the store.
import type { Commands } from '../model/commands';
import type { AppState, ViewOptions } from '../model/store';
import type { SceneInput } from '../model/sceneInput';

/**
 * Text blocks. Strings are the project's own; `$…$` inside a paragraph is inline TeX,
 * a 'math' block is display TeX (both typeset with KaTeX, see ./text.ts).
 */
export type Block =
  | { readonly kind: 'p'; readonly text: string }
  | { readonly kind: 'math'; readonly tex: string }
  | { readonly kind: 'list'; readonly items: readonly string[] };

export const p = (text: string): Block => ({ kind: 'p', text });
export const math = (tex: string): Block => ({ kind: 'math', tex });
export const list = (...items: string[]): Block => ({ kind: 'list', items });

export type ViewId = 'gimbal' | 'sphere' | 'stage' | 'plots';

/** One slide of the lesson in presenter mode: a caption, and where the playhead goes. */
export interface Step {
  readonly caption: string;
  readonly time: number;
}

export interface TaskResult {
  readonly done: boolean;
  /** What the student sees: what is still missing, or why it worked. */
  readonly feedback: string;
}

/** Interactive part of a lesson inside the lesson panel (a calculator, a live formula). */
export interface LessonWidget {
  readonly element: HTMLElement;
  /** Called after store changes (throttled while playing); must be cheap when nothing changed. */
  update(state: AppState): void;
  /** Whatever the task reads from the widget (e.g. the calculator's inputs). */
  value?(): unknown;
}

export interface WidgetContext {
  /** Widgets may offer a control of their own (e.g. the SLERP path); it goes through commands. */
  readonly commands: Commands;
  /** Asks the panel to check the task again (the widget's value changed). */
  recheck(): void;
}

export interface Lesson {
  /** Slug used in scene.lesson and the URL; matches /^[a-z0-9-]{1,40}$/. */
  readonly id: string;
  readonly title: string;
  /** A word or two for the header navigation. */
  readonly short: string;
  readonly text: readonly Block[];
  /** A complete scene (order, frame, keys, methods, path, time): the views switch to it. */
  readonly preset: Required<Omit<SceneInput, 'lesson'>>;
  /** The views that matter for this lesson (one or two): presenter mode maximises these. */
  readonly views: readonly ViewId[];
  readonly steps: readonly Step[];
  readonly task: {
    readonly prompt: string;
    /** Reads the store (and the widget's value, if the lesson has one); pure. */
    check(state: AppState, widgetValue: unknown): TaskResult;
  };
  readonly widget?: (context: WidgetContext) => LessonWidget;
  /** View options the lesson switches on when it opens (e.g. the −q antipodes). */
  readonly view?: Partial<ViewOptions>;
}
