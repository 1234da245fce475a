import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { atan2Open } from '../../../src/math/eulerMethod';

/** What atan2Open stands for: Math.atan2 with −π folded to π. */
const folded = (y: number, x: number) => {
  const a = Math.atan2(y, x);
  return a === -Math.PI ? Math.PI : a;
};
const same = (y: number, x: number) => Object.is(atan2Open(y, x), folded(y, x));

describe('atan2Open', () => {
  it('returns the bits of Math.atan2 (−π folded to π) on any doubles', () => {
    fc.assert(fc.property(fc.double(), fc.double(), same), { numRuns: 20000 });
  });

  it('returns the bits of Math.atan2 for ratios around the bounds of its quotient path', () => {
    for (let e = 40; e <= 70; e++) {
      for (const m of [1, 1.0000000000000002, 1.3, 1.9999999999999998]) {
        for (const x of [-1, -0.75, 1, 3e-200, -3e-200]) {
          const y = x * m * 2 ** e;
          for (const [a, b] of [[y, x], [-y, x], [x * m * 2 ** -e, x], [-x * m * 2 ** -e, x]] as const) {
            expect(same(a, b), `atan2Open(${a}, ${b})`).toBe(true);
          }
        }
      }
    }
  });

  it('returns the bits of Math.atan2 on zeros, extremes, infinities and NaN', () => {
    const specials = [0, -0, 1, -1, 5e-324, -5e-324, 1e-300, -1e-300, 1e300, -1e300, Number.MAX_VALUE, -Number.MAX_VALUE, Infinity, -Infinity, NaN];
    for (const y of specials) for (const x of specials) expect(same(y, x), `atan2Open(${y}, ${x})`).toBe(true);
  });

  it('stays in (−π, π]', () => {
    expect(atan2Open(-0, -1)).toBe(Math.PI);
    expect(atan2Open(-1e-300, -1)).toBe(Math.PI);
  });
});
