// The lesson documents (docs/lesson-format.md): both folders read clean, the catalogue is the
// documents folder in its `order:`, every document round-trips through serialize and parse,
// errors name the file, line and field, and every task's solutions hold for 200 seeds,
// checked with the math module (and gl-matrix) independently of the templates' own algebra.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  angleBetween, dot, fromAxisAngle, fromEuler, interpolate, inverse, isProperEuler, multiply, negate, norm, pow, slerp, quat, rotate, toEuler, toMatrix, vec3, type EulerFrame,
  type EulerOrder, type Quat,
} from '../../../src/math';
import { DOCUMENTS, LESSONS } from '../../../src/lessons/catalogue';
import { checkLessonFolders } from '../../../src/lessons/doc/folders';
import { splitLessonFiles } from '../../../src/lessons/doc/locale';
import { parseLessonDocument, serializeLessonDocument } from '../../../src/lessons/doc/parse';
import { REGISTRY } from '../../../src/lessons/doc/registry';
import { readLessonDocument } from '../../../src/lessons/doc/schema';
import { judge } from '../../../src/lessons/judge';
import { questionRandom } from '../../../src/lessons/random';
import { blocksToText } from '../../../src/lessons/text';
import type { Challenge, Lesson } from '../../../src/lessons/types';
import { defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';
import { fmt } from '../../../src/text/format';
import { speedsAround, velocityJump } from '../../../src/lessons/severalKeys';

const ROOT = resolve(__dirname, '../../..');
const files = (folder: string) =>
  readdirSync(join(ROOT, folder))
    .filter((n) => n.endsWith('.md'))
    .map((n) => ({ file: `${folder}/${n}`, text: readFileSync(join(ROOT, folder, n), 'utf8') }));
/** The folder as the build reads it (base documents and their translations), and the base documents alone. */
const FOLDER = files('src/lessons/documents');
const DOCS = splitLessonFiles(FOLDER).bases;
/** The templates' folder (examples and their translations), and the examples alone. */
const TEMPLATE_FOLDER = files('src/lessons/templates');
const TEMPLATES = splitLessonFiles(TEMPLATE_FOLDER).bases;
const DEG = Math.PI / 180;
const SEEDS = Array.from({ length: 200 }, (_, i) => 17 + 104729 * i);

const names = { ...REGISTRY, lessons: new Set(DOCUMENTS.map((d) => d.id)) };

function templateLesson(id: string): Lesson {
  const file = TEMPLATES.find((f) => f.file.endsWith(`/${id}.md`))!;
  const result = parseLessonDocument(file.text, file.file);
  if (!result.ok) throw new Error(JSON.stringify(result.errors));
  return result.lesson;
}

const challenges = (lesson: Lesson): Challenge[] =>
  SEEDS.flatMap((seed) => Array.from({ length: lesson.task.rounds }, (_, round) => lesson.task.make(questionRandom(seed, lesson.id), round)));

describe('the lesson folders', () => {
  it('hold no errors (the check the build runs)', () => {
    expect(checkLessonFolders(FOLDER, TEMPLATE_FOLDER)).toEqual([]);
  });

  it('are the catalogue: one lesson per document, in the order their headers give, ids as the file names', () => {
    expect(LESSONS.length).toBe(DOCS.length);
    expect(DOCUMENTS.map((d) => `src/lessons/documents/${d.id}.md`).sort()).toEqual(DOCS.map((f) => f.file).sort());
    const orders = DOCUMENTS.map((d) => d.order!);
    expect([...orders].sort((a, b) => a - b)).toEqual(orders);
    expect(new Set(orders).size).toBe(orders.length);
  });

  it('number cross-references from the catalogue: no lesson text writes a number by hand', () => {
    for (const d of DOCUMENTS) {
      for (const b of d.text) {
        const text = b.kind === 'p' ? b.text : b.kind === 'list' ? b.items.join(' ') : '';
        expect(text, d.id).not.toMatch(/\blessons? \d/);
      }
    }
    const composition = LESSONS.find((l) => l.id === 'composition')!;
    const rotation = LESSONS.findIndex((l) => l.id === 'quaternion-rotation') + 1;
    expect(blocksToText(composition.text)).toContain(`(lesson ${rotation})`);
  });

  it('offer one template for each kind of question the authoring lists', () => {
    expect(TEMPLATES.map((f) => f.file.split('/').pop()).sort()).toEqual(
      ['euler-at-time.md', 'lock-combination.md', 'quaternion-product.md', 'slerp-weights.md', 'which-order-locks.md'],
    );
  });
});

describe('docs/lesson-format.md', () => {
  it('holds a complete example that is a valid lesson', () => {
    const doc = readFileSync(join(ROOT, 'docs/lesson-format.md'), 'utf8');
    const example = /```markdown\n([\s\S]*?)\n```\n/.exec(doc)![1]!;
    const result = parseLessonDocument(example, 'lesson-format.md');
    expect(result.ok, JSON.stringify(!result.ok && result.errors)).toBe(true);
    if (!result.ok) return;
    const c = result.lesson.task.make(questionRandom(5, result.lesson.id), 0);
    expect(judge(c, c.solutions[0]!).correct).toBe(true);
    expect(result.lesson.text.filter((b) => b.kind === 'figure').map((b) => (b as { holds: readonly string[] }).holds)).toEqual([
      ['lock-combination', 'euler-angles'],
      ['interpolation', 'quaternion'],
    ]);
  });
});

describe('serialize and parse', () => {
  it.each([...DOCS, ...TEMPLATES].map((f) => [f.file, f] as const))('%s round-trips', (_, f) => {
    const first = readLessonDocument(f.text, f.file, names);
    expect(first.ok, JSON.stringify(!first.ok && first.errors)).toBe(true);
    if (!first.ok) return;
    const text = serializeLessonDocument(first.document);
    const again = readLessonDocument(text, f.file, names);
    expect(again.ok, JSON.stringify(!again.ok && again.errors)).toBe(true);
    if (again.ok) expect(again.document).toEqual(first.document);
    // And the text it writes is stable.
    if (again.ok) expect(serializeLessonDocument(again.document)).toBe(text);
  });
});

/** A document with one thing changed, and where the error must be. */
function broken(id: string, edit: (text: string) => string): ReturnType<typeof parseLessonDocument> {
  const text = DOCS.find((f) => f.file.endsWith(`/${id}.md`))!.text;
  return parseLessonDocument(edit(text), `${id}.md`);
}

const lineOf = (text: string, needle: string, from = 0) => text.split('\n').findIndex((l, i) => i >= from && l.includes(needle)) + 1;

describe('errors name the file, the line and the field', () => {
  const gimbal = DOCS.find((f) => f.file.endsWith('/gimbal-lock.md'))!.text;

  it('a step time that is not a number', () => {
    const result = broken('gimbal-lock', (t) => t.replace('    time: 1.5', '    time: soon'));
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.errors[0]).toMatchObject({ file: 'gimbal-lock.md', line: lineOf(gimbal, '    time: 1.5'), field: 'steps[1].time', message: 'must be a number, got "soon"' });
  });

  it('a bad id, an unknown field, an unknown view', () => {
    const result = broken('gimbal-lock', (t) => t.replace('id: gimbal-lock', 'id: Gimbal Lock').replace('short: Lock', 'short: Lock\ncolour: red').replace('[ gimbal, stage ]', '[ gimbal, radar ]'));
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.errors.map((e) => [e.line, e.field])).toEqual([
      [lineOf(gimbal, 'short: Lock') + 1, 'colour'],
      [2, 'id'],
      [lineOf(gimbal, 'views:') + 1, 'views[1]'],
    ]);
  });

  it('an unknown figure, HTML and a reference to no lesson, in the text', () => {
    const result = broken('gimbal-lock', (t) =>
      t.replace('::: figure lock-matrix', '::: figure lock-matrx').replace('A gimbal is', 'A <b>gimbal</b> is').replace('Why: at', 'Why ([](lesson:nowhere)): at'),
    );
    expect(result.ok).toBe(false);
    if (result.ok) return;
    const lines = gimbal.split('\n');
    const textStart = lines.indexOf('---', 1) + 2;
    expect(result.errors.map((e) => [e.line, e.field, e.message.slice(0, 30)])).toEqual([
      [textStart, 'text', 'HTML is not allowed in a lesso'],
      [lineOf(gimbal, '::: figure lock-matrix'), 'text', 'there is no figure called "loc'],
      [lineOf(gimbal, 'Why: at'), 'text', '[](lesson:nowhere): there is n'],
    ]);
  });

  it('an expression that does not parse, and a constraint no draw satisfies', () => {
    const result = broken('gimbal-lock', (t) => t.replace('      a: sign() * int(1, 17) * 5', '      a: sign() * int(1, 17) *'));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.errors[0]).toMatchObject({ line: lineOf(gimbal, '      a: sign()'), field: 'task.template.params.a' });
    const never = broken('gimbal-lock', (t) => t.replace('      - abs(abs(a) - abs(c)) >= 10', '      - a > 1000'));
    expect(never.ok).toBe(false);
    if (!never.ok) {
      expect(never.errors[0]).toMatchObject({ line: lineOf(gimbal, '      - abs(abs(a)'), field: 'task.template.where[0]' });
      expect(never.errors[0]!.message).toMatch(/no draw satisfied it in 200 tries/);
    }
  });

  it('an expression that fails when evaluated names itself', () => {
    const result = broken('gimbal-lock', (t) => t.replace('      frame: pick(["intrinsic", "extrinsic"])', '      frame: pick(90)'));
    expect(result.ok).toBe(false);
    if (!result.ok) {
      expect(result.errors[0]).toMatchObject({ line: lineOf(gimbal, '      frame: pick('), field: 'task.template.params.frame' });
      expect(result.errors[0]!.message).toBe('“pick(90)”: pick needs a list, got a number (seed 1)');
    }
  });

  it('a YAML syntax error and a missing header', () => {
    const result = broken('gimbal-lock', (t) => t.replace('title: Gimbal lock', 'title: [Gimbal lock'));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.errors[0]!.message).toMatch(/^YAML/);
    expect(parseLessonDocument('Just text.', 'x.md')).toMatchObject({ ok: false, errors: [{ file: 'x.md', line: 1, field: 'header', message: expect.stringMatching(/starts with a line "---"/) }] });
  });

  it('TeX that could link or define macros', () => {
    const result = broken('gimbal-lock', (t) => t.replace('$\\beta = \\pi/2$', '$\\href{javascript:alert(1)}{x}$'));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.errors[0]!.message).toMatch(/\\href is not allowed/);
  });
});

// ---- every task's solutions, checked with the math module ----

function angles(challenge: Challenge): { order: EulerOrder; frame: EulerFrame; euler: [number, number, number] } {
  const s = challenge.situation!;
  return { order: s.order!, frame: s.frame!, euler: s.keyframes![1]!.euler! };
}

/** Which combination a lock leaves, found by turning a forward and c back (or forward) and seeing whether the pose moves. */
function survivor(order: EulerOrder, frame: EulerFrame, [a, b, c]: [number, number, number]): 'a+c' | 'a-c' {
  const base = fromEuler([a * DEG, b * DEG, c * DEG], order, frame);
  const sum = fromEuler([(a + 7) * DEG, b * DEG, (c - 7) * DEG], order, frame);
  const diff = fromEuler([(a + 7) * DEG, b * DEG, (c + 7) * DEG], order, frame);
  if (angleBetween(base, sum) < 1e-9) return 'a+c';
  expect(angleBetween(base, diff)).toBeLessThan(1e-9);
  return 'a-c';
}

const qOf = (k: { q?: { w: number; x: number; y: number; z: number } }): Quat => quat(k.q!.w, k.q!.x, k.q!.y, k.q!.z);
const glq = (q: Quat) => glQuat.fromValues(q.x, q.y, q.z, q.w);

describe('template tasks over 200 seeds, solutions verified independently', () => {
  it('gimbal-lock: the surviving combination and its value', () => {
    const lesson = LESSONS.find((l) => l.id === 'gimbal-lock')!;
    for (const c of challenges(lesson)) {
      const { order, frame, euler } = angles(c);
      const s = c.solutions[0]!;
      const combination = survivor(order, frame, euler);
      expect(s.combination).toBe(combination);
      expect(s.value).toBe(combination === 'a+c' ? euler[0] + euler[2] : euler[0] - euler[2]);
      expect(blocksToText(c.question)).toContain(`${frame} ${order}`);
      expect(isProperEuler(order) ? [0, 180] : [90, -90]).toContain(euler[1]);
      expect(judge(c, s).correct).toBe(true);
      for (const m of c.mistakes) expect(judge(c, m.answer).correct).toBe(false);
    }
  });

  it('slerp-vs-euler, its weights round: the weights and the turn of the formula as written', () => {
    const lesson = LESSONS.find((l) => l.id === 'slerp-vs-euler')!;
    for (const c of challenges(lesson).filter((q) => q.fields.some((f) => f.id === 'alpha'))) {
      const [k0, k1] = c.reveal!.keyframes!;
      const q0 = qOf(k0!), q1 = qOf(k1!);
      const u = c.reveal!.time!;
      const { alpha, beta, turned } = c.solutions[0] as { alpha: number; beta: number; turned: number };
      const p = quat(alpha * q0.w + beta * q1.w, alpha * q0.x + beta * q1.x, alpha * q0.y + beta * q1.y, alpha * q0.z + beta * q1.z);
      // On the sphere, and a fraction u of the way along the arc as written.
      expect(norm(p)).toBeCloseTo(1, 9);
      const arc = Math.acos(dot(q0, q1));
      expect(Math.acos(Math.min(1, dot(q0, p)))).toBeCloseTo(u * arc, 9);
      // The body turns the short way (angleBetween) when q₀·q₁ > 0, else the long way round.
      const short = angleBetween(q0, q1) / DEG;
      expect(turned).toBeCloseTo(dot(q0, q1) > 0 ? short : 360 - short, 6);
      expect(judge(c, c.solutions[0]!).correct).toBe(true);
      for (const m of c.mistakes) expect(judge(c, m.answer).correct).toBe(false);
    }
  });

  it('lock-combination (template): as the gimbal-lock task', () => {
    for (const c of challenges(templateLesson('lock-combination'))) {
      const { order, frame, euler } = angles(c);
      const combination = survivor(order, frame, euler);
      expect(c.solutions[0]).toEqual({ combination, value: combination === 'a+c' ? euler[0] + euler[2] : euler[0] - euler[2] });
    }
  });

  it('quaternion-product (template): the product against gl-matrix, q v q̄ against gl-matrix, the matrix entry against toMatrix', () => {
    const asked = new Set<string>();
    for (const c of challenges(templateLesson('quaternion-product'))) {
      const text = blocksToText(c.question);
      const s = c.solutions[0]!;
      const ids = c.fields.map((f) => f.id).join(',');
      asked.add(ids);
      const axis = /about the ([xyz]) axis/.exec(text)?.[1];
      const q = axis ? fromAxisAngle({ x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) }[axis]!, Number(/turns by ([-−]?\d+)°/.exec(text)![1]!.replace('−', '-')) * DEG) : null;
      const tuples = [...text.matchAll(/\(([^)]*)\)/g)].map((m) => m[1]!.split(', ').map((x) => Number(x.replace('−', '-')))).filter((t) => t.length > 1 && t.every(Number.isFinite));
      if (ids === 'w,x,y,z') {
        const [a, b] = tuples;
        const out = glQuat.multiply(glQuat.create(), glQuat.fromValues(a![1]!, a![2]!, a![3]!, a![0]!), glQuat.fromValues(b![1]!, b![2]!, b![3]!, b![0]!));
        for (const [k, i] of [['w', 3], ['x', 0], ['y', 1], ['z', 2]] as const) expect(Math.abs((s[k] as number) - out[i]!)).toBeLessThan(1e-9);
      } else if (ids === 'vx,vy,vz') {
        const v = tuples[tuples.length - 1]!;
        const out = glVec3.transformQuat(glVec3.create(), glVec3.fromValues(v[0]!, v[1]!, v[2]!), glq(q!));
        for (const [k, i] of [['vx', 0], ['vy', 1], ['vz', 2]] as const) expect(Math.abs((s[k] as number) - out[i]!)).toBeLessThan(1e-6);
      } else {
        expect(ids).toBe('entry');
        const [, row, col] = /row (\d), column (\d)/.exec(text)!.map(Number);
        expect(Math.abs((s.entry as number) - toMatrix(q!)[(row! - 1) * 3 + col! - 1]!)).toBeLessThan(1e-9);
      }
      // Only the asked fields are judged: the answer of a question is its fields' values, nothing else.
      expect(Object.keys(s).sort()).toEqual(c.fields.map((f) => f.id).sort());
    }
    expect([...asked].sort()).toEqual(['entry', 'vx,vy,vz', 'w,x,y,z']);
  });

  it('euler-at-time (template): the angles give the SLERP orientation at that time', () => {
    for (const c of challenges(templateLesson('euler-at-time'))) {
      const [k0, k1] = c.situation!.keyframes!;
      const t = c.reveal!.time!;
      const order = c.reveal!.order!;
      const a = fromEuler(k0!.euler!.map((x) => x * DEG) as [number, number, number], 'XYZ', 'intrinsic');
      const b = fromEuler(k1!.euler!.map((x) => x * DEG) as [number, number, number], 'XYZ', 'intrinsic');
      const hemisphere = dot(a, b) < 0 ? quat(-b.w, -b.x, -b.y, -b.z) : b;
      // SLERP by hand: the geodesic a fraction u = t/2 of the way.
      const phi = Math.acos(Math.min(1, dot(a, hemisphere)));
      const u = t / 2;
      const [wa, wb] = [Math.sin((1 - u) * phi) / Math.sin(phi), Math.sin(u * phi) / Math.sin(phi)];
      const want = quat(wa * a.w + wb * hemisphere.w, wa * a.x + wb * hemisphere.x, wa * a.y + wb * hemisphere.y, wa * a.z + wb * hemisphere.z);
      for (const s of c.solutions) {
        const got = fromEuler([(s.a as number) * DEG, (s.b as number) * DEG, (s.c as number) * DEG], order, 'intrinsic');
        expect(angleBetween(got, want)).toBeLessThan(1e-6);
      }
    }
  });

  it('which-order-locks (template): of the four orders only the answer\'s is at a lock for the pose', () => {
    for (const c of challenges(templateLesson('which-order-locks'))) {
      const pose = qOf(c.reveal!.keyframes![1]!);
      const text = blocksToText(c.question);
      const orders = /A: ([XYZ]{3}), B: ([XYZ]{3}), C: ([XYZ]{3}), D: ([XYZ]{3})/.exec(text)!.slice(1) as EulerOrder[];
      const locked = orders.map((o) => toEuler(pose, o, 'intrinsic').gimbalLock);
      expect(locked.filter(Boolean)).toHaveLength(1);
      expect(c.solutions[0]).toEqual({ order: 'ABCD'[locked.indexOf(true)] });
      // The rig shows the pose in an order that is not at its lock while asking.
      expect(toEuler(pose, c.situation!.order!, 'intrinsic').gimbalLock).toBe(false);
    }
  });

  it('slerp-weights (template): w₀ q₀ + w₁ q₁ is the math module\'s slerp, and the turn so far is u of the whole', () => {
    const asked = new Set<string>();
    for (const c of challenges(templateLesson('slerp-weights'))) {
      const [k0, k1] = c.reveal!.keyframes!;
      const q0 = qOf(k0!), q1 = qOf(k1!);
      const u = c.reveal!.time! / 4;
      const s = c.solutions[0]!;
      asked.add(Object.keys(s).sort().join(','));
      if ('turned' in s) expect(s.turned as number).toBeCloseTo((u * angleBetween(q0, q1)) / DEG, 6);
      else {
        const { w0, w1 } = s as { w0: number; w1: number };
        const p = quat(w0 * q0.w + w1 * q1.w, w0 * q0.x + w1 * q1.x, w0 * q0.y + w1 * q1.y, w0 * q0.z + w1 * q1.z);
        expect(angleBetween(p, slerp(q0, q1, u))).toBeLessThan(1e-9);
        expect(norm(p)).toBeCloseTo(1, 9);
      }
    }
    expect([...asked].sort()).toEqual(['turned', 'w0,w1']);
  });
});

const nums = (text: string) => [...text.replace(/−/g, '-').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
const lessonOf = (id: string) => LESSONS.find((l) => l.id === id)!;
const AXIS3 = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) } as const;

describe('converted lesson tasks over 200 seeds, solutions verified independently', () => {
  it('tweening: the cycle fraction (t mod T)/T, the ball blended between its keys, the body a quarter turn over the cycle', () => {
    for (const c of challenges(lessonOf('tweening'))) {
      const text = blocksToText(c.question);
      const [, T, t] = /cycleInterval ([\d.]+) s .* At t = ([\d.]+) s/.exec(text)!.map(Number);
      expect([2, 2.5, 4, 5, 8]).toContain(T);
      const f = (t! % T!) / T!;
      // Away from the keys 0, 0.5 and 1, and up to three cycles in.
      expect(Math.min(f, Math.abs(f - 0.5), 1 - f)).toBeGreaterThan(0.055);
      expect(t! / T!).toBeLessThan(3);
      const y = f < 0.5 ? 2 * (f / 0.5) : 2 * ((1 - f) / 0.5);
      expect(c.solutions).toHaveLength(1);
      expect(c.solutions[0]!.y).toBeCloseTo(y, 9);
      expect(c.solutions[0]!.turned).toBeCloseTo(90 * f, 9);
      expect(c.reveal!.time).toBeCloseTo(f, 12);
      expect(judge(c, { y: 0, turned: 90 }).feedback).toContain('the last key, held');
    }
  });

  it('nlerp: the angle the normalised blend has turned (src/math interpolate), ahead or behind u·θ, by how much', () => {
    for (const c of challenges(lessonOf('nlerp'))) {
      const [theta, u] = nums(blocksToText(c.question));
      expect(theta! % 10).toBe(0);
      expect(theta).toBeGreaterThanOrEqual(60);
      expect(theta).toBeLessThanOrEqual(170);
      expect(theta).not.toBe(150);
      const [k0, k1] = c.reveal!.keyframes!;
      expect(k0!.euler).toEqual([0, 0, 0]);
      const q1 = qOf(k1!);
      expect(angleBetween(quat(1, 0, 0, 0), q1) / DEG).toBeCloseTo(theta!, 9);
      const p = interpolate([{ time: 0, q: quat(1, 0, 0, 0) }, { time: 1, q: q1 }], u!, 'nlerp');
      const turned = angleBetween(quat(1, 0, 0, 0), p) / DEG;
      const s = c.solutions[0]!;
      expect(s.turned as number).toBeCloseTo(turned, 9);
      expect(s.where).toBe(turned > u! * theta! ? 'ahead' : 'behind');
      expect(s.gap as number).toBeCloseTo(Math.abs(turned - u! * theta!), 9);
      expect(c.reveal!.time).toBe(u);
    }
  });

  it('quaternion-algebra: q = q₁⁻¹ p against gl-matrix, and q₁, q do not commute', () => {
    for (const c of challenges(lessonOf('quaternion-algebra'))) {
      const text = blocksToText(c.question);
      const [q1, p] = [...text.matchAll(/\(([^)]*)\)/g)].map((m) => nums(m[1]!)).filter((t) => t.length === 4);
      const g1 = glQuat.fromValues(q1![1]!, q1![2]!, q1![3]!, q1![0]!);
      const q = glQuat.multiply(glQuat.create(), glQuat.invert(glQuat.create(), g1), glQuat.fromValues(p![1]!, p![2]!, p![3]!, p![0]!));
      const s = c.solutions[0]!;
      for (const [k, i] of [['qw', 3], ['qx', 0], ['qy', 1], ['qz', 2]] as const) expect(Math.abs((s[k] as number) - q[i]!)).toBeLessThan(1e-9);
      expect(q1!.reduce((n, x) => n + x * x, 0)).toBeGreaterThanOrEqual(2);
      const other = glQuat.multiply(glQuat.create(), q, g1);
      expect(Math.hypot(other[0]! - p![1]!, other[1]! - p![2]!, other[2]! - p![3]!, other[3]! - p![0]!)).toBeGreaterThan(0.05);
      // The comment multiplies the answer out again.
      expect(judge(c, { qw: 1, qx: 0, qy: 0, qz: 0 }).feedback).toContain(`q₁ times your q is (${q1!.map((x) => fmt(x, 2).replace(/\.?0+$/, '')).join(', ')})`);
      expect(judge(c, { qw: Number.NaN, qx: 0, qy: 0, qz: 0 }).feedback).not.toContain('Check:');
    }
  });

  it('double-cover: q = [cos θ/2, n sin θ/2] followed from +1 at θ = rate·t, back at +1 after 720°', () => {
    for (const c of challenges(lessonOf('double-cover'))) {
      const text = blocksToText(c.question);
      const [, letter, rate, t] = /about ([xyz]) at (\d+)°\/s.*At t = ([\d.]+) s/.exec(text)!;
      const theta = Number(rate) * Number(t);
      // 210° to 690°, never a whole number of quarter turns (t is rounded to 0.01 s).
      expect(theta).toBeGreaterThan(209);
      expect(theta).toBeLessThan(691);
      expect(Math.abs(theta / 90 - Math.round(theta / 90))).toBeGreaterThan(0.05);
      const s = c.solutions[0]!;
      expect(s.w as number).toBeCloseTo(Math.cos((theta * DEG) / 2), 9);
      expect(s.s as number).toBeCloseTo(Math.sin((theta * DEG) / 2), 9);
      expect(s.back as number).toBeCloseTo(720 / Number(rate), 9);
      expect(c.fields[1]!.label).toBe(`${letter} component`);
      // The reveal's keys: quarter turns about the axis, 90°/rate apart, followed continuously (no sign flip).
      const keys = c.reveal!.keyframes!;
      expect(keys).toHaveLength(9);
      keys.forEach((k, i) => {
        expect(k.time).toBeCloseTo((90 * i) / Number(rate), 12);
        const want = fromAxisAngle(AXIS3[letter as 'x'], 90 * i * DEG);
        expect(Math.abs(dot(qOf(k), want))).toBeCloseTo(1, 9);
        expect(qOf(k).w).toBeCloseTo(want.w, 9);
      });
      expect(c.revealView).toEqual({ antipodes: true, sphereMode: 'stereographic' });
    }
  });

  it('axis-angle, rounds 1 and 2: the one turn of the two turns (src/math multiply), judged as a rotation whatever the axis length or sign', () => {
    const lesson = lessonOf('axis-angle');
    for (const seed of SEEDS) {
      for (const round of [0, 1]) {
        const c = lesson.task.make(questionRandom(seed, lesson.id), round);
        const text = blocksToText(c.question);
        const [, s1, a1, x1, s2, a2, x2, about] = /turns ([+−])(\d+)° about ([xyz]) .*then ([+−])(\d+)° about ([xyz]) \((the body|the fixed)/.exec(text)!;
        const t1 = fromAxisAngle(AXIS3[x1 as 'x'], (s1 === '−' ? -1 : 1) * Number(a1) * DEG);
        const t2 = fromAxisAngle(AXIS3[x2 as 'x'], (s2 === '−' ? -1 : 1) * Number(a2) * DEG);
        const q = about === 'the body' ? multiply(t1, t2) : multiply(t2, t1);
        expect(x1).not.toBe(x2);
        for (const k of lesson.preset.keyframes) expect(angleBetween(q, fromEuler(k.euler!.map((d) => d * DEG) as [number, number, number], 'XYZ'))).toBeGreaterThan(DEG);
        for (const s of c.solutions) {
          const turn = fromAxisAngle(vec3(s.nx as number, s.ny as number, s.nz as number), (s.angle as number) * DEG);
          expect(angleBetween(turn, q)).toBeLessThan(1e-9);
        }
        // Any axis length, and the axis and angle both negated, are the same turn.
        const s = c.solutions[0]!;
        expect(judge(c, { nx: -3 * (s.nx as number), ny: -3 * (s.ny as number), nz: -3 * (s.nz as number), angle: -(s.angle as number) }).correct).toBe(true);
        expect(judge(c, { nx: 0, ny: 0, nz: 0, angle: s.angle as number }).correct).toBe(false);
      }
    }
  });

  it('axis-angle, round 3: v∥ = (n·v) n for the unit n and R(v) = q v q̄, for an axis of any length', () => {
    const lesson = lessonOf('axis-angle');
    for (const seed of SEEDS) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 2);
      const text = blocksToText(c.question);
      const [theta, dx, dy, dz] = nums(text) as [number, number, number, number];
      const [vx, vy, vz] = nums(text.slice(text.indexOf('v ='))) as [number, number, number];
      const d = vec3(dx, dy, dz);
      const length = Math.hypot(dx, dy, dz);
      const n = vec3(dx / length, dy / length, dz / length);
      const v = vec3(vx, vy, vz);
      const along = n.x * v.x + n.y * v.y + n.z * v.z;
      const r = rotate(fromAxisAngle(d, theta * DEG), v);
      const s = c.solutions[0]!;
      for (const [k, want] of [['px', n.x * along], ['py', n.y * along], ['pz', n.z * along], ['rx', r.x], ['ry', r.y], ['rz', r.z]] as const) {
        expect(s[k] as number).toBeCloseTo(want, 9);
      }
      expect(text.includes('(not of length 1)')).toBe(Math.abs(length - 1) > 1e-12);
      expect(Math.abs(along)).toBeGreaterThanOrEqual(0.5);
    }
  });

  it('euler-order, rounds 1 and 2: the angles give the same pose, or its inverse, in the order and frame asked (src/math fromEuler)', () => {
    const lesson = lessonOf('euler-order');
    const kinds = new Set<string>();
    for (const seed of SEEDS) {
      for (const round of [0, 1]) {
        const c = lesson.task.make(questionRandom(seed, lesson.id), round);
        const text = blocksToText(c.question);
        const [, frame, order, a, b, cc, inverse, toFrame, toOrder] =
          /given as (intrinsic|extrinsic) ([XYZ]{3}) with \(a, b, c\) = \((−?\d+)°, (−?\d+)°, (−?\d+)°\)\. Give the angles a, b, c of the (same|inverse) pose.* in (intrinsic|extrinsic) ([XYZ]{3})\.$/.exec(text)!;
        const given = [a, b, cc].map((x) => Number(x!.replace('−', '-')) * DEG) as [number, number, number];
        expect(Math.abs(given[0] - given[2]) / DEG).toBeGreaterThan(20 - 1e-9);
        const pose = fromEuler(given, order as EulerOrder, frame as EulerFrame);
        const want = inverse === 'same' ? pose : quat(pose.w, -pose.x, -pose.y, -pose.z);
        const switched = toFrame !== frame;
        kinds.add(`${inverse} ${switched ? 'frame switched' : 'frame kept'}`);
        // The same pose about the fixed axes in reverse; the inverse in reverse keeping the frame, or in the same order switching it.
        expect(toOrder).toBe(inverse === 'inverse' && switched ? order : [...order!].reverse().join(''));
        if (inverse === 'same') expect(switched).toBe(true);
        const s = c.solutions[0]!;
        const got = fromEuler([(s.a as number) * DEG, (s.b as number) * DEG, (s.c as number) * DEG], toOrder as EulerOrder, toFrame as EulerFrame);
        expect(angleBetween(got, want)).toBeLessThan(1e-9);
        expect(c.reveal).toMatchObject({ order: toOrder, frame: toFrame });
        // Any angles of that pose count: a full turn added, or the other branch of the angles.
        expect(judge(c, { a: (s.a as number) + 360, b: s.b!, c: s.c! }).correct).toBe(true);
        const other = toEuler(want, toOrder as EulerOrder, toFrame as EulerFrame).angles.map((x) => x / DEG);
        expect(judge(c, { a: other[0]!, b: other[1]!, c: other[2]! }).correct).toBe(true);
        expect(judge(c, { a: s.a!, b: s.b!, c: (s.c as number) + 3 }).correct).toBe(false);
      }
    }
    expect([...kinds].sort()).toEqual(['inverse frame kept', 'inverse frame switched', 'same frame switched']);
  });

  it('euler-order, round 3: the printed R is slide 13\'s R(a) R(b) for row vectors, v R is Rᵀ v, and the reveal turns v as v R does', () => {
    const slide = (axis: string, r: number): number[] => {
      const [c, s] = [Math.cos(r), Math.sin(r)];
      return axis === 'x' ? [1, 0, 0, 0, c, s, 0, -s, c] : axis === 'y' ? [c, 0, -s, 0, 1, 0, s, 0, c] : [c, s, 0, -s, c, 0, 0, 0, 1];
    };
    const times = (m: number[], n: number[]) => [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => m[3 * r]! * n[c]! + m[3 * r + 1]! * n[3 + c]! + m[3 * r + 2]! * n[6 + c]!));
    const lesson = lessonOf('euler-order');
    for (const seed of SEEDS) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 2);
      const text = blocksToText(c.question);
      const [, first, a, second, b] = /R = R([xyz])\((−?\d+)°\) R([xyz])\((−?\d+)°\)/.exec(text)!;
      expect(first).not.toBe(second);
      const m = nums(text.slice(text.indexOf('pmatrix}'), text.lastIndexOf('\\end')));
      const R = times(slide(first!, Number(a!.replace('−', '-')) * DEG), slide(second!, Number(b!.replace('−', '-')) * DEG));
      m.forEach((x, i) => expect(Math.abs(x - R[i]!)).toBeLessThanOrEqual(0.0005 + 1e-12));
      const [vx, vy, vz] = nums(text.slice(text.indexOf('row vector v =')));
      const row = [0, 1, 2].map((j) => vx! * m[j]! + vy! * m[3 + j]! + vz! * m[6 + j]!);
      const column = [0, 1, 2].map((i) => m[3 * i]! * vx! + m[3 * i + 1]! * vy! + m[3 * i + 2]! * vz!);
      expect(c.solutions).toHaveLength(1);
      const s = c.solutions[0]!;
      expect([s.vx, s.vy, s.vz, s.form]).toEqual([expect.closeTo(row[0]!, 9), expect.closeTo(row[1]!, 9), expect.closeTo(row[2]!, 9), 'RTv']);
      expect(judge(c, { vx: column[0]!, vy: column[1]!, vz: column[2]!, form: 'Rv' }).feedback).toContain('That is R v');
      // The reveal's key 2 turns v where v R sends it (to the printed three decimals).
      const turned = rotate(qOf(c.reveal!.keyframes![1]!), vec3(vx!, vy!, vz!));
      expect(Math.hypot(turned.x - row[0]!, turned.y - row[1]!, turned.z - row[2]!)).toBeLessThan(0.01);
    }
  });

  it('sphere, round 1: q and −q projected from −1 (v/(1 + w) and −v/(1 − w)), q not one of the preset\'s keys', () => {
    const lesson = lessonOf('sphere');
    const keys = lesson.preset.keyframes.map((k) => fromEuler(k.euler!.map((d) => d * DEG) as [number, number, number], lesson.preset.order, lesson.preset.frame));
    for (const seed of SEEDS) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 0);
      const q = qOf(c.reveal!.keyframes![1]!);
      const printed = nums(blocksToText(c.question)).slice(0, 4);
      expect(Math.hypot(printed[0]! - q.w, printed[1]! - q.x, printed[2]! - q.y, printed[3]! - q.z)).toBeLessThan(1e-4);
      for (const k of keys) expect(angleBetween(q, k)).toBeGreaterThan(DEG);
      const s = c.solutions[0]!;
      const want = [q.x / (1 + q.w), q.y / (1 + q.w), q.z / (1 + q.w), -q.x / (1 - q.w), -q.y / (1 - q.w), -q.z / (1 - q.w)];
      (['px', 'py', 'pz', 'ax', 'ay', 'az'] as const).forEach((k, i) => expect(s[k] as number).toBeCloseTo(want[i]!, 9));
      expect(c.revealView).toEqual({ antipodes: true, sphereMode: 'stereographic' });
    }
  });

  it('sphere, round 2: q₀(q₀⁻¹q₁)^u as written turns the body 2uφ by u (sampled along pow), and with −q₁ 2u(180° − φ)', () => {
    const lesson = lessonOf('sphere');
    for (const seed of SEEDS.slice(0, 80)) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 1);
      const [k0, k1] = c.reveal!.keyframes!;
      const q0 = qOf(k0!), q1 = qOf(k1!);
      const u = c.reveal!.time!;
      expect(nums(blocksToText(c.question))[8]).toBe(u);
      expect(dot(q0, q1)).toBeLessThan(0);
      const step = (to: Quat, t: number) => multiply(q0, pow(multiply(inverse(q0), to), t));
      let direct = 0;
      let shortest = 0;
      for (let i = 1; i <= 400; i++) {
        direct += angleBetween(step(q1, ((i - 1) * u) / 400), step(q1, (i * u) / 400));
        shortest += angleBetween(step(negate(q1), ((i - 1) * u) / 400), step(negate(q1), (i * u) / 400));
      }
      const s = c.solutions[0]!;
      expect(direct / DEG).toBeCloseTo(s.direct as number, 1);
      expect(shortest / DEG).toBeCloseTo(s.shortest as number, 1);
      // And the direct path is slerp's 'direct' path, which the reveal plays.
      expect(angleBetween(step(q1, u), slerp(q0, q1, u, 'direct'))).toBeLessThan(1e-6);
      expect(c.reveal!.slerpPath).toBe('direct');
      expect(c.withhold).toEqual(['quaternion', 'interpolation', 'path-measures']);
    }
  });

  it('slerp-vs-euler, round 2: the Euler tween (sampled) and the geodesic turn what the solution says, asked in its keys before it is played', () => {
    const lesson = lessonOf('slerp-vs-euler');
    for (const seed of SEEDS.slice(0, 80)) {
      const c = lesson.task.make(questionRandom(seed, lesson.id), 1);
      const [k0, k1] = c.situation!.keyframes!;
      expect(c.reveal!.keyframes).toEqual(c.situation!.keyframes);
      const [a0, b, c0] = k0!.euler!;
      const [a1, b1, c1] = k1!.euler!;
      expect(b1).toBe(b);
      expect(blocksToText(c.question)).toContain(`b stays at ${String(b).replace('-', '−')}°`);
      const at = (t: number) => fromEuler([(a0 + t * (a1 - a0)) * DEG, b * DEG, (c0 + t * (c1 - c0)) * DEG], 'XYZ', 'intrinsic');
      let length = 0;
      for (let i = 1; i <= 400; i++) length += angleBetween(at((i - 1) / 400), at(i / 400));
      const s = c.solutions[0]!;
      expect(length / DEG).toBeCloseTo(s.euler as number, 2);
      expect(angleBetween(at(0), at(1)) / DEG).toBeCloseTo(s.slerp as number, 6);
      expect(s.euler as number).toBeGreaterThan((s.slerp as number) + 5);
      expect(c.withhold).toContain('path-measures');
      expect([c.situation!.time, c.reveal!.time]).toEqual([0, 1]);
    }
  });

  it('lock-everywhere: each order\'s lock found by turning the rig to it, three different places, and the reveal\'s keys locked', () => {
    for (const c of challenges(lessonOf('lock-everywhere'))) {
      const picked = c.fields.map((f) => /^(\d)\. (intrinsic|extrinsic) ([XYZ]{3}) locks with$/.exec(f.label)!);
      const s = c.solutions[0]!;
      picked.forEach(([, n, frame, order], i) => {
        const middle = order![0] === order![2] ? 0 : Math.PI / 2;
        const q = fromEuler([0.3, middle, 0.7], order as EulerOrder, frame as EulerFrame);
        const found = (['x', 'y', 'z'] as const).flatMap((body) => (['x', 'y', 'z'] as const).filter((w) => Math.abs(rotate(q, AXIS3[body])[w]) > 0.999).map((w) => `${body}${w}`));
        expect(found).toContain(s[`lock${n}`]);
        expect(blocksToText(c.question)).toContain(`${n}. ${frame} ${order}`);
        const key = qOf(c.reveal!.keyframes![i + 1]!);
        const b = toEuler(key, order as EulerOrder, frame as EulerFrame).angles[1];
        expect(isProperEuler(order as EulerOrder) ? Math.min(Math.abs(b), Math.abs(Math.PI - Math.abs(b))) : Math.PI / 2 - Math.abs(b)).toBeLessThan(1e-6);
      });
      expect(new Set(Object.values(s)).size).toBe(3);
    }
  });

  it('several-keys: the speeds the reveal\'s scene plays (src/model sampling) step at the key the solution names, by its change; the axis as the angular velocity turns', () => {
    const misconceptions = new Set<string>();
    for (const c of challenges(lessonOf('several-keys'))) {
      const text = blocksToText(c.question);
      const segments = [...text.matchAll(/(\d+)° about (?:the body's )?([xyz]) in ([\d.]+) s/g)].map(([, a, axis, s]) => ({ degrees: Number(a), axis: axis!, seconds: Number(s) }));
      expect(segments).toHaveLength(3);
      expect(text).toMatch(/^From rest: \d+° about [xyz] in [\d.]+ s, then \d+° about the body's [xyz] in [\d.]+ s, then \d+° about the body's [xyz]/);
      // The reveal's keys: one per segment end, each the last turned on about the body's axis.
      const keys = c.reveal!.keyframes!;
      expect(keys).toHaveLength(4);
      expect(keys[0]).toEqual({ time: 0, euler: [0, 0, 0] });
      let q = quat(1, 0, 0, 0);
      let time = 0;
      segments.forEach(({ degrees, axis, seconds }, i) => {
        expect(degrees % 10).toBe(0);
        expect([0.5, 1, 1.5, 2]).toContain(seconds);
        q = multiply(q, fromAxisAngle(AXIS3[axis as 'x' | 'y' | 'z'], degrees * DEG));
        time += seconds;
        expect(keys[i + 1]!.time).toBeCloseTo(time, 12);
        expect(angleBetween(qOf(keys[i + 1]!), q)).toBeLessThan(1e-9);
      });
      // The lab's own SLERP, sampled around keys 2 and 3 (index 1 and 2) of the scene the reveal sets.
      const scene = applySceneInput(c.reveal!, defaultScene(), 0).scene;
      expect(c.reveal!.compare).toEqual(['slerp', 'squad']);
      const steps = [1, 2].map((i) => {
        const { before, after } = speedsAround(scene, 'slerp', i);
        return { change: after - before, jump: velocityJump(scene, 'slerp', i) };
      });
      const at = Math.abs(steps[0]!.change) > Math.abs(steps[1]!.change) ? 0 : 1;
      expect(Math.abs(Math.abs(steps[0]!.change) - Math.abs(steps[1]!.change))).toBeGreaterThan(9.99);
      const s = c.solutions[0]!;
      expect(c.solutions).toHaveLength(1);
      expect(s.key).toBe(String(at + 2));
      expect(s.change as number).toBeCloseTo(steps[at]!.change, 3);
      // Same axis: the angular velocity only changes its length, |Δω| = |Δ speed|; a new axis turns it.
      const turned = steps[at]!.jump - Math.abs(steps[at]!.change) > 1e-3;
      expect(s.axis).toBe(turned ? 'changes' : 'stays');
      expect(segments[at]!.axis !== segments[at + 1]!.axis).toBe(turned);
      expect(c.reveal!.time).toBeCloseTo(scene.keyframes[at + 1]!.time, 12);
      expect(judge(c, s).correct).toBe(true);
      for (const m of c.mistakes) {
        const verdict = judge(c, { ...s, ...m.answer });
        expect(verdict.correct).toBe(false);
        expect(verdict.misconception).toBe(m.misconception);
        misconceptions.add(m.misconception!);
      }
      // The sign slip is always a typical mistake; a wrong axis is commented on after every wrong answer.
      expect(judge(c, { ...s, change: -(s.change as number) }).misconception).toBe('before-minus-after');
      const otherAxis = s.axis === 'changes' ? 'stays' : 'changes';
      expect(judge(c, { ...s, change: (s.change as number) + 7, axis: otherAxis }).feedback).toContain('About the axis: a turn about the body\'s own axis');
      expect(judge(c, { ...s, change: (s.change as number) + 7 }).feedback).not.toContain('About the axis');
    }
    expect([...misconceptions].sort()).toEqual(['before-minus-after', 'signed-comparison']);
  });
});

describe('every task over 200 seeds', () => {
  const all = [...LESSONS.map((l) => [l.id, l] as const), ...TEMPLATES.map((f) => { const id = f.file.split('/').pop()!.replace('.md', ''); return [`template ${id}`, templateLesson(id)] as const; })];
  it.each(all)('%s: asks, accepts its solutions, refuses its mistakes, and sets valid scenes', (_, lesson) => {
    for (const c of challenges(lesson)) {
      expect(c.fields.length).toBeGreaterThan(0);
      for (const s of c.solutions) {
        for (const f of c.fields) expect(f.id in s, `${lesson.id}: ${f.id}`).toBe(true);
        expect(judge(c, s).correct).toBe(true);
      }
      for (const m of c.mistakes) expect(judge(c, m.answer).correct).toBe(false);
      for (const scene of [c.situation, c.reveal]) if (scene) expect(() => applySceneInput(scene, defaultScene(), 0)).not.toThrow();
    }
  });
});

describe('references by id', () => {
  it('read "lesson N: Title", or the label with # for the number; a lesson outside the catalogue by its title', async () => {
    const { refText } = await import('../../../src/lessons/doc/compile');
    const name = refText((id) => (id === 'a' ? { number: 7, title: 'Rotating' } : id === 'me' ? { number: 0, title: 'Mine' } : undefined));
    expect(name('a', '')).toBe('lesson 7: Rotating');
    expect(name('a', 'lesson #')).toBe('lesson 7');
    expect(name('me', '')).toBe('“Mine”');
    expect(name('me', 'see lesson #')).toBe('see “Mine”');
  });
});

describe('the template library', () => {
  it('offers every example document with its id and title, each a valid lesson', async () => {
    const { TEMPLATE_FILES } = await import('../../../src/lessons/templateLibrary');
    expect(TEMPLATE_FILES.map((t) => `src/lessons/templates/${t.id}.md`)).toEqual(TEMPLATES.map((f) => f.file).sort());
    for (const t of TEMPLATE_FILES) {
      const result = parseLessonDocument(t.text, `${t.id}.md`);
      expect(result.ok).toBe(true);
      if (result.ok) expect(result.lesson.title).toBe(t.title);
    }
  });
});
