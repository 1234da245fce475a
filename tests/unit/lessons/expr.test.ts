// The lesson documents' expression language (src/lessons/doc/expr.ts): values, operators,
// functions from src/math, errors that say what is wrong, and nothing ever evaluated as code.
import { describe, expect, it } from 'vitest';
import { angleBetween, fromEuler, multiply, quat, rotate, slerp, toMatrix, vec3 } from '../../../src/math';
import { evaluateText, ExprError, fillPlaceholders, parseExpr, quatValue, splitPlaceholders, type Value } from '../../../src/lessons/doc/expr';
import { seededRandom } from '../../../src/lessons/random';
import { drawParams, TemplateError } from '../../../src/lessons/doc/template';

const DEG = Math.PI / 180;
const vars = new Map<string, Value>([
  ['q1', quatValue(fromEuler([30 * DEG, 0, 0], 'XYZ', 'intrinsic'))],
  ['q2', quatValue(fromEuler([0, 40 * DEG, 0], 'XYZ', 'intrinsic'))],
  ['a', 35],
]);
const ev = (text: string) => evaluateText(text, { vars });

describe('the expression language', () => {
  it('computes numbers with the usual precedence, degrees for angles', () => {
    expect(ev('1 + 2 * 3 ^ 2')).toBe(19);
    expect(ev('-2 ^ 2')).toBe(-4);
    expect(ev('(1 + 2) * 3')).toBe(9);
    expect(ev('sin(30)')).toBeCloseTo(0.5, 12);
    expect(ev('a > 30 && a < 40 ? "in" : "out"')).toBe('in');
    expect(ev('"b = " + a + "°"')).toBe('b = 35°');
    expect(ev('[1, 2, 3][2]')).toBe(3);
  });

  it('has the math module\'s quaternions, rotations and matrices', () => {
    const q1 = fromEuler([30 * DEG, 0, 0], 'XYZ', 'intrinsic');
    const q2 = fromEuler([0, 40 * DEG, 0], 'XYZ', 'intrinsic');
    expect(ev('q1 * q2')).toEqual(quatValue(multiply(q1, q2)));
    expect(ev('angleBetween(q1, q2)')).toBeCloseTo(angleBetween(q1, q2) / DEG, 12);
    expect(ev('rotate(q1, vec(0, 1, 0))')).toEqual({ kind: 'vec', v: rotate(q1, vec3(0, 1, 0)) });
    expect(ev('entry(matrix(q1), 2, 3)')).toBe(toMatrix(q1)[5]);
    expect(ev('slerp(q1, q2, 0.5)')).toEqual(quatValue(slerp(q1, q2, 0.5)));
    expect(ev('toEuler(fromEuler([10, 20, 30], "ZYX", "extrinsic"), "ZYX", "extrinsic").y')).toBeCloseTo(20, 9);
    expect(ev('lockedCombination("XYZ", 90, "intrinsic")')).toBe('a+c');
    expect(ev('lockedCombination("XYZ", -90, "intrinsic")')).toBe('a-c');
    expect(ev('conj(q1) * q1')).toEqual(quatValue(multiply(quat(q1.w, -q1.x, -q1.y, -q1.z), q1)));
    expect(ev('quatText(quat(1, 0, 0, 0))')).toBe('(1, 0, 0, 0)');
  });

  it('says what is wrong, naming the expression', () => {
    expect(() => ev('1 +')).toThrow(ExprError);
    expect(() => ev('1 +')).toThrow(/“1 \+”: ends too early/);
    expect(() => ev('nope(1)')).toThrow(/“nope” is not a known function/);
    expect(() => ev('b + 1')).toThrow(/“b” is not defined here/);
    expect(() => ev('q1 + 1')).toThrow(/does not apply to a quaternion and a number/);
    expect(() => ev('1 / 0')).toThrow(/no finite value/);
    expect(() => ev('int(1, 3)')).toThrow(/only a template's params may use it/);
    expect(() => ev('entry(matrix(q1), 0, 1)')).toThrow(/from 1 to 3/);
    expect(() => parseExpr('('.repeat(200) + '1' + ')'.repeat(200))).toThrow(/nested too deeply|longer than/);
  });

  it('never runs code: names are only variables and the listed functions', () => {
    for (const text of ['constructor', 'this', 'globalThis', 'eval("1")', 'Function("return 1")()', '__proto__', 'toString()', 'a.constructor']) {
      expect(() => ev(text), text).toThrow(ExprError);
    }
  });

  it('fills {placeholders}, with {{ and }} as braces', () => {
    expect(fillPlaceholders('a = {a}, {{x}}, {degText(-a, 0)}', { vars })).toBe('a = 35, {x}, −35°');
    expect(splitPlaceholders('{"}"}')).toEqual([{ expr: '"}"' }]);
    expect(() => splitPlaceholders('{a')).toThrow(/not closed/);
  });

  it('draws params in order and rejects draws a constraint refuses, within a bound', () => {
    const template = { params: [['x', 'int(1, 6)'], ['y', 'x * 2']] as [string, string][], where: ['x > 3'], question: '', fields: [], solutions: [], hints: [], explanation: '' };
    for (let seed = 0; seed < 50; seed++) {
      const p = drawParams(template, seededRandom(seed));
      expect(p.get('x')).toBeGreaterThan(3);
      expect(p.get('y')).toBe((p.get('x') as number) * 2);
    }
    expect(() => drawParams({ ...template, where: ['x > 6'], tries: 30 }, seededRandom(1))).toThrow(TemplateError);
    expect(() => drawParams({ ...template, where: ['x > 6'], tries: 30 }, seededRandom(1))).toThrow(/where\[0\]: “x > 6”: no draw satisfied it in 30 tries/);
  });
});
