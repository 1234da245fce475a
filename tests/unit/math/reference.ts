/**
 * An independent reference for the math module, written differently on purpose:
 * rotations are 3×3 matrices (arrays of rows) composed from elementary matrices and
 * Rodrigues' formula; quaternions enter only through a 4×4 left-multiplication matrix;
 * SLERP is recomputed in double-double arithmetic. Nothing here imports src/math.
 */

export type Matrix = number[][];
export interface Q4 { w: number; x: number; y: number; z: number }
export type OrderName = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX' | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

export const ORDERS: OrderName[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
export const FRAMES = ['intrinsic', 'extrinsic'] as const;
export const DEG = Math.PI / 180;

export function identity(): Matrix {
  return [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
}

export function matMul(a: Matrix, b: Matrix): Matrix {
  const out: Matrix = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += a[r]![k]! * b[k]![c]!;
      out[r]![c] = s;
    }
  }
  return out;
}

export function transpose(a: Matrix): Matrix {
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => a[c]![r]!));
}

export function apply(m: Matrix, v: readonly number[]): number[] {
  return m.map((row) => row[0]! * v[0]! + row[1]! * v[1]! + row[2]! * v[2]!);
}

/** Active right-handed rotation about a coordinate axis, for column vectors. */
export function elementary(axis: 'X' | 'Y' | 'Z', angle: number): Matrix {
  const c = Math.cos(angle), s = Math.sin(angle);
  if (axis === 'X') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'Y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}

/** Rodrigues: R = cos θ I + sin θ [n]× + (1 − cos θ) n nᵀ. */
export function axisAngleMatrix(axis: readonly number[], angle: number): Matrix {
  const len = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  const n = axis.map((a) => a / len);
  const c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
  const cross = [[0, -n[2]!, n[1]!], [n[2]!, 0, -n[0]!], [-n[1]!, n[0]!, 0]];
  return [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === k ? c : 0) + s * cross[r]![k]! + t * n[r]! * n[k]!));
}

/** M = R_A(a) R_B(b) R_C(c) (intrinsic) or R_C(c) R_B(b) R_A(a) (extrinsic). */
export function eulerMatrix(angles: readonly number[], order: OrderName, frame: 'intrinsic' | 'extrinsic'): Matrix {
  const axes = [...order] as ('X' | 'Y' | 'Z')[];
  const rs = axes.map((ax, i) => elementary(ax, angles[i]!));
  return frame === 'intrinsic' ? matMul(matMul(rs[0]!, rs[1]!), rs[2]!) : matMul(matMul(rs[2]!, rs[1]!), rs[0]!);
}

/** Left-multiplication matrix: p ↦ q p as a 4×4 matrix acting on (w, x, y, z). */
function leftMatrix(q: Q4): number[][] {
  const { w, x, y, z } = q;
  return [
    [w, -x, -y, -z],
    [x, w, -z, y],
    [y, z, w, -x],
    [z, -y, x, w],
  ];
}

export function quatProduct(a: Q4, b: Q4): Q4 {
  const l = leftMatrix(a);
  const v = [b.w, b.x, b.y, b.z];
  const r = l.map((row) => row[0]! * v[0]! + row[1]! * v[1]! + row[2]! * v[2]! + row[3]! * v[3]!);
  return { w: r[0]!, x: r[1]!, y: r[2]!, z: r[3]! };
}

/** The matrix of q: its columns are q e_k q̄ / ‖q‖² for the basis vectors e_k. */
export function quatMatrix(q: Q4): Matrix {
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  const conj = { w: q.w, x: -q.x, y: -q.y, z: -q.z };
  const cols = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].map((e) => {
    const r = quatProduct(quatProduct(q, { w: 0, x: e[0]!, y: e[1]!, z: e[2]! }), conj);
    return [r.x / n2, r.y / n2, r.z / n2];
  });
  return transpose(cols);
}

/** Rotation angle of a rotation matrix in [0, π]: atan2(‖skew‖, (tr − 1)/2). */
export function rotationAngle(m: Matrix): number {
  const sx = (m[2]![1]! - m[1]![2]!) / 2, sy = (m[0]![2]! - m[2]![0]!) / 2, sz = (m[1]![0]! - m[0]![1]!) / 2;
  const cos = (m[0]![0]! + m[1]![1]! + m[2]![2]! - 1) / 2;
  return Math.atan2(Math.hypot(sx, sy, sz), cos);
}

/** The angle of the rotation taking A to B (the orientation error between them). */
export function matrixDistance(a: Matrix, b: Matrix): number {
  return rotationAngle(matMul(transpose(a), b));
}

export function orientationError(q: Q4, m: Matrix): number {
  return matrixDistance(quatMatrix(q), m);
}

/** Unit axis and angle in [0, π] of a rotation matrix, robust near 0 and π. */
export function matrixAxisAngle(m: Matrix): { axis: number[]; angle: number } {
  const angle = rotationAngle(m);
  const skew = [m[2]![1]! - m[1]![2]!, m[0]![2]! - m[2]![0]!, m[1]![0]! - m[0]![1]!];
  const sl = Math.hypot(skew[0]!, skew[1]!, skew[2]!);
  if (angle < 3) {
    if (sl === 0) return { axis: [1, 0, 0], angle: 0 };
    return { axis: skew.map((s) => s / sl), angle };
  }
  // Near π: (R + Rᵀ)/2 + (1 − cos θ)... use B = (R + I)/2 ≈ n nᵀ; take its largest column.
  const cos = Math.cos(angle);
  const b = [0, 1, 2].map((r) => [0, 1, 2].map((c) => ((m[r]![c]! + m[c]![r]!) / 2 - (r === c ? cos : 0)) / (1 - cos)));
  let k = 0;
  for (let i = 1; i < 3; i++) if (b[i]![i]! > b[k]![k]!) k = i;
  let axis = [b[0]![k]!, b[1]![k]!, b[2]![k]!];
  const len = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  axis = axis.map((a) => a / len);
  if (axis[0]! * skew[0]! + axis[1]! * skew[1]! + axis[2]! * skew[2]! < 0) axis = axis.map((a) => -a);
  return { axis, angle };
}

/** Reference SLERP of orientations: R_a · Rot(axis of R_aᵀR_b, t·angle). Shortest way. */
export function slerpMatrix(a: Matrix, b: Matrix, t: number): Matrix {
  const rel = matrixAxisAngle(matMul(transpose(a), b));
  return matMul(a, axisAngleMatrix(rel.axis, t * rel.angle));
}

// ---- double-double arithmetic (Dekker / Knuth), ~106-bit significands ----

export type DD = readonly [number, number];

function twoSum(a: number, b: number): DD {
  const s = a + b;
  const bb = s - a;
  return [s, (a - (s - bb)) + (b - bb)];
}

function split(a: number): DD {
  const c = 134217729 * a;
  const hi = c - (c - a);
  return [hi, a - hi];
}

function twoProd(a: number, b: number): DD {
  const p = a * b;
  const [ah, al] = split(a);
  const [bh, bl] = split(b);
  return [p, ((ah * bh - p) + ah * bl + al * bh) + al * bl];
}

function norm2(s: number, e: number): DD {
  const hi = s + e;
  return [hi, e - (hi - s)];
}

export function ddAdd(x: DD, y: DD): DD {
  const [s, e] = twoSum(x[0], y[0]);
  return norm2(s, e + x[1] + y[1]);
}

export function ddNeg(x: DD): DD {
  return [-x[0], -x[1]];
}

export function ddMul(x: DD, y: DD): DD {
  const [p, e] = twoProd(x[0], y[0]);
  return norm2(p, e + x[0] * y[1] + x[1] * y[0]);
}

export function ddDiv(x: DD, y: DD): DD {
  const q1 = x[0] / y[0];
  let r = ddAdd(x, ddNeg(ddMul([q1, 0], y)));
  const q2 = r[0] / y[0];
  r = ddAdd(r, ddNeg(ddMul([q2, 0], y)));
  const q3 = r[0] / y[0];
  return ddAdd(norm2(q1, q2), [q3, 0]);
}

export function ddSqrt(x: DD): DD {
  if (x[0] === 0) return [0, 0];
  const s = Math.sqrt(x[0]);
  const r = ddAdd(x, ddNeg(twoProd(s, s)));
  return ddAdd([s, 0], [r[0] / (2 * s), 0]);
}

function ddDot(a: DD[], b: DD[]): DD {
  let s: DD = [0, 0];
  for (let i = 0; i < a.length; i++) s = ddAdd(s, ddMul(a[i]!, b[i]!));
  return s;
}

/**
 * SLERP in double-double: the unit vector of b orthogonal to a, by one Gram–Schmidt step
 * at ~106 bits, so the plane of the arc is exact to far below double precision even for
 * nearly opposite inputs; the angle comes from atan2 of the double-double components.
 * 'shortest' flips b when a·b < 0. Exactly opposite inputs are not handled.
 */
export function slerpDD(a: Q4, b: Q4, t: number, path: 'shortest' | 'direct' = 'shortest'): Q4 {
  const A: DD[] = [a.w, a.x, a.y, a.z].map((v) => [v, 0]);
  let B: DD[] = [b.w, b.x, b.y, b.z].map((v) => [v, 0]);
  if (path === 'shortest' && ddDot(A, B)[0] < 0) B = B.map(ddNeg);
  const aa = ddDot(A, A), ab = ddDot(A, B);
  const c = ddDiv(ab, aa);
  const E = B.map((bi, i) => ddAdd(bi, ddNeg(ddMul(c, A[i]!))));
  const ne = ddSqrt(ddDot(E, E)), na = ddSqrt(aa);
  if (ne[0] === 0) return unit(a);
  const phi = Math.atan2(ddMul(ne, na)[0], ab[0]);
  const cos = Math.cos(t * phi), sin = Math.sin(t * phi);
  const r = A.map((ai, i) => ddDiv(ai, na)[0] * cos + ddDiv(E[i]!, ne)[0] * sin);
  return { w: r[0]!, x: r[1]!, y: r[2]!, z: r[3]! };
}

/** Euclidean distance in R⁴ (no sign folding: for comparing quaternions, not rotations). */
export function quatDistance(a: Q4, b: Q4): number {
  return Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
}

/** Normalise to unit length. */
export function unit(q: Q4): Q4 {
  const n = Math.hypot(q.w, q.x, q.y, q.z);
  return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
}

/** The unit quaternion a small rotation `angle` away from q, about a fixed odd axis. */
export function nudge(q: Q4, angle: number, axis: readonly number[] = [0.36, -0.48, 0.8]): Q4 {
  const h = angle / 2, s = Math.sin(h);
  return unit(quatProduct(q, { w: Math.cos(h), x: axis[0]! * s, y: axis[1]! * s, z: axis[2]! * s }));
}
