import { describe, expect, it } from 'vitest';
import { jsonErrorOffset } from '../../../src/exchange/jsonError';
import { describeImport } from '../../../src/exchange/importReport';
import { buildImport, readTracks } from '../../../src/exchange/trackImport';
import { defaultScene } from '../../../src/model/scene';
import { STANDARD_WORLD } from './fixtures';

describe('where JSON stops being JSON', () => {
  const cases: [string, string, number][] = [
    ['valid JSON', '{"a": [1, 2, {"b": null}], "c": "x"}', -1],
    ['a missing value', '{"a": }', 6],
    ['a trailing comma', '[1, 2, ]', 7],
    ['a missing colon', '{"a" 1}', 5],
    ['text after the value', '{} x', 3],
    ['an unclosed array', '[1, 2', 5],
    ['a bad escape', '["\\q"]', 1],
  ];
  it.each(cases)('finds the offset for %s', (_what, text, offset) => {
    expect(jsonErrorOffset(text)).toBe(offset);
  });

  it('scans a million nested brackets without recursion', () => {
    expect(jsonErrorOffset('['.repeat(1_000_000))).toBe(1_000_000);
  });
});

describe('the import report in words', () => {
  it('says what was read, how it was timed, the keys kept, the order, lock, jumps and what was ignored', () => {
    const read = readTracks(STANDARD_WORLD);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    const lines = Object.fromEntries(describeImport(built.report).map(([term, text]) => [term, text]));
    expect(lines.Read).toBe('OrientationInterpolator Spin (3 keys, TimeSensor Clock, 4 s → Body.set_rotation) from VRML97');
    expect(lines.Timing).toBe('key × the cycleInterval of TimeSensor Clock (4 s)');
    expect(lines.Keys).toBe('all 3, as in the file (tracks of 32 keys or fewer are not reduced)');
    expect(lines['Euler angles']).toBe('intrinsic XYZ; lock when the middle angle is ±90°');
    expect(lines['Near lock']).toBe('never within 10° of lock');
    expect(lines['Angle jumps']).toBe('none: the angle curves are continuous');
    expect(describeImport(built.report).filter(([t]) => t === 'Ignored').map(([, t]) => t).join(' | ')).toMatch(/Viewpoint.*\| fields: TimeSensor\.startTime/);
  });
});
