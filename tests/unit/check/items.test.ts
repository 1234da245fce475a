// The concept check's items: two parallel forms over the same concepts, every key checked
// against src/math where one can be computed, every wrong option a tagged misconception.
import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { CONCEPTS, CONCEPT_IDS, MISCONCEPTIONS } from '../../../src/check/concepts';
import { buildItems, FORMS, ITEMS, ITEM_COUNT, shuffledOptions, type CheckItem } from '../../../src/check/items';
import { lessonById } from '../../../src/lessons/catalogue';
import { seededRandom } from '../../../src/lessons/random';

const ALL: readonly CheckItem[] = [...ITEMS.A, ...ITEMS.B];

describe('the concept check items', () => {
  it('are 16 per form, 32 in all, with unique ids', () => {
    expect(ITEM_COUNT).toBe(16);
    expect(ITEMS.A).toHaveLength(16);
    expect(ITEMS.B).toHaveLength(16);
    expect(new Set(ALL.map((i) => i.id)).size).toBe(32);
  });

  it('pair up: slot n of form A and of form B test the same concept, with different text', () => {
    for (let slot = 0; slot < ITEM_COUNT; slot++) {
      const a = ITEMS.A[slot]!, b = ITEMS.B[slot]!;
      expect(a.slot).toBe(slot);
      expect(b.slot).toBe(slot);
      expect(b.concept, a.id).toBe(a.concept);
      expect(b.prompt, a.id).not.toBe(a.prompt);
    }
  });

  it('cover every concept in both forms, and the same number of times', () => {
    for (const form of FORMS) expect(new Set(ITEMS[form].map((i) => i.concept))).toEqual(new Set(CONCEPT_IDS));
    const count = (form: 'A' | 'B', id: string) => ITEMS[form].filter((i) => i.concept === id).length;
    for (const id of CONCEPT_IDS) expect(count('A', id)).toBe(count('B', id));
  });

  it('have at least three options with unique ids and texts, and a key among them', () => {
    for (const item of ALL) {
      expect(item.options.length, item.id).toBeGreaterThanOrEqual(3);
      expect(new Set(item.options.map((o) => o.id)).size, item.id).toBe(item.options.length);
      expect(new Set(item.options.map((o) => o.text)).size, item.id).toBe(item.options.length);
      expect(item.options.map((o) => o.id), item.id).toContain(item.key);
      expect(item.options.length, `${item.id}: the short code packs an answer in a nibble`).toBeLessThan(16);
    }
  });

  it('tag every distractor with a known misconception, and never the key', () => {
    for (const item of ALL) {
      for (const option of item.options) {
        if (option.id === item.key) expect(option.misconception, item.id).toBeUndefined();
        else expect(Object.keys(MISCONCEPTIONS), `${item.id}/${option.id}`).toContain(option.misconception);
      }
    }
  });

  it('use the misconceptions the issue names as distractors', () => {
    const used = new Set(ALL.flatMap((i) => i.options.map((o) => o.misconception)));
    for (const m of ['euler-shortest', 'lock-mechanical', 'q-minus-q-differ', 'full-turn-identity', 'nlerp-path-differs'] as const) {
      expect(used.has(m), m).toBe(true);
    }
  });

  it('have an explanation and lessons to revisit that exist', () => {
    for (const item of ALL) {
      expect(item.explanation.length, item.id).toBeGreaterThan(40);
      expect(item.lessons.length, item.id).toBeGreaterThan(0);
      for (const id of item.lessons) expect(lessonById(id), `${item.id}: lesson ${id}`).toBeDefined();
    }
    for (const concept of CONCEPTS) for (const id of concept.lessons) expect(lessonById(id), id).toBeDefined();
  });

  it('have keys the math agrees with, wherever a key can be computed', () => {
    const verified = ALL.filter((i) => i.verify);
    expect(verified.length).toBe(ALL.length);
    for (const item of verified) expect(item.verify!(), item.id).toBe(item.key);
  });

  it('keep the answer out of the prompt, the picture and the option order', () => {
    for (const item of ALL) {
      expect(item.options[0]!.id === item.key || item.options.length > 1).toBe(true);
      const shown = `${item.prompt} ${item.picture?.alt ?? ''} ${item.code ?? ''}`;
      expect(shown, item.id).not.toContain(item.explanation.slice(0, 30));
    }
    // Shuffled per attempt: the key is not always in the same place.
    const keyPlaces = new Set<number>();
    for (let seed = 0; seed < 20; seed++) {
      const random = seededRandom(seed);
      const item = ITEMS.A[0]!;
      keyPlaces.add(shuffledOptions(item, random).findIndex((o) => o.id === item.key));
    }
    expect(keyPlaces.size).toBeGreaterThan(1);
  });

  it('shuffle the same way for the same seed', () => {
    const order = (seed: number) => ITEMS.B.map((item) => shuffledOptions(item, seededRandom(seed)).map((o) => o.id).join());
    expect(order(7)).toEqual(order(7));
    expect(order(7)).not.toEqual(order(8));
  });
});

describe('the items in Spanish', () => {
  afterEach(() => setLocale('en'));

  it('are the same items with the same math, in other words', () => {
    setLocale('es');
    const es = buildItems();
    for (const form of FORMS) {
      es[form].forEach((item, slot) => {
        const en = ITEMS[form][slot]!;
        expect(item.key, item.id).toBe(en.key);
        expect(item.options.map((o) => [o.id, o.misconception]), item.id).toEqual(en.options.map((o) => [o.id, o.misconception]));
        expect(item.verify?.(), item.id).toBe(en.verify?.());
        expect(item.prompt, item.id).not.toBe(en.prompt);
        expect(item.explanation, item.id).not.toBe(en.explanation);
        expect(new Set(item.options.map((o) => o.text)).size, item.id).toBe(item.options.length);
      });
    }
    const all = FORMS.flatMap((f) => es[f]).map((i) => `${i.prompt} ${i.options.map((o) => o.text).join(' ')} ${i.explanation}`).join(' ');
    for (const term of ['cuaternión', 'bloqueo de cardán', 'interpolación esférica', 'anillos']) expect(all).toContain(term);
    // Numbers in the prose take the decimal comma; the VRML file keeps its own syntax.
    const vrml = es.A[15]!;
    expect(vrml.prompt).toContain('[0; 0,25; 1]');
    expect(vrml.code).toContain('key [ 0, 0.25, 1 ]');
  });
});
