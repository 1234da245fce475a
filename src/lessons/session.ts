// The lesson session's rules: what opening a lesson, answering, asking for a hint and moving on
// do to the session slice of the store (src/model/lessonSession.ts). Pure functions of the
// session and the lesson; src/lessons/sessionCommands.ts applies them to the store.
//
// A question is asked until it is answered right, or wrong twice: after a first wrong answer the
// student tries the same question again (the verdict names what is off, never the value); after
// the second the worked solution of that question is shown. Only a first-try right answer counts
// towards the streak, so a choice between two options cannot be passed by trying both.
import { t } from '../i18n';
import { judge } from './judge';
import { freshSeed, nextSeed, questionRandom } from './random';
import { findLesson } from './library';
import { blocksToText } from './text';
import type { Answer, Challenge, Lesson, NumberField, TaskSnapshot } from './types';
import { emptySession, NO_WITHHOLDING, type LessonSession, type ParkedQuestion } from '../model/lessonSession';

/** Wrong tries on one question before its worked solution is shown. */
export const TRIES_PER_QUESTION = 2;

export const ASK = t('session.ask');
const PRACTICE_NOTE = t('session.practice');

/** The question on show, computed once per (lesson, seed, round); per lesson object, so an edited lesson asks afresh. */
const challenges = new WeakMap<Lesson, Map<string, Challenge>>();
const CHALLENGE_CACHE = 64;

export function challengeFor(lesson: Lesson, seed: number, round: number): Challenge {
  const key = `${seed}:${round}`;
  let cache = challenges.get(lesson);
  if (!cache) challenges.set(lesson, (cache = new Map()));
  let challenge = cache.get(key);
  if (!challenge) {
    challenge = lesson.task.make(questionRandom(seed, lesson.id), round);
    if (cache.size >= CHALLENGE_CACHE) cache.delete(cache.keys().next().value!);
    cache.set(key, challenge);
  }
  return challenge;
}

/** The open lesson's question, or null when no lesson (of ours) is open. */
export function currentChallenge(session: LessonSession): Challenge | null {
  const lesson = findLesson(session.lesson);
  return lesson ? challengeFor(lesson, session.seed, session.round) : null;
}

function question(lesson: Lesson, seed: number, round: number, fields: Partial<ParkedQuestion> = {}): Partial<LessonSession> {
  const challenge = challengeFor(lesson, seed, round);
  const wrong = fields.wrong ?? 0;
  return {
    seed, round, tries: 0, phase: 'asking', verdict: 'none', feedback: ASK, solution: '',
    hintsShown: Math.min(wrong, challenge.hints.length), withhold: challenge.withhold ?? lesson.task.withhold ?? NO_WITHHOLDING, ...fields,
  };
}

function park(session: LessonSession): LessonSession['parked'] {
  if (session.lesson === '') return session.parked;
  const answered = session.phase === 'answered';
  const parked: ParkedQuestion = {
    seed: answered ? nextSeed(session.seed) : session.seed,
    round: answered ? session.streak : session.round,
    attempt: answered ? session.attempt + 1 : session.attempt,
    streak: session.streak, wrong: session.wrong, tries: answered ? 0 : session.tries,
    hintsShown: answered ? 0 : session.hintsShown, done: session.done, practice: answered ? false : session.practice,
  };
  return Object.freeze({ ...session.parked, [session.lesson]: Object.freeze(parked) });
}

export interface OpenOptions {
  /** Ask this seed's question (a link, a test) instead of a fresh one or the one left open. */
  readonly seed?: number;
  readonly step?: number;
  /** Start the lesson over: a fresh question, attempts and streak at zero. */
  readonly restart?: boolean;
  /** The seed's question was answered before in this browser: ask it as practice. */
  readonly answeredBefore?: boolean;
}

/**
 * The session with `lesson` open. A lesson left with a question open asks that question again
 * when it is opened the plain way; a given seed, or a restart, asks from the start.
 */
export function openSession(session: LessonSession, lesson: Lesson, options: OpenOptions = {}): LessonSession {
  const parked = park(session);
  const step = Math.min(Math.max(0, options.step ?? 0), lesson.steps.length - 1);
  const kept = options.seed === undefined && !options.restart ? parked[lesson.id] : undefined;
  const rest: Record<string, ParkedQuestion> = { ...parked };
  delete rest[lesson.id];
  const base = { ...session, lesson: lesson.id, step, parked: Object.freeze(rest) };
  if (kept) return Object.freeze({ ...base, ...question(lesson, kept.seed, kept.round, kept) }) as LessonSession;
  const seed = options.seed ?? freshSeed();
  return Object.freeze({
    ...base, attempt: 0, streak: 0, wrong: 0, done: false, practice: options.answeredBefore === true,
    ...question(lesson, seed, 0),
  }) as LessonSession;
}

/** No lesson open; the open question is kept for when the student comes back. */
export function closeSession(session: LessonSession): LessonSession {
  return Object.freeze({ ...emptySession(), parked: park(session), myScene: session.myScene });
}

/** What a submission did: the new session, and what the app shows with it. */
export interface Submission {
  readonly session: LessonSession;
  /** The verdict is final for this question (right, or wrong twice): the reveal is shown. */
  readonly final: boolean;
  /** The task was completed by this answer. */
  readonly justDone: boolean;
}

/** Judges `answer` to the open question. A session that is not asking is returned unchanged. */
export function submitAnswer(session: LessonSession, lesson: Lesson, answer: Answer): Submission {
  const unchanged = { session, final: false, justDone: false };
  if (session.lesson !== lesson.id || session.phase !== 'asking') return unchanged;
  const challenge = challengeFor(lesson, session.seed, session.round);
  const verdict = judge(challenge, answer);
  const practice = session.practice ? ` ${PRACTICE_NOTE}` : '';
  if (verdict.correct) {
    const firstTry = session.tries === 0 && !session.practice;
    const streak = firstTry ? session.streak + 1 : session.streak;
    const justDone = firstTry && !session.done && streak >= lesson.task.rounds;
    const second = session.tries > 0 ? ` ${t('session.secondTry')}` : '';
    return {
      session: Object.freeze({
        ...session, streak, done: session.done || justDone, phase: 'answered', verdict: 'right',
        feedback: `${verdict.feedback}${second}${practice}`, solution: '',
      }),
      final: true,
      justDone,
    };
  }
  const tries = session.tries + 1;
  const wrong = session.wrong + 1;
  const hintsShown = Math.max(session.hintsShown, Math.min(wrong, challenge.hints.length));
  if (tries < TRIES_PER_QUESTION) {
    return {
      session: Object.freeze({
        ...session, tries, wrong, hintsShown, streak: 0, verdict: 'retry',
        feedback: `${verdict.feedback} ${t('session.onceMore')}${practice}`,
      }),
      final: false,
      justDone: false,
    };
  }
  return {
    session: Object.freeze({
      ...session, tries, wrong, hintsShown, streak: 0, phase: 'answered', verdict: 'wrong',
      feedback: `${verdict.feedback}${practice}`, solution: workedSolution(challenge),
    }),
    final: true,
    justDone: false,
  };
}

/** The next question, with fresh numbers (after an answer). */
export function nextQuestion(session: LessonSession, lesson: Lesson): LessonSession {
  if (session.lesson !== lesson.id) return session;
  const seed = nextSeed(session.seed);
  return Object.freeze({
    ...session, attempt: session.attempt + 1, practice: false,
    ...question(lesson, seed, session.streak, { wrong: session.wrong }),
  }) as LessonSession;
}

/** One more hint on show. */
export function moreHints(session: LessonSession, lesson: Lesson): LessonSession {
  const challenge = challengeFor(lesson, session.seed, session.round);
  const hintsShown = Math.min(challenge.hints.length, session.hintsShown + 1);
  return hintsShown === session.hintsShown ? session : Object.freeze({ ...session, hintsShown });
}

function valueText(field: Challenge['fields'][number], value: number | string | undefined): string {
  if (value === undefined) return '';
  if (field.kind === 'choice') return field.options.find((o) => o.value === value)?.label ?? String(value);
  const unit = (field as NumberField).unit ?? '';
  const rounded = Math.abs(value as number) < 1e-9 ? 0 : Number((value as number).toFixed(3));
  return `${String(rounded).replace('-', '−')}${unit}`;
}

/**
 * The worked solution of a question: its own steps where the lesson wrote them, then the
 * answer field by field and why it is so.
 */
export function workedSolution(challenge: Challenge): string {
  const solution = challenge.solutions[0] ?? {};
  const values = challenge.fields.map((f) => `${f.label}: ${valueText(f, solution[f.id])}`).join('; ');
  const steps = challenge.working ? `${blocksToText(challenge.working)} ` : '';
  return t('session.worked', { steps, values, explanation: challenge.explanation });
}

/** What window.gimbalLab.getState().task reports. */
export function taskSnapshot(session: LessonSession): TaskSnapshot | null {
  const lesson = findLesson(session.lesson);
  if (!lesson) return null;
  const challenge = challengeFor(lesson, session.seed, session.round);
  return {
    lesson: lesson.id, done: session.done, feedback: session.feedback, attempt: session.attempt + 1, streak: session.streak,
    rounds: lesson.task.rounds, question: blocksToText(challenge.question), phase: session.phase, verdict: session.verdict,
    tries: session.tries, solution: session.solution, practice: session.practice, seed: session.seed,
  };
}
