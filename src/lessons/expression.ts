// What a student may type into a task's number field: a decimal ("0.707"; "−0,5" in a locale
// with a decimal comma, src/i18n normalizeNumerals) or a small
// arithmetic expression ("sqrt(2)/2", "cos(30)", "1/sqrt(3)", "2*sin(45)^2"). Trigonometric
// functions take and give DEGREES, like the rest of the UI. A tiny recursive-descent parser:
// nothing typed is ever evaluated as code.

import { normalizeNumerals, t } from '../i18n';

export class ExpressionError extends Error {}

const DEG = Math.PI / 180;
const FUNCTIONS: Readonly<Record<string, (x: number) => number>> = {
  sqrt: Math.sqrt,
  sin: (x) => Math.sin(x * DEG),
  cos: (x) => Math.cos(x * DEG),
  tan: (x) => Math.tan(x * DEG),
  asin: (x) => Math.asin(x) / DEG,
  acos: (x) => Math.acos(x) / DEG,
  atan: (x) => Math.atan(x) / DEG,
  abs: Math.abs,
};
/** Longer input is surely not an answer; it also bounds the parser's recursion. */
const MAX_LENGTH = 120;

type Token = { kind: 'num'; value: number } | { kind: 'name'; name: string } | { kind: 'op'; op: string };

function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  let i = 0;
  while (i < text.length) {
    const ch = text[i]!;
    if (ch === ' ') {
      i++;
    } else if (/[0-9.]/.test(ch)) {
      const match = /^(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?/i.exec(text.slice(i));
      if (!match) throw new ExpressionError(t('expression.badNumber', { ch }));
      tokens.push({ kind: 'num', value: Number(match[0]) });
      i += match[0].length;
    } else if (/[a-z]/i.test(ch)) {
      const name = /^[a-z]+/i.exec(text.slice(i))![0].toLowerCase();
      tokens.push({ kind: 'name', name });
      i += name.length;
    } else if ('+-*/^()√π'.includes(ch)) {
      tokens.push(ch === 'π' ? { kind: 'name', name: 'pi' } : { kind: 'op', op: ch });
      i++;
    } else {
      throw new ExpressionError(t('expression.badCharacter', { ch }));
    }
  }
  return tokens;
}

/** The value of `input`, or an ExpressionError saying what is wrong with it. */
export function evaluate(input: string): number {
  const text = input
    .trim()
    .replace(/[−–]/g, '-')
    .replace(/[×·]/g, '*')
    .replace(/÷/g, '/')
    .replace(/°/g, '');
  if (text === '') throw new ExpressionError(t('expression.empty'));
  if (text.length > MAX_LENGTH) throw new ExpressionError(t('expression.tooLong'));
  const numerals = normalizeNumerals(text);
  if (!numerals.ok) throw new ExpressionError(numerals.error);
  const tokens = tokenize(numerals.text);
  let at = 0;
  const peek = () => tokens[at];
  const isOp = (op: string) => {
    const token = peek();
    return token?.kind === 'op' && token.op === op;
  };
  const expect = (op: string) => {
    if (!isOp(op)) throw new ExpressionError(t('expression.expected', { op }));
    at++;
  };

  const sum = (): number => {
    let value = product();
    while (isOp('+') || isOp('-')) {
      const op = (tokens[at++] as { op: string }).op;
      const rhs = product();
      value = op === '+' ? value + rhs : value - rhs;
    }
    return value;
  };
  const product = (): number => {
    let value = unary();
    while (isOp('*') || isOp('/')) {
      const op = (tokens[at++] as { op: string }).op;
      const rhs = unary();
      value = op === '*' ? value * rhs : value / rhs;
    }
    return value;
  };
  const unary = (): number => {
    if (isOp('-')) {
      at++;
      return -unary();
    }
    if (isOp('+')) {
      at++;
      return unary();
    }
    return power();
  };
  const power = (): number => {
    const base = atom();
    if (isOp('^')) {
      at++;
      return Math.pow(base, unary());
    }
    return base;
  };
  const atom = (): number => {
    const token = peek();
    if (!token) throw new ExpressionError(t('expression.endsEarly'));
    at++;
    if (token.kind === 'num') return token.value;
    if (token.kind === 'op') {
      if (token.op === '(') {
        const value = sum();
        expect(')');
        return value;
      }
      if (token.op === '√') return Math.sqrt(atom());
      throw new ExpressionError(t('expression.misplaced', { op: token.op }));
    }
    if (token.name === 'pi') return Math.PI;
    const fn = FUNCTIONS[token.name];
    if (!fn) throw new ExpressionError(t('expression.unknownFunction', { name: token.name }));
    expect('(');
    const value = sum();
    expect(')');
    return fn(value);
  };

  const value = sum();
  if (at < tokens.length) throw new ExpressionError(t('expression.leftOver'));
  if (!Number.isFinite(value)) throw new ExpressionError(t('expression.notFinite'));
  return value;
}
