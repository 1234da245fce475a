// Result records and short codes: round trips, strict refusal of anything that is not ours,
// and fuzzing (never throws; whatever parses is a valid record with no markup in it).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ITEMS, ITEM_COUNT, type Form } from '../../../src/check/items';
import {
  CODE_PREFIX, MAX_RECORD_CHARS, parseCode, parseRecord, parseRecordOrCode, recordCode, recordJson, recordValue,
} from '../../../src/check/record';
import type { Attempt, ResultRecord } from '../../../src/check/scoring';
import { INITIAL_CHECK, answer, finish, parseState, start, stateJson, snapshot, formFor, goTo } from '../../../src/check/session';

/** Thousands of runs take a second or two; with other suites sharing two cores, allow a minute. */
const FUZZ_TIMEOUT_MS = 60_000;

const answerArb = (form: Form) =>
  fc.tuple(...ITEMS[form].map((item) => fc.option(fc.constantFrom(...item.options.map((o) => o.id)), { nil: null })));
const attemptArb: fc.Arbitrary<Attempt> = fc.constantFrom<Form>('A', 'B').chain((form) => answerArb(form).map((answers) => ({ form, answers })));
const nameArb = fc.stringMatching(/^[A-Za-zÀ-ÖØ-öø-ÿ0-9 .,'_-]{0,40}$/).map((s) => s.trim());
const recordArb: fc.Arbitrary<ResultRecord> = fc
  .record({ name: nameArb, before: fc.option(attemptArb, { nil: null }), after: fc.option(attemptArb, { nil: null }) })
  .filter((r) => r.before !== null || r.after !== null);

function valid(record: ResultRecord): void {
  expect(record.name).not.toMatch(/[<>&"]/);
  for (const a of [record.before, record.after]) {
    if (!a) continue;
    expect(a.answers).toHaveLength(ITEM_COUNT);
    a.answers.forEach((id, slot) => {
      if (id !== null) expect(ITEMS[a.form][slot]!.options.map((o) => o.id)).toContain(id);
    });
  }
}

const sample: ResultRecord = {
  name: 'Ada L.',
  before: { form: 'A', answers: ITEMS.A.map((i, s) => (s % 3 === 0 ? null : i.key)) },
  after: { form: 'B', answers: ITEMS.B.map((i) => i.options[1]!.id) },
};

describe('records', () => {
  it('round-trip through JSON and through the short code', () => {
    expect(parseRecord(recordJson(sample))).toEqual({ ok: true, value: sample });
    const code = recordCode(sample);
    expect(code.startsWith(CODE_PREFIX)).toBe(true);
    expect(code.length).toBeLessThan(60);
    expect(code).toMatch(/^GLC1\.[A-Za-z0-9_-]+$/);
    expect(parseCode(code)).toEqual({ ok: true, value: sample });
    expect(parseRecordOrCode(` ${code}\n`)).toEqual({ ok: true, value: sample });
  });

  it('round-trip any valid record (property)', () => {
    fc.assert(
      fc.property(recordArb, (record) => {
        expect(parseRecord(recordJson(record))).toEqual({ ok: true, value: record });
        expect(parseCode(recordCode(record))).toEqual({ ok: true, value: record });
      }),
      { numRuns: 300 },
    );
  }, FUZZ_TIMEOUT_MS);

  it('refuse what is not ours, with a readable message', () => {
    const base = recordValue(sample);
    const cases: unknown[] = [
      '', 'null', '[]', '{}', '"text"', JSON.stringify({ ...base, app: 'other' }), JSON.stringify({ ...base, v: 2 }),
      JSON.stringify({ ...base, extra: 1 }), JSON.stringify({ ...base, name: '<img src=x onerror=alert(1)>' }),
      JSON.stringify({ ...base, name: 'x'.repeat(41) }), JSON.stringify({ ...base, before: null, after: null }),
      JSON.stringify({ ...base, before: { form: 'C', answers: [] } }),
      JSON.stringify({ ...base, before: { form: 'A', answers: Array(ITEM_COUNT - 1).fill(null) } }),
      JSON.stringify({ ...base, before: { form: 'A', answers: Array(ITEM_COUNT).fill('<b>') } }),
      JSON.stringify({ ...base, before: { form: 'A', answers: Array(ITEM_COUNT).fill(null), score: 1 } }),
      ' '.repeat(MAX_RECORD_CHARS + 1), 42, undefined,
    ];
    for (const input of cases) {
      const result = parseRecord(input);
      expect(result.ok, String(input).slice(0, 80)).toBe(false);
      if (!result.ok) expect(result.error.length).toBeGreaterThan(5);
    }
  });

  it('refuse a mistyped or truncated code', () => {
    const code = recordCode(sample);
    expect(parseCode(code.slice(0, -1)).ok).toBe(false);
    expect(parseCode(code.slice(0, -3)).ok).toBe(false);
    const flipped = code.slice(0, 8) + (code[8] === 'A' ? 'B' : 'A') + code.slice(9);
    expect(parseCode(flipped).ok).toBe(false);
    expect(parseCode('GLC1.').ok).toBe(false);
    expect(parseCode('GLC1.!!!!').ok).toBe(false);
  });

  it('never throw on hostile input, and accept only valid records (fuzz)', () => {
    const base = recordJson(sample);
    const mutated = fc.tuple(fc.nat(base.length), fc.nat(8), fc.string({ maxLength: 8 })).map(([at, cut, text]) => base.slice(0, at) + text + base.slice(at + cut));
    const codeMutated = fc.tuple(fc.nat(40), fc.string({ maxLength: 3 })).map(([at, text]) => {
      const code = recordCode(sample);
      return code.slice(0, at) + text + code.slice(at + text.length);
    });
    const anything = fc.oneof(fc.string({ maxLength: 300 }), fc.string({ unit: 'binary', maxLength: 200 }), mutated, codeMutated, fc.json(), fc.anything().map((v) => JSON.stringify(v) ?? ''));
    fc.assert(
      fc.property(anything, (text) => {
        for (const parse of [parseRecord, parseCode, parseRecordOrCode, (t: string) => ({ ok: true as const, value: parseState(t).record })]) {
          const result = parse(text);
          if (result.ok) valid(result.value);
          else expect(typeof result.error).toBe('string');
        }
      }),
      { numRuns: 3000 },
    );
  }, FUZZ_TIMEOUT_MS);
});

describe('a session', () => {
  it('takes the other form after, keeps answers unjudged until finished, and survives storage', () => {
    let state = start(INITIAL_CHECK, 'before', 4);
    expect(state.current!.form).toBe('A');
    expect(snapshot(state)).toMatchObject({ phase: 'before', form: 'A', item: 0, answered: 0, pre: null });
    state = answer(state, ITEMS.A[0]!.key);
    state = goTo(state, 99);
    expect(state.current!.index).toBe(ITEM_COUNT - 1);
    expect(parseState(stateJson(state))).toEqual(state);
    expect(snapshot(state).pre).toBeNull();
    state = finish(state);
    expect(snapshot(state)).toMatchObject({ phase: 'idle', pre: 1 / ITEM_COUNT, post: null, gain: null });
    expect(formFor('after', state.record, 4)).toBe('B');
    state = start(state, 'after', 5);
    expect(state.current!.form).toBe('B');
    state = finish(state);
    const s = snapshot(state);
    expect(s.phase).toBe('done');
    expect(s.post).toBe(0);
    expect(s.perConcept['euler-order']).toEqual({ pre: 0.5, post: 0 });
    expect(parseState(stateJson(state))).toEqual(state);
  });
  it('starts afresh from unreadable storage', () => {
    for (const text of [null, '', '{', '{"v":2}', '{"v":1,"record":{"name":"<script>"}}', '{"v":1,"current":{"phase":"before","form":"A","seed":-1,"answers":[],"index":0}}']) {
      expect(parseState(text)).toEqual(INITIAL_CHECK);
    }
  });
});
