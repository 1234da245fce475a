import { describe, expect, it } from 'vitest';
import { jsonErrorOffset } from '../../../src/text/jsonSyntax';
import { describeImport } from '../../../src/exchange/importReport';
import { buildImport, readTracks } from '../../../src/exchange/trackImport';
import { exportWorld } from '../../../src/exchange/worldExport';
import { defaultScene } from '../../../src/model/scene';
import { STANDARD_WORLD, writeBvh } from './fixtures';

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
    expect(lines['Euler angles']).toBe('intrinsic XYZ, kept from the scene that was open: the file holds quaternions, which have no Euler order (change it on the Rig tab); lock when the middle angle is ±90°');
    expect(lines['Not used']).toBe('PositionInterpolator Move (line 14): positions — the lab animates orientations');
    expect(lines['Near lock']).toBe('never within 10° of lock');
    expect(lines['Angle jumps']).toBe('none: the angle curves are continuous');
    expect(describeImport(built.report).filter(([t]) => t === 'Ignored').map(([, t]) => t).join(' | ')).toMatch(/Viewpoint.*\| fields: TimeSensor\.startTime/);
  });

  it('gives each note once, the chosen track’s only: a TimeSensor with loop FALSE shared by 12 interpolators', () => {
    const interpolators = Array.from({ length: 12 }, (_, i) => `DEF O${i} OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 ${i + 1} ] }\nROUTE C.fraction_changed TO O${i}.set_fraction`);
    const read = readTracks(`DEF C TimeSensor { cycleInterval 2 loop FALSE }\n${interpolators.join('\n')}`);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    const notes = describeImport(built.report).filter(([t]) => t === 'Note').map(([, t]) => t);
    expect(notes.filter((n) => /loop FALSE/.test(n))).toEqual(['TimeSensor C has loop FALSE: a player runs its cycle once']);
    expect(new Set(notes).size).toBe(notes.length);
    expect(notes.length).toBeLessThanOrEqual(2);
  });

  it('says a BVH uses the joint’s own order, and lists position channels (root motion) as not used', () => {
    const bvh = writeBvh([{ name: 'Hips', order: 'ZXY', parent: -1 }], 0.1, [[0, 1, 0, 0, 0, 0], [0, 1, 0, 10, 0, 0]]);
    const read = readTracks(bvh);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    const lines = Object.fromEntries(describeImport(built.report));
    expect(lines['Euler angles']).toMatch(/^intrinsic ZXY, the joint’s own channel order in the file/);
    expect(lines['Not used']).toBe('3 position channels of joint Hips (root motion) — the lab animates orientations');
  });
});

describe('the default track', () => {
  it('is the one that moves most; tracks that do not move are marked', () => {
    const read = readTracks(`DEF Stand OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0.5, 0 0 1 0.5 ] }
DEF Small OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 0.2 ] }
DEF Big OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 2 ] }`);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    expect(built.report.track).toBe(2);
    expect(built.report.tracks.map((t) => t.still)).toEqual([true, false, false]);
  });

  it('is the keys (OI) in a world the lab exported, though its baked Euler body moves more', () => {
    for (const format of ['vrml97', 'x3d-classic', 'x3d-xml'] as const) {
      const read = readTracks(exportWorld(defaultScene(), format).text);
      if (!read.ok) throw new Error(read.error);
      const built = buildImport(read.file, defaultScene());
      if (!built.ok) throw new Error(built.error);
      expect(built.report.label).toMatch(/^OrientationInterpolator OI /);
      expect(built.input.keyframes!.map((k) => k.time)).toEqual([0, 2, 4]);
    }
  });
});
