import { describe, expect, it } from 'vitest';
import { stageFit } from '../../../../src/views/stage/stageFit';

describe('stageFit', () => {
  it('lays the bodies side by side in a wide view and one above the other in a tall one', () => {
    expect(stageFit('side', 1200, 400).angle).toBe(0);
    expect(stageFit('side', 380, 900).angle).toBeCloseTo(Math.PI / 2, 12);
  });

  it('goes diagonal in a near-square view, nearer than side by side would be', () => {
    const fit = stageFit('side', 660, 760);
    expect(fit.angle).toBeGreaterThan(0.3);
    expect(fit.angle).toBeLessThan(1.3);
    // Side by side the width decides: 2·1.5 + 2.6 world units across 640 of 760 px.
    const k = 2 * Math.tan((17.5 * Math.PI) / 180);
    expect(fit.distance).toBeLessThan((1.08 * 5.6) / (k * (640 / 760)) - 1);
  });

  it('comes nearer as the view grows in its short direction', () => {
    expect(stageFit('side', 900, 500).distance).toBeLessThan(stageFit('side', 900, 300).distance);
    expect(stageFit('overlay', 500, 500).distance).toBeLessThan(stageFit('side', 500, 500).distance);
  });
});
