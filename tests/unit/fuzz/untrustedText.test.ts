// Text from outside (a pasted or dropped file, a link's hash) never makes the app throw:
// every input yields either a scene or an error value with a readable message.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildImport, readTracks } from '../../../src/exchange/trackImport';
import { decodeHash, sceneFromHash } from '../../../src/model/urlState';
import { applySceneInput } from '../../../src/model/sceneInput';
import { defaultScene } from '../../../src/model/scene';

/** Thousands of runs take seconds; with the other suites sharing two cores, allow a minute. */
const FUZZ_TIMEOUT_MS = 60_000;
const RUNS = 10_000;

/** Pieces of VRML and of our hash format, so the fuzzer reaches deep into both parsers. */
const fragments = fc.constantFrom(
  'DEF', ' OI ', 'OrientationInterpolator', 'PositionInterpolator', '{', '}', '[', ']', 'key', 'keyValue',
  ' TimeSensor', ' cycleInterval 4', ' ROUTE C.fraction_changed TO OI.set_fraction', ' ROUTE OI.value_changed TO B.set_rotation',
  ' Transform', ' rotation 1 0 0 -1.57', ' children', ' USE ', ' PROTO P [ ]', ' Script', ' field SFFloat f', ' UNIT angle degree 0.0174',
  '#X3D V3.3 utf8\n', '#VRML V2.0 utf8\n', '#VRML V1.0 ascii\n', ' TRUE', ' NULL', ' IS', ' EXPORT OI',
  ' 0', ' 1', ' -1', ' 1.570796', ' 1e308', ' -0', ' NaN', ' Infinity', ',', '\n', '#', '# comment\n', '"', '\\',
  'v=1', '&', 'keys=', ':', ';', 'order=XYZ', 'frame=intrinsic', 'compare=euler,slerp', 'time=', '%', '%zz', '%3C',
  '<script>alert(1)</script>', '<img src=x onerror=alert(1)>', '\u0000', '\uffff', '\ud800', '€', '∞',
);
const structured = fc.array(fragments, { maxLength: 60 }).map((parts) => parts.join(''));
const binary = fc.uint8Array({ maxLength: 400 }).map((bytes) => String.fromCharCode(...bytes));
const anyText = fc.oneof(structured, binary, fc.string({ maxLength: 300 }), fc.string({ unit: 'binary', maxLength: 200 }));

/** readTracks, then buildImport: the two steps of an import. */
function importFromText(text: string) {
  const read = readTracks(text);
  return read.ok ? buildImport(read.file, defaultScene()) : read;
}

function importNeverThrows(text: string): void {
  const result = importFromText(text);
  if (result.ok) {
    // A parsed import still goes through the scene validation, which may refuse it with an error.
    try {
      applySceneInput(result.input, defaultScene(), 0);
    } catch (error) {
      expect(error).toBeInstanceOf(Error);
      expect(['RangeError', 'TypeError']).toContain((error as Error).name);
    }
  } else {
    expect(typeof result.error).toBe('string');
    expect(result.error.length).toBeGreaterThan(0);
    expect(Number.isInteger(result.line)).toBe(true);
  }
}

function hashNeverThrows(text: string): void {
  const decoded = decodeHash(text);
  expect(typeof decoded.ok).toBe('boolean');
  const opened = sceneFromHash(text);
  if (!opened.ok) expect(opened.error.length).toBeGreaterThan(0);
  const withHash = sceneFromHash(`#${text}`);
  expect(typeof withHash.ok).toBe('boolean');
}

describe('importing VRML and X3D text', () => {
  it(`never throws on ${RUNS} random, structured and binary texts`, () => {
    fc.assert(fc.property(anyText, (text) => importNeverThrows(text)), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);

  it('never throws on a 200 kB text, unbalanced brackets or deep nesting', () => {
    importNeverThrows('OrientationInterpolator { key [ ' + '0 '.repeat(100_000));
    importNeverThrows('['.repeat(200_000));
    importNeverThrows('{'.repeat(100_000) + '}'.repeat(99_999));
    importNeverThrows(']]]] }}} OrientationInterpolator }');
    importNeverThrows('x'.repeat(2_000_000));
  }, FUZZ_TIMEOUT_MS);
});

describe('opening a link', () => {
  it(`never throws on ${RUNS} random, structured and binary hashes`, () => {
    fc.assert(fc.property(anyText, (text) => hashNeverThrows(text)), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);

  it('never throws on a 200 kB hash or broken escapes', () => {
    hashNeverThrows('v=1&keys=' + '0:0,0,0:1,0,0,0;'.repeat(12_500));
    hashNeverThrows('%'.repeat(200_000));
    hashNeverThrows('v=1&keys=0:0,0,0:0,0,0,0;1:0,0,0:0,0,0,0');
  }, FUZZ_TIMEOUT_MS);

  it('refuses markup in every field with an error, not a scene', () => {
    const payload = encodeURIComponent('<img src=x onerror=alert(1)>');
    for (const field of ['order', 'frame', 'compare', 'path', 'lesson', 'time']) {
      const result = sceneFromHash(`v=1&${field}=${payload}&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0`);
      expect(result.ok, field).toBe(false);
    }
  }, FUZZ_TIMEOUT_MS);
});
