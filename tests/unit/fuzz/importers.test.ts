// The file importers (X3D XML, glTF JSON and binary, BVH) never throw and never hang, whatever
// the bytes: every input yields either tracks or an error value naming where; huge and hostile
// inputs are refused quickly.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { buildImport, readTracks, type ReadResult } from '../../../src/exchange/trackImport';
import { applySceneInput } from '../../../src/model/sceneInput';
import { defaultScene } from '../../../src/model/scene';
import { writeBvh, writeGlb, writeGltfJson } from '../exchange/fixtures';

/** Thousands of runs take seconds; with the other suites sharing two cores, allow a minute. */
const FUZZ_TIMEOUT_MS = 60_000;
const RUNS = 1_000;
/** One import of a fuzzed input must take less than this (ms): a hang would take forever; a loaded 2-core machine can take a second. */
const QUICK_MS = 2_000;

function check(data: string | Uint8Array): void {
  const start = performance.now();
  let read: ReadResult;
  try {
    read = readTracks(data);
  } catch (error) {
    throw new Error(`readTracks threw ${String(error)}`);
  }
  if (read.ok) {
    for (const options of [{}, { eulerFilter: true }, { toleranceDeg: 5, track: read.file.tracks.length - 1 }]) {
      const built = buildImport(read.file, defaultScene(), options);
      if (built.ok) {
        try {
          applySceneInput(built.input, defaultScene(), 0);
        } catch (error) {
          expect(['RangeError', 'TypeError']).toContain((error as Error).name);
        }
      } else {
        expect(built.error.length).toBeGreaterThan(0);
      }
    }
  } else {
    expect(read.error.length).toBeGreaterThan(0);
    expect(Number.isInteger(read.line)).toBe(true);
  }
  expect(performance.now() - start).toBeLessThan(QUICK_MS);
}

/** Splices random bytes into, or cuts, a valid file. */
function mutated(base: Uint8Array) {
  return fc.record({ at: fc.nat(base.length), cut: fc.nat(base.length), bytes: fc.uint8Array({ maxLength: 16 }), truncate: fc.boolean() })
    .map(({ at, cut, bytes, truncate }) => {
      const out = Uint8Array.from(base);
      out.set(bytes.subarray(0, Math.max(0, out.length - at)), Math.min(at, out.length));
      return truncate ? out.subarray(0, cut) : out;
    });
}

const xyzw = [0, 0, 0, 1, 0, 0.7071, 0, 0.7071, 0, 1, 0, 0];
const GLB = writeGlb({ nodes: [{ name: 'A', children: [1] }, { name: 'B' }], channels: [{ node: 1, times: [0, 1, 2], values: xyzw }, { node: 0, times: [0, 1], values: [...xyzw.slice(0, 12), ...xyzw.slice(0, 12)], interpolation: 'CUBICSPLINE' }] });
const GLTF = writeGltfJson({ nodes: [{ name: 'A' }], channels: [{ node: 0, times: [0, 1, 2], values: xyzw, interpolation: 'STEP' }] });
const BVH = writeBvh([{ name: 'Hips', order: 'ZXY', parent: -1 }, { name: 'Spine', order: 'XYZ', parent: 0 }], 0.1, [[0, 0, 0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 179, 89, -179, 4, 5, 6]]);

const xmlFragments = fc.constantFrom(
  '<X3D>', '</X3D>', '<Scene>', '</Scene>', '<head>', '</head>', "<unit category='angle' conversionFactor='0.01'/>",
  "<TimeSensor DEF='C' cycleInterval='4'/>", "<OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0, 0 1 0 1'/>",
  "<ROUTE fromNode='C' fromField='fraction_changed' toNode='O' toField='set_fraction'/>", "<Transform DEF='T' rotation='1 0 0 1'>", '</Transform>',
  "<Group USE='T'/>", '<!--', '-->', '<![CDATA[', ']]>', '<?xml version="1.0"?>', '<!DOCTYPE X3D [ <!ENTITY a "aaaa"> ]>', '&a;', '&amp;', '&#x41;', '&#0;',
  "'", '"', '<', '>', '=', ' ', '\n', 'key', "key='1e999'", '<ProtoDeclare>', '<Script>',
);
/** Pieces of classic worlds with prototypes: declarations, IS, instances, nested and recursive uses, EXTERNPROTO. */
const protoFragments = fc.constantFrom(
  'PROTO P [ field SFTime rate 1 field MFRotation turns [ 0 1 0 0, 0 1 0 1 ] eventOut SFRotation out ] {', 'PROTO Q [ exposedField SFRotation rotation 0 0 1 0 ] {',
  'PROTO P [ ] {', 'EXTERNPROTO E [ field SFTime rate ] "e.wrl#E"', '}', '{', '[', ']', 'DEF T TimeSensor { cycleInterval IS rate loop TRUE }',
  'DEF I OrientationInterpolator { key [ 0 1 ] keyValue IS turns value_changed IS out }', 'DEF F Transform { rotation IS rotation children [ ] }',
  'ROUTE T.fraction_changed TO I.set_fraction', 'ROUTE I.value_changed TO F.set_rotation', 'ROUTE A.out TO X.set_rotation', 'ROUTE O.value_changed TO A.set_rotation',
  'DEF A P { rate 2 }', 'P { }', 'Q { }', 'DEF A Q { }', 'E { rate 3 }', 'USE A', 'DEF X Transform { }', 'P { children P { } }', 'Group { children [ P { } Q { } ] }',
  'DEF O OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 2 ] }', 'IS', 'rate IS rate', 'turns', '0 1 0 1', ' ', '\n',
);
const protoXmlFragments = fc.constantFrom(
  "<ProtoDeclare name='P'>", '</ProtoDeclare>', '<ProtoInterface>', '</ProtoInterface>', '<ProtoBody>', '</ProtoBody>',
  "<field name='rate' type='SFTime' accessType='initializeOnly' value='2'/>", "<field name='kids' type='MFNode' accessType='initializeOnly'>", '</field>',
  "<TimeSensor DEF='T' loop='true'>", '</TimeSensor>', '<IS>', '</IS>', "<connect nodeField='cycleInterval' protoField='rate'/>", "<connect nodeField='children' protoField='kids'/>",
  "<OrientationInterpolator DEF='I' key='0 1' keyValue='0 1 0 0, 0 1 0 1'/>", "<ROUTE fromNode='T' fromField='fraction_changed' toNode='I' toField='set_fraction'/>",
  "<ProtoInstance name='P'>", "<ProtoInstance DEF='A' name='P'/>", '</ProtoInstance>', "<fieldValue name='rate' value='3'/>", "<fieldValue name='kids'>", '</fieldValue>',
  "<ExternProtoDeclare name='E' url='\"e.x3d#E\"'/>", "<ProtoInstance name='E'/>", "<Transform DEF='X'>", '</Transform>', '<X3D><Scene>', '</Scene></X3D>', ' ',
);
const bvhFragments = fc.constantFrom(
  'HIERARCHY\n', 'ROOT Hips\n', 'JOINT J\n', 'End Site\n', '{\n', '}\n', 'OFFSET 0 0 0\n', 'CHANNELS 3 Zrotation Xrotation Yrotation\n',
  'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n', 'CHANNELS 2 Xrotation\n', 'MOTION\n', 'Frames: 2\n', 'Frames: 1e9\n',
  'Frame Time: 0.1\n', 'Frame Time: 0\n', '0 0 0\n', '1 2 3 4 5 6\n', 'NaN 1e999 -0\n', ' ', '\t',
);

describe('importing files from outside', () => {
  it(`never throws on ${RUNS} mutated glb files`, () => {
    fc.assert(fc.property(mutated(GLB), (bytes) => check(bytes)), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);

  it(`never throws on ${RUNS} mutated glTF JSON texts`, () => {
    const base = new TextEncoder().encode(GLTF);
    fc.assert(fc.property(mutated(base), (bytes) => check(bytes)), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);

  it(`never throws on ${RUNS} mutated BVH files and structured BVH text`, () => {
    fc.assert(fc.property(mutated(new TextEncoder().encode(BVH)), (bytes) => check(bytes)), { numRuns: RUNS });
    fc.assert(fc.property(fc.array(bvhFragments, { maxLength: 40 }), (parts) => check(`HIERARCHY\n${parts.join('')}`)), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);

  it(`never throws on ${RUNS} structured X3D XML texts`, () => {
    fc.assert(fc.property(fc.array(xmlFragments, { maxLength: 40 }), (parts) => check(parts.join(''))), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);

  it(`never throws on ${RUNS} structured classic worlds with prototypes, nor on ${RUNS} XML ones, nor on mutated real prototype worlds`, () => {
    fc.assert(fc.property(fc.array(protoFragments, { maxLength: 40 }), (parts) => check(`#VRML V2.0 utf8\n${parts.join(' ')}`)), { numRuns: RUNS });
    fc.assert(fc.property(fc.array(protoXmlFragments, { maxLength: 40 }), (parts) => check(`<X3D><Scene>${parts.join('')}</Scene></X3D>`)), { numRuns: RUNS });
    const rotor = new Uint8Array(readFileSync(new URL('../../fixtures/xj3d/Rotor.x3d', import.meta.url)));
    fc.assert(fc.property(mutated(rotor), (bytes) => check(bytes)), { numRuns: RUNS / 2 });
  }, FUZZ_TIMEOUT_MS);

  it('never throws on random bytes', () => {
    fc.assert(fc.property(fc.uint8Array({ maxLength: 300 }), (bytes) => check(bytes)), { numRuns: RUNS });
  }, FUZZ_TIMEOUT_MS);
});

describe('huge and hostile files', () => {
  const cases: [string, () => string | Uint8Array, RegExp][] = [
    ['a file over the size limit', () => new Uint8Array(65 * 1024 * 1024), /at most \d+ are read/],
    ['XML nested a million deep', () => `<X3D><Scene>${'<Group>'.repeat(1_000_000)}`, /nested more than 200 deep/],
    ['classic text nested a million deep', () => '#VRML V2.0 utf8\n' + 'Group { children [ '.repeat(500_000), /nested more than 200 deep/],
    ['an XML entity bomb', () => `<!DOCTYPE X3D [ ${Array.from({ length: 10 }, (_, i) => `<!ENTITY e${i} "${`&e${i - 1};`.repeat(10)}">`).join(' ')} ]><X3D><Scene><WorldInfo title='&e9;'/></Scene></X3D>`, /unknown entity/],
    ['a BVH claiming a billion frames', () => BVH.replace('Frames: 2', 'Frames: 1000000000'), /at most \d+ are read/],
    ['a glTF accessor claiming a billion keys', () => { const j = JSON.parse(GLTF); j.accessors[0].count = 1e9; return JSON.stringify(j); }, /more than the \d+ read/],
    ['prototypes that multiply (each holds ten of the one before, six deep)', () => {
      let text = '#VRML V2.0 utf8\nPROTO L0 [ ] { Group { } }\n';
      for (let i = 1; i <= 6; i++) text += `PROTO L${i} [ ] { Group { children [ ${`L${i - 1} { } `.repeat(10)}] } }\n`;
      return `${text}L6 { }\n`;
    }, /expanding the prototypes makes more than \d+ nodes/],
    ['a prototype that contains itself', () => '#VRML V2.0 utf8\nPROTO P [ ] { Group { children [ P { } ] } }\nP { }\n', /instanced inside its own body/],
    ['an interpolator of 2 million keys', () => `OrientationInterpolator { key [ ${'0 '.repeat(2_000_000)}] keyValue [ ] }`, /key holds more than 400000 values/],
  ];
  it.each(cases)('refuses %s quickly, naming why', (_what, make, message) => {
    const data = make();
    const start = performance.now();
    const read = readTracks(data);
    const ms = performance.now() - start;
    expect(read.ok).toBe(false);
    if (!read.ok) expect(read.error).toMatch(message);
    expect(ms).toBeLessThan(3_000);
  });
});
