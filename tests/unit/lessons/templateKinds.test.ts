// What templates can say beyond params and answers (docs/lesson-format.md): names computed
// from the submitted answer (`given`), the canonical form an answer is judged in, a comment on
// wrong answers, misconception names, labels with the question's numbers, several kinds of
// question by round, and the preset's keys; and the schema's errors about them, with the
// file, the line and the field.
import { describe, expect, it } from 'vitest';
import { evaluateText, quatValue, type Value } from '../../../src/lessons/doc/expr';
import { parseLessonDocument } from '../../../src/lessons/doc/parse';
import { judge } from '../../../src/lessons/judge';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Lesson } from '../../../src/lessons/types';
import { quat } from '../../../src/math';

const HEAD = `---
id: kinds-test
title: Kinds
short: Kinds
slides: ""
views: [ stage ]
preset:
  order: XYZ
  frame: intrinsic
  keyframes:
    - { time: 0, euler: [ 0, 0, 0 ] }
    - { time: 1, euler: [ 0, 0, 90 ] }
  compare: [ euler, slerp ]
steps:
  - { caption: The two keys of the lesson., time: 0 }
task:
  prompt: Say an angle, then a turn.
  withhold: [ quaternion ]
  rounds: 3
`;
const ANGLE_KIND = `    - params:
        x: int(1, 35) * 10
      question: "Give the angle {x}° in (−180°, 180°]."
      fields:
        - { kind: number, id: angle, label: "Angle for {x}°", tolerance: 0.5 }
      solutions:
        - { angle: "wrap(x, -180, 180) == -180 ? 180 : wrap(x, -180, 180)" }
      mistakes:
        - name: negated
          answer: { angle: "-wrap(x, -180, 180)" }
          feedback: The other way round.
      given:
        typed: answer("angle")
      canonical:
        - when: typed > 180 || typed <= -180
          answer: { angle: "wrap(typed, -180, 180)" }
      comment: "{typed > 0 ? \\"Yours is positive.\\" : \\"Yours is not positive.\\"}"
      explanation: Angles equal modulo 360° are one turn.
      hints: [ "Add or take away 360° until it lies in the range.", "The range is one full turn wide." ]
`;
const TURN_KIND = `    - params:
        q: 'pick([quat(0, 1, 0, 0), quat(0, 0, 1, 0)])'
        shown: angleBetween(q, keys[1])
      question: "Which quaternion is {quatText(q)}, sign fixed? (It is {num(shown, 0)}° from key 2.)"
      fields:
        - { kind: number, id: w, label: w, tolerance: 0.01 }
        - { kind: number, id: x, label: x, tolerance: 0.01 }
        - kind: choice
          id: axis
          label: About
          options: [ { value: x, label: x }, { value: y, label: y } ]
      solutions:
        - { w: signFixed(q).w, x: signFixed(q).x, axis: 'q.x != 0 ? "x" : "y"' }
      explanation: A half turn.
      hints: [ "Look at which component is not zero.", "That component's axis is the answer." ]
`;

function parse(text: string): Lesson {
  const result = parseLessonDocument(text, 'kinds-test.md');
  if (!result.ok) throw new Error(JSON.stringify(result.errors));
  return result.lesson;
}

describe('a task with kinds of question by round', () => {
  const lesson = parse(`${HEAD}  kinds:\n${ANGLE_KIND}${TURN_KIND}---\nText.\n\n::: figure slider label="t"\n`);

  it('asks kind k in round k, and the last kind for every round after', () => {
    const kinds = [0, 1, 2, 5].map((round) => lesson.task.make(questionRandom(3, lesson.id), round).fields.map((f) => f.id).join());
    expect(kinds).toEqual(['angle', 'w,x,axis', 'w,x,axis', 'w,x,axis']);
  });

  it('fills field labels from the params, and gives the template the preset\'s keys', () => {
    for (let seed = 0; seed < 30; seed++) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 0);
      const x = Number(/angle (\d+)°/.exec(blocksToText(c.question))![1]);
      expect(c.fields[0]!.label).toBe(`Angle for ${x}°`);
      const t = lesson.task.make(questionRandom(seed, lesson.id), 1);
      expect(blocksToText(t.question)).toMatch(/It is (90|180)° from key 2/);
    }
  });

  it('judges an answer in its canonical form, comments on a wrong one, and names the misconception', () => {
    for (let seed = 0; seed < 40; seed++) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 0);
      const right = c.solutions[0]!.angle as number;
      expect(judge(c, { angle: right }).correct).toBe(true);
      // A full turn more is brought back into the range by `canonical`: the same answer.
      expect(judge(c, { angle: right + 360 }).correct).toBe(true);
      expect(judge(c, { angle: right + 720 }).correct).toBe(true);
      expect(judge(c, { angle: right + 10 }).correct).toBe(false);
      expect(judge(c, { angle: 5 }).feedback).toMatch(/Yours is positive\./);
      if (Math.abs(right) !== 180) {
        const verdict = judge(c, { angle: -right });
        expect(verdict.feedback).toContain('The other way round.');
        expect(verdict.misconception).toBe('negated');
      }
      // An answer the given names have no value for (not a number) is judged as it is, without a comment.
      expect(judge(c, { angle: Number.NaN }).feedback).not.toMatch(/Yours/);
    }
  });

  it('signFixed, wrap, sort, join, reverse and lockAxes compute what they say', () => {
    const vars = new Map<string, Value>([['q', quatValue(quat(-0.5, 0.5, -0.5, 0.5))], ['z', quatValue(quat(0, -1, 0, 0))]]);
    const ev = (text: string) => evaluateText(text, { vars });
    expect(ev('signFixed(q)')).toEqual(quatValue(quat(0.5, -0.5, 0.5, -0.5)));
    expect(ev('signFixed(z)')).toEqual(quatValue(quat(-0, 1, -0, -0)));
    expect(ev('wrap(190, -180, 180)')).toBe(-170);
    expect(ev('wrap(-540, 0, 360)')).toBe(180);
    expect(ev('sort([3, 1, 2])')).toEqual([1, 2, 3]);
    expect(ev('sort(["c", "a"])')).toEqual(['a', 'c']);
    expect(ev('join(sort(["y", "x"]), " and ")')).toBe('x and y');
    expect(ev('reverse("XZY")')).toBe('YZX');
    expect(ev('reverse([1, 2])')).toEqual([2, 1]);
    expect(ev('lockAxes("XYZ", "intrinsic") + lockAxes("XYZ", "extrinsic") + lockAxes("ZXZ", "intrinsic")')).toBe('zxxzzz');
    expect(() => ev('answer("a")')).toThrow(/only given, canonical and comment may use it/);
    expect(() => ev('sort([1, "a"])')).toThrow(/numbers or a list of strings/);
  });
});

describe('schema errors about the new fields name the file, the line and the field', () => {
  const lineOf = (text: string, needle: string) => text.split('\n').findIndex((l) => l.includes(needle)) + 1;
  const errors = (text: string) => {
    const result = parseLessonDocument(text, 'kinds-test.md');
    expect(result.ok).toBe(false);
    return result.ok ? [] : result.errors;
  };
  const doc = (kinds: string) => `${HEAD}  kinds:\n${kinds}---\nText.\n\n::: figure slider label="t"\n`;

  it('a canonical rule that does not parse, a bad misconception name, a reserved param name', () => {
    const text = doc(ANGLE_KIND.replace('typed > 180 || typed <= -180', 'typed >').replace('name: negated', 'name: Negated Sign').replace('x: int(1, 35) * 10', 'x: int(1, 35) * 10\n        keys: 1'));
    expect(errors(text).map((e) => [e.line, e.field])).toEqual([
      [lineOf(text, 'keys: 1'), 'task.kinds[0].params.keys'],
      [lineOf(text, 'name: Negated'), 'task.kinds[0].mistakes[0].name'],
      [lineOf(text, 'when: typed >'), 'task.kinds[0].canonical[0].when'],
    ]);
  });

  it('a canonical form that turns a solution into an answer no solution accepts', () => {
    const text = doc(ANGLE_KIND.replace('typed > 180 || typed <= -180', 'true').replace('"wrap(typed, -180, 180)"', 'typed + 1'));
    const [e] = errors(text);
    expect(e).toMatchObject({ file: 'kinds-test.md', line: lineOf(text, '- when: true'), field: 'task.kinds[0].canonical' });
    expect(e!.message).toMatch(/turns solutions\[0\] into an answer no solution accepts \(seed 1\)/);
  });

  it('an answer used outside given, and both template and kinds', () => {
    const text = doc(TURN_KIND.replace('shown: angleBetween(q, keys[1])', 'shown: answer("w")'));
    expect(errors(text)[0]).toMatchObject({ line: lineOf(text, 'shown: answer'), field: 'task.kinds[0].params.shown' });
    const both = `${HEAD}  template: {}\n  kinds: []\n---\nText.\n`;
    expect(errors(both)[0]).toMatchObject({ field: 'task', message: expect.stringMatching(/exactly one of generator .*template and kinds/) });
  });
});

// ---- Lists built by the draw (docs/lesson-format.md, "Lists built by the draw") ----

const LIST_KIND = `    - params:
        a: int(2, 9)
        keep: chance(0.5)
        wrong: "keep ? 3 : 2"
      lists:
        steps:
          - "a = {a}"
          - { when: keep, text: "2a = {2 * a}" }
          - "a + a = {2 * a + 1}"
      question: |-
        Find the false step:

        - {each steps}Step {index + 1}: {item}
      fields:
        - kind: choice
          id: line
          label: False step
          options: { each: steps, value: str(index + 1), label: "Step {index + 1}" }
      solutions:
        - { line: str(wrong) }
      mistakes:
        - name: other-step
          each: steps
          when: index + 1 != wrong
          answer: { line: str(index + 1) }
          feedback: "Step {index + 1} holds."
      explanation: Twice a is a + a.
      hints: [ "Work each step out with the number a.", "a + a is 2a, not one more." ]
`;
const VARIANT_KIND = `    - variants:
        - params: { x: 'int(1, 5)' }
          question: "One: give {x}."
          fields: [ { kind: number, id: v, label: Value, tolerance: 0.1 } ]
          solutions: [ { v: x } ]
          explanation: It is x.
          hints: [ "Read the number in the question.", "Type it as it is." ]
        - params: { x: 'int(1, 5)' }
          question: "Two: give twice {x}."
          fields: [ { kind: number, id: v, label: Value, tolerance: 0.1 } ]
          solutions: [ { v: 2 * x } ]
          explanation: It is 2x.
          hints: [ "Read the number in the question.", "Double it." ]
`;

describe('lists built by the draw, each, and variants', () => {
  const lesson = parse(`${HEAD}  kinds:\n${LIST_KIND}${VARIANT_KIND}---\nText.\n\n::: figure slider label="t"\n`);

  it('builds a list by the draw: its items in the question, one option and one mistake per item', () => {
    const lengths = new Set<number>();
    for (let seed = 0; seed < 40; seed++) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 0);
      const list = c.question.find((b) => b.kind === 'list');
      const items = list && list.kind === 'list' ? list.items : [];
      lengths.add(items.length);
      expect(items[0]).toMatch(/^Step 1: a = \d$/);
      const field = c.fields[0]!;
      expect(field.kind === 'choice' ? field.options.map((o) => o.label) : []).toEqual(items.map((_, i) => `Step ${i + 1}`));
      const wrong = items.length;
      expect(judge(c, { line: String(wrong) }).correct).toBe(true);
      for (let k = 1; k < wrong; k++) {
        const verdict = judge(c, { line: String(k) });
        expect(verdict.correct).toBe(false);
        expect(verdict.feedback).toContain(`Step ${k} holds.`);
        expect(verdict.misconception).toBe('other-step');
      }
    }
    expect([...lengths].sort()).toEqual([2, 3]);
  });

  it('asks one of a round\'s variants, drawn for each question', () => {
    const asked = new Set<string>();
    for (let seed = 0; seed < 40; seed++) asked.add(blocksToText(lesson.task.make(questionRandom(seed, lesson.id), 1).question).split(':')[0]!);
    expect([...asked].sort()).toEqual(['One', 'Two']);
  });

  const doc = (kinds: string) => `${HEAD}  kinds:\n${kinds}---\nText.\n\n::: figure slider label="t"\n`;
  const lineOf = (text: string, needle: string) => text.split('\n').findIndex((l) => l.includes(needle)) + 1;
  const errors = (text: string) => {
    const result = parseLessonDocument(text, 'kinds-test.md');
    expect(result.ok).toBe(false);
    return result.ok ? [] : result.errors;
  };

  it('errors name the file, the line and the field: a list item, an option list too short, each outside a list item', () => {
    const badWhen = doc(LIST_KIND.replace('when: keep, text', 'when: a, text'));
    expect(errors(badWhen)[0]).toMatchObject({ file: 'kinds-test.md', line: lineOf(badWhen, 'when: a, text'), field: 'task.kinds[0].lists.steps[1].when' });
    const short = doc(LIST_KIND.replace('options: { each: steps', 'options: { each: "[steps[0]]"'));
    expect(errors(short)[0]).toMatchObject({ line: lineOf(short, 'options: { each'), field: 'task.kinds[0].fields[0].options.each', message: expect.stringMatching(/gives 1 options; a choice has 2 to 12/) });
    const outside = doc(LIST_KIND.replace('Find the false step:', 'Find the false step {each steps}:'));
    expect(errors(outside)[0]).toMatchObject({ field: 'task.kinds[0].question', message: expect.stringMatching(/stands only at the start of a list item/) });
  });

  it('refuses a param named index in a template that uses each, a list named like a param, and a kind with one variant', () => {
    const index = doc(LIST_KIND.replace('a: int(2, 9)', 'a: int(2, 9)\n        index: 1'));
    expect(errors(index)[0]).toMatchObject({ line: lineOf(index, 'index: 1'), field: 'task.kinds[0].params.index' });
    const named = doc(LIST_KIND.replace('        steps:\n', '        a:\n          - "x"\n        steps:\n'));
    expect(errors(named)[0]).toMatchObject({ field: 'task.kinds[0].lists.a', message: expect.stringMatching(/is a param already/) });
    const one = doc(VARIANT_KIND.replace(/        - params: \{ x: 'int\(1, 5\)' \}\n          question: "Two[\s\S]*$/, ''));
    expect(errors(one)[0]).toMatchObject({ field: 'task.kinds[0].variants', message: expect.stringMatching(/must hold 2 to 6 items, got 1/) });
  });

  it('writes lists, options built from a list, each and variants back as they were read', async () => {
    const { serializeLessonDocument } = await import('../../../src/lessons/doc/parse');
    const first = parseLessonDocument(doc(`${LIST_KIND}${VARIANT_KIND}`), 'kinds-test.md');
    if (!first.ok) throw new Error(JSON.stringify(first.errors));
    const text = serializeLessonDocument(first.document);
    const again = parseLessonDocument(text, 'kinds-test.md');
    expect(again.ok).toBe(true);
    if (again.ok) expect(again.document.task).toEqual(first.document.task);
  });
});
