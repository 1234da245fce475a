import { describe, expect, it } from 'vitest';
import { fromEuler } from '../../../src/math';
import { axisAngleTex, eulerTex, matrixTex, quatTex } from '../../../src/ui/readouts';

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
