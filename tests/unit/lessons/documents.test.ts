// The lesson documents (docs/lesson-format.md): both folders read clean, the catalogue is the
// documents folder in its `order:`, every document round-trips through serialize and parse,
// errors name the file, line and field, and every task's solutions hold for 200 seeds,
// checked with the math module (and gl-matrix) independently of the templates' own algebra.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  angleBetween, dot, fromAxisAngle, fromEuler, isProperEuler, norm, quat, rotate, slerp, toEuler, toMatrix, vec3, type EulerFrame, type EulerOrder, type Quat,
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

const ROOT = resolve(__dirname, '../../..');
const files = (folder: string) =>
  readdirSync(join(ROOT, folder))
    .filter((n) => n.endsWith('.md'))
    .map((n) => ({ file: `${folder}/${n}`, text: readFileSync(join(ROOT, folder, n), 'utf8') }));
/** The folder as the build reads it (base documents and their translations), and the base documents alone. */
const FOLDER = files('src/lessons/documents');
const DOCS = splitLessonFiles(FOLDER).bases;
const TEMPLATES = files('src/lessons/templates');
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
    expect(checkLessonFolders(FOLDER, TEMPLATES)).toEqual([]);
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
    expect(result.errors[0]).toEqual({ file: 'gimbal-lock.md', line: lineOf(gimbal, '    time: 1.5'), field: 'steps[1].time', message: 'must be a number, got "soon"' });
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
    expect(parseLessonDocument('Just text.', 'x.md')).toEqual({ ok: false, errors: [{ file: 'x.md', line: 1, field: 'header', message: expect.stringMatching(/starts with a line "---"/) }] });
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
