// @vitest-environment happy-dom
// The small rig beside the lock matrix: its rings are the rig's (src/model/rigRings against
// src/math), its outer and inner axes meet exactly at the lock and say which way round, and its
// sliders set the angles the matrix shows, by keyboard as by pointer, one undo step each.
import { describe, expect, it } from 'vitest';
import { EULER_ORDERS, fromEuler, isProperEuler, lockedCombination, rotate, vec3, type EulerFrame } from '../../../src/math';
import { createCommands } from '../../../src/model/commands';
import { Store } from '../../../src/model/store';
import { gimbalAt } from '../../../src/model/sampling';
import { DEG } from '../../../src/model/scene';
import { rigSketchWidget, sketchOf, sketchText } from '../../../src/lessons/figures/rigSketch';
import { REGISTRY } from '../../../src/lessons/doc/registry';

const FRAMES: readonly EulerFrame[] = ['intrinsic', 'extrinsic'];

describe('the rig sketch', () => {
  it('turns the inner ring with the body: the inner axis is the body\'s own', () => {
    for (const order of EULER_ORDERS) for (const frame of FRAMES) {
      const angles = [35, isProperEuler(order) ? 70 : 25, -50] as const;
      const sketch = sketchOf(angles, order, frame);
      const body = fromEuler([angles[0] * DEG, angles[1] * DEG, angles[2] * DEG], order, frame);
      // Intrinsic: the inner ring turns about the body's last letter; extrinsic: about its first.
      const letter = frame === 'intrinsic' ? order[2]! : order[0]!;
      const local = { X: vec3(1, 0, 0), Y: vec3(0, 1, 0), Z: vec3(0, 0, 1) }[letter as 'X' | 'Y' | 'Z'];
      const expected = rotate(body, local);
      const inner = sketch.rings[2].axis;
      expect(Math.abs(inner.x * expected.x + inner.y * expected.y + inner.z * expected.z)).toBeCloseTo(1, 9);
      expect(sketch.aligned).toBe(false);
      expect(sketch.gapDeg).toBeGreaterThan(1);
    }
  });

  it('puts the outer and inner axes on one line at the lock, and the text names the surviving combination', () => {
    for (const order of EULER_ORDERS) for (const frame of FRAMES) for (const b of isProperEuler(order) ? [0, 180] : [90, -90]) {
      const angles = [40, b, 25] as const;
      const sketch = sketchOf(angles, order, frame);
      expect(sketch.aligned).toBe(true);
      expect(sketch.gapDeg).toBeLessThan(1e-6);
      const combination = lockedCombination(order, b * DEG, frame);
      expect(sketch.alignment > 0 ? 'a+c' : 'a-c').toBe(combination);
      expect(sketchText(sketch, angles, order, frame)).toContain(combination === 'a+c' ? 'a + c' : 'a − c');
      // While a question asks for it, the words keep the combination back.
      const held = sketchText(sketch, angles, order, frame, true);
      expect(held).toContain('which one? predict first');
      expect(held).not.toMatch(/a [+−] c/);
    }
  });

  it('measures the gap between the axes as 90° − |b| for XYZ', () => {
    for (const b of [0, 30, -60, 89]) expect(sketchOf([10, b, 20], 'XYZ', 'intrinsic').gapDeg).toBeCloseTo(90 - Math.abs(b), 6);
  });

  it('is registered for the gimbal-lock document: the matrix is held while asking, the sketch holds back only its words', () => {
    const spec = REGISTRY.figures.get('lock-rig-sketch')!;
    expect([...spec.holds({})]).toEqual([]);
    expect([...REGISTRY.figures.get('lock-matrix')!.holds({})].sort()).toEqual(['euler-angles', 'lock-combination']);
  });

  it('draws the pose on show, says it in words, and its sliders set the angles (one undo step per change)', () => {
    const store = new Store();
    const commands = createCommands(store);
    commands.setScene({ order: 'XYZ', frame: 'intrinsic', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [40, 60, 30] }], time: 2 });
    const widget = rigSketchWidget({ commands });
    document.body.replaceChildren(widget.element);
    widget.update(store.get());
    const caption = widget.element.querySelector('figcaption')!;
    const picture = widget.element.querySelector('svg')!;
    expect(picture.getAttribute('role')).toBe('img');
    expect(picture.getAttribute('aria-labelledby')).toBe(caption.id);
    expect(caption.textContent).toContain('b = 60.0°');
    expect(caption.textContent).toContain('30.0° apart');
    expect(widget.element.querySelectorAll('path.rig-sketch-hoop:not(.is-back)')).toHaveLength(3);
    expect(widget.element.querySelector('.rig-sketch-lost')!.getAttribute('style')).toContain('display: none');

    const sliders = [...widget.element.querySelectorAll<HTMLInputElement>('input[type=range]')];
    expect(sliders.map((s) => s.labels?.[0]?.textContent?.trim())).toEqual(['a', 'b', 'c']);
    expect([sliders[1]!.min, sliders[1]!.max]).toEqual(['-90', '90']);
    const undo = store.undoLabel();
    sliders[1]!.value = '90';
    sliders[1]!.dispatchEvent(new Event('input'));
    sliders[1]!.dispatchEvent(new Event('change'));
    expect(store.undoLabel()).not.toBe(undo);
    expect(gimbalAt(store.get().scene, store.get().time).locked).toBe(true);
    widget.update(store.get());
    expect(caption.textContent).toContain('Locked');
    expect(caption.textContent).toContain('a + c');
    expect(widget.element.querySelector('.rig-sketch-lost')!.getAttribute('style') ?? '').not.toContain('display: none');
    expect(widget.element.querySelector('path.rig-sketch-hoop.is-locked')).not.toBeNull();
  });
});
