// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { setAttr, setStyle, setText } from '../../../src/dom/el';

/** The DOM mutations `change` makes to `element`. */
async function mutations(element: HTMLElement, change: () => void): Promise<number> {
  const seen: MutationRecord[] = [];
  const observer = new MutationObserver((records) => seen.push(...records));
  observer.observe(element, { attributes: true, childList: true, characterData: true, subtree: true });
  change();
  await Promise.resolve();
  seen.push(...observer.takeRecords());
  observer.disconnect();
  return seen.length;
}

describe('writes that happen only when something changed (a drag redraws every frame)', () => {
  it('setAttr writes a new value and leaves the same one alone', async () => {
    const e = document.createElement('div');
    expect(await mutations(e, () => setAttr(e, 'aria-valuenow', '10'))).toBe(1);
    expect(await mutations(e, () => setAttr(e, 'aria-valuenow', '10'))).toBe(0);
    expect(await mutations(e, () => setAttr(e, 'aria-valuenow', '11'))).toBe(1);
    expect(e.getAttribute('aria-valuenow')).toBe('11');
  });

  it('setStyle compares with what it wrote, not with the browser’s spelling of it', async () => {
    const e = document.createElement('div');
    expect(await mutations(e, () => setStyle(e, 'color', '#ff0000'))).toBe(1);
    expect(await mutations(e, () => setStyle(e, 'color', '#ff0000'))).toBe(0);
    expect(await mutations(e, () => setStyle(e, 'color', '#00ff00'))).toBe(1);
    expect(e.style.getPropertyValue('color')).not.toBe('');
  });

  it('setText writes new words only', async () => {
    const e = document.createElement('p');
    setText(e, 'a = 1.0°');
    expect(await mutations(e, () => setText(e, 'a = 1.0°'))).toBe(0);
    expect(await mutations(e, () => setText(e, 'a = 2.0°'))).toBeGreaterThan(0);
  });
});
