/**
 * Quaternion ↔ rotation matrix. Matrices are row-major and act on column vectors
 * (v' = M v); see `./types.ts`.
 */
import type { Mat3, Quat } from './types';
import { checkRotation, isFiniteNumber } from './validate';

/**
 * How far from orthonormal (max |MᵀM − I| entry, and |det − 1|) a matrix may be and still
 * count as a rotation: loose enough for matrices that went through float32 (three.js's
 * Matrix4 elements, ≈1e-7), tight enough to reject scalings and reflections.
 */
export const ROTATION_MATRIX_TOLERANCE = 1e-5;

/**
 * The rotation matrix of q (need not be unit: the matrix of q/‖q‖).
 * RangeError on the zero quaternion or non-finite input.
 */
export function toMatrix(q: Quat): Mat3 {
  checkRotation('toMatrix', 'q', q);
  const { w, x, y, z } = q;
  const s = 2 / (w * w + x * x + y * y + z * z);
  const xx = s * x * x, yy = s * y * y, zz = s * z * z;
  const xy = s * x * y, xz = s * x * z, yz = s * y * z;
  const wx = s * w * x, wy = s * w * y, wz = s * w * z;
  return [
    1 - yy - zz, xy - wz, xz + wy,
    xy + wz, 1 - xx - zz, yz - wx,
    xz - wy, yz + wx, 1 - xx - yy,
  ];
}

/**
 * The unit quaternion, with w ≥ 0, of the rotation matrix m.
 * Shepperd's method: solve for the largest of |w|, |x|, |y|, |z| from the diagonal, the
 * others from off-diagonal sums and differences, so half turns (w = 0) are exact.
 * TypeError if m is not an array of 9 numbers; RangeError if an entry is not finite or
 * m is not a rotation within ROTATION_MATRIX_TOLERANCE.
 */
export function fromMatrix(m: Mat3): Quat {
  checkMatrix(m);
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
  const trace = m00 + m11 + m22;
  let w: number, x: number, y: number, z: number;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const r = Math.sqrt(1 + trace);
    const k = 0.5 / r;
    w = 0.5 * r; x = (m21 - m12) * k; y = (m02 - m20) * k; z = (m10 - m01) * k;
  } else if (m00 >= m11 && m00 >= m22) {
    const r = Math.sqrt(1 + m00 - m11 - m22);
    const k = 0.5 / r;
    x = 0.5 * r; w = (m21 - m12) * k; y = (m01 + m10) * k; z = (m02 + m20) * k;
  } else if (m11 >= m22) {
    const r = Math.sqrt(1 - m00 + m11 - m22);
    const k = 0.5 / r;
    y = 0.5 * r; w = (m02 - m20) * k; x = (m01 + m10) * k; z = (m12 + m21) * k;
  } else {
    const r = Math.sqrt(1 - m00 - m11 + m22);
    const k = 0.5 / r;
    z = 0.5 * r; w = (m10 - m01) * k; x = (m02 + m20) * k; y = (m12 + m21) * k;
  }
  // Re-normalise: a matrix within the tolerance but not exactly orthonormal gives ‖q‖ ≈ 1.
  const n = (w < 0 ? -1 : 1) * Math.sqrt(w * w + x * x + y * y + z * z);
  return { w: w / n + 0, x: x / n, y: y / n, z: z / n };
}

function checkMatrix(m: Mat3): void {
  if (!Array.isArray(m) || m.length !== 9 || !m.every((e) => typeof e === 'number')) {
    throw new TypeError(`fromMatrix: m must be an array of 9 numbers (row-major 3×3), got ${String(m)}`);
  }
  const bad = m.findIndex((e) => !isFiniteNumber(e));
  if (bad >= 0) throw new RangeError(`fromMatrix: entry m[${bad}] is not finite (${String(m[bad])})`);
  const [a, b, c, d, e, f, g, h, i] = m;
  const cols = [[a, d, g], [b, e, h], [c, f, i]] as const;
  let worst = 0;
  for (let p = 0; p < 3; p++) {
    for (let q = p; q < 3; q++) {
      const u = cols[p]!, v = cols[q]!;
      const g2 = u[0] * v[0] + u[1] * v[1] + u[2] * v[2] - (p === q ? 1 : 0);
      worst = Math.max(worst, Math.abs(g2));
    }
  }
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  if (worst > ROTATION_MATRIX_TOLERANCE || Math.abs(det - 1) > ROTATION_MATRIX_TOLERANCE) {
    throw new RangeError(
      `fromMatrix: m is not a rotation matrix (max |MᵀM − I| = ${worst}, det = ${det}): [${m.join(', ')}]`,
    );
  }
}
