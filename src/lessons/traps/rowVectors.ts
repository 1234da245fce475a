// Slides 13–14 write rotations for row vectors, v′ = v R. The question: with the slide's own
// matrices and fresh angles, compute v R, and say which column-vector product it is (Rᵀ v:
// transposing a product reverses it, and R v would turn the other way).
import { fromAxisAngle, multiply, vec3, type Mat3, type Quat, type Vec3 } from '../../math';
import { texNum } from '../../text/format';
import { choiceField, num, rad, vecText, vectorAnswer, vectorFields } from '../format';
import { distinctMistakes } from '../judge';
import type { Random } from '../random';
import { math, p, type Answer, type Challenge } from '../types';

type Letter = 'x' | 'y' | 'z';
const LETTERS: readonly Letter[] = ['x', 'y', 'z'];

/** Slide 13's R_axis(α) for row vectors: +sin above the diagonal for x and z, below for y (row-major). */
export function slideRowMatrix(axis: Letter, radians: number): Mat3 {
  const c = Math.cos(radians);
  const s = Math.sin(radians);
  if (axis === 'x') return [1, 0, 0, 0, c, s, 0, -s, c];
  if (axis === 'y') return [c, 0, -s, 0, 1, 0, s, 0, c];
  return [c, s, 0, -s, c, 0, 0, 0, 1];
}

const product = (a: Mat3, b: Mat3): Mat3 =>
  [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => a[3 * r]! * b[c]! + a[3 * r + 1]! * b[3 + c]! + a[3 * r + 2]! * b[6 + c]!)) as unknown as Mat3;

/** v R for a row vector v (row-major R): component j is Σᵢ vᵢ Rᵢⱼ. */
export const rowTimes = (v: Vec3, m: Mat3): Vec3 =>
  vec3(v.x * m[0] + v.y * m[3] + v.z * m[6], v.x * m[1] + v.y * m[4] + v.z * m[7], v.x * m[2] + v.y * m[5] + v.z * m[8]);
/** R v for a column vector v. */
export const columnTimes = (m: Mat3, v: Vec3): Vec3 =>
  vec3(m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z);

const ANGLES = [30, 45, 60, 90, 120, -30, -60] as const;
const texMat = (m: Mat3) => `\\begin{pmatrix} ${[0, 1, 2].map((r) => [0, 1, 2].map((c) => texNum(m[3 * r + c]!, 3)).join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;

export function rowVectorChallenge(random: Random): Challenge {
  let first: Letter, second: Letter, a: number, b: number, R: Mat3, v: Vec3, right: Vec3, column: Vec3;
  do {
    first = random.pick(LETTERS);
    second = random.pick(LETTERS.filter((l) => l !== first));
    a = random.pick(ANGLES);
    b = random.pick(ANGLES);
    // As printed: three decimals, and the answer worked out from the printed numbers.
    R = product(slideRowMatrix(first, rad(a)), slideRowMatrix(second, rad(b))).map((x) => Math.round(x * 1000) / 1000 + 0) as unknown as Mat3;
    v = vec3(random.int(-2, 2), random.int(-2, 2), random.int(-2, 2));
    right = rowTimes(v, R);
    column = columnTimes(R, v);
  } while (Math.hypot(right.x - column.x, right.y - column.y, right.z - column.z) < 0.3);
  const fields = [...vectorFields('v', 'v R', 0.01), choiceField('form', 'As a column-vector product, v R is', [['Rv', 'R v'], ['RTv', 'Rᵀ v']])];
  const solutions: Answer[] = [{ ...vectorAnswer('v', right), form: 'RTv' }];
  const mistakes = distinctMistakes(fields, solutions, [
    { answer: { ...vectorAnswer('v', column), form: 'Rv' }, feedback: 'That is R v: the rows of R times v. A row vector multiplies R from the left, and meets R\'s columns: v R = (Rᵀ v)ᵀ, the turn the other way.' },
    { answer: { ...vectorAnswer('v', column), form: 'RTv' }, feedback: 'The form is right, but your numbers are R v (the rows of R times v). v R takes v times each column of R.' },
    { answer: { ...vectorAnswer('v', right), form: 'Rv' }, feedback: 'Your numbers are right. As a column product they are Rᵀ v, not R v: transposing a product reverses it, (v R)ᵀ = Rᵀ vᵀ.' },
  ]);
  // The lab's column-vector quaternion of the turn v ↦ v R: Rᵀ = R_second(b)ᵀ R_first(a)ᵀ, the first factor's turn last.
  const axis = (l: Letter) => vec3(l === 'x' ? 1 : 0, l === 'y' ? 1 : 0, l === 'z' ? 1 : 0);
  const q: Quat = multiply(fromAxisAngle(axis(second), rad(b)), fromAxisAngle(axis(first), rad(a)));
  return {
    question: [
      p(`Slide 13 writes its matrices for row vectors, v′ = v R. Take R = R${first}(${num(a)}°) R${second}(${num(b)}°), multiplied as slide 14 multiplies them:`),
      math(`R = ${texMat(R)}`),
      p(`For the row vector v = ${vecText(v)}, what is v R? And which column-vector product (v′ = M v) is it?`),
    ],
    fields,
    solutions,
    mistakes,
    explanation: 'A row vector times a matrix takes v with each column: (v R)ⱼ = Σᵢ vᵢ Rᵢⱼ, which is row j of Rᵀ times v. So v R = (Rᵀ v)ᵀ, and the lecture\'s row matrices are the transposes of this lab\'s column ones. Key 2 now holds the turn v ↦ v R.',
    hints: [
      'A row vector sits on the left of the matrix: each component of v R combines v with one column of R.',
      'Component j of v R is v₁R₁ⱼ + v₂R₂ⱼ + v₃R₃ⱼ. Written as a column, that is the j-th row of the transpose times v.',
      'A check: R v is the other product, and it turns the other way. Rotations keep lengths: your v R must be as long as v.',
    ],
    working: [
      p(`(v R)ⱼ = v₁R₁ⱼ + v₂R₂ⱼ + v₃R₃ⱼ with v = ${vecText(v)}: v R = ${vecText(right, 3)}. That is Rᵀ v; R v would be ${vecText(column, 3)}.`),
      p(`For example the first component: ${num(v.x)} · ${num(R[0], 3)} + ${num(v.y)} · ${num(R[3], 3)} + ${num(v.z)} · ${num(R[6], 3)} = ${num(right.x, 3)}.`),
    ],
    reveal: {
      keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w: q.w, x: q.x, y: q.y, z: q.z } }],
      time: 2,
    },
  };
}
