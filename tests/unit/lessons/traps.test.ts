// The trap questions' formulas, each checked against src/math on its own terms (products,
// rotations, sampled paths), and the questions themselves: which line is false, and the
// corrected value computed again here from the numbers.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  angleBetween, conjugate, dot, fromAxisAngle, fromMatrix, multiply, quat, rotate, toMatrix, vec3, type Mat3, type Quat, type Vec3,
} from '../../../src/math';
import {
  angleSumError, droppedCrossError, invarianceSignError, matrixSlipError, minusThetaError, sandwichSignError,
} from '../../../src/lessons/traps/errors';
import { byRound } from '../../../src/lessons/traps/rounds';
import { LESSONS } from '../../../src/lessons/catalogue';
import { judge } from '../../../src/lessons/judge';
import { seededRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Challenge } from '../../../src/lessons/types';

const DEG = Math.PI / 180;
const SEEDS = Array.from({ length: 60 }, (_, i) => 17 + 104729 * i);
const near = (a: Vec3, b: Vec3, tol = 1e-9) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= tol;
const AXIS = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) } as const;
const pure = (v: Vec3) => quat(0, v.x, v.y, v.z);
const vectorPart = (q: Quat) => vec3(q.x, q.y, q.z);
const nums = (text: string) => [...text.replace(/−/g, '-').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
const angleArb = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const vecArb = fc.tuple(fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 })).map(([x, y, z]) => vec3(x, y, z));
const letterArb = fc.constantFrom('x', 'y', 'z' as const);

function challenges(make: (r: ReturnType<typeof seededRandom>) => Challenge): Challenge[] {
  return SEEDS.map((seed) => make(seededRandom(seed)));
}

describe('find the error', () => {
  const falseLine = (c: Challenge) => Number(c.solutions[0]!.line);
  const lineText = (c: Challenge, k: number) => {
    const list = c.question.find((b) => b.kind === 'list');
    return list && list.kind === 'list' ? list.items[k - 1]! : '';
  };

  it('slide 21: q̄ v q has −(n × v) sin θ; the line with + is q v q̄, and the corrected component is q̄ v q\'s', () => {
    fc.assert(fc.property(letterArb, angleArb, vecArb, (l, a, v) => {
      const n = AXIS[l];
      const q = fromAxisAngle(n, a);
      const lecture = vectorPart(multiply(multiply(conjugate(q), pure(v)), q));
      const nv = n.x * v.x + n.y * v.y + n.z * v.z;
      const cross = vec3(n.y * v.z - n.z * v.y, n.z * v.x - n.x * v.z, n.x * v.y - n.y * v.x);
      const minus = vec3(...(['x', 'y', 'z'] as const).map((k) => v[k] * Math.cos(a) + n[k] * nv * (1 - Math.cos(a)) - cross[k] * Math.sin(a)) as [number, number, number]);
      return near(lecture, minus, 1e-9);
    }));
    for (const c of challenges(sandwichSignError)) {
      expect(lineText(c, falseLine(c))).toContain('\\bar q\\,v\\,q = v\\cos\\theta');
      const text = blocksToText(c.question);
      const [vx, vy, vz, theta] = nums(text) as [number, number, number, number];
      const letter = text.match(/n = ([xyz])/)![1] as 'x' | 'y' | 'z';
      const comp = text.match(/the ([xyz]) component/)![1] as 'x' | 'y' | 'z';
      const r = rotate(fromAxisAngle(AXIS[letter], -theta * DEG), vec3(vx, vy, vz));
      expect(judge(c, { line: String(falseLine(c)), fix: r[comp] }).correct, text).toBe(true);
    }
  });

  it('slide 23: [cos θ/2, −n sin θ/2] is the turn by −θ about n (not q); the turn by −θ about −n is q', () => {
    fc.assert(fc.property(letterArb, angleArb, (l, a) => {
      const n = AXIS[l];
      const q = fromAxisAngle(n, a);
      return angleBetween(fromAxisAngle(n, -a), conjugate(q)) < 1e-9 && Math.abs(dot(fromAxisAngle(vec3(-n.x, -n.y, -n.z), -a), q) - 1) < 1e-12;
    }));
    for (const c of challenges(minusThetaError)) {
      expect(lineText(c, falseLine(c))).toContain('= [\\cos\\tfrac{\\theta}{2},\\ n\\sin\\tfrac{\\theta}{2}]$, so');
      const theta = nums(blocksToText(c.question))[1]!;
      expect(judge(c, { line: String(falseLine(c)), fix: -theta }).correct).toBe(true);
      expect(judge(c, { line: String(falseLine(c)), fix: theta }).correct).toBe(false);
    }
  });

  it('slide 23\'s invariance proof: [s, −c v][0, v] has scalar part +c (v·v), and the sandwich gives v back', () => {
    for (const c of challenges(invarianceSignError)) {
      const text = blocksToText(c.question);
      const [vx, vy, vz, theta] = nums(text.slice(text.indexOf('Here v ='))) as [number, number, number, number];
      const v = vec3(vx, vy, vz);
      const len = Math.hypot(vx, vy, vz);
      const q = quat(Math.cos((theta * DEG) / 2), ...([vx, vy, vz].map((x) => (x * Math.sin((theta * DEG) / 2)) / len) as [number, number, number]));
      const half = multiply(conjugate(q), pure(v));
      expect(near(vectorPart(multiply(half, q)), v, 1e-9)).toBe(true);
      expect(lineText(c, falseLine(c))).toContain('[-c\\,(v\\cdot v)');
      expect(judge(c, { line: String(falseLine(c)), fix: half.w }).correct, text).toBe(true);
    }
  });

  it('slide 23\'s angle sum holds about one axis only; otherwise the angle comes from w = cos θ/2', () => {
    fc.assert(fc.property(letterArb, angleArb, angleArb, (l, a, b) => {
      const same = multiply(fromAxisAngle(AXIS[l], a), fromAxisAngle(AXIS[l], b));
      return angleBetween(same, fromAxisAngle(AXIS[l], a + b)) < 1e-9;
    }));
    for (const c of challenges(angleSumError)) {
      const text = blocksToText(c.question);
      const letters = [...text.matchAll(/n_[12] = ([xyz])\$/g)].map((m) => m[1] as 'x' | 'y' | 'z');
      const angles = [...text.matchAll(/\\theta_[12] = (-?\d+)°/g)].map((m) => Number(m[1]));
      const product = multiply(fromAxisAngle(AXIS[letters[0]!], angles[0]! * DEG), fromAxisAngle(AXIS[letters[1]!], angles[1]! * DEG));
      const angle = (2 * Math.acos(Math.min(1, Math.abs(product.w)))) / DEG;
      expect(lineText(c, falseLine(c))).toContain('one turn by');
      expect(judge(c, { line: String(falseLine(c)), fix: angle }).correct, text).toBe(true);
      expect(judge(c, { line: String(falseLine(c)), fix: angles[0]! + angles[1]! }).correct).toBe(false);
    }
  });

  it('the product rule keeps n₁ × n₂: the vector part is n₁ s₁c₂ + n₂ c₁s₂ + (n₁ × n₂) s₁s₂', () => {
    for (const c of challenges(droppedCrossError)) {
      const text = blocksToText(c.question);
      const letters = [...text.matchAll(/n_[12] = ([xyz])\$/g)].map((m) => m[1] as 'x' | 'y' | 'z');
      const angles = [...text.matchAll(/\\theta_[12] = (-?\d+)°/g)].map((m) => Number(m[1]));
      const product = multiply(fromAxisAngle(AXIS[letters[0]!], angles[0]! * DEG), fromAxisAngle(AXIS[letters[1]!], angles[1]! * DEG));
      const comp = text.match(/the ([xyz]) component/)![1] as 'x' | 'y' | 'z';
      expect(lineText(c, falseLine(c))).not.toContain('n_1\\times n_2');
      expect(judge(c, { line: String(falseLine(c)), fix: product[comp] }).correct, text).toBe(true);
    }
  });

  it('slide 26: 4wx = M₃₂ − M₂₃ for the matrix of slide 25; M₂₂ − M₃₃ is not it', () => {
    fc.assert(fc.property(letterArb, angleArb, (l, a) => {
      const q = fromAxisAngle(vec3(AXIS[l].x + 0.3, AXIS[l].y - 0.2, AXIS[l].z + 0.5), a);
      const m = toMatrix(q);
      return Math.abs(m[7] - m[5] - 4 * q.w * q.x) < 1e-12;
    }));
    for (const c of challenges(matrixSlipError)) {
      const text = blocksToText(c.question);
      const m = nums(text.slice(text.indexOf('pmatrix}'), text.indexOf('\\end{pmatrix}'))) as unknown as Mat3;
      const w = Math.sqrt(1 + m[0] + m[4] + m[8]) / 2;
      expect(lineText(c, falseLine(c))).toContain('M_{22} - M_{33}');
      expect(judge(c, { line: String(falseLine(c)), fix: (m[7] - m[5]) / (4 * w) }).correct, text).toBe(true);
      // The lab's own conversion agrees (the printed M is rounded to three decimals).
      expect(Math.abs(fromMatrix(toMatrix(fromMatrix(toMatrix(quat(w, (m[7] - m[5]) / (4 * w), (m[2] - m[6]) / (4 * w), (m[3] - m[1]) / (4 * w)))))).x - (m[7] - m[5]) / (4 * w))).toBeLessThan(0.01);
    }
  });

  it('puts the false line in more than one place, and never first', () => {
    for (const make of [sandwichSignError, minusThetaError, invarianceSignError, angleSumError, droppedCrossError, matrixSlipError]) {
      const places = new Set(challenges(make).map(falseLine));
      expect(places.size, make.name).toBeGreaterThan(1);
      expect(places.has(1)).toBe(false);
    }
  });
});

describe('byRound', () => {
  it('asks kind k in round k, and the last kind after that', () => {
    const kind = (name: string) => () => ({ question: [], fields: [], solutions: [], mistakes: [], explanation: name, hints: [] }) as Challenge;
    const make = byRound(kind('a'), kind('b'));
    expect([0, 1, 2, 5].map((r) => make(seededRandom(1), r, LESSONS[0]!.preset).explanation)).toEqual(['a', 'b', 'b', 'b']);
    expect(() => byRound()).toThrow(RangeError);
  });
});
