// The lesson session: which lesson is open, its presenter step, and where its task stands
// (the question's seed, attempts, streak, tries, hints, phase, verdict). It is a slice of the
// store beside the scene and outside the undo history: undoing a key edit never brings an
// answered question back, and answering never adds an undo step. The task's rules (what a
// submission does) are src/lessons/session.ts; this module only says what the slice holds.
import { t } from '../i18n';
import type { Scene } from './scene';

/** 'asking' while the question is open (nothing on screen may answer it), 'answered' after the verdict. */
export type TaskPhase = 'asking' | 'answered';

/**
 * What the last submission earned: 'retry' after a first wrong answer (same question, a second
 * try), 'wrong' after the second (the worked solution is shown), 'right' for a right one.
 */
export type TaskVerdict = 'none' | 'right' | 'retry' | 'wrong';

/**
 * Facts the open question may ask for; while it is open, panels and figures that would state
 * one of them hold it back ("predict first") and show it again with the reveal.
 */
export const WITHHELD_FACTS = [
  /** Which combination of a and c survives a lock, and its value (lock notes, the rig's words, lock figures). */
  'lock-combination',
  /** The Euler angles of an orientation in other orders or frames (readouts, key editor re-expressions). */
  'euler-angles',
  /** Products, inverses and conjugates of quaternions (the readouts' calculator). */
  'quaternion-algebra',
  /** The quaternion and axis-angle of the orientation on show (readouts, the key editor). */
  'quaternion',
  /** The rotation matrix of the orientation on show (readouts). */
  'matrix',
  /** Values along an interpolation at a given moment: weights, angles turned, leads, speeds (lesson figures). */
  'interpolation',
  /** Path lengths and speeds of the two methods (plot captions, figures). */
  'path-measures',
] as const;
export type WithheldFact = (typeof WITHHELD_FACTS)[number];

/** An open question of a lesson the student left, kept so that coming back asks it again. */
export interface ParkedQuestion {
  readonly seed: number;
  readonly round: number;
  readonly attempt: number;
  readonly streak: number;
  readonly wrong: number;
  readonly tries: number;
  readonly hintsShown: number;
  readonly done: boolean;
  readonly practice: boolean;
}

export interface LessonSession extends ParkedQuestion {
  /** The open lesson's id, or '' when none is open. */
  readonly lesson: string;
  /**
   * The seed a link or a reload carries: the open question's while it is asked, the next
   * question's once it is answered (so a reload never asks an answered question again).
   */
  readonly linkSeed: number;
  /** The presenter step on show (0-based). */
  readonly step: number;
  readonly phase: TaskPhase;
  readonly verdict: TaskVerdict;
  /** What the student was last told: the verdict on the last answer, or what to do next. */
  readonly feedback: string;
  /** After the second wrong try: the question's worked solution, in plain text (TeX between $ signs). */
  readonly solution: string;
  /** What the open question asks for (see WITHHELD_FACTS). */
  readonly withhold: readonly WithheldFact[];
  /** Open questions of lessons left, by lesson id. */
  readonly parked: Readonly<Record<string, ParkedQuestion>>;
  /** The student's own scene from before the first lesson opened ("Back to my scene"), if any. */
  readonly myScene: Scene | null;
  /** The scene a lesson's preset or reveal made, until the student changes it. */
  readonly lessonScene: Scene | null;
}

export const NO_WITHHOLDING: readonly WithheldFact[] = Object.freeze([]);

export function emptySession(): LessonSession {
  return Object.freeze({
    lesson: '', linkSeed: 0, step: 0, seed: 0, round: 0, attempt: 0, streak: 0, wrong: 0, tries: 0, hintsShown: 0, done: false,
    practice: false, phase: 'asking', verdict: 'none', feedback: '', solution: '', withhold: NO_WITHHOLDING,
    parked: Object.freeze({}), myScene: null, lessonScene: null,
  });
}

/** True while a question is open that asks for `fact`: whatever would state it must be held back. */
export function isWithheld(session: LessonSession, fact: WithheldFact): boolean {
  return session.lesson !== '' && session.phase === 'asking' && session.withhold.includes(fact);
}

/**
 * How a scene input's lesson fields (setScene, a link, the saved scene) change the session:
 * implemented by the lessons (src/lessons/sessionCommands.ts), which know the lessons'
 * questions; until they are loaded the input waits.
 */
export interface LessonRules {
  apply(session: LessonSession, input: { readonly lesson?: string; readonly seed?: number }): LessonSession;
  /** The scene a newly asked question is set in (its pose on the rig), if it has one; setScene input. */
  situation(before: LessonSession, after: LessonSession): unknown;
}

/**
 * True when the rig's angle values must be held back: the open question asks for Euler angles
 * the lab computed (a new order, a quaternion's angles), or for what survives the lock the rig
 * is in (at lock the computed angles carry the surviving combination in the first angle).
 */
export function rigAnglesHeld(session: LessonSession, scene: Scene, locked: boolean, time: number): boolean {
  if (betweenKeysHeld(session, scene, time)) return true;
  const computed = scene.compare[0] !== 'euler' || scene.keyframes.some((k) => k.derived === true);
  if (!computed) return false;
  return isWithheld(session, 'euler-angles') || (locked && isWithheld(session, 'lock-combination'));
}

/**
 * True when the open question asks for a value along an interpolation and the playhead is
 * between keys: then every number describing the orientation there (angles, quaternion,
 * matrix) would answer it.
 */
export function betweenKeysHeld(session: LessonSession, scene: Scene, time: number): boolean {
  return isWithheld(session, 'interpolation') && !scene.keyframes.some((k) => k.time === time);
}

/** The placeholder a panel shows in place of a withheld value (in the page's language, chosen before this module loads). */
export const WITHHELD_TEXT = t('withheld.text');
