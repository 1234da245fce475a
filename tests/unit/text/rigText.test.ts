import { describe, expect, it } from 'vitest';
import { rigStateOf } from '../../../src/model/rigState';
import { fmt } from '../../../src/text/format';
import { describeRig, formatSpan, lockMessage, ringRoles } from '../../../src/text/rigText';

describe('the rig in words', () => {
  it('states order, frame, angles and the lock in its aria-label', () => {
    const rig = rigStateOf('XYZ', 'intrinsic', { angles: [30, 90, 10], locked: true });
    expect(describeRig(rig)).toBe(
      'Gimbal rig, intrinsic XYZ: a = 30.0° about x (outer ring), b = 90.0° about y (middle ring), c = 10.0° about z (inner ring); ' +
        'gimbal locked: only a + c is determined, 3 degrees of freedom became 2.',
    );
    expect(lockMessage(rig)).toBe('Gimbal lock: only a + c is determined — 3 degrees of freedom became 2.');
  });

  it('lists an extrinsic rig outer ring first, which is the last world axis', () => {
    const rig = rigStateOf('XYZ', 'extrinsic', { angles: [30, 20, -10], locked: false });
    expect(describeRig(rig)).toMatch(/^Gimbal rig, extrinsic XYZ: c = −10\.0° about z \(outer ring\), b = 20\.0° about y \(middle ring\), a = 30\.0° about x \(inner ring\); not locked, lock gauge \d+%\.$/);
    expect(lockMessage(rig)).toBeNull();
    expect(ringRoles('XYZ', 'extrinsic').rings[0]).toBe('Outer ring: c about world z, the last rotation applied.');
  });

  it('says a − c for intrinsic XYZ at −90°', () => {
    expect(lockMessage(rigStateOf('XYZ', 'intrinsic', { angles: [0, -90, 0], locked: true }))).toMatch(/only a − c/);
  });

  it('formats degrees with a true minus and no negative zero, and the gauge as a percentage', () => {
    expect(fmt(-0.04, 1)).toBe('0.0');
    expect(fmt(-12.345, 1)).toBe('−12.3');
    expect(formatSpan(1)).toBe('100%');
    expect(formatSpan(0.0123)).toBe('1.2%');
    expect(formatSpan(0)).toBe('0%');
  });
});

