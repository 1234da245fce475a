// The catalogues' two parts (src/i18n/parts.ts): together every message, each in one part,
// and the later part holds only what the chunks loaded after start-up say.
import { describe, expect, it } from 'vitest';
import en from '../../../src/i18n/messages/en.json';
import es from '../../../src/i18n/messages/es.json';
import { LATER_PREFIXES, messagesIn, partOf } from '../../../src/i18n/parts';

describe.each([['en', en], ['es', es]] as const)('the %s catalogue in parts', (_locale, catalogue) => {
  const first = messagesIn(catalogue, 'first');
  const later = messagesIn(catalogue, 'later');
  it('puts every message in exactly one part', () => {
    expect({ ...first, ...later }).toEqual(catalogue);
    expect(Object.keys(first).filter((key) => key in later)).toEqual([]);
  });
  it('keeps the first screen’s words in the first part and the concept check’s in the later one', () => {
    expect(partOf('tabs.lesson')).toBe('first');
    expect(partOf('page.skipPlayback')).toBe('first');
    expect(partOf('item.order.prompt')).toBe('later');
    expect(Object.keys(later).length).toBeGreaterThan(100);
  });
  it('names only prefixes the catalogue uses', () => {
    const prefixes = new Set(Object.keys(catalogue).map((key) => key.split('.')[0]));
    expect(LATER_PREFIXES.filter((prefix) => !prefixes.has(prefix))).toEqual([]);
  });
});
