// Every lesson's task, checked the same way on many seeds: the question is reproducible from
// its seed and fresh on every attempt, the accepted answers pass, the typical mistakes and the
// cheap answers fail, and no verdict, hint or explanation ever prints the value asked for.
import { describe, expect, it } from 'vitest';
import { LESSONS } from '../../../src/lessons/catalogue';
import { judge, matches } from '../../../src/lessons/judge';
import { nextSeed, questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Answer, Challenge, Lesson } from '../../../src/lessons/types';
import { defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';
import { fmt } from '../../../src/text/format';

const SEEDS = Array.from({ length: 40 }, (_, i) => 1000 + 7919 * i);
const each = LESSONS.map((l) => [l.id, l] as const);

/** The question of attempt `attempt`: each answer moves the seed on by nextSeed, as the panel does. */
function make(lesson: Lesson, seed: number, attempt: number, round = 0): Challenge {
  let s = seed;
  for (let i = 0; i < attempt; i++) s = nextSeed(s);
  return lesson.task.make(questionRandom(s, lesson.id), round);
}

function allChallenges(lesson: Lesson): Challenge[] {
  return SEEDS.flatMap((seed) => Array.from({ length: lesson.task.rounds }, (_, round) => make(lesson, seed, round, round)));
}

/** The digits a verdict must not print: each non-round number of the accepted answer, as the app would write it. */
function answerTexts(challenge: Challenge): string[] {
  const texts: string[] = [];
  for (const field of challenge.fields) {
    if (field.kind !== 'number') continue;
    const value = challenge.solutions[0]![field.id] as number;
    const round = Math.abs(value * 2 - Math.round(value * 2)) < 1e-9;
    if (!round && Math.abs(value) >= 0.05) texts.push(fmt(value, 2), fmt(Math.abs(value), 2));
  }
  return texts;
}

/** Wrong on purpose: every number shifted well past its tolerance, every choice moved to another option. */
function wrongEverywhere(challenge: Challenge): Answer {
  const answer: Record<string, number | string> = {};
  for (const field of challenge.fields) {
    const right = challenge.solutions[0]![field.id]!;
    if (field.kind === 'number') answer[field.id] = (right as number) + 37 * field.tolerance + 0.37;
    else answer[field.id] = field.options.find((o) => o.value !== right)!.value;
  }
  return answer;
}

function cheapAnswers(challenge: Challenge): Answer[] {
  const zeros: Record<string, number | string> = {};
  const firsts: Record<string, number | string> = {};
  const lasts: Record<string, number | string> = {};
  for (const field of challenge.fields) {
    zeros[field.id] = field.kind === 'number' ? 0 : field.options[0]!.value;
    firsts[field.id] = field.kind === 'number' ? 1 : field.options[0]!.value;
    lasts[field.id] = field.kind === 'number' ? -1 : field.options[field.options.length - 1]!.value;
  }
  return [zeros, firsts, lasts];
}

describe.each(each)('the %s task', (id, lesson) => {
  it('asks the same question for the same seed and attempt', () => {
    for (const seed of SEEDS.slice(0, 10)) {
      const a = make(lesson, seed, 3);
      const b = make(lesson, seed, 3);
      expect(blocksToText(a.question)).toBe(blocksToText(b.question));
      expect(a.solutions).toEqual(b.solutions);
    }
  });

  it('asks fresh numbers on the next attempt, and on another seed', () => {
    const fresh = SEEDS.filter((seed) => blocksToText(make(lesson, seed, 0).question) !== blocksToText(make(lesson, seed, 1).question));
    expect(fresh.length).toBeGreaterThanOrEqual(SEEDS.length * 0.9);
    const others = SEEDS.filter((seed) => blocksToText(make(lesson, seed, 0).question) !== blocksToText(make(lesson, seed + 1, 0).question));
    expect(others.length).toBeGreaterThanOrEqual(SEEDS.length * 0.9);
  });

  it('accepts every accepted answer, and recognises none of its mistakes as right', () => {
    for (const challenge of allChallenges(lesson)) {
      expect(challenge.solutions.length).toBeGreaterThan(0);
      for (const solution of challenge.solutions) {
        const verdict = judge(challenge, solution);
        expect(verdict.correct, `${id}: ${blocksToText(challenge.question)}`).toBe(true);
        expect(verdict.feedback.startsWith('Right.')).toBe(true);
      }
      for (const mistake of challenge.mistakes) {
        expect(challenge.solutions.some((s) => matches(challenge.fields, mistake.answer, s)), `${id}: a mistake equals an accepted answer`).toBe(false);
        const verdict = judge(challenge, mistake.answer);
        expect(verdict.correct).toBe(false);
        expect(verdict.feedback).toContain(mistake.feedback);
      }
    }
  });

  it('fails the cheap answers: zeros, ones, the first or last option, and a neighbour\'s answer to other numbers', () => {
    const challenges = allChallenges(lesson);
    let passedByNeighbour = 0;
    challenges.forEach((challenge, i) => {
      for (const cheap of cheapAnswers(challenge)) expect(judge(challenge, cheap).correct, `${id}: ${JSON.stringify(cheap)}`).toBe(false);
      expect(judge(challenge, wrongEverywhere(challenge)).correct).toBe(false);
      // The next question of the same kind (a task may ask several kinds, with other fields).
      const kind = (c: Challenge) => c.fields.map((f) => f.id).join();
      const neighbour = [...challenges.slice(i + 1), ...challenges.slice(0, i + 1)].find((c) => kind(c) === kind(challenge))!;
      if (judge(challenge, neighbour.solutions[0]!).correct) passedByNeighbour++;
    });
    // Copying the answer to someone else's numbers almost never passes the whole task.
    expect((passedByNeighbour / challenges.length) ** lesson.task.rounds).toBeLessThanOrEqual(0.05);
  });

  it('never prints the value asked for: not in the hints, the explanation or any verdict', () => {
    for (const challenge of allChallenges(lesson)) {
      const texts = answerTexts(challenge);
      const wrongs = [wrongEverywhere(challenge), ...cheapAnswers(challenge), ...challenge.mistakes.map((m) => m.answer)];
      const said = [
        ...challenge.hints,
        challenge.explanation,
        judge(challenge, challenge.solutions[0]!).feedback,
        ...wrongs.map((w) => judge(challenge, w).feedback),
      ];
      for (const text of said) for (const digits of texts) expect(text, `${id} printed ${digits}`).not.toContain(digits);
    }
  });

  it('escalates its hints: at least two, the first about what to look at', () => {
    for (const challenge of allChallenges(lesson).slice(0, 5)) {
      expect(challenge.hints.length).toBeGreaterThanOrEqual(2);
      for (const hint of challenge.hints) expect(hint.length).toBeGreaterThan(20);
    }
  });

  it('labels its fields uniquely, and reveals through a valid scene that leaves the lesson session alone', () => {
    const base = applySceneInput(lesson.preset, defaultScene(), 0).scene;
    for (const challenge of allChallenges(lesson)) {
      const labels = challenge.fields.map((f) => f.label);
      expect(new Set(labels).size).toBe(labels.length);
      const ids = challenge.fields.map((f) => f.id);
      expect(new Set(ids).size).toBe(ids.length);
      for (const solution of challenge.solutions) expect(Object.keys(solution).sort()).toEqual([...ids].sort());
      if (challenge.reveal) {
        expect(challenge.reveal).not.toHaveProperty('lesson');
        expect(challenge.reveal).not.toHaveProperty('seed');
        expect(applySceneInput(challenge.reveal, base, 0).session).toEqual({});
      }
    }
  });

  it('needs more than one right answer in a row when a guess among its choices alone could pass', () => {
    const challenge = make(lesson, 1, 0);
    const numbers = challenge.fields.filter((f) => f.kind === 'number').length;
    const combos = challenge.fields.reduce((n, f) => n * (f.kind === 'choice' ? f.options.length : 1), 1);
    if (numbers === 0) expect(combos ** lesson.task.rounds).toBeGreaterThanOrEqual(50);
  });
});
