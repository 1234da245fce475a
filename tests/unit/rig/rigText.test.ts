import { describe, expect, it } from 'vitest';
import { fromEuler } from '../../../src/math';
import { rigStateOf } from '../../../src/model/rigState';
import { fmt } from '../../../src/text/format';
import { describeRig, formatSpan, lockMessage, ringRoles } from '../../../src/text/rigText';
import { angleRange, fitAngle, parseDegrees } from '../../../src/ui/rigAngleInput';
import { axisAngleTex, eulerTex, matrixTex, quatTex } from '../../../src/ui/readouts';

describe('typed angles', () => {
  it.each([
    ['45', 45], ['-12.5', -12.5], ['−30', -30], ['+7', 7], ['.5', 0.5], ['1e2', 100], [' 90° ', 90], ['3.', 3],
  ])('reads %j as %d degrees', (text, value) => {
    expect(parseDegrees(text)).toEqual({ ok: true, value });
  });

  it.each([
    ['', /Enter an angle/], ['   ', /Enter an angle/], ['abc', /not a number/], ['12abc', /not a number/],
    ['Infinity', /not a number/], ['NaN', /not a number/], ['0x10', /not a number/], ['1e999', /too large/],
  ])('refuses %j with a message', (text, message) => {
    const parsed = parseDegrees(text);
    expect(parsed.ok).toBe(false);
    if (!parsed.ok) expect(parsed.error).toMatch(message);
  });
});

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

describe('readout formulas', () => {
  const q = fromEuler([0, Math.PI / 2, 0], 'XYZ');

  it('write the quaternion scalar first, as w + xi + yj + zk', () => {
    expect(quatTex(q)).toBe('q = 0.7071 + 0.0000\\,i + 0.7071\\,j + 0.0000\\,k');
    expect(quatTex({ w: 0, x: -1, y: 0, z: 0 })).toBe('q = 0.0000 - 1.0000\\,i + 0.0000\\,j + 0.0000\\,k');
  });

  it('write the axis-angle in degrees, and no axis for no rotation', () => {
    expect(axisAngleTex(q)).toBe('\\theta = 90.0^\\circ,\\ \\mathbf{n} = (0.000,\\ 1.000,\\ 0.000)');
    expect(axisAngleTex({ w: 1, x: 0, y: 0, z: 0 })).toMatch(/no rotation/);
  });

  it('write the matrix row by row, for column vectors', () => {
    // A quarter turn about y takes x to −z: the first column is (0, 0, −1).
    expect(matrixTex(q)).toBe('M = \\begin{bmatrix} 0.000 & 0.000 & 1.000 \\\\ 0.000 & 1.000 & 0.000 \\\\ -1.000 & 0.000 & 0.000 \\end{bmatrix}');
  });

  it('write Euler angles in degrees', () => {
    expect(eulerTex([30, 90, -10])).toBe('(a, b, c) = (30.0^\\circ,\\ 90.0^\\circ,\\ -10.0^\\circ)');
  });
});
