// Collections of lessons: what is written reads back, and anything else is refused with a reason.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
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

  it('says where and why a file is not JSON in its own words, in the page\'s language', () => {
    const broken = '{\n  "format": "gimbal-lab-collection",\n  "lessons": ["a",]\n}';
    const english = parseCollection(broken);
    expect(english).toEqual({ ok: false, error: expect.stringMatching(/^the collection is not JSON \(line 3, column 19: .*“\]”/) });
    expect(parseCollection('  ')).toEqual({ ok: false, error: expect.stringMatching(/^the file is empty: a collection is a JSON object, \{ … \}$/) });
    try {
      setLocale('es');
      const spanish = parseCollection(broken);
      expect(spanish).toEqual({ ok: false, error: expect.stringMatching(/^la colección no es JSON \(línea 3, columna 19: hay una coma/) });
      // No engine text: V8 says "Unexpected token" or "Expected double-quoted property name".
      if (!spanish.ok) expect(spanish.error).not.toMatch(/Unexpected|Expected|position/);
    } finally {
      setLocale('en');
    }
  });

  it('never throws on any text (fuzz)', () => {
    fc.assert(fc.property(fc.oneof(fc.string(), fc.json()), (text) => {
      expect(typeof parseCollection(text).ok).toBe('boolean');
    }));
  });
});
