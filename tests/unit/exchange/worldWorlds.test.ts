// Standard worlds in, the lab's worlds out: timing by the TimeSensor, axes by the parents, and
// the lab's own exports read back as they were written.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween, fromAxisAngle, fromEuler, normalize, quat, vec3, type Quat } from '../../../src/math';
import { buildImport, readTracks, type ImportBuild } from '../../../src/exchange/trackImport';
import { exportWorld, toVrmlRotation, type WorldFormat } from '../../../src/exchange/worldExport';
import { orientationAt } from '../../../src/model/sampling';
import { defaultScene, keyFromQuat, type Scene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';
import { STANDARD_WORLD } from './fixtures';

const FORMATS: WorldFormat[] = ['vrml97', 'x3d-classic', 'x3d-xml'];

function imported(text: string, options = {}, scene: Scene = defaultScene()): ImportBuild & { ok: true } {
  const read = readTracks(text);
  if (!read.ok) throw new Error(read.error);
  const built = buildImport(read.file, scene, options);
  if (!built.ok) throw new Error(built.error);
  return built;
}

function sceneOf(built: ImportBuild & { ok: true }, base: Scene = defaultScene()): Scene {
  return applySceneInput(built.input, base, 0).scene;
}

describe('importing standard worlds', () => {
  it("scales each key by the cycleInterval of the TimeSensor routed in: 4 s, so the half turn is 90° at 2 s", () => {
    const built = imported(STANDARD_WORLD);
    expect(built.input.keyframes!.map((k) => k.time)).toEqual([0, 2, 4]);
    const scene = sceneOf(built);
    // Y-up's y is the lab's z: the turn about the world's up stays a turn about up.
    expect(angleBetween(orientationAt(scene, 'slerp', 2), fromAxisAngle(vec3(0, 0, 1), Math.PI / 2))).toBeLessThan(1e-12);
    expect(angleBetween(orientationAt(scene, 'slerp', 1), fromAxisAngle(vec3(0, 0, 1), Math.PI / 4))).toBeLessThan(1e-12);
    expect(built.report.timing).toMatch(/cycleInterval of TimeSensor Clock \(4 s\)/);
    expect(built.report.ignored.join(' ')).toMatch(/Viewpoint/);
    expect(built.report.ignored.join(' ')).toMatch(/TimeSensor\.startTime/);
    expect(built.report.notes.join(' ')).toMatch(/re-expressed from the file's Y-up axes/);
  });

  it('reads an interpolator cut out alone as one second per unit of key, as written', () => {
    const built = imported('DEF OI OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 -1 0 1.570796 ] }');
    expect(built.input.keyframes!.map((k) => k.time)).toEqual([0, 1]);
    const q = built.input.keyframes![1]!.q!;
    expect(q.y).toBeCloseTo(-Math.SQRT1_2, 6);
    expect(built.report.timing).toMatch(/fraction of 1 s/);
  });

  it('lists every interpolator, picks the first orientation one, and takes another by index or name', () => {
    const read = readTracks(STANDARD_WORLD);
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks.map((t) => t.label)).toEqual([
      'OrientationInterpolator Spin (3 keys, TimeSensor Clock, 4 s → Body.set_rotation)',
      'PositionInterpolator Move (2 keys, TimeSensor Clock, 4 s → Body.set_translation)',
    ]);
    const byName = buildImport(read.file, defaultScene(), { track: 'Move' });
    expect(byName).toMatchObject({ ok: false, error: expect.stringMatching(/^line 14: PositionInterpolator Move.*orientations/), line: 14 });
    expect(buildImport(read.file, defaultScene(), { track: 5 })).toMatchObject({ ok: false, error: expect.stringMatching(/no track 5/) });
  });

  it('turns the values by the parents’ rotations, and honours UNIT angle', () => {
    // The body sits in a Transform turned 90° about x: its "up" (y) is the world's z.
    const text = `#X3D V3.3 utf8
UNIT angle degree 0.017453292519943295
Transform { rotation 1 0 0 90 children [ DEF B Transform { } ] }
DEF OI OrientationInterpolator { key [ 0 1 ] keyValue [ 0 1 0 0, 0 1 0 90 ] }
ROUTE OI.value_changed TO B.rotation`;
    const q = imported(text).input.keyframes![1]!.q!;
    // Parent frame: about x by 90° in Y-up; the parent's y is Y-up's z, which is the lab's −y.
    expect(angleBetween(quat(q.w, q.x, q.y, q.z), fromAxisAngle(vec3(0, -1, 0), Math.PI / 2))).toBeLessThan(1e-12);
  });

  it('reads X3D XML the same way as the classic encoding', () => {
    const xml = `<X3D profile='Interchange' version='3.3'><Scene>
<TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
<Transform DEF='Body'><Shape><Box/></Shape></Transform>
<OrientationInterpolator DEF='Spin' key='0 0.5 1' keyValue='0 1 0 0, 0 1 0 1.5707963267948966, 0 1 0 3.141592653589793'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Spin' toField='set_fraction'/>
<ROUTE fromNode='Spin' fromField='value_changed' toNode='Body' toField='set_rotation'/>
</Scene></X3D>`;
    const a = imported(xml).input.keyframes!;
    const b = imported(STANDARD_WORLD).input.keyframes!;
    expect(a.map((k) => k.time)).toEqual(b.map((k) => k.time));
    a.forEach((k, i) => expect(angleBetween(k.q as Quat, b[i]!.q as Quat)).toBeLessThan(1e-12));
  });

  const errors: [string, string, number, RegExp][] = [
    ['a zero axis', 'OrientationInterpolator {\n key [ 0 1 ]\n keyValue [ 0 0 1 0,\n 0 0 0 1 ]\n}', 4, /keyValue 2 has the zero axis/],
    ['more keys than values', 'OrientationInterpolator {\n key [ 0 1 2 ]\n keyValue [ 0 0 1 0, 0 0 1 1 ]\n}', 3, /key has 3 entries but keyValue has 2 values/],
    ['keys that do not increase', 'OrientationInterpolator {\n key [ 0 1\n 1 ]\n keyValue [ 0 0 1 0, 0 0 1 1, 0 0 1 2 ] }', 3, /keys must increase: key 3/],
    ['a word inside key', 'OrientationInterpolator {\n key [ 0 TRUE ]\n keyValue [ 0 0 1 0 0 0 1 1 ] }', 2, /expected a number in key, got “TRUE”/],
    ['a missing keyValue', 'OrientationInterpolator { key [ 0 ] }', 1, /has no keyValue field/],
    ['a zero cycleInterval', 'DEF C TimeSensor {\n cycleInterval 0 }\nDEF O OrientationInterpolator { key [0 1] keyValue [0 0 1 0, 0 0 1 1] }\nROUTE C.fraction_changed TO O.set_fraction', 2, /cycleInterval 0; it must be positive/],
    ['no interpolator at all', 'Transform { }\n', 2, /found none/],
  ];
  it.each(errors)('names the line for %s and imports nothing', (_what, text, line, message) => {
    const read = readTracks(text);
    const result = read.ok ? buildImport(read.file, defaultScene()) : read;
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.line).toBe(line);
    expect(result.error).toMatch(message);
    expect(result.error).toMatch(new RegExp(`^line ${line}: `));
  });
});

const unitQuat = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => normalize(quat(w, x, y, z)));

const sceneArb = fc
  .record({
    qs: fc.array(unitQuat, { minLength: 2, maxLength: 8 }),
    start: fc.double({ min: -100, max: 100, noNaN: true }),
    gaps: fc.array(fc.double({ min: 1e-2, max: 10, noNaN: true }), { minLength: 8, maxLength: 8 }),
    path: fc.constantFrom('shortest' as const, 'direct' as const),
  })
  .map(({ qs, start, gaps, path }): Scene => {
    const base = defaultScene();
    let t = start;
    const keyframes = qs.map((q, i) => {
      if (i > 0) t += gaps[i]!;
      return keyFromQuat(t, q, base.order, base.frame);
    });
    // SLERP alone: these properties are about the keys (baking is tested on its own below).
    return Object.freeze({ ...base, compare: ['slerp', 'slerp'] as const, keyframes: Object.freeze(keyframes), slerpPath: path });
  });

describe('exported worlds', () => {
  it.each(FORMATS)('%s: a TimeSensor over the span, keys (tᵢ − t₀)/T, the wrapper, bodies and ROUTEs', (format) => {
    const { text, world } = exportWorld(defaultScene(), format);
    expect(world.span).toBe(4);
    const classic = format !== 'x3d-xml';
    expect(text).toMatch(classic ? /DEF Clock TimeSensor \{ cycleInterval 4 loop TRUE \}/ : /<TimeSensor DEF='Clock' cycleInterval='4' loop='true'\/>/);
    expect(text).toMatch(classic ? /DEF Z_UP_TO_Y_UP Transform \{ rotation 1 0 0 -1\.5707963267948966/ : /DEF='Z_UP_TO_Y_UP' rotation='1 0 0 -1\.5707963267948966'/);
    expect(text).toMatch(classic ? /key \[ 0, 0\.5, 1 \]/ : /key='0 0\.5 1'/);
    expect(text).toMatch(classic ? /ROUTE Clock\.fraction_changed TO OI\.set_fraction/ : /<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='OI' toField='set_fraction'\/>/);
    expect(text).toMatch(classic ? /ROUTE OI\.value_changed TO SLERP_BODY\.set_rotation/ : /toNode='SLERP_BODY' toField='set_rotation'/);
    expect(text).toMatch(/Viewpoint/);
    expect(text.includes('EXPORT OI') || text.includes("<EXPORT localDEF='OI'/>")).toBe(format !== 'vrml97');
    expect(text.startsWith({ 'vrml97': '#VRML V2.0 utf8\n', 'x3d-classic': '#X3D V3.3 utf8\nPROFILE Interchange\n', 'x3d-xml': '<?xml' }[format])).toBe(true);
  });

  it.each(FORMATS)('%s → import gives back the keys: same signed quaternions, times from 0', (format) => {
    fc.assert(
      fc.property(sceneArb.filter((s) => s.slerpPath === 'shortest'), (scene) => {
        const built = imported(exportWorld(scene, format).text);
        const keys = built.input.keyframes!;
        const t0 = scene.keyframes[0]!.time;
        const span = scene.keyframes[scene.keyframes.length - 1]!.time - t0;
        // Segments turning nearly 180° get a key in the middle; the others come back as they were.
        const originals = keys.filter((k) => scene.keyframes.some((e) => Math.abs(k.time - (e.time - t0)) < 1e-9 * Math.max(1, span)));
        expect(originals).toHaveLength(scene.keyframes.length);
        originals.forEach((k, i) => {
          const e = scene.keyframes[i]!;
          expect(Math.abs(k.time - (e.time - t0))).toBeLessThan(1e-12 * Math.max(1, span));
          expect(Math.max(Math.abs(k.q!.w - e.q.w), Math.abs(k.q!.x - e.q.x), Math.abs(k.q!.y - e.q.y), Math.abs(k.q!.z - e.q.z))).toBeLessThan(1e-12);
        });
      }),
      { numRuns: 25 },
    );
  });

  it('a direct-path scene gets the keys that make a short-arc player go the long way, and says so', () => {
    fc.assert(
      fc.property(sceneArb.filter((s) => s.slerpPath === 'direct'), (scene) => {
        const { text, world, summary } = exportWorld(scene, 'vrml97');
        const slerp = world.bodies.find((b) => b.method === 'slerp')!;
        // Every written segment is short: the player's flip never happens.
        slerp.values.forEach((q, i) => {
          if (i > 0) expect(q.w * slerp.values[i - 1]!.w + q.x * slerp.values[i - 1]!.x + q.y * slerp.values[i - 1]!.y + q.z * slerp.values[i - 1]!.z).toBeGreaterThan(0.1);
        });
        const long = scene.keyframes.some((k, i) => i > 0 && k.q.w * scene.keyframes[i - 1]!.q.w + k.q.x * scene.keyframes[i - 1]!.q.x + k.q.y * scene.keyframes[i - 1]!.q.y + k.q.z * scene.keyframes[i - 1]!.q.z < 0);
        if (long) expect(summary).toMatch(/direct path: \d+ keys? (was|were) added/);
        // The imported keys, played the short way, follow the lab's direct path.
        const back = sceneOf(imported(text), { ...defaultScene(), slerpPath: 'shortest' });
        const t0 = scene.keyframes[0]!.time;
        for (let k = 0; k <= 40; k++) {
          const t = world.span * (k / 40);
          expect(angleBetween(orientationAt(back, 'slerp', t), orientationAt(scene, 'slerp', t0 + t))).toBeLessThan(1e-9);
        }
      }),
      { numRuns: 30 },
    );
  });

  it('bakes the Euler-angle body within 0.1° of the lab at every instant, every key time on its grid', () => {
    const scene = defaultScene();
    const { world } = exportWorld(scene, 'x3d-classic');
    const euler = world.bodies.find((b) => b.method === 'euler')!;
    for (const key of scene.keyframes) expect(euler.times).toContain(key.time);
    let worst = 0;
    for (let k = 0; k <= 4000; k++) {
      const t = (4 * k) / 4000;
      let i = 1;
      while (euler.times[i]! < t) i++;
      const u = (t - euler.times[i - 1]!) / (euler.times[i]! - euler.times[i - 1]!);
      const player = normalize(slerpShort(euler.values[i - 1]!, euler.values[i]!, u));
      worst = Math.max(worst, angleBetween(player, orientationAt(scene, 'euler', t)));
    }
    expect(worst * (180 / Math.PI)).toBeLessThan(0.1);
  });

  it('writes −q as the turn past 180° about the same axis, so the sign survives the round trip', () => {
    const q = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
    const [x, y, z, angle] = toVrmlRotation(quat(-q.w, -q.x, -q.y, -q.z));
    expect([x + 0, y + 0, z]).toEqual([0, 0, -1]);
    expect(angle).toBeCloseTo((3 * Math.PI) / 2, 12);
    expect(toVrmlRotation(quat(-1, 0, 0, 0))).toEqual([0, 0, 1, 2 * Math.PI]);
    expect(angleBetween(fromEuler([0, 0, 0], 'XYZ'), quat(1, 0, 0, 0))).toBe(0);
  });
});

function slerpShort(a: Quat, b: Quat, u: number): Quat {
  let d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  let bb = b;
  if (d < 0) {
    d = -d;
    bb = quat(-b.w, -b.x, -b.y, -b.z);
  }
  const th = Math.acos(Math.min(1, d));
  if (th < 1e-9) return a;
  const s = Math.sin(th);
  const ka = Math.sin((1 - u) * th) / s;
  const kb = Math.sin(u * th) / s;
  return quat(ka * a.w + kb * bb.w, ka * a.x + kb * bb.x, ka * a.y + kb * bb.y, ka * a.z + kb * bb.z);
}

describe('files players accept', () => {
  const spin = 'DEF Clock TimeSensor { cycleInterval 2 }\nDEF OI OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 0 0, 0 1 0 1.5707963267948966 ] }\nROUTE Clock.fraction_changed TO OI.set_fraction';

  it.each(['Scripting : 1', 'Scripting: 1', 'Scripting :1', 'Scripting:1', 'Scripting'])('reads COMPONENT %s', (component) => {
    const read = readTracks(`#X3D V3.3 utf8\nPROFILE Immersive\nCOMPONENT ${component}\n${spin}`);
    expect(read.ok).toBe(true);
  });

  it('refuses a COMPONENT level that is not a number, at its line', () => {
    expect(readTracks(`#X3D V3.3 utf8\nCOMPONENT Scripting : one\n${spin}`)).toMatchObject({ ok: false, line: 2, error: expect.stringMatching(/component level/) });
  });

  it('reads 0 0 0 0 (no axis, no angle) as the identity', () => {
    const keys = imported(spin).input.keyframes!;
    expect(keys[0]!.q).toEqual({ w: 1, x: 0, y: 0, z: 0 });
  });

  it('lists a malformed interpolator as skipped, with its line, and offers the others', () => {
    const text = `#VRML V2.0 utf8
DEF Broken OrientationInterpolator {
  key [ 0 0.25 0.5 0.75 1 ]
  keyValue [ 0 0 1 0, 0 0 1 1, 0 0 1 2 ]
}
${spin}`;
    const read = readTracks(text);
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks[0]).toMatchObject({ name: 'Broken', line: 2, unusable: expect.stringMatching(/^skipped, it cannot be read: line 4: key has 5 entries but keyValue has 3 values/) });
    expect(read.file.ignored.join(' ')).toMatch(/1 interpolator that cannot be read, skipped: Broken \(line 2; line 4: key has 5 entries/);
    const built = buildImport(read.file, defaultScene());
    expect(built).toMatchObject({ ok: true, report: { track: 1 } });
    expect(buildImport(read.file, defaultScene(), { track: 'Broken' })).toMatchObject({ ok: false, line: 2, error: expect.stringMatching(/^line 2: .*skipped/) });
  });

  it('says an interpolator inside a PROTO that is never instanced, at the prototype’s line', () => {
    const text = `#VRML V2.0 utf8
PROTO Spinner [ field SFTime cycle 1 ] {
  Group { children [
    DEF Inner OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] }
  ] }
}
`;
    expect(readTracks(text)).toMatchObject({
      ok: false, line: 2,
      error: 'line 2: the OrientationInterpolator on line 4 is inside PROTO Spinner, which this world declares but never instances; a player plays only instances',
    });
    const read = readTracks(`${text}${spin}`);
    if (!read.ok) throw new Error(read.error);
    expect(read.file.ignored.join(' ')).toMatch(/the OrientationInterpolator on line 4, inside PROTO Spinner \(line 2\), which is never instanced/);
  });

  it('expands an instanced PROTO and an X3D XML ProtoInstance: the interpolator inside is a track', () => {
    const text = `#VRML V2.0 utf8
PROTO Spinner [ field SFTime cycle 1 ] {
  Group { children [
    DEF Inner OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] }
  ] }
}
Spinner { }
`;
    const read = readTracks(text);
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks.map((t) => t.name)).toEqual(['Spinner@7.Inner']);
    const xml = `<X3D profile='Immersive' version='3.3'><Scene>
<ProtoDeclare name='Spinner'>
  <ProtoBody>
    <OrientationInterpolator DEF='Inner' key='0 1' keyValue='0 0 1 0, 0 0 1 1'/>
  </ProtoBody>
</ProtoDeclare>
<ProtoInstance DEF='S1' name='Spinner'/>
</Scene></X3D>`;
    const readXml = readTracks(xml);
    if (!readXml.ok) throw new Error(readXml.error);
    expect(readXml.file.tracks.map((t) => [t.name, t.line])).toEqual([['S1.Inner', 4]]);
    expect(readXml.file.tracks[0]!.label).toMatch(/in ProtoDeclare Spinner S1 \(the instance on line 7\)$/);
  });

  it('refuses an EXTERNPROTO clearly, at its line, when nothing else animates', () => {
    const text = '#VRML V2.0 utf8\n\nEXTERNPROTO Spinner [ ] "spinner.wrl#Spinner"\nSpinner { }\n';
    expect(readTracks(text)).toMatchObject({ ok: false, line: 3, error: expect.stringMatching(/^line 3: EXTERNPROTO Spinner is defined in another file, which the lab does not load/) });
  });
});
