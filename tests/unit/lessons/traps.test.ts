// The trap questions' formulas, each checked against src/math on its own terms (products,
// rotations, sampled paths), and the questions themselves — the "find the error" rounds of
// quaternion-rotation, composition and quaternion-matrix, templates in their documents with
// lists built by the draw and variants — : which line is false, and the corrected value
// computed again here from the numbers.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  angleBetween, conjugate, dot, fromAxisAngle, fromMatrix, multiply, quat, rotate, toMatrix, vec3, type Mat3, type Quat, type Vec3,
} from '../../../src/math';
import { LESSONS } from '../../../src/lessons/catalogue';
import { judge } from '../../../src/lessons/judge';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Challenge } from '../../../src/lessons/types';

const DEG = Math.PI / 180;
const SEEDS = Array.from({ length: 180 }, (_, i) => 17 + 104729 * i);
const near = (a: Vec3, b: Vec3, tol = 1e-9) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= tol;
const AXIS = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) } as const;
const pure = (v: Vec3) => quat(0, v.x, v.y, v.z);
const vectorPart = (q: Quat) => vec3(q.x, q.y, q.z);
const nums = (text: string) => [...text.replace(/−/g, '-').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
const angleArb = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const vecArb = fc.tuple(fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 })).map(([x, y, z]) => vec3(x, y, z));
const letterArb = fc.constantFrom('x', 'y', 'z' as const);

/** The find-the-error questions of a lesson's round, one variant of them (recognised by its words). */
interface Variant {
  readonly lesson: string;
  readonly round: number;
  readonly marker: string;
}
const SANDWICH_SIGN: Variant = { lesson: 'quaternion-rotation', round: 1, marker: 'lecture\'s sandwich q̄ v q send' };
const MINUS_THETA: Variant = { lesson: 'quaternion-rotation', round: 1, marker: 'argues that a turn by θ about n' };
const INVARIANCE: Variant = { lesson: 'quaternion-rotation', round: 1, marker: 'proves that a turn about v leaves v' };
const ANGLE_SUM: Variant = { lesson: 'composition', round: 2, marker: 'one turn by the sum of their angles' };
const DROPPED_CROSS: Variant = { lesson: 'composition', round: 2, marker: 'Slide 23 multiplies two unit quaternions' };
const MATRIX_SLIP: Variant = { lesson: 'quaternion-matrix', round: 2, marker: 'Slide 26 reads a quaternion off' };
const VARIANTS = [SANDWICH_SIGN, MINUS_THETA, INVARIANCE, ANGLE_SUM, DROPPED_CROSS, MATRIX_SLIP];

function challenges(v: Variant): Challenge[] {
  const lesson = LESSONS.find((l) => l.id === v.lesson)!;
  const found = SEEDS.map((seed) => lesson.task.make(questionRandom(seed, lesson.id), v.round)).filter((c) => blocksToText(c.question).includes(v.marker));
  expect(found.length, v.marker).toBeGreaterThanOrEqual(40);
  return found;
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
    for (const c of challenges(SANDWICH_SIGN)) {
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
    for (const c of challenges(MINUS_THETA)) {
      expect(lineText(c, falseLine(c))).toContain('= [\\cos\\tfrac{\\theta}{2},\\ n\\sin\\tfrac{\\theta}{2}]$, so');
      const theta = nums(blocksToText(c.question))[1]!;
      expect(judge(c, { line: String(falseLine(c)), fix: -theta }).correct).toBe(true);
      expect(judge(c, { line: String(falseLine(c)), fix: theta }).correct).toBe(false);
    }
  });

  it('slide 23\'s invariance proof: [s, −c v][0, v] has scalar part +c (v·v), and the sandwich gives v back', () => {
    for (const c of challenges(INVARIANCE)) {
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
    for (const c of challenges(ANGLE_SUM)) {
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
    for (const c of challenges(DROPPED_CROSS)) {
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
    for (const c of challenges(MATRIX_SLIP)) {
      const text = blocksToText(c.question);
      const m = nums(text.slice(text.indexOf('pmatrix}'), text.indexOf('\\end{pmatrix}'))) as unknown as Mat3;
      const w = Math.sqrt(1 + m[0] + m[4] + m[8]) / 2;
      expect(lineText(c, falseLine(c))).toContain('M_{22} - M_{33}');
      expect(judge(c, { line: String(falseLine(c)), fix: (m[7] - m[5]) / (4 * w) }).correct, text).toBe(true);
      // The lab's own conversion agrees (the printed M is rounded to three decimals).
      expect(Math.abs(fromMatrix(toMatrix(fromMatrix(toMatrix(quat(w, (m[7] - m[5]) / (4 * w), (m[2] - m[6]) / (4 * w), (m[3] - m[1]) / (4 * w)))))).x - (m[7] - m[5]) / (4 * w))).toBeLessThan(0.01);
    }
  });

  it('puts the false line in more than one place, and never first; offers one option per line', () => {
    for (const v of VARIANTS) {
      const found = challenges(v);
      const places = new Set(found.map(falseLine));
      expect(places.size, v.marker).toBeGreaterThan(1);
      expect(places.has(1)).toBe(false);
      for (const c of found) {
        const list = c.question.find((b) => b.kind === 'list')!;
        const lines = list.kind === 'list' ? list.items : [];
        lines.forEach((line, i) => expect(line.startsWith(`Line ${i + 1}: `)).toBe(true));
        const field = c.fields.find((f) => f.id === 'line')!;
        expect(field.kind === 'choice' ? field.options : []).toEqual(lines.map((_, i) => ({ value: String(i + 1), label: `Line ${i + 1}` })));
      }
    }
  });

  it('names every other line as a mistake of its own: a true line before, a carried error, a true line after', () => {
    for (const v of VARIANTS) {
      for (const c of challenges(v)) {
        const wrong = falseLine(c);
        const count = c.fields.find((f) => f.id === 'line')!;
        const n = count.kind === 'choice' ? count.options.length : 0;
        for (let k = 1; k <= n; k++) {
          const verdict = judge(c, { line: String(k), fix: c.solutions[0]!.fix! });
          expect(verdict.correct).toBe(k === wrong);
          if (k !== wrong) {
            expect(verdict.misconception, `${v.marker}: line ${k}`).toMatch(k < wrong ? /^true-line-doubted$/ : /^(carried-error|later-line)$/);
            expect(verdict.feedback).toContain(`Line ${k} `);
          }
        }
      }
    }
  });
});

describe('a round with variants', () => {
  it('asks each of its variants, drawn per question, and only in its round', () => {
    for (const [lesson, round, variants] of [['quaternion-rotation', 1, [SANDWICH_SIGN, MINUS_THETA, INVARIANCE]], ['composition', 2, [ANGLE_SUM, DROPPED_CROSS]]] as const) {
      const l = LESSONS.find((x) => x.id === lesson)!;
      const texts = SEEDS.map((seed) => blocksToText(l.task.make(questionRandom(seed, lesson), round).question));
      for (const v of variants) expect(texts.filter((t) => t.includes(v.marker)).length, v.marker).toBeGreaterThan(SEEDS.length / (2 * variants.length));
      expect(texts.every((t) => variants.some((v) => t.includes(v.marker)))).toBe(true);
      const earlier = SEEDS.slice(0, 20).map((seed) => blocksToText(l.task.make(questionRandom(seed, lesson), 0).question));
      expect(earlier.some((t) => t.includes('Which line is the first that is wrong?'))).toBe(false);
    }
  });
});
