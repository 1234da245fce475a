// The lesson session's rules: a second try after a first wrong answer, then the worked
// solution; only first-try right answers count; a lesson left keeps its open question; a
// replayed seed is practice.
import { describe, expect, it } from 'vitest';
import { lessonById } from '../../../src/lessons/catalogue';
import { challengeFor, closeSession, nextQuestion, openSession, submitAnswer, taskSnapshot } from '../../../src/lessons/session';
import type { Answer, Challenge, Lesson } from '../../../src/lessons/types';
import { emptySession, isWithheld } from '../../../src/model/lessonSession';

const tweening = lessonById('tweening')!;
const lock = lessonById('gimbal-lock')!;

function rightAnswer(challenge: Challenge): Answer {
  return challenge.solutions[0]!;
}

/** An answer no solution or mistake matches: every number field far off, every choice the first wrong option. */
function wrongAnswer(challenge: Challenge): Answer {
  const out: Record<string, number | string> = {};
  for (const f of challenge.fields) {
    const right = challenge.solutions[0]![f.id];
    if (f.kind === 'number') out[f.id] = (right as number) + 1234.5;
    else out[f.id] = f.options.find((o) => !challenge.solutions.some((s) => s[f.id] === o.value))!.value;
  }
  return out;
}

const asked = (lesson: Lesson, seed = 7) => openSession(emptySession(), lesson, { seed });
const challengeOf = (lesson: Lesson, s: ReturnType<typeof asked>) => challengeFor(lesson, s.seed, s.round);

describe('the lesson session', () => {
  it('opens a lesson on a question of the given seed, asking', () => {
    const s = asked(tweening, 11);
    expect(s).toMatchObject({ lesson: 'tweening', seed: 11, attempt: 0, streak: 0, tries: 0, phase: 'asking', verdict: 'none' });
    expect(taskSnapshot(s)).toMatchObject({ lesson: 'tweening', attempt: 1, phase: 'asking', seed: 11 });
  });

  it('gives a second try on the same question after a first wrong answer, never stating the value', () => {
    const s = asked(tweening);
    const challenge = challengeOf(tweening, s);
    const first = submitAnswer(s, tweening, wrongAnswer(challenge));
    expect(first.final).toBe(false);
    expect(first.session).toMatchObject({ phase: 'asking', verdict: 'retry', tries: 1, seed: s.seed, solution: '' });
    expect(first.session.feedback).toMatch(/Try this question once more/);
    const value = String(challenge.solutions[0]!['y']);
    expect(first.session.feedback).not.toContain(value);
  });

  it('shows the worked solution, with its numbers, after the second wrong answer', () => {
    const s = asked(tweening);
    const challenge = challengeOf(tweening, s);
    const once = submitAnswer(s, tweening, wrongAnswer(challenge)).session;
    const twice = submitAnswer(once, tweening, wrongAnswer(challenge));
    expect(twice.final).toBe(true);
    expect(twice.session).toMatchObject({ phase: 'answered', verdict: 'wrong', tries: 2 });
    expect(twice.session.solution).toMatch(/^Worked solution\./);
    const y = challenge.solutions[0]!['y'] as number;
    expect(twice.session.solution).toContain(String(Number(y.toFixed(3))));
    // Then fresh numbers.
    const next = nextQuestion(twice.session, tweening);
    expect(next).toMatchObject({ phase: 'asking', tries: 0, attempt: 1, solution: '' });
    expect(next.seed).not.toBe(s.seed);
  });

  it('counts only a first-try right answer towards the streak', () => {
    const s = asked(lock);
    const challenge = challengeOf(lock, s);
    const retry = submitAnswer(s, lock, wrongAnswer(challenge)).session;
    const right = submitAnswer(retry, lock, rightAnswer(challenge));
    expect(right.session).toMatchObject({ verdict: 'right', phase: 'answered', streak: 0, done: false });
    const fresh = nextQuestion(right.session, lock);
    const first = submitAnswer(fresh, lock, rightAnswer(challengeOf(lock, fresh)));
    expect(first.session.streak).toBe(1);
  });

  it('completes the task after `rounds` first-try right answers in a row', () => {
    let s = asked(lock, 3);
    for (let round = 1; round <= lock.task.rounds; round++) {
      const result = submitAnswer(s, lock, rightAnswer(challengeOf(lock, s)));
      expect(result.justDone).toBe(round === lock.task.rounds);
      s = round < lock.task.rounds ? nextQuestion(result.session, lock) : result.session;
    }
    expect(s.done).toBe(true);
  });

  it('keeps the open question of a lesson left, and asks it again on coming back', () => {
    const s = submitAnswer(asked(tweening, 21), tweening, wrongAnswer(challengeOf(tweening, asked(tweening, 21)))).session;
    const away = openSession(s, lock);
    expect(away.lesson).toBe('gimbal-lock');
    const back = openSession(away, tweening);
    expect(back).toMatchObject({ lesson: 'tweening', seed: 21, tries: 1, phase: 'asking' });
    expect(openSession(closeSession(s), tweening)).toMatchObject({ seed: 21 });
    // A restart asks afresh.
    expect(openSession(away, tweening, { restart: true }).seed).not.toBe(21);
  });

  it('asks a replayed seed as practice: a right answer does not count', () => {
    const s = openSession(emptySession(), tweening, { seed: 5, answeredBefore: true });
    const result = submitAnswer(s, tweening, rightAnswer(challengeOf(tweening, s)));
    expect(result.session).toMatchObject({ verdict: 'right', streak: 0, done: false });
    expect(result.justDone).toBe(false);
    expect(result.session.feedback).toMatch(/practice/);
  });

  it('holds back what the open question asks for while it is asked, and only then', () => {
    const s = asked(lock);
    expect(isWithheld(s, 'lock-combination')).toBe(true);
    const done = submitAnswer(s, lock, rightAnswer(challengeOf(lock, s))).session;
    expect(isWithheld(done, 'lock-combination')).toBe(false);
  });
});
