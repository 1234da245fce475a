// Scoring the concept check: per-concept scores, the normalised gain and its edge cases,
// lessons to revisit, the class summary and its CSV.
import { describe, expect, it } from 'vitest';
import { CONCEPT_IDS } from '../../../src/check/concepts';
import { ITEMS, ITEM_COUNT, type CheckItem, type Form } from '../../../src/check/items';
import { classCsv, csvField, lessonsToRevisit, normalisedGain, scoreAttempt, summarise, summariseClass, type Attempt } from '../../../src/check/scoring';

const wrong = (item: CheckItem) => item.options.find((o) => o.id !== item.key)!.id;
/** An attempt with the first `right` items right and the rest wrong. */
function attempt(form: Form, right: number): Attempt {
  return { form, answers: ITEMS[form].map((item, slot) => (slot < right ? item.key : wrong(item))) };
}
const allRight = (form: Form): Attempt => attempt(form, ITEM_COUNT);

describe('normalisedGain', () => {
  it('is the fraction of the possible improvement', () => {
    expect(normalisedGain(0.5, 0.75)).toBeCloseTo(0.5);
    expect(normalisedGain(0, 1)).toBe(1);
    expect(normalisedGain(0.25, 0.25)).toBe(0);
    expect(normalisedGain(0.5, 0.25)).toBeCloseTo(-0.5);
  });
  it('is undefined (null) when pre is 100 % or a score is missing', () => {
    expect(normalisedGain(1, 1)).toBeNull();
    expect(normalisedGain(1, 0.5)).toBeNull();
    expect(normalisedGain(null, 0.5)).toBeNull();
    expect(normalisedGain(0.5, null)).toBeNull();
  });
});

describe('scoreAttempt', () => {
  it('counts right answers per concept; skipped answers count as missed', () => {
    const all = scoreAttempt(allRight('A'));
    expect(all.total).toBe(1);
    expect(all.missed).toEqual([]);
    for (const id of CONCEPT_IDS) expect(all.perConcept[id]).toBe(1);
    const none = scoreAttempt({ form: 'B', answers: Array(ITEM_COUNT).fill(null) });
    expect(none.total).toBe(0);
    expect(none.missed).toHaveLength(ITEM_COUNT);
  });
  it('scores a concept with two items in halves', () => {
    const s = scoreAttempt(attempt('A', 1));
    expect(s.correct).toBe(1);
    expect(s.perConcept['euler-order']).toBe(0.5);
    expect(s.perConcept.lock).toBe(0);
  });
  it('names the lessons of the missed items, each once', () => {
    expect(lessonsToRevisit(allRight('A'))).toEqual([]);
    const lessons = lessonsToRevisit(attempt('A', ITEM_COUNT - 1));
    expect(lessons).toEqual(['tweening']);
    const many = lessonsToRevisit(attempt('B', 0));
    expect(new Set(many).size).toBe(many.length);
    expect(many).toContain('gimbal-lock');
  });
});

describe('summaries', () => {
  it('give a student pre, post, gain and per-concept scores', () => {
    const s = summarise({ name: 'Ada', before: attempt('A', 8), after: attempt('B', 12) });
    expect(s.pre).toBe(0.5);
    expect(s.post).toBe(0.75);
    expect(s.gain).toBeCloseTo(0.5);
    expect(s.perConcept['vrml-keys']).toEqual({ pre: 0, post: 0 });
    expect(s.perConcept['euler-order']).toEqual({ pre: 1, post: 1 });
  });
  it('leave the gain undefined with only one check', () => {
    expect(summarise({ name: '', before: null, after: allRight('B') }).gain).toBeNull();
    expect(summarise({ name: '', before: allRight('A'), after: allRight('B') }).gain).toBeNull();
  });
  it('give a class its means, a gain over matched students only, and the most missed items', () => {
    const records = [
      { name: 'a', before: attempt('A', 4), after: attempt('B', 12) },
      { name: 'b', before: attempt('B', 8), after: attempt('A', 16) },
      { name: 'c', before: attempt('A', 0), after: null },
    ];
    const c = summariseClass(records);
    expect(c.students).toBe(3);
    expect(c.matched).toBe(2);
    expect(c.pre).toBeCloseTo(12 / 48);
    expect(c.post).toBeCloseTo(28 / 32);
    expect(c.gain).toBeCloseTo((0.875 - 0.375) / (1 - 0.375));
    expect(c.missed[0]!.missed / c.missed[0]!.taken).toBe(1);
    const rates = c.missed.map((m) => m.missed / m.taken);
    expect([...rates].sort((x, y) => y - x)).toEqual(rates);
    expect(summariseClass([]).gain).toBeNull();
  });
});

describe('classCsv', () => {
  it('has a header and one row per student, in percent', () => {
    const csv = classCsv([{ name: 'Ada', before: attempt('A', 8), after: allRight('B') }]);
    const lines = csv.trim().split('\r\n');
    expect(lines).toHaveLength(2);
    expect(lines[0]).toContain('"pre_percent"');
    expect(lines[1]).toMatch(/^"Ada","A","B","50","100","1.00"/);
    expect(lines[0]!.split(',').length).toBe(6 + 2 * CONCEPT_IDS.length);
  });
  it('quotes fields and defuses formulas', () => {
    expect(csvField('a"b')).toBe('"a""b"');
    expect(csvField('=HYPERLINK(1)')).toBe('"\'=HYPERLINK(1)"');
    expect(csvField('-1')).toBe('"\'-1"');
  });
});
