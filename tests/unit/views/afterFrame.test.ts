// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { afterFrame } from '../../../src/views/afterFrame';

const frame = () => new Promise<number>((resolve) => requestAnimationFrame(resolve));

describe('work after the frame that shows an input', () => {
  it('runs once the next animation frame is over, not before', async () => {
    const order: string[] = [];
    afterFrame(() => order.push('after'));
    requestAnimationFrame(() => order.push('frame'));
    expect(order).toEqual([]);
    await frame();
    await new Promise((resolve) => setTimeout(resolve, 20));
    expect(order).toEqual(['frame', 'after']);
  });

  it('runs a function asked for several times in one frame once, and each function in turn', async () => {
    const calls: string[] = [];
    const a = () => calls.push('a');
    const b = () => calls.push('b');
    afterFrame(a);
    afterFrame(b);
    afterFrame(a);
    await frame();
    await new Promise((resolve) => setTimeout(resolve, 20));
    expect(calls).toEqual(['a', 'b']);
    afterFrame(a);
    await frame();
    await new Promise((resolve) => setTimeout(resolve, 20));
    expect(calls).toEqual(['a', 'b', 'a']);
  });
});
