// The lesson documents' expression language (docs/lesson-format.md): numbers, strings,
// booleans, lists, vectors, quaternions and 3×3 matrices, with operators and functions from
// src/math. A tokenizer and a recursive-descent parser build a small tree; evaluation walks
// it. Nothing is ever handed to eval or Function, and names resolve only to the given
// variables and the functions below. Angles are in degrees, as everywhere in the UI.
import {
  angleBetween, conjugate, dot, EULER_ORDERS, fromAxisAngle, fromEuler, fromMatrix, inverse, isProperEuler, lockedCombination, multiply,
  negate, norm, normalize, quat, rotate, slerp, toAxisAngle, toEuler, toMatrix, vec3, type EulerFrame, type EulerOrder, type Mat3, type Quat,
  type Vec3,
} from '../../math';
import { fmt, texMatrix, texNum, texQuat, texVec } from '../../text/format';
import { decimalMark, listSeparator, type MessageKey, type MessageValues } from '../../i18n';
import type { Random } from '../random';
import { englishWords, errorPart, lessonProblem, type LessonProblem, type ProblemPart } from './problem';

export type Value =
  | number
  | string
  | boolean
  | readonly Value[]
  | { readonly kind: 'vec'; readonly v: Vec3 }
  | { readonly kind: 'quat'; readonly q: Quat }
  | { readonly kind: 'mat'; readonly m: Mat3 };

/** What is wrong with an expression: its problem (lessonFile.expr.*, a code and values), its message the problem in English. */
export class ExprError extends Error {
  readonly problem: LessonProblem;
  constructor(problem: LessonProblem) {
    super(englishWords(problem));
    this.problem = problem;
  }
}

/** An ExprError of the catalogue's `key` with `values` (and parts). */
const exprError = (key: MessageKey, values?: MessageValues, parts?: Readonly<Record<string, ProblemPart>>): ExprError => new ExprError(lessonProblem(key, values, parts));

/** Longest expression a document may hold: it also bounds the parser's recursion. */
export const MAX_EXPR_LENGTH = 400;
const MAX_DEPTH = 40;
const MAX_LIST = 64;
const DEG = Math.PI / 180;

type Node =
  | { t: 'lit'; v: Value }
  | { t: 'name'; name: string }
  | { t: 'list'; items: Node[] }
  | { t: 'call'; name: string; args: Node[] }
  | { t: 'un'; op: string; x: Node }
  | { t: 'bin'; op: string; a: Node; b: Node }
  | { t: 'if'; c: Node; a: Node; b: Node }
  | { t: 'index'; x: Node; i: Node }
  | { t: 'member'; x: Node; name: string };

type Token = { k: 'num'; v: number } | { k: 'str'; v: string } | { k: 'name'; v: string } | { k: 'op'; v: string };

const OPS = ['&&', '||', '==', '!=', '<=', '>=', '+', '-', '*', '/', '%', '^', '(', ')', '[', ']', ',', '.', '?', ':', '<', '>', '!'];

function tokenize(text: string): Token[] {
  const out: Token[] = [];
  let i = 0;
  while (i < text.length) {
    const ch = text[i]!;
    if (/\s/.test(ch)) {
      i++;
      continue;
    }
    const rest = text.slice(i);
    const number = /^(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?/i.exec(rest);
    if (number) {
      out.push({ k: 'num', v: Number(number[0]) });
      i += number[0].length;
      continue;
    }
    const name = /^[A-Za-z_][A-Za-z0-9_]*/.exec(rest);
    if (name) {
      out.push({ k: 'name', v: name[0] });
      i += name[0].length;
      continue;
    }
    if (ch === '"' || ch === "'") {
      const end = text.indexOf(ch, i + 1);
      if (end < 0) throw exprError('lessonFile.expr.stringOpen');
      out.push({ k: 'str', v: text.slice(i + 1, end) });
      i = end + 1;
      continue;
    }
    if (ch === '−') {
      out.push({ k: 'op', v: '-' });
      i++;
      continue;
    }
    const op = OPS.find((o) => rest.startsWith(o));
    if (!op) throw exprError('lessonFile.expr.badChar', { char: ch });
    out.push({ k: 'op', v: op });
    i += op.length;
  }
  return out;
}

/** The tree of an expression, or an ExprError. */
export function parseExpr(text: string): Node {
  if (typeof text !== 'string') throw exprError('lessonFile.expr.notText');
  if (text.length > MAX_EXPR_LENGTH) throw exprError('lessonFile.expr.long', { max: MAX_EXPR_LENGTH });
  if (text.trim() === '') throw exprError('lessonFile.expr.empty');
  const tokens = tokenize(text);
  let at = 0;
  let depth = 0;
  const isOp = (v: string) => tokens[at]?.k === 'op' && tokens[at]!.v === v;
  const expect = (v: string) => {
    if (!isOp(v)) throw exprError('lessonFile.expr.expected', tokens[at] ? { token: v, before: String(tokens[at]!.v), end: 'no' } : { token: v, before: '', end: 'yes' });
    at++;
  };
  const deeper = <T>(f: () => T): T => {
    if (++depth > MAX_DEPTH) throw exprError('lessonFile.expr.nested');
    try {
      return f();
    } finally {
      depth--;
    }
  };
  const binary = (ops: readonly string[], next: () => Node) => (): Node => {
    let a = next();
    for (;;) {
      const op = ops.find(isOp);
      if (!op) return a;
      at++;
      a = { t: 'bin', op, a, b: next() };
    }
  };
  const conditional = (): Node =>
    deeper(() => {
      const c = or();
      if (!isOp('?')) return c;
      at++;
      const a = conditional();
      expect(':');
      return { t: 'if', c, a, b: conditional() };
    });
  const unary = (): Node =>
    deeper(() => {
      if (isOp('-') || isOp('!') || isOp('+')) {
        const op = (tokens[at++] as { v: string }).v;
        const x = unary();
        return op === '+' ? x : { t: 'un', op, x };
      }
      return power();
    });
  const power = (): Node => {
    const base = postfix();
    if (!isOp('^')) return base;
    at++;
    return { t: 'bin', op: '^', a: base, b: unary() };
  };
  const postfix = (): Node => {
    let x = atom();
    for (;;) {
      if (isOp('[')) {
        at++;
        const i = conditional();
        expect(']');
        x = { t: 'index', x, i };
      } else if (isOp('.')) {
        at++;
        const t = tokens[at++];
        if (t?.k !== 'name') throw exprError('lessonFile.expr.componentName');
        x = { t: 'member', x, name: t.v };
      } else return x;
    }
  };
  const args = (close: string): Node[] => {
    const items: Node[] = [];
    if (isOp(close)) {
      at++;
      return items;
    }
    for (;;) {
      items.push(conditional());
      if (items.length > MAX_LIST) throw exprError('lessonFile.expr.manyItems', { max: MAX_LIST });
      if (isOp(',')) {
        at++;
        continue;
      }
      expect(close);
      return items;
    }
  };
  const atom = (): Node => {
    const t = tokens[at];
    if (!t) throw exprError('lessonFile.expr.early');
    at++;
    if (t.k === 'num') return { t: 'lit', v: t.v };
    if (t.k === 'str') return { t: 'lit', v: t.v };
    if (t.k === 'name') {
      if (t.v === 'true' || t.v === 'false') return { t: 'lit', v: t.v === 'true' };
      if (t.v === 'pi') return { t: 'lit', v: Math.PI };
      if (isOp('(')) {
        at++;
        if (!Object.hasOwn(FUNCTIONS, t.v)) throw exprError('lessonFile.expr.unknownFunction', { name: t.v });
        return { t: 'call', name: t.v, args: deeper(() => args(')')) };
      }
      return { t: 'name', name: t.v };
    }
    if (t.v === '(') {
      const x = conditional();
      expect(')');
      return x;
    }
    if (t.v === '[') return { t: 'list', items: deeper(() => args(']')) };
    throw exprError('lessonFile.expr.cannotStand', { token: String(t.v) });
  };
  const mul = binary(['*', '/', '%'], unary);
  const add = binary(['+', '-'], mul);
  const cmp = binary(['<=', '>=', '<', '>'], add);
  const eq = binary(['==', '!='], cmp);
  const and = binary(['&&'], eq);
  const or = binary(['||'], and);
  const tree = conditional();
  if (at < tokens.length) throw exprError('lessonFile.expr.leftOver', { token: String(tokens[at]!.v) });
  return tree;
}

// ---- values ----

const isVec = (v: Value): v is { kind: 'vec'; v: Vec3 } => typeof v === 'object' && !Array.isArray(v) && (v as { kind: string }).kind === 'vec';
const isQuat = (v: Value): v is { kind: 'quat'; q: Quat } => typeof v === 'object' && !Array.isArray(v) && (v as { kind: string }).kind === 'quat';
const isMat = (v: Value): v is { kind: 'mat'; m: Mat3 } => typeof v === 'object' && !Array.isArray(v) && (v as { kind: string }).kind === 'mat';
const isList = (v: Value): v is readonly Value[] => Array.isArray(v);

export const vecValue = (v: Vec3): Value => ({ kind: 'vec', v });
export const quatValue = (q: Quat): Value => ({ kind: 'quat', q });
export const matValue = (m: Mat3): Value => ({ kind: 'mat', m });

export type TypeCode = 'number' | 'string' | 'boolean' | 'list' | 'vector' | 'quaternion' | 'matrix';

/** What kind of value v is, as a code: the catalogue's lessonFile.type says it ("a number", "un número"). */
export function typeCode(v: Value): TypeCode {
  if (typeof v === 'number') return 'number';
  if (typeof v === 'string') return 'string';
  if (typeof v === 'boolean') return 'boolean';
  if (isList(v)) return 'list';
  if (isVec(v)) return 'vector';
  if (isQuat(v)) return 'quaternion';
  return 'matrix';
}

/** What kind of value v is, as a problem's part. */
export const typePart = (v: Value): LessonProblem => lessonProblem('lessonFile.type', { type: typeCode(v) });

/** What kind of value v is, in English ("a number"). */
export const typeName = (v: Value): string => englishWords(typePart(v));

/** `what` (a function's name, an operator in quotes, or "index") needs a value of `kind`, and got v. */
const needs = (what: string, kind: TypeCode, v: Value): ExprError => exprError('lessonFile.expr.needs', { what, kind }, { got: typePart(v) });

function num(v: Value, what: string): number {
  if (typeof v !== 'number') throw needs(what, 'number', v);
  return v;
}
function str(v: Value, what: string): string {
  if (typeof v !== 'string') throw needs(what, 'string', v);
  return v;
}
function bool(v: Value, what: string): boolean {
  if (typeof v !== 'boolean') throw needs(what, 'boolean', v);
  return v;
}
function list(v: Value, what: string): readonly Value[] {
  if (!isList(v)) throw needs(what, 'list', v);
  return v;
}
/** A vector, or a list of three numbers. */
function vec(v: Value, what: string): Vec3 {
  if (isVec(v)) return v.v;
  if (isList(v) && v.length === 3 && v.every((x) => typeof x === 'number')) return vec3(v[0] as number, v[1] as number, v[2] as number);
  throw needs(what, 'vector', v);
}
function qt(v: Value, what: string): Quat {
  if (isQuat(v)) return v.q;
  throw needs(what, 'quaternion', v);
}
function mat(v: Value, what: string): Mat3 {
  if (isMat(v)) return v.m;
  throw needs(what, 'matrix', v);
}
function order(v: Value, what: string): EulerOrder {
  const s = str(v, what);
  if (!(EULER_ORDERS as readonly string[]).includes(s)) throw exprError('lessonFile.expr.notOrder', { what, got: s });
  return s as EulerOrder;
}
function frame(v: Value, what: string): EulerFrame {
  const s = str(v, what);
  if (s !== 'intrinsic' && s !== 'extrinsic') throw exprError('lessonFile.expr.notFrame', { what, got: s });
  return s;
}

const vadd = (a: Vec3, b: Vec3, s = 1): Vec3 => vec3(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z);
const qadd = (a: Quat, b: Quat, s = 1): Quat => quat(a.w + s * b.w, a.x + s * b.x, a.y + s * b.y, a.z + s * b.z);

/** Text as questions print it: up to `digits` decimals, trailing zeros dropped, a true minus, the locale's decimal mark. */
export function numText(value: number, digits = 3): string {
  const text = fmt(value, digits);
  const mark = decimalMark();
  return text.includes(mark) ? text.replace(mark === ',' ? /,?0+$/ : /\.?0+$/, '') : text;
}

/** A value as a placeholder prints it. */
export function formatValue(v: Value): string {
  if (typeof v === 'number') return numText(v);
  if (typeof v === 'string') return v;
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  // Between numbers a comma, or a semicolon where the comma is the decimal mark: (0,5; 0,5; 0,71).
  const sep = `${listSeparator()} `;
  if (isList(v)) return v.map(formatValue).join(sep);
  if (isVec(v)) return `(${[v.v.x, v.v.y, v.v.z].map((x) => numText(x)).join(sep)})`;
  if (isQuat(v)) return `(${[v.q.w, v.q.x, v.q.y, v.q.z].map((x) => numText(x)).join(sep)})`;
  return [0, 3, 6].map((r) => `(${(v as { readonly m: Mat3 }).m.slice(r, r + 3).map((x: number) => numText(x)).join(sep)})`).join(sep);
}

type Fn = (args: readonly Value[], random: Random | null) => Value;

function arity(name: string, args: readonly Value[], min: number, max = min): void {
  if (args.length < min || args.length > max) {
    throw exprError('lessonFile.expr.arity', { name, min, max, same: min === max ? 'yes' : 'no', count: args.length });
  }
}

function rng(name: string, random: Random | null): Random {
  if (!random) throw exprError('lessonFile.expr.random', { name });
  return random;
}

const f1 = (name: string, g: (x: number) => number): Fn => (a) => {
  arity(name, a, 1);
  return g(num(a[0]!, name));
};

/**
 * Which body axis lies along which world axis (either way round) when the order locks: the
 * first and last turns are about one line. Intrinsic ABC turns first about world A and last
 * about the body's C; extrinsic ABC's first turn, about world A, is carried onto the body's A
 * and its last is about world C; a proper order ABA has A for both.
 */
export function lockAxes(o: EulerOrder, f: EulerFrame): { body: 'x' | 'y' | 'z'; world: 'x' | 'y' | 'z' } {
  const [first, , last] = [...o.toLowerCase()] as ('x' | 'y' | 'z')[];
  if (isProperEuler(o)) return { body: first!, world: first! };
  return f === 'intrinsic' ? { body: last!, world: first! } : { body: first!, world: last! };
}

const TAIT_BRYAN = EULER_ORDERS.filter((o) => !isProperEuler(o));
const PROPER = EULER_ORDERS.filter((o) => isProperEuler(o));

// ---- Lists built by the draw (docs/lesson-format.md, "Lists built by the draw"): the TeX and
// rounding a derivation's lines need. Kept in a block of their own. ----

/** x with every component rounded to `digits` decimals (a number, vector, quaternion or matrix); never −0. */
function roundedValue(x: Value, digits: number): Value {
  const p = 10 ** digits;
  const r = (v: number) => Math.round(v * p) / p + 0;
  if (typeof x === 'number') return r(x);
  if (isVec(x)) return vecValue(vec3(r(x.v.x), r(x.v.y), r(x.v.z)));
  if (isQuat(x)) return quatValue(quat(r(x.q.w), r(x.q.x), r(x.q.y), r(x.q.z)));
  if (isMat(x)) return matValue(x.m.map(r) as unknown as Mat3);
  throw exprError('lessonFile.expr.rounded', {}, { got: typePart(x) });
}

const LIST_FUNCTIONS: Readonly<Record<string, Fn>> = {
  rounded: (a) => {
    arity('rounded', a, 2);
    return roundedValue(a[0]!, num(a[1]!, 'rounded'));
  },
  signedAxis: (a) => {
    arity('signedAxis', a, 1);
    const v = vec(a[0]!, 'signedAxis');
    const c = [v.x, v.y, v.z];
    const i = c.reduce((best, value, k) => (Math.abs(value) > Math.abs(c[best]!) ? k : best), 0);
    return `${c[i]! < 0 ? '−' : '+'}${'xyz'[i]}`;
  },
  vecTex: (a) => {
    arity('vecTex', a, 1, 2);
    return texVec(vec(a[0]!, 'vecTex'), a[1] === undefined ? 3 : num(a[1], 'vecTex'));
  },
  pairTex: (a) => {
    arity('pairTex', a, 1, 2);
    return texQuat(qt(a[0]!, 'pairTex'), a[1] === undefined ? 3 : num(a[1], 'pairTex'));
  },
  matrixTex: (a) => {
    arity('matrixTex', a, 1, 2);
    return texMatrix(mat(a[0]!, 'matrixTex'), a[1] === undefined ? 3 : num(a[1], 'matrixTex'));
  },
};

/** `{each list}` at the start of a list item: the expression of the list, or null for any other placeholder. */
export function eachExpr(placeholder: string): string | null {
  const m = /^\s*each\s+([\s\S]+)$/.exec(placeholder);
  return m ? m[1]! : null;
}

// ---- end of lists built by the draw ----

const FUNCTIONS: Readonly<Record<string, Fn>> = {
  ...LIST_FUNCTIONS,
  // random draws
  int: (a, r) => {
    arity('int', a, 2);
    const lo = num(a[0]!, 'int'), hi = num(a[1]!, 'int');
    if (!Number.isInteger(lo) || !Number.isInteger(hi) || hi < lo) throw exprError('lessonFile.expr.intRange');
    return rng('int', r).int(lo, hi);
  },
  uniform: (a, r) => {
    arity('uniform', a, 2);
    const lo = num(a[0]!, 'uniform'), hi = num(a[1]!, 'uniform');
    return lo + rng('uniform', r).next() * (hi - lo);
  },
  pick: (a, r) => {
    arity('pick', a, 1);
    const items = list(a[0]!, 'pick');
    if (items.length === 0) throw exprError('lessonFile.expr.pickEmpty');
    return rng('pick', r).pick(items);
  },
  sign: (a, r) => {
    arity('sign', a, 0);
    return rng('sign', r).sign();
  },
  chance: (a, r) => {
    arity('chance', a, 1);
    return rng('chance', r).next() < num(a[0]!, 'chance');
  },
  shuffle: (a, r) => {
    arity('shuffle', a, 1);
    return rng('shuffle', r).shuffle(list(a[0]!, 'shuffle'));
  },
  // numbers
  abs: f1('abs', Math.abs),
  sqrt: f1('sqrt', Math.sqrt),
  floor: f1('floor', Math.floor),
  ceil: f1('ceil', Math.ceil),
  sin: f1('sin', (x) => Math.sin(x * DEG)),
  cos: f1('cos', (x) => Math.cos(x * DEG)),
  tan: f1('tan', (x) => Math.tan(x * DEG)),
  asin: f1('asin', (x) => Math.asin(x) / DEG),
  acos: f1('acos', (x) => Math.acos(Math.max(-1, Math.min(1, x))) / DEG),
  atan: f1('atan', (x) => Math.atan(x) / DEG),
  atan2: (a) => {
    arity('atan2', a, 2);
    return Math.atan2(num(a[0]!, 'atan2'), num(a[1]!, 'atan2')) / DEG;
  },
  min: (a) => {
    if (a.length === 0) throw exprError('lessonFile.expr.noNumbers', { name: 'min' });
    return Math.min(...a.map((x) => num(x, 'min')));
  },
  max: (a) => {
    if (a.length === 0) throw exprError('lessonFile.expr.noNumbers', { name: 'max' });
    return Math.max(...a.map((x) => num(x, 'max')));
  },
  wrap: (a) => {
    arity('wrap', a, 3);
    const x = num(a[0]!, 'wrap'), lo = num(a[1]!, 'wrap'), hi = num(a[2]!, 'wrap');
    if (!(hi > lo)) throw exprError('lessonFile.expr.wrap');
    const period = hi - lo;
    return lo + ((((x - lo) % period) + period) % period);
  },
  round: (a) => {
    arity('round', a, 1, 2);
    const p = 10 ** (a[1] === undefined ? 0 : num(a[1], 'round'));
    return Math.round(num(a[0]!, 'round') * p) / p;
  },
  // vectors and quaternions
  vec: (a) => {
    arity('vec', a, 3);
    return vecValue(vec3(num(a[0]!, 'vec'), num(a[1]!, 'vec'), num(a[2]!, 'vec')));
  },
  quat: (a) => {
    arity('quat', a, 4);
    return quatValue(quat(num(a[0]!, 'quat'), num(a[1]!, 'quat'), num(a[2]!, 'quat'), num(a[3]!, 'quat')));
  },
  axisAngle: (a) => {
    arity('axisAngle', a, 2);
    const axis = vec(a[0]!, 'axisAngle');
    const n = Math.hypot(axis.x, axis.y, axis.z);
    if (n < 1e-12) throw exprError('lessonFile.expr.zeroAxis');
    return quatValue(fromAxisAngle(vec3(axis.x / n, axis.y / n, axis.z / n), num(a[1]!, 'axisAngle') * DEG));
  },
  fromEuler: (a) => {
    arity('fromEuler', a, 3);
    const v = vec(a[0]!, 'fromEuler');
    return quatValue(fromEuler([v.x * DEG, v.y * DEG, v.z * DEG], order(a[1]!, 'fromEuler'), frame(a[2]!, 'fromEuler')));
  },
  toEuler: (a) => {
    arity('toEuler', a, 3);
    const e = toEuler(qt(a[0]!, 'toEuler'), order(a[1]!, 'toEuler'), frame(a[2]!, 'toEuler')).angles;
    return vecValue(vec3(e[0] / DEG, e[1] / DEG, e[2] / DEG));
  },
  conj: (a) => {
    arity('conj', a, 1);
    return quatValue(conjugate(qt(a[0]!, 'conj')));
  },
  inv: (a) => {
    arity('inv', a, 1);
    const q = qt(a[0]!, 'inv');
    if (norm(q) < 1e-12) throw exprError('lessonFile.expr.zero', { name: 'inv', what: 'quaternion' });
    return quatValue(inverse(q));
  },
  normalize: (a) => {
    arity('normalize', a, 1);
    const x = a[0]!;
    if (isQuat(x)) {
      if (norm(x.q) < 1e-12) throw exprError('lessonFile.expr.zero', { name: 'normalize', what: 'quaternion' });
      return quatValue(normalize(x.q));
    }
    const v = vec(x, 'normalize');
    const n = Math.hypot(v.x, v.y, v.z);
    if (n < 1e-12) throw exprError('lessonFile.expr.zero', { name: 'normalize', what: 'vector' });
    return vecValue(vec3(v.x / n, v.y / n, v.z / n));
  },
  norm: (a) => {
    arity('norm', a, 1);
    const x = a[0]!;
    if (isQuat(x)) return norm(x.q);
    const v = vec(x, 'norm');
    return Math.hypot(v.x, v.y, v.z);
  },
  dot: (a) => {
    arity('dot', a, 2);
    if (isQuat(a[0]!)) return dot(a[0].q, qt(a[1]!, 'dot'));
    const u = vec(a[0]!, 'dot'), v = vec(a[1]!, 'dot');
    return u.x * v.x + u.y * v.y + u.z * v.z;
  },
  cross: (a) => {
    arity('cross', a, 2);
    const u = vec(a[0]!, 'cross'), v = vec(a[1]!, 'cross');
    return vecValue(vec3(u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x));
  },
  rotate: (a) => {
    arity('rotate', a, 2);
    return vecValue(rotate(qt(a[0]!, 'rotate'), vec(a[1]!, 'rotate')));
  },
  angleBetween: (a) => {
    arity('angleBetween', a, 2);
    return angleBetween(qt(a[0]!, 'angleBetween'), qt(a[1]!, 'angleBetween')) / DEG;
  },
  slerp: (a) => {
    arity('slerp', a, 3);
    return quatValue(slerp(qt(a[0]!, 'slerp'), qt(a[1]!, 'slerp'), num(a[2]!, 'slerp')));
  },
  axisOf: (a) => {
    arity('axisOf', a, 1);
    return vecValue(toAxisAngle(qt(a[0]!, 'axisOf')).axis);
  },
  angleOf: (a) => {
    arity('angleOf', a, 1);
    return toAxisAngle(qt(a[0]!, 'angleOf')).angle / DEG;
  },
  neg: (a) => {
    arity('neg', a, 1);
    return quatValue(negate(qt(a[0]!, 'neg')));
  },
  signFixed: (a) => {
    arity('signFixed', a, 1);
    const q = qt(a[0]!, 'signFixed');
    // w ≥ 0; at w = 0 the first component that is not zero is positive.
    const lead = [q.w, q.x, q.y, q.z].find((c) => Math.abs(c) > 1e-12) ?? 0;
    return quatValue(lead < 0 ? negate(q) : q);
  },
  // matrices
  matrix: (a) => {
    arity('matrix', a, 1);
    return matValue(toMatrix(qt(a[0]!, 'matrix')));
  },
  entry: (a) => {
    arity('entry', a, 3);
    const m = mat(a[0]!, 'entry');
    const r = num(a[1]!, 'entry'), c = num(a[2]!, 'entry');
    if (![1, 2, 3].includes(r) || ![1, 2, 3].includes(c)) throw exprError('lessonFile.expr.entry');
    return m[(r - 1) * 3 + (c - 1)]!;
  },
  fromMatrix: (a) => {
    arity('fromMatrix', a, 1);
    try {
      return quatValue(fromMatrix(mat(a[0]!, 'fromMatrix')));
    } catch (error) {
      throw exprError('lessonFile.expr.fromMatrix', {}, { detail: errorPart(error) });
    }
  },
  // Euler orders
  orders: (a) => (arity('orders', a, 0), [...EULER_ORDERS]),
  properOrders: (a) => (arity('properOrders', a, 0), [...PROPER]),
  taitBryanOrders: (a) => (arity('taitBryanOrders', a, 0), [...TAIT_BRYAN]),
  isProper: (a) => (arity('isProper', a, 1), isProperEuler(order(a[0]!, 'isProper'))),
  lockedCombination: (a) => {
    arity('lockedCombination', a, 3);
    return lockedCombination(order(a[0]!, 'lockedCombination'), num(a[1]!, 'lockedCombination') * DEG, frame(a[2]!, 'lockedCombination')) ?? '';
  },
  lockAxes: (a) => {
    arity('lockAxes', a, 2);
    const { body, world } = lockAxes(order(a[0]!, 'lockAxes'), frame(a[1]!, 'lockAxes'));
    return body + world;
  },
  locksAt: (a) => {
    arity('locksAt', a, 3);
    const o = order(a[0]!, 'locksAt');
    const e = toEuler(qt(a[2]!, 'locksAt'), o, frame(a[1]!, 'locksAt')).angles;
    return lockedCombination(o, e[1], frame(a[1]!, 'locksAt')) !== null;
  },
  // lists
  len: (a) => {
    arity('len', a, 1);
    const x = a[0]!;
    return typeof x === 'string' ? x.length : list(x, 'len').length;
  },
  contains: (a) => {
    arity('contains', a, 2);
    return list(a[0]!, 'contains').some((x) => same(x, a[1]!));
  },
  indexOf: (a) => {
    arity('indexOf', a, 2);
    return list(a[0]!, 'indexOf').findIndex((x) => same(x, a[1]!));
  },
  sort: (a) => {
    arity('sort', a, 1);
    const items = list(a[0]!, 'sort');
    if (items.every((x) => typeof x === 'number')) return [...(items as number[])].sort((x, y) => x - y);
    if (items.every((x) => typeof x === 'string')) return [...(items as string[])].sort();
    throw exprError('lessonFile.expr.sort');
  },
  reverse: (a) => {
    arity('reverse', a, 1);
    const x = a[0]!;
    return typeof x === 'string' ? [...x].reverse().join('') : [...list(x, 'reverse')].reverse();
  },
  join: (a) => {
    arity('join', a, 2);
    return list(a[0]!, 'join').map(formatValue).join(str(a[1]!, 'join'));
  },
  // the submitted answer (evaluated by evalNode, which knows the scope)
  answer: () => {
    throw exprError('lessonFile.expr.answerOnly');
  },
  // text
  num: (a) => {
    arity('num', a, 1, 2);
    return numText(num(a[0]!, 'num'), a[1] === undefined ? 3 : num(a[1], 'num'));
  },
  degText: (a) => {
    arity('degText', a, 1, 2);
    return `${numText(num(a[0]!, 'degText'), a[1] === undefined ? 1 : num(a[1], 'degText'))}°`;
  },
  quatText: (a) => {
    arity('quatText', a, 1, 2);
    const q = qt(a[0]!, 'quatText');
    const d = a[1] === undefined ? 3 : num(a[1], 'quatText');
    return `(${[q.w, q.x, q.y, q.z].map((x) => numText(x, d)).join(`${listSeparator()} `)})`;
  },
  vecText: (a) => {
    arity('vecText', a, 1, 2);
    const v = vec(a[0]!, 'vecText');
    const d = a[1] === undefined ? 3 : num(a[1], 'vecText');
    return `(${[v.x, v.y, v.z].map((x) => numText(x, d)).join(`${listSeparator()} `)})`;
  },
  texNum: (a) => {
    arity('texNum', a, 1, 2);
    return texNum(num(a[0]!, 'texNum'), a[1] === undefined ? 3 : num(a[1], 'texNum'));
  },
  quatTex: (a) => {
    arity('quatTex', a, 1, 2);
    const q = qt(a[0]!, 'quatTex');
    const d = a[1] === undefined ? 3 : num(a[1], 'quatTex');
    return `(${[q.w, q.x, q.y, q.z].map((x) => texNum(x, d)).join(',\\ ')})`;
  },
  str: (a) => {
    arity('str', a, 1);
    return formatValue(a[0]!);
  },
};

/** The names of the functions the language knows (for the docs and the authoring UI). */
export const FUNCTION_NAMES: readonly string[] = Object.keys(FUNCTIONS);

function same(a: Value, b: Value): boolean {
  if (typeof a !== 'object' || typeof b !== 'object') return a === b;
  return JSON.stringify(a) === JSON.stringify(b);
}

const COMPONENTS = ['x', 'y', 'z', 'w'];

function member(x: Value, name: string): Value {
  if (!COMPONENTS.includes(name)) throw exprError('lessonFile.expr.notComponent', { name });
  if (isQuat(x)) return x.q[name as 'w' | 'x' | 'y' | 'z'];
  if (isVec(x) && name !== 'w') return x.v[name as 'x' | 'y' | 'z'];
  throw exprError('lessonFile.expr.noComponent', { name }, { got: typePart(x) });
}

function index(x: Value, i: number): Value {
  if (!Number.isInteger(i)) throw exprError('lessonFile.expr.indexWhole', { value: i });
  const items: readonly Value[] | null = isList(x) ? x : isVec(x) ? [x.v.x, x.v.y, x.v.z] : isMat(x) ? [0, 3, 6].map((r) => vecValue(vec3(x.m[r]!, x.m[r + 1]!, x.m[r + 2]!))) : null;
  if (!items) throw exprError('lessonFile.expr.notIndexable', {}, { got: typePart(x) });
  if (i < 0 || i >= items.length) throw exprError('lessonFile.expr.indexRange', { index: i, last: items.length - 1 });
  return items[i]!;
}

function arithmetic(op: string, a: Value, b: Value): Value {
  if (typeof a === 'number' && typeof b === 'number') {
    switch (op) {
      case '+': return a + b;
      case '-': return a - b;
      case '*': return a * b;
      case '/': return a / b;
      case '%': return a % b;
      default: return a ** b;
    }
  }
  if (op === '+' && (typeof a === 'string' || typeof b === 'string')) return formatValue(a) + formatValue(b);
  if (isQuat(a) && isQuat(b) && op !== '/' && op !== '%' && op !== '^') {
    return quatValue(op === '*' ? multiply(a.q, b.q) : qadd(a.q, b.q, op === '+' ? 1 : -1));
  }
  if (op === '*' && typeof a === 'number' && isQuat(b)) return quatValue(quat(a * b.q.w, a * b.q.x, a * b.q.y, a * b.q.z));
  if ((op === '*' || op === '/') && isQuat(a) && typeof b === 'number') {
    const s = op === '*' ? b : 1 / b;
    return quatValue(quat(s * a.q.w, s * a.q.x, s * a.q.y, s * a.q.z));
  }
  if (isVec(a) && isVec(b) && (op === '+' || op === '-')) return vecValue(vadd(a.v, b.v, op === '+' ? 1 : -1));
  if (op === '*' && typeof a === 'number' && isVec(b)) return vecValue(vec3(a * b.v.x, a * b.v.y, a * b.v.z));
  if ((op === '*' || op === '/') && isVec(a) && typeof b === 'number') {
    const s = op === '*' ? b : 1 / b;
    return vecValue(vec3(s * a.v.x, s * a.v.y, s * a.v.z));
  }
  throw exprError('lessonFile.expr.operands', { op }, { a: typePart(a), b: typePart(b) });
}

/** What an expression may refer to: variables by name; a random stream for the generators (params only). */
export interface Scope {
  readonly vars: ReadonlyMap<string, Value>;
  readonly random?: Random;
  /** The submitted answer, by field id: what `answer("id")` reads (in a template's given, canonical and comment). */
  readonly answer?: Readonly<Record<string, number | string>>;
}

function answerValue(args: readonly Value[], scope: Scope): Value {
  arity('answer', args, 1);
  const id = str(args[0]!, 'answer');
  if (!scope.answer) throw exprError('lessonFile.expr.answerOnly');
  const v = scope.answer[id];
  if (v === undefined) throw exprError('lessonFile.expr.noAnswerField', { id: JSON.stringify(id) });
  if (typeof v === 'number' && !Number.isFinite(v)) throw exprError('lessonFile.expr.answerNaN', { id });
  return v;
}

function evalNode(node: Node, scope: Scope): Value {
  switch (node.t) {
    case 'lit':
      return node.v;
    case 'name': {
      const v = scope.vars.get(node.name);
      if (v === undefined) throw exprError('lessonFile.expr.undefined', { name: node.name });
      return v;
    }
    case 'list':
      return node.items.map((n) => evalNode(n, scope));
    case 'call': {
      const args = node.args.map((n) => evalNode(n, scope));
      return node.name === 'answer' ? answerValue(args, scope) : FUNCTIONS[node.name]!(args, scope.random ?? null);
    }
    case 'un': {
      const x = evalNode(node.x, scope);
      if (node.op === '!') return !bool(x, '“!”');
      if (typeof x === 'number') return -x;
      if (isQuat(x)) return quatValue(negate(x.q));
      if (isVec(x)) return vecValue(vec3(-x.v.x, -x.v.y, -x.v.z));
      throw exprError('lessonFile.expr.negate', {}, { got: typePart(x) });
    }
    case 'if':
      return bool(evalNode(node.c, scope), '“? :”') ? evalNode(node.a, scope) : evalNode(node.b, scope);
    case 'index':
      return index(evalNode(node.x, scope), num(evalNode(node.i, scope), 'index'));
    case 'member':
      return member(evalNode(node.x, scope), node.name);
    case 'bin': {
      if (node.op === '&&') return bool(evalNode(node.a, scope), '“&&”') && bool(evalNode(node.b, scope), '“&&”');
      if (node.op === '||') return bool(evalNode(node.a, scope), '“||”') || bool(evalNode(node.b, scope), '“||”');
      const a = evalNode(node.a, scope);
      const b = evalNode(node.b, scope);
      if (node.op === '==') return same(a, b);
      if (node.op === '!=') return !same(a, b);
      if (['<', '<=', '>', '>='].includes(node.op)) {
        const x = num(a, `“${node.op}”`), y = num(b, `“${node.op}”`);
        return node.op === '<' ? x < y : node.op === '<=' ? x <= y : node.op === '>' ? x > y : x >= y;
      }
      return arithmetic(node.op, a, b);
    }
  }
}

export type Expr = ReturnType<typeof parseExpr>;

/** The value of a parsed expression; an ExprError if it has none (a number that is not finite counts as none). */
export function evaluateExpr(tree: Expr, scope: Scope): Value {
  const value = evalNode(tree, scope);
  if (typeof value === 'number' && !Number.isFinite(value)) throw exprError('lessonFile.expr.infinite');
  return value;
}

/** The names a parsed expression refers to (variables, not functions). */
export function namesIn(tree: Expr): Set<string> {
  const found = new Set<string>();
  const walk = (n: Node): void => {
    switch (n.t) {
      case 'name': found.add(n.name); break;
      case 'list': n.items.forEach(walk); break;
      case 'call': n.args.forEach(walk); break;
      case 'un': walk(n.x); break;
      case 'bin': walk(n.a); walk(n.b); break;
      case 'if': walk(n.c); walk(n.a); walk(n.b); break;
      case 'index': walk(n.x); walk(n.i); break;
      case 'member': walk(n.x); break;
      case 'lit': break;
    }
  };
  walk(tree);
  return found;
}

/** Parsed expressions by text: a template asks the same ones for every question. */
const parsed = new Map<string, Expr>();
const MAX_CACHED = 4000;

/** parseExpr, remembered (trees are never changed once built). */
export function parseExprCached(text: string): Expr {
  let tree = parsed.get(text);
  if (!tree) {
    tree = parseExpr(text);
    if (parsed.size >= MAX_CACHED) parsed.clear();
    parsed.set(text, tree);
  }
  return tree;
}

/** Parses and evaluates `text`, with an error that quotes it. */
export function evaluateText(text: string, scope: Scope): Value {
  try {
    return evaluateExpr(parseExprCached(text), scope);
  } catch (error) {
    if (error instanceof ExprError) throw exprError('lessonFile.quoted', { text: text.length > 60 ? text.slice(0, 60) + '…' : text }, { detail: error.problem });
    throw error;
  }
}

/** Splits a template text into literal parts and {expression} parts; `{{` and `}}` are literal braces. */
export function splitPlaceholders(text: string): ({ lit: string } | { expr: string })[] {
  const parts: ({ lit: string } | { expr: string })[] = [];
  let lit = '';
  let i = 0;
  while (i < text.length) {
    const ch = text[i]!;
    if ((ch === '{' || ch === '}') && text[i + 1] === ch) {
      lit += ch;
      i += 2;
    } else if (ch === '{') {
      // The expression runs to the matching }, skipping braces inside strings.
      let j = i + 1;
      let quote = '';
      let depth = 0;
      for (; j < text.length; j++) {
        const c = text[j]!;
        if (quote) {
          if (c === quote) quote = '';
        } else if (c === '"' || c === "'") quote = c;
        else if (c === '{') depth++;
        else if (c === '}') {
          if (depth === 0) break;
          depth--;
        }
      }
      if (j >= text.length) throw exprError('lessonFile.expr.placeholderOpen');
      if (lit) parts.push({ lit });
      lit = '';
      parts.push({ expr: text.slice(i + 1, j) });
      i = j + 1;
    } else if (ch === '}') {
      throw exprError('lessonFile.expr.placeholderClose');
    } else {
      lit += ch;
      i++;
    }
  }
  if (lit) parts.push({ lit });
  return parts;
}

/** A template text with its placeholders filled. */
export function fillPlaceholders(text: string, scope: Scope): string {
  return splitPlaceholders(text)
    .map((part) => {
      if ('lit' in part) return part.lit;
      if (eachExpr(part.expr) !== null) throw exprError('lessonFile.expr.eachStart', { expr: part.expr.slice(0, 40) });
      return formatValue(evaluateText(part.expr, scope));
    })
    .join('');
}

/** Checks a template text's placeholders parse (without evaluating them); throws an ExprError. */
export function checkPlaceholders(text: string): Expr[] {
  return splitPlaceholders(text).flatMap((part) => {
    if ('lit' in part) return [];
    try {
      return [parseExpr(eachExpr(part.expr) ?? part.expr)];
    } catch (error) {
      throw exprError('lessonFile.expr.placeholder', { expr: part.expr.slice(0, 60) }, { detail: errorPart(error) });
    }
  });
}
