import { describe, expect, it } from 'vitest';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { mergeCrowded, type MergeTag } from '../../../src/views/labelLayer';

/** A stand-in for a CSS2D label: only what the merge reads and writes. */
function tag(index: number, x: number, y: number, group = 'key', prefix = 'K') {
  const element = { textContent: `${prefix}${index + 1}`, style: { display: '' } };
  const object = { element, userData: { merge: { group, prefix, index } satisfies MergeTag } } as unknown as CSS2DObject;
  return { object, x, y, priority: 4, order: index };
}

describe('labels that pile up', () => {
  it('merge into one at the middle of the heap, and hide the others', () => {
    const labels = [tag(0, 100, 100), tag(1, 300, 100), tag(2, 104, 103), tag(3, 98, 96)];
    const kept = mergeCrowded(labels);
    expect(kept.map((l) => l.object.element.textContent)).toEqual(['K1, K3, K4', 'K2']);
    expect(kept[0]!.x).toBeCloseTo(302 / 3, 9);
    expect(kept[0]!.y).toBeCloseTo(299 / 3, 9);
    expect(labels[2]!.object.element.style.display).toBe('none');
    expect(labels[1]!.object.element.style.display).toBe('');
  });

  it('take back their own words when they no longer pile up', () => {
    const labels = [tag(0, 100, 100), tag(1, 105, 100)];
    mergeCrowded(labels);
    expect(labels[0]!.object.element.textContent).toBe('K1, K2');
    labels[1]!.x = 200;
    labels[0]!.x = 100;
    const kept = mergeCrowded(labels);
    expect(kept.map((l) => l.object.element.textContent)).toEqual(['K1', 'K2']);
  });

  it('merge only within a group, and leave untagged labels alone', () => {
    const plain = { object: { element: { textContent: 'identity', style: { display: '' } }, userData: {} } as unknown as CSS2DObject, x: 100, y: 100, priority: 1, order: 9 };
    const kept = mergeCrowded([tag(0, 100, 100), tag(0, 101, 100, 'antipode', '−K'), plain]);
    expect(kept.map((l) => l.object.element.textContent).sort()).toEqual(['K1', 'identity', '−K1']);
  });

  it('keep a heap within twice the merge distance: a row of close marks gives several labels', () => {
    const row = Array.from({ length: 10 }, (_, i) => tag(i, 100 + i * 10, 100));
    const kept = mergeCrowded(row);
    expect(kept.length).toBeGreaterThan(3);
    expect(kept[0]!.object.element.textContent).toBe('K1, K2');
  });
});
