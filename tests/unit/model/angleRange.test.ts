import { describe, expect, it } from 'vitest';
import { angleRange, fitAngle } from '../../../src/model/angleRange';

describe('rig angle ranges', () => {
  it('wraps the first and third angles into (−180°, 180°] and says so', () => {
    const range = angleRange('XYZ', 0);
    expect(fitAngle(190, range)).toEqual({ value: -170, note: 'Wrapped to -170°, the same turn within −180° to 180°.' });
    expect(fitAngle(-180, range).value).toBe(180);
    expect(fitAngle(540, range).value).toBe(180);
    expect(fitAngle(-190, range).value).toBe(170);
    expect(fitAngle(180, range)).toEqual({ value: 180, note: null });
  });

  it('clamps a Tait–Bryan middle angle to ±90° and a proper Euler one to 0°…180°', () => {
    expect(fitAngle(91, angleRange('XYZ', 1))).toEqual({ value: 90, note: 'Clamped to 90°: this angle runs from -90° to 90°.' });
    expect(fitAngle(-5, angleRange('ZXZ', 1)).value).toBe(0);
    expect(fitAngle(200, angleRange('ZXZ', 1)).value).toBe(180);
    expect(fitAngle(45, angleRange('ZXZ', 1)).note).toBeNull();
  });
});

