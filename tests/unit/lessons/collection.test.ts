// Collections of lessons: what is written reads back, and anything else is refused with a reason.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_COLLECTION_LESSONS, parseCollection, serializeCollection } from '../../../src/lessons/authoring/collection';

describe('a collection', () => {
  it('reads back as written', () => {
    const collection = { title: 'Week 3', lessons: ['---\nid: a\n---\nA\n', '---\nid: b\n---\nB\n'] };
    expect(parseCollection(serializeCollection(collection))).toEqual({ ok: true, collection });
  });

  it.each([
    ['not JSON', '{', /not JSON/],
    ['a list', '[]', /not a JSON object/],
    ['another format', JSON.stringify({ format: 'x', version: 1, title: 't', lessons: ['a'] }), /not a Gimbal Lab collection/],
    ['another version', JSON.stringify({ format: 'gimbal-lab-collection', version: 2, title: 't', lessons: ['a'] }), /version 2/],
    ['no title', JSON.stringify({ format: 'gimbal-lab-collection', version: 1, title: ' ', lessons: ['a'] }), /"title"/],
    ['no lessons', JSON.stringify({ format: 'gimbal-lab-collection', version: 1, title: 't', lessons: [] }), /"lessons"/],
    ['too many lessons', JSON.stringify({ format: 'gimbal-lab-collection', version: 1, title: 't', lessons: Array(MAX_COLLECTION_LESSONS + 1).fill('a') }), /at most 20/],
    ['a lesson that is not text', JSON.stringify({ format: 'gimbal-lab-collection', version: 1, title: 't', lessons: ['a', 3] }), /lessons\[1\]/],
    ['an unknown field', JSON.stringify({ format: 'gimbal-lab-collection', version: 1, title: 't', lessons: ['a'], script: 'x' }), /unknown field "script"/],
  ])('is refused when it is %s', (_name, text, reason) => {
    const result = parseCollection(text);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toMatch(reason);
  });

  it('never throws on any text (fuzz)', () => {
    fc.assert(fc.property(fc.oneof(fc.string(), fc.json()), (text) => {
      expect(typeof parseCollection(text).ok).toBe('boolean');
    }));
  });
});
