// A lesson document as data (docs/lesson-format.md): what parseLessonDocument reads from a
// file and serializeLessonDocument writes back. Plain JSON-like values only, so a document
// can be kept, compared, sent in a link and edited by the authoring UI; compile.ts turns one
// into the Lesson the panel, the session and the presenter use.
import type { EulerFrame, EulerOrder } from '../../math';
import type { WithheldFact } from '../../model/lessonSession';
import type { SceneInput } from '../../model/sceneInput';
import type { ViewOptions } from '../../model/store';
import type { ViewId } from '../types';
import type { LessonProblem } from './problem';

/** A text block of the document: as written, cross-references unresolved. */
export type DocBlock =
  | { readonly kind: 'p'; readonly text: string }
  | { readonly kind: 'math'; readonly tex: string }
  | { readonly kind: 'list'; readonly items: readonly string[] }
  | { readonly kind: 'figure'; readonly name: string; readonly params: Readonly<Record<string, string>> };

export interface DocStep {
  readonly caption: string;
  readonly time: number;
  readonly order?: EulerOrder;
  readonly frame?: EulerFrame;
}

export type DocNumberField = {
  readonly kind: 'number';
  readonly id: string;
  readonly label: string;
  readonly unit?: string;
  readonly tolerance: number;
  readonly period?: number;
  /** Asked only when this expression over the params is true (a template asking different things per question). */
  readonly when?: string;
};

export type DocChoiceField = {
  readonly kind: 'choice';
  readonly id: string;
  readonly label: string;
  readonly options: readonly { readonly value: string; readonly label: string }[];
  readonly when?: string;
  /** Options built by the draw (lists below): one per element of a list; `options` is then empty. */
  readonly optionsEach?: DocOptionsEach;
};

export type DocField = DocNumberField | DocChoiceField;

/** A value in an answer or a scene template: an expression (a string) or a literal number. */
export type DocExpr = string | number;

export interface DocMistake {
  readonly answer: Readonly<Record<string, DocExpr>>;
  readonly feedback: string;
  readonly when?: string;
  /** The misconception it stands for, a short name (e.g. "inverse-side"), reported with the verdict. */
  readonly name?: string;
  /** One mistake per element of this list (lists below): its when, answer and feedback see `item` and `index`. */
  readonly each?: string;
}

/** A rule of `canonical`: when `when` holds for the submitted answer (always, without it), the answer is judged as `answer`. */
export interface DocCanonicalRule {
  readonly when?: string;
  readonly answer: Readonly<Record<string, DocExpr>>;
}

/** A scene whose values may be expressions: any string starting with "=" is computed. */
export type DocSceneTemplate = { readonly [key: string]: DocSceneValue };
export type DocSceneValue = number | string | boolean | readonly DocSceneValue[] | DocSceneTemplate;

export interface DocTemplate {
  /** name → expression, in order (each may use the names before it). */
  readonly params: readonly (readonly [string, string])[];
  readonly where?: readonly string[];
  readonly tries?: number;
  readonly question: string;
  readonly fields: readonly DocField[];
  readonly solutions: readonly Readonly<Record<string, DocExpr>>[];
  readonly mistakes?: readonly DocMistake[];
  /** name → expression over the submitted answer (`answer("id")`) and the params, in order: for `canonical` and `comment`. */
  readonly given?: readonly (readonly [string, string])[];
  /** How an answer is brought to the solutions' form before it is judged: the first rule that holds. */
  readonly canonical?: readonly DocCanonicalRule[];
  /** Said after every wrong answer, about that answer (text with placeholders over `given`); never the right value. */
  readonly comment?: string;
  readonly hints: readonly string[];
  readonly working?: readonly string[];
  readonly explanation: string;
  readonly situation?: DocSceneTemplate;
  readonly reveal?: DocSceneTemplate;
  readonly revealView?: Partial<Pick<ViewOptions, 'antipodes' | 'sphereMode'>>;
  /** What this kind of question asks for besides the task's `withhold`: held back while it is open. */
  readonly withhold?: readonly WithheldFact[];
  /** Lists built by the draw (below): name → items, in order, each a name once built. */
  readonly lists?: readonly (readonly [string, readonly DocListItem[]])[];
}

// ---- Lists built by the draw, and variants of a kind (docs/lesson-format.md, "Lists built by the draw") ----

/** An item of a template's list: a text with placeholders, in the list only when `when` holds (always, without it). */
export interface DocListItem {
  readonly text: string;
  readonly when?: string;
}

/** A choice field's options built from a list: one per element, `value` an expression and `label` a text, both over `item` and `index`. */
export interface DocOptionsEach {
  readonly each: string;
  readonly value: string;
  readonly label: string;
}

/** A round whose question is one of several templates, drawn at random for each question. */
export interface DocVariants {
  readonly variants: readonly DocTemplate[];
}

/** An entry of `kinds`: a template, or variants of one kind of question. */
export type DocKind = DocTemplate | DocVariants;

/** The templates a kind may ask: itself, or its variants. */
export const kindTemplates = (kind: DocKind): readonly DocTemplate[] => ('variants' in kind ? kind.variants : [kind]);

export interface DocTask {
  readonly prompt: string;
  readonly withhold: readonly WithheldFact[];
  readonly rounds: number;
  /** A registered TypeScript question maker (src/lessons/doc/registry.ts) … */
  readonly generator?: string;
  /** … or a template in the expression language … */
  readonly template?: DocTemplate;
  /** … or several kinds of question: round k asks kinds[k] (the last kind past the list); exactly one of the three. */
  readonly kinds?: readonly DocKind[];
}

export interface LessonDocument {
  readonly id: string;
  /** Place in the catalogue (built-in lessons); the shown number is its rank. */
  readonly order?: number;
  readonly title: string;
  readonly short: string;
  readonly slides: string;
  readonly views: readonly ViewId[];
  readonly preset: SceneInput;
  readonly view?: Partial<Pick<ViewOptions, 'antipodes' | 'sphereMode'>>;
  readonly steps: readonly DocStep[];
  readonly task: DocTask;
  readonly text: readonly DocBlock[];
}

/** One problem found in a document: where, which field, and what is wrong. */
export interface DocumentError {
  readonly file: string;
  /** 1-based line in the file. */
  readonly line: number;
  /** The field's path, e.g. "steps[1].time", "task.template.params.b", "text". */
  readonly field: string;
  /** What is wrong, in English (the build's check and the API say it). */
  readonly message: string;
  /** The same as a code and values, said in the page's language beside the control (./problem.ts: documentErrorText). */
  readonly problem?: LessonProblem;
}
