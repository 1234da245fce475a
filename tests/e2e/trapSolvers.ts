// The trap questions (row vectors, find the error, Rodrigues' split, the Euler detour, the long
// arc), each recognised by its text: how a student who understood answers it (computed here
// from src/math, from the question's numbers alone) and how a copier puts it into the lab.
import {
  angleBetween, conjugate, fromAxisAngle, fromEuler, fromMatrix, inverse, multiply, negate, normalize, pow, quat, rotate, vec3,
  type Mat3, type Quat, type Vec3,
} from '../../src/math';
import type { Fill } from './lessonSolvers';

type SceneInput = Parameters<Window['gimbalLab']['setScene']>[0];
type Letter = 'x' | 'y' | 'z';

const DEG = Math.PI / 180;
const AXIS: Record<Letter, Vec3> = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) };
const IDENTITY = { w: 1, x: 0, y: 0, z: 0 };
const plain = (q: Quat) => ({ w: q.w, x: q.x, y: q.y, z: q.z });
const fixed = (v: number, digits = 4) => Number(v.toFixed(digits));
const nums = (text: string) => [...text.replace(/−/g, '-').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
const after = (text: string, marker: string, count: number) => {
  const start = text.indexOf(marker);
  if (start < 0) throw new Error(`"${marker}" not in: ${text}`);
  return nums(text.slice(start + marker.length)).slice(0, count);
};
const matrixOf = (text: string): Mat3 => nums(text.slice(text.indexOf('pmatrix}'), text.indexOf('\\end{pmatrix}'))) as unknown as Mat3;
const keyScene = (...qs: Quat[]): SceneInput[] => [
  { keyframes: [{ time: 0, q: IDENTITY }, ...qs.map((q, i) => ({ time: qs.length === 1 ? 2 : i + 1, q: plain(q) }))], time: 2 },
];

/** The numbered lines of a find-the-error question. */
function lines(question: string): string[] {
  return [...question.matchAll(/Line (\d+): (.*?)(?= Line \d+: | Which line)/g)].map((m) => m[2]!);
}

/** Picks the first line that states `falsehood`, and the corrected value. */
function errorFill(question: string, falsehood: (line: string) => boolean, label: string, value: number): Fill[] {
  const all = lines(question);
  const k = all.findIndex(falsehood) + 1;
  if (k === 0) throw new Error(`no false line found in: ${question}`);
  const line: Fill = all.length > 4 ? { select: 'First wrong line', option: `Line ${k}` } : { group: 'First wrong line', option: `Line ${k}` };
  return [line, { label, value: fixed(value) }];
}

/** Two turns from pairLine: θ₁ about n₁, θ₂ about n₂. */
function pairOf(question: string): { q1: Quat; q2: Quat } {
  const letters = [...question.matchAll(/n_[12] = ([xyz])\$/g)].map((m) => m[1] as Letter);
  const angles = [...question.matchAll(/\\theta_[12] = (-?\d+)°/g)].map((m) => Number(m[1]));
  return { q1: fromAxisAngle(AXIS[letters[0]!], angles[0]! * DEG), q2: fromAxisAngle(AXIS[letters[1]!], angles[1]! * DEG) };
}

function sampledTurn(at: (t: number) => Quat, steps = 720): number {
  let total = 0;
  for (let i = 1; i <= steps; i++) total += angleBetween(at((i - 1) / steps), at(i / steps));
  return total / DEG;
}

export interface Trap {
  readonly name: string;
  readonly lesson: string;
  /** The round of the lesson's task that asks it (0-based). */
  readonly round: number;
  readonly matches: (question: string) => boolean;
  readonly solve: (question: string) => Fill[];
  /** What a copier following the old hints sets up in the lab. */
  readonly setup: (question: string) => SceneInput[];
}

export const TRAPS: readonly Trap[] = [
  {
    name: 'row vectors',
    lesson: 'euler-order',
    round: 2,
    matches: (q) => q.includes('writes its matrices for row vectors'),
    solve(q) {
      const m = matrixOf(q);
      const [x, y, z] = after(q, 'row vector v =', 3) as [number, number, number];
      const row = [x * m[0] + y * m[3] + z * m[6], x * m[1] + y * m[4] + z * m[7], x * m[2] + y * m[5] + z * m[8]];
      return [
        ...(['x', 'y', 'z'] as const).map((c, i) => ({ label: `v R ${c}`, value: fixed(row[i]!) })),
        { group: 'As a column-vector product, v R is', option: 'Rᵀ v' },
      ];
    },
    setup(q) {
      const m = matrixOf(q);
      // The turn v ↦ v R as the lab's column matrix, Rᵀ, entered as its quaternion.
      try {
        return keyScene(normalize(fromMatrix([m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]])));
      } catch {
        return [];
      }
    },
  },
  {
    name: 'Rodrigues',
    lesson: 'axis-angle',
    round: 2,
    matches: (q) => q.includes('Split v into v∥'),
    solve(q) {
      const [theta, dx, dy, dz] = after(q, 'θ =', 4) as [number, number, number, number];
      const v = after(q, 'applied to v =', 3) as [number, number, number];
      const d = Math.hypot(dx, dy, dz);
      const n = vec3(dx / d, dy / d, dz / d);
      const along = n.x * v[0] + n.y * v[1] + n.z * v[2];
      const r = rotate(fromAxisAngle(n, theta * DEG), vec3(v[0], v[1], v[2]));
      return [
        ...(['x', 'y', 'z'] as const).map((c) => ({ label: `v∥ ${c}`, value: fixed(n[c] * along) })),
        ...(['x', 'y', 'z'] as const).map((c) => ({ label: `R(v) ${c}`, value: fixed(r[c]) })),
      ];
    },
    setup(q) {
      const [theta, dx, dy, dz] = after(q, 'θ =', 4) as [number, number, number, number];
      return keyScene(fromAxisAngle(vec3(dx, dy, dz), theta * DEG));
    },
  },
  {
    name: 'find the error: q̄ v q\'s sign',
    lesson: 'quaternion-rotation',
    round: 1,
    matches: (q) => q.includes('lecture\'s sandwich q̄ v q send'),
    solve(q) {
      const [vx, vy, vz, theta] = after(q, 'send v =', 4) as [number, number, number, number];
      const n = AXIS[q.match(/about n = ([xyz])/)![1] as Letter];
      const c = q.match(/the ([xyz]) component/)![1] as Letter;
      const r = rotate(conjugate(fromAxisAngle(n, theta * DEG)), vec3(vx, vy, vz));
      // q̄ v q turns by −θ: the line that gives it +(n × v) sin θ is false.
      return errorFill(q, (l) => l.startsWith('$\\bar q\\,v\\,q = v\\cos\\theta') && l.includes('+ (n\\times v)\\sin\\theta'), `Corrected ${c} of q̄ v q`, r[c]);
    },
    setup(q) {
      const theta = after(q, 'θ =', 1)[0]!;
      return keyScene(fromAxisAngle(AXIS[q.match(/about n = ([xyz])/)![1] as Letter], theta * DEG));
    },
  },
  {
    name: 'find the error: θ and −θ',
    lesson: 'quaternion-rotation',
    round: 1,
    matches: (q) => q.includes('argues that a turn by θ about n and a turn by −θ'),
    solve(q) {
      const theta = after(q, 'Here θ =', 1)[0]!;
      // [cos θ/2, −n sin θ/2] is q̄, not q: the line equating them is false.
      return errorFill(q, (l) => l.startsWith('$[\\cos\\tfrac{\\theta}{2},\\ -n\\sin\\tfrac{\\theta}{2}] = [\\cos'), 'Left side turns about n by', -theta);
    },
    setup(q) {
      const [theta, nx, ny, nz] = after(q, 'Here θ =', 4) as [number, number, number, number];
      return keyScene(fromAxisAngle(vec3(nx, ny, nz), theta * DEG));
    },
  },
  {
    name: 'find the error: the invariance proof',
    lesson: 'quaternion-rotation',
    round: 1,
    matches: (q) => q.includes('proves that a turn about v leaves v'),
    solve(q) {
      const [vx, vy, vz, theta] = after(q, 'Here v =', 4) as [number, number, number, number];
      const qv = fromAxisAngle(vec3(vx, vy, vz), theta * DEG);
      const half = multiply(conjugate(qv), quat(0, vx, vy, vz));
      return errorFill(q, (l) => l.includes('[0, v] = [-c\\,(v\\cdot v)'), 'Scalar part of q̄ [0, v]', half.w);
    },
    setup(q) {
      const [vx, vy, vz, theta] = after(q, 'Here v =', 4) as [number, number, number, number];
      return keyScene(fromAxisAngle(vec3(vx, vy, vz), theta * DEG));
    },
  },
  {
    name: 'find the error: the angle sum',
    lesson: 'composition',
    round: 2,
    matches: (q) => q.includes('one turn by the sum of their angles'),
    solve(q) {
      const { q1, q2 } = pairOf(q);
      const w = multiply(q1, q2).w;
      // Angles add only about a common axis: the line claiming θ₁ + θ₂ is false.
      return errorFill(q, (l) => l.includes('one turn by $\\theta_1 + \\theta_2'), 'Angle of q₁q₂', (2 * Math.acos(Math.min(1, Math.abs(w)))) / DEG);
    },
    setup(q) {
      const { q1, q2 } = pairOf(q);
      return keyScene(q1, multiply(q1, q2));
    },
  },
  {
    name: 'find the error: the dropped cross term',
    lesson: 'composition',
    round: 2,
    matches: (q) => q.includes('Slide 23 multiplies two unit quaternions'),
    solve(q) {
      const { q1, q2 } = pairOf(q);
      const c = q.match(/the ([xyz]) component/)![1] as Letter;
      return errorFill(q, (l) => l.startsWith('the vector part of $q_1 q_2$ is') && !l.includes('\\times'), `Corrected ${c} of q₁q₂`, multiply(q1, q2)[c]);
    },
    setup(q) {
      const { q1, q2 } = pairOf(q);
      return keyScene(q1, multiply(q1, q2));
    },
  },
  {
    name: 'find the error: slide 26',
    lesson: 'quaternion-matrix',
    round: 2,
    matches: (q) => q.includes('Slide 26 reads a quaternion off'),
    solve(q) {
      const m = matrixOf(q);
      const w = Math.sqrt(1 + m[0] + m[4] + m[8]) / 2;
      return errorFill(q, (l) => l.includes('4wx = M_{22} - M_{33}'), 'Corrected x', (m[7] - m[5]) / (4 * w));
    },
    setup() {
      return [];
    },
  },
  {
    name: 'the Euler detour',
    lesson: 'slerp-vs-euler',
    round: 1,
    matches: (q) => q.includes('Before you play it: key 1'),
    solve(q) {
      const k1 = after(q, 'key 1 is intrinsic XYZ (a, b, c) =', 3);
      const k2 = after(q, 'two seconds later, is', 3);
      const at = (t: number) => fromEuler([0, 1, 2].map((i) => (k1[i]! + t * (k2[i]! - k1[i]!)) * DEG) as unknown as [number, number, number], 'XYZ', 'intrinsic');
      return [
        { label: 'Euler path turns', value: fixed(sampledTurn(at), 2) },
        { label: 'SLERP turns', value: fixed(angleBetween(at(0), at(1)) / DEG, 2) },
      ];
    },
    setup(q) {
      const k1 = after(q, 'key 1 is intrinsic XYZ (a, b, c) =', 3) as [number, number, number];
      const k2 = after(q, 'two seconds later, is', 3) as [number, number, number];
      // Played to the end: the plots have the whole path.
      return [{ order: 'XYZ', frame: 'intrinsic', keyframes: [{ time: 0, euler: k1 }, { time: 2, euler: k2 }], compare: ['euler', 'slerp'], slerpPath: 'shortest', time: 2 }];
    },
  },
  {
    name: 'the long arc',
    lesson: 'sphere',
    round: 1,
    matches: (q) => q.includes('without flipping q₁'),
    solve(q) {
      const values = nums(q);
      const q0 = quat(values[0]!, values[1]!, values[2]!, values[3]!);
      const q1 = quat(values[4]!, values[5]!, values[6]!, values[7]!);
      const u = after(q, 'by u =', 1)[0]!;
      const path = (to: Quat) => (t: number) => multiply(q0, pow(multiply(inverse(q0), to), t * u));
      return [
        { label: 'Turned by u, as written', value: fixed(sampledTurn(path(q1)), 2) },
        { label: 'Turned by u, shortest', value: fixed(sampledTurn(path(negate(q1))), 2) },
      ];
    },
    setup(q) {
      const values = nums(q);
      const u = after(q, 'by u =', 1)[0]!;
      return [{
        keyframes: [{ time: 0, q: plain(quat(values[0]!, values[1]!, values[2]!, values[3]!)) }, { time: 1, q: plain(quat(values[4]!, values[5]!, values[6]!, values[7]!)) }],
        compare: ['euler', 'slerp'],
        slerpPath: 'direct',
        time: u,
      }];
    },
  },
];

export const trapFor = (lesson: string, question: string): Trap | undefined => TRAPS.find((t) => t.lesson === lesson && t.matches(question));
