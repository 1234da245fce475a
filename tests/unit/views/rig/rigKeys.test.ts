import { describe, expect, it } from 'vitest';
import { ringKeyStep, RING_BIG_STEP_DEG, RING_STEP_DEG } from '../../../../src/views/rig/rigKeys';

describe('turning a ring from the keyboard', () => {
  it('steps 1° with the arrows, 15° with Shift or PageUp/PageDown, and to the ends with Home/End', () => {
    expect(RING_STEP_DEG).toBe(1);
    expect(RING_BIG_STEP_DEG).toBe(15);
    expect(ringKeyStep('ArrowRight', false)).toBe(1);
    expect(ringKeyStep('ArrowUp', false)).toBe(1);
    expect(ringKeyStep('ArrowLeft', false)).toBe(-1);
    expect(ringKeyStep('ArrowDown', true)).toBe(-15);
    expect(ringKeyStep('ArrowRight', true)).toBe(15);
    expect(ringKeyStep('PageUp', false)).toBe(15);
    expect(ringKeyStep('PageDown', false)).toBe(-15);
    expect(ringKeyStep('Home', false)).toBe('min');
    expect(ringKeyStep('End', false)).toBe('max');
    expect(ringKeyStep('a', false)).toBeNull();
    expect(ringKeyStep(' ', false)).toBeNull();
  });
});
