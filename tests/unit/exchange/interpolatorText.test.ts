import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween, fromAxisAngle, normalize, quat, vec3, type Quat } from '../../../src/math';
import {
  exportInterpolatorText, importFromText, parseInterpolators, toVrmlRotation, type OrientationTrack, type PositionTrack,
} from '../../../src/exchange/interpolatorText';
import { keyFromQuat, type Scene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';
import { defaultScene } from '../../../src/model/scene';

const LECTURE = `
DEF PI PositionInterpolator {
  key [ 0 0.5 1 ]
  keyValue [
    0 0.50 0, # (x(t) y(t) z(t))
    0 2.50 0,
    0 0.50 0
  ]
}

DEF OI OrientationInterpolator {
  key [ 0 1 ]
  keyValue [
    0 0 1 0,
    0 -1 0 1.570796, # (n_x(t) n_y(t) n_z(t) theta(t))
  ]
}
`;

function parsed(text: string) {
  const result = parseInterpolators(text);
  if (!result.ok) throw new Error(`expected a parse, got ${result.error}`);
  return result.tracks;
}

function failure(text: string) {
  const result = parseInterpolators(text);
  if (result.ok) throw new Error('expected a parse error');
  return result;
}

describe('parseInterpolators', () => {
  it("reads the lecture's PositionInterpolator and OrientationInterpolator, comments and commas included", () => {
    const [pi, oi] = parsed(LECTURE) as [PositionTrack, OrientationTrack];
    expect(pi.kind).toBe('position');
    expect(pi.name).toBe('PI');
    expect(pi.keys).toEqual([0, 0.5, 1]);
    expect(pi.values.map((v) => v.y)).toEqual([0.5, 2.5, 0.5]);
    expect(oi.kind).toBe('orientation');
    expect(oi.name).toBe('OI');
    expect(oi.keys).toEqual([0, 1]);
    expect(angleBetween(oi.values[0]!, quat(1, 0, 0, 0))).toBeLessThan(1e-12);
    const quarter = fromAxisAngle(vec3(0, -1, 0), Math.PI / 2);
    expect(angleBetween(oi.values[1]!, quarter)).toBeLessThan(1e-6);
  });

  it('reads a node without DEF, single-value fields without brackets, and an X3D header with PROFILE, COMPONENT and META', () => {
    const text = `#X3D V3.3 utf8
PROFILE Interchange
COMPONENT Interpolation:1
META "title" "two keys"
OrientationInterpolator { key [0, 2] keyValue [1 0 0 0, 1 0 0 3.14159] }`;
    const [oi] = parsed(text) as [OrientationTrack];
    expect(oi.name).toBeNull();
    expect(oi.keys).toEqual([0, 2]);
    expect(oi.line).toBe(5);
  });

  it('accepts keyValue written with exponents and signs', () => {
    const [oi] = parsed('OrientationInterpolator { key [ 0 1e0 ] keyValue [ +0 0 1 0 0 0 1 -1.5E-1 ] }') as [OrientationTrack];
    expect(oi.keys).toEqual([0, 1]);
    expect(angleBetween(oi.values[1]!, fromAxisAngle(vec3(0, 0, 1), -0.15))).toBeLessThan(1e-12);
  });

  const errors: [string, string, number, RegExp][] = [
    ['an empty text', '', 1, /found none/],
    ['a comment only', '# nothing here\n', 2, /found none/],
    ['an unknown node', 'Transform { }', 1, /expected OrientationInterpolator or PositionInterpolator, got “Transform”/],
    ['DEF without a name', 'DEF { }', 1, /expected a name after DEF/],
    ['a missing opening brace', 'OrientationInterpolator key [ 0 1 ]', 1, /expected “\{” after OrientationInterpolator/],
    ['an unknown field', 'OrientationInterpolator {\n  keys [ 0 1 ]\n}', 2, /expected a field name \(key or keyValue\), got “keys”/],
    ['a word inside key', 'OrientationInterpolator {\n key [ 0 one ]\n keyValue [ 0 0 1 0 0 0 1 1 ] }', 2, /expected a number in key, got “one”/],
    ['an unclosed key list', 'OrientationInterpolator {\n key [ 0 1\n', 3, /expected a number or “\]” to close key, but the text ends/],
    ['an unclosed node', 'OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0 0 0 1 1 ]\n', 4, /or “\}” to close OrientationInterpolator, but the text ends/],
    ['a missing key field', 'OrientationInterpolator {\n keyValue [ 0 0 1 0 ] }', 1, /has no key field/],
    ['a missing keyValue field', 'OrientationInterpolator { key [ 0 ] }', 1, /has no keyValue field/],
    ['a repeated field', 'OrientationInterpolator {\n key [ 0 ]\n key [ 1 ]\n}', 3, /key is given twice/],
    ['a keyValue count that is not whole', 'OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0,\n 0 0 1 ]\n}', 4, /not a whole number of values/],
    ['more keys than values', 'OrientationInterpolator {\n key [ 0 1 2 ]\n keyValue [ 0 0 1 0, 0 0 1 1 ]\n}', 3, /key has 3 entries but keyValue has 2 values/],
    ['keys that do not increase', 'OrientationInterpolator {\n key [ 0 1 1 ]\n keyValue [ 0 0 1 0, 0 0 1 1, 0 0 1 2 ] }', 2, /keys must increase: key 3 \(1\) is not after key 2 \(1\)/],
    ['a zero axis', 'OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0,\n 0 0 0 1 ]\n}', 4, /keyValue 2 has the zero axis/],
    ['a number too large', 'OrientationInterpolator {\n key [ 0 1e999 ]\n keyValue [ 0 0 1 0, 0 0 1 1 ] }', 2, /too large/],
    ['an annotation among the values', 'OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0, 0 0 1 (1) ] }', 3, /expected a number in keyValue, got “\(1\)”/],
    ['a stray character', 'OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0, 0 0 1 1.5.5 ] }', 3, /expected a number or a name, got “1.5.5”/],
    ['an unclosed string', 'META "title\n', 1, /never closed/],
    ['a metadata field', 'OrientationInterpolator {\n metadata MetadataString { }\n}', 2, /metadata nodes are not supported/],
  ];
  it.each(errors)('names the line and what was expected for %s', (_what, text, line, message) => {
    const result = failure(text);
    expect(result.line).toBe(line);
    expect(result.error).toMatch(message);
    expect(result.error).toMatch(new RegExp(`^line ${line}: `));
  });

  it('never throws, whatever the text', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 200 }), (text) => {
        const result = parseInterpolators(text);
        expect(typeof result.ok).toBe('boolean');
      }),
      { numRuns: 500 },
    );
    fc.assert(
      fc.property(fc.array(fc.constantFrom('DEF', 'OI', 'OrientationInterpolator', '{', '}', '[', ']', 'key', 'keyValue', '0', '1', '-1', '1.5', ',', '#', '\n', '"'), { maxLength: 40 }), (parts) => {
        const result = parseInterpolators(parts.join(' '));
        if (!result.ok) expect(result.line).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: 500 },
    );
  });
});

describe('importFromText', () => {
  it("turns the lecture's OrientationInterpolator into keyframes at 0 s and 1 s", () => {
    const result = importFromText(LECTURE);
    if (!result.ok) throw new Error(result.error);
    expect(result.input.keyframes).toHaveLength(2);
    expect(result.input.keyframes!.map((k) => k.time)).toEqual([0, 1]);
    expect(result.input.time).toBe(0);
    expect(result.summary).toMatch(/OrientationInterpolator OI: 2 keys/);
    expect(result.summary).toMatch(/1 more interpolator read and left out/);
    const { scene } = applySceneInput(result.input, defaultScene(), 0);
    expect(angleBetween(scene.keyframes[1]!.q, fromAxisAngle(vec3(0, -1, 0), 1.570796))).toBeLessThan(1e-12);
  });

  it('refuses a text with position interpolators only, naming the first one', () => {
    const result = importFromText('\nDEF PI PositionInterpolator { key [ 0 1 ] keyValue [ 0 0 0, 1 1 1 ] }');
    expect(result).toMatchObject({ ok: false, line: 2 });
  });

  it('refuses a single key, since a scene needs two', () => {
    const result = importFromText('OrientationInterpolator { key 0 keyValue [ 0 0 1 0 ] }');
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toMatch(/needs 2 to 32 keys/);
  });
});

describe('toVrmlRotation', () => {
  it('writes the identity as 0 0 1 0 and −1 as a full turn, keeping the sign', () => {
    expect(toVrmlRotation(quat(1, 0, 0, 0))).toEqual([0, 0, 1, 0]);
    expect(toVrmlRotation(quat(-1, 0, 0, 0))).toEqual([0, 0, 1, 2 * Math.PI]);
  });

  it('writes −q as the turn past 180° about the same axis', () => {
    const q = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
    const [x, y, z, angle] = toVrmlRotation(quat(-q.w, -q.x, -q.y, -q.z));
    expect([x + 0, y + 0, z]).toEqual([0, 0, -1]);
    expect(angle).toBeCloseTo((3 * Math.PI) / 2, 12);
  });
});

const unitQuat = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => normalize(quat(w, x, y, z)));

const sceneArb = fc
  .record({
    qs: fc.array(unitQuat, { minLength: 2, maxLength: 12 }),
    start: fc.double({ min: -100, max: 100, noNaN: true }),
    gaps: fc.array(fc.double({ min: 1e-3, max: 10, noNaN: true }), { minLength: 12, maxLength: 12 }),
  })
  .map(({ qs, start, gaps }): Scene => {
    const base = defaultScene();
    let t = start;
    const keyframes = qs.map((q, i) => {
      if (i > 0) t += gaps[i]!;
      return keyFromQuat(t, q, base.order, base.frame);
    });
    return Object.freeze({ ...base, keyframes: Object.freeze(keyframes) });
  });

function sameSigned(a: Quat, b: Quat): number {
  return Math.max(Math.abs(a.w - b.w), Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
}

describe('exportInterpolatorText', () => {
  it('writes a VRML97 header, the DEF name, the keys in seconds and one commented value per key', () => {
    const text = exportInterpolatorText(defaultScene(), 'vrml');
    expect(text.startsWith('#VRML V2.0 utf8\n')).toBe(true);
    expect(text).toContain('DEF OI OrientationInterpolator {');
    expect(text).toContain('key [ 0, 2, 4 ]');
    expect(text).toMatch(/# t = 2 s, Euler intrinsic XYZ \(90°, 60°, 0°\)/);
  });

  it('writes an X3D classic header with a profile', () => {
    expect(exportInterpolatorText(defaultScene(), 'x3d').startsWith('#X3D V3.3 utf8\nPROFILE Interchange\n')).toBe(true);
  });

  it.each(['vrml', 'x3d'] as const)('export → import is the identity (%s): same times, same signed quaternions', (format) => {
    fc.assert(
      fc.property(sceneArb, (scene) => {
        const result = importFromText(exportInterpolatorText(scene, format));
        if (!result.ok) throw new Error(result.error);
        const keys = result.input.keyframes!;
        // −0 is written "0": equal as numbers.
        expect(keys.map((k) => k.time)).toEqual(scene.keyframes.map((k) => k.time + 0));
        keys.forEach((k, i) => expect(sameSigned(k.q!, scene.keyframes[i]!.q)).toBeLessThan(1e-12));
      }),
      { numRuns: 200 },
    );
  });
});
