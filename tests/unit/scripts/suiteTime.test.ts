// scripts/suite-time.mjs reads its command line strictly: a run of several minutes must not start on a typo.
import { describe, expect, it } from 'vitest';
// @ts-expect-error -- plain ES module shared with the scripts, no types needed
import { parseArgs } from '../../../scripts/suite-time.mjs';

describe('suite-time: the command line', () => {
  it('takes a baseline, and measures HEAD once against it by default', () => {
    expect(parseArgs(['57968e8'])).toEqual({ baseline: '57968e8', candidate: 'HEAD', rounds: 1 });
  });

  it('takes a candidate and a number of rounds, in any order', () => {
    expect(parseArgs(['--rounds', '3', 'main~4', '--candidate', 'abc123'])).toEqual({ baseline: 'main~4', candidate: 'abc123', rounds: 3 });
  });

  it('refuses no baseline, two baselines, an unknown option and a count that is not a whole number of at least 1', () => {
    expect(() => parseArgs([])).toThrow(/usage:/);
    expect(() => parseArgs(['a', 'b'])).toThrow(/unknown argument b/);
    expect(() => parseArgs(['a', '--fast'])).toThrow(/unknown argument --fast/);
    for (const rounds of ['0', '1.5', 'two', '-1']) expect(() => parseArgs(['a', '--rounds', rounds]), rounds).toThrow(/--rounds takes a whole number/);
    expect(() => parseArgs(['a', '--candidate'])).toThrow(/usage:/);
  });
});
