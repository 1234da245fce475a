// What a student types, how an answer is judged, and how questions are seeded.
import { describe, expect, it } from 'vitest';
import { ExpressionError, evaluate } from '../../../src/lessons/expression';
import { distinctMistakes, fieldsOff, judge } from '../../../src/lessons/judge';
import { nextSeed, questionRandom, seededRandom } from '../../../src/lessons/random';
import type { Challenge } from '../../../src/lessons/types';
import { angleField, numberField, choiceField } from '../../../src/lessons/format';
import { defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';
import { decodeHash, encodeScene, sceneFromHash } from '../../../src/model/urlState';

describe('an answer field reads', () => {
  it.each([
    ['0.707', 0.707], ['−0.5', -0.5], ['  3 ', 3], ['1e-3', 0.001], ['.5', 0.5],
    ['sqrt(2)/2', Math.SQRT1_2], ['√3', Math.sqrt(3)], ['cos(60)', 0.5], ['2*sin(30)^2', 0.5], ['1/sqrt(3)', 1 / Math.sqrt(3)],
    ['acos(0.5)', 60], ['atan(1)', 45], ['-(1 + 2) * 3', -9], ['2^-1', 0.5], ['pi/2', Math.PI / 2], ['45°', 45], ['3×4', 12],
  ])('%s as %d', (text, value) => {
    expect(evaluate(text)).toBeCloseTo(value, 12);
  });

  it.each(['', 'abc', '1 +', '(1', 'foo(2)', '1/0', 'sqrt(-1)', '2 3', 'alert(1)', '1;2', 'x'.repeat(200)])('rejects %j with a message', (text) => {
    expect(() => evaluate(text)).toThrow(ExpressionError);
  });
});

const challenge: Challenge = {
  question: [],
  fields: [numberField('x', 'x', 0.01), angleField('angle', 'Angle', 1), choiceField('which', 'Which', [['a', 'A'], ['b', 'B']])],
  solutions: [{ x: 0.5, angle: 30, which: 'a' }],
  mistakes: [{ answer: { x: -0.5, angle: 30, which: 'a' }, feedback: 'The sign is off.' }],
  explanation: 'Because.',
  hints: ['Look here.', 'Then there.'],
};

describe('judging an answer', () => {
  it('accepts numbers within the tolerance and angles equal modulo 360°', () => {
    expect(judge(challenge, { x: 0.505, angle: 390.5, which: 'a' }).correct).toBe(true);
    expect(judge(challenge, { x: 0.5, angle: -330, which: 'a' })).toEqual({ correct: true, feedback: 'Right. Because.' });
  });
  it('recognises a known mistake and says what it shows', () => {
    expect(judge(challenge, { x: -0.5, angle: 30, which: 'a' })).toEqual({ correct: false, feedback: 'Not quite. The sign is off.' });
  });
  it('otherwise names the fields that are off, without their values', () => {
    const verdict = judge(challenge, { x: 0.52, angle: 31.5, which: 'a' });
    expect(verdict.correct).toBe(false);
    expect(verdict.feedback).toBe('Not quite: x and Angle are off. The other is right.');
    expect(fieldsOff(challenge.fields, { x: 0.5, angle: 30, which: 'b' }, challenge.solutions[0]!)).toEqual(['which']);
  });
  it('drops mistakes that coincide with an accepted answer or an earlier mistake', () => {
    const kept = distinctMistakes(challenge.fields, challenge.solutions, [
      { answer: { x: 0.5, angle: 390, which: 'a' }, feedback: 'same as right' },
      { answer: { x: -0.5, angle: 30, which: 'a' }, feedback: 'first' },
      { answer: { x: -0.5, angle: 30.2, which: 'a' }, feedback: 'second, the same' },
    ]);
    expect(kept.map((m) => m.feedback)).toEqual(['first']);
  });
});

describe('seeded questions', () => {
  it('repeat for the same seed and lesson, and differ for the next seed, another seed or another lesson', () => {
    const draw = (seed: number, lesson: string) => {
      const random = questionRandom(seed, lesson);
      return Array.from({ length: 5 }, () => random.next());
    };
    expect(draw(7, 'sphere')).toEqual(draw(7, 'sphere'));
    expect(draw(7, 'sphere')).not.toEqual(draw(nextSeed(7), 'sphere'));
    expect(draw(7, 'sphere')).not.toEqual(draw(8, 'sphere'));
    expect(draw(7, 'sphere')).not.toEqual(draw(7, 'nlerp'));
  });
  it('move on through seeds that do not come back soon, and stay 32-bit', () => {
    const seen = new Set<number>();
    let s = 0;
    for (let i = 0; i < 10_000; i++) {
      s = nextSeed(s);
      expect(Number.isInteger(s) && s >= 0 && s <= 0xffffffff).toBe(true);
      seen.add(s);
    }
    expect(seen.size).toBe(10_000);
  });
  it('draw integers in range, and every value of a small range', () => {
    const random = seededRandom(42);
    const seen = new Set<number>();
    for (let i = 0; i < 500; i++) {
      const n = random.int(-2, 2);
      expect(n).toBeGreaterThanOrEqual(-2);
      expect(n).toBeLessThanOrEqual(2);
      seen.add(n);
    }
    expect([...seen].sort()).toEqual([-1, -2, 0, 1, 2]);
  });
});

describe('the seed in scene input', () => {
  it('goes to the lesson session, not the scene, and is checked', () => {
    const { scene, session } = applySceneInput({ seed: 12345 }, defaultScene(), 0);
    expect(session).toEqual({ seed: 12345 });
    expect(scene).not.toHaveProperty('seed');
    expect(applySceneInput({ order: 'ZYX' }, scene, 0).session).toEqual({});
    expect(() => applySceneInput({ seed: -1 }, scene, 0)).toThrow(RangeError);
    expect(() => applySceneInput({ seed: 1.5 }, scene, 0)).toThrow(RangeError);
    expect(() => applySceneInput({ seed: 2 ** 32 }, scene, 0)).toThrow(RangeError);
    expect(() => applySceneInput({ seed: '7' }, scene, 0)).toThrow(TypeError);
  });
  it('travels in the link and comes back; a link without one keeps the seed it opens on', () => {
    const { scene } = applySceneInput({ seed: 4294967295, lesson: 'sphere' }, defaultScene(), 0);
    const hash = encodeScene(scene, 1, { lesson: 'sphere', seed: 4294967295 });
    expect(hash).toContain('seed=4294967295');
    const back = sceneFromHash(hash);
    expect(back.ok && back.session).toEqual({ lesson: 'sphere', seed: 4294967295 });
    const without = decodeHash(hash.replace(/&seed=\d+/, ''));
    expect(without.ok && without.input.seed).toBeUndefined();
    expect(decodeHash(hash.replace(/seed=\d+/, 'seed=-3')).ok).toBe(false);
    expect(decodeHash(hash.replace(/seed=\d+/, 'seed=1e3')).ok).toBe(false);
  });
});
