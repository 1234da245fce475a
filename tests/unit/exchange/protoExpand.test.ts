// Prototypes expanded as players expand them: IS connections, defaults and overrides, events
// through the interface, nested prototypes, DEF names per instance, and the limits.
import { describe, expect, it } from 'vitest';
import { angleBetween, conjugate, fromAxisAngle, multiply, slerp, vec3 } from '../../../src/math';
import { reexpress, Y_UP_FROM_LAB } from '../../../src/exchange/basis';
import { CUBIC_FIT_RAD } from '../../../src/exchange/gltfImport';
import { expandPrototypes, MAX_EXPANDED_NODES, MAX_PROTO_DEPTH } from '../../../src/exchange/protoExpand';
import { buildImport, readTracks, type ImportBuild } from '../../../src/exchange/trackImport';
import { parseClassic } from '../../../src/exchange/vrmlSyntax';
import { parseX3dXml } from '../../../src/exchange/x3dXml';
import { orientationAt } from '../../../src/model/sampling';
import { defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';

function read(text: string) {
  const result = readTracks(text);
  if (!result.ok) throw new Error(result.error);
  return result.file;
}

function built(text: string, track?: string): ImportBuild & { ok: true } {
  const b = buildImport(read(text), defaultScene(), track === undefined ? {} : { track });
  if (!b.ok) throw new Error(b.error);
  return b;
}

const SPINNER = `#VRML V2.0 utf8
PROTO Spinner [
  field SFTime rate 1
  field MFRotation turns [ 0 1 0 0, 0 1 0 1.5 ]
  field MFNode children [ ]
] {
  DEF F Transform { children IS children }
  DEF T TimeSensor { cycleInterval IS rate loop TRUE }
  DEF I OrientationInterpolator { key [ 0 1 ] keyValue IS turns }
  ROUTE T.fraction_changed TO I.set_fraction
  ROUTE I.value_changed TO F.set_rotation
}
DEF A Spinner { rate 4 children Shape { geometry Box { } } }
DEF B Spinner { turns [ 0 1 0 0, 0 1 0 -1 ] }
`;

describe('PROTO (classic encoding)', () => {
  it('gives each instance its own copy: the instance’s values where given, the defaults elsewhere, DEF names per instance', () => {
    const file = read(SPINNER);
    expect(file.tracks.map((t) => t.name)).toEqual(['A.I', 'B.I']);
    expect(file.tracks.map((t) => t.label)).toEqual([
      'OrientationInterpolator A.I (2 keys, TimeSensor T, 4 s → F.set_rotation) in PROTO Spinner A (the instance on line 13)',
      'OrientationInterpolator B.I (2 keys, TimeSensor T, 1 s → F.set_rotation) in PROTO Spinner B (the instance on line 14)',
    ]);
    const a = built(SPINNER, 'A.I');
    expect(a.input.keyframes!.map((k) => k.time)).toEqual([0, 4]);
    const b = built(SPINNER, 'B.I');
    expect(b.input.keyframes!.map((k) => k.time)).toEqual([0, 1]);
    // F is the instance's first node, at the top: turns about the file's y are the lab's z.
    const scene = applySceneInput(b.input, defaultScene(), 0).scene;
    expect(angleBetween(orientationAt(scene, 'slerp', 1), fromAxisAngle(vec3(0, 0, 1), -1))).toBeLessThan(1e-12);
    expect(a.report.notes).toContain('prototypes expanded as players expand them: Spinner ×2');
  });

  it('puts the first body node in the instance’s place: a parent Transform’s rotation turns it', () => {
    const text = SPINNER.replace('DEF A Spinner', 'Transform { rotation 1 0 0 1.5707963267948966 children DEF A Spinner').replace('Box { } } }', 'Box { } } } }');
    const a = built(text, 'A.I');
    expect(a.report.notes.join(' ')).toMatch(/re-expressed from the file's Y-up axes \(the parents of F\.set_rotation\)/);
    const plain = built(SPINNER, 'A.I');
    expect(angleBetween(a.input.keyframes![1]!.q as never, plain.input.keyframes![1]!.q as never)).toBeGreaterThan(1);
  });

  it('carries events through the interface: a ROUTE to an instance’s field reaches the body field connected to it', () => {
    const text = `#VRML V2.0 utf8
PROTO Joint [ exposedField SFRotation rotation 0 0 1 0 exposedField MFNode children [ ] ] {
  DEF JT Transform { rotation IS rotation children IS children }
}
DEF Arm Transform { rotation 0 0 1 1.5707963267948966 children [
  DEF Elbow Joint { }
] }
DEF Clock TimeSensor { cycleInterval 2 loop TRUE }
DEF Bend OrientationInterpolator { key [ 0 1 ] keyValue [ 1 0 0 0, 1 0 0 1 ] }
ROUTE Clock.fraction_changed TO Bend.set_fraction
ROUTE Bend.value_changed TO Elbow.set_rotation
`;
    const b = built(text);
    expect(b.report.label).toBe('OrientationInterpolator Bend (2 keys, TimeSensor Clock, 2 s → Elbow.rotation)');
    // Re-expressed through Arm's rotation (the Joint's Transform sits inside it): the turn about
    // the file's x, seen through 90° about its z, is a turn about the file's y, the lab's z.
    const q = b.input.keyframes![1]!.q!;
    expect(angleBetween(q as never, fromAxisAngle(vec3(0, 0, 1), 1))).toBeLessThan(1e-12);
  });

  it('expands prototypes inside prototypes, their IS connections reaching the outer interface', () => {
    const text = `#VRML V2.0 utf8
PROTO Outer [ field SFTime speed 3 field SFTime unused 9 ] {
  PROTO Inner [ field SFTime rate 1 eventOut SFRotation turned ] {
    DEF T TimeSensor { cycleInterval IS rate loop TRUE }
    DEF I OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] value_changed IS turned }
    ROUTE T.fraction_changed TO I.set_fraction
  }
  DEF F Transform { }
  DEF In Inner { rate IS speed }
  ROUTE In.turned TO F.set_rotation
}
DEF O1 Outer { }
DEF O2 Outer { speed 5 }
`;
    const file = read(text);
    expect(file.tracks.map((t) => t.name)).toEqual(['O1.In.I', 'O2.In.I']);
    expect(file.tracks.map((t) => t.label.replace(/ in PROTO.*/, ''))).toEqual([
      'OrientationInterpolator O1.In.I (2 keys, TimeSensor T, 3 s → F.set_rotation)',
      'OrientationInterpolator O2.In.I (2 keys, TimeSensor T, 5 s → F.set_rotation)',
    ]);
    expect(file.tracks[1]!.label).toMatch(/in PROTO Inner In \(the instance on line 9\), in PROTO Outer O2 \(the instance on line 13\)$/);
  });

  it('shares a USEd instance, and keeps a ROUTE to a DEF inside a prototype from outside unresolved (names are per instance)', () => {
    const text = `${SPINNER}Group { children USE A }
DEF Other TimeSensor { }
ROUTE Other.fraction_changed TO I.set_fraction
`;
    const file = read(text);
    expect(file.tracks.length).toBe(2);
    expect(file.ignored.join(' ')).toMatch(/the ROUTE on line 17, whose node I is not defined in this file/);
  });

  it('notes a Script that rewrites an interpolator’s keyValue while playing (players play the Script’s values)', () => {
    const text = `#VRML V2.0 utf8
DEF T TimeSensor { loop TRUE }
DEF S Script { eventOut MFRotation rotation url "javascript: function initialize() { }" }
DEF I OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] }
ROUTE T.fraction_changed TO I.set_fraction
ROUTE S.rotation TO I.set_keyValue
`;
    expect(built(text).report.notes).toContain('Script S sets the keyValue of OrientationInterpolator I while playing (ROUTE on line 6); the lab reads it as written');
  });

  it('refuses what players refuse, at the line: IS outside a body, IS naming no interface field, a prototype inside itself', () => {
    expect(readTracks('#VRML V2.0 utf8\nTransform { rotation IS r }\n')).toMatchObject({ ok: false, line: 2, error: expect.stringMatching(/belongs inside a PROTO's body/) });
    expect(readTracks('#VRML V2.0 utf8\nPROTO P [ field SFTime a 1 ] { TimeSensor { cycleInterval IS b } }\nP { }\n')).toMatchObject({
      ok: false, line: 2, error: expect.stringMatching(/cycleInterval IS b, but PROTO P has no field b/),
    });
    expect(readTracks('#VRML V2.0 utf8\nPROTO P [ ] { Group { children P { } } }\nP { }\n')).toMatchObject({
      ok: false, line: 2, error: expect.stringMatching(/PROTO P is instanced inside its own body \(line 2\); a prototype cannot contain itself/),
    });
    expect(readTracks('#VRML V2.0 utf8\nPROTO P [ field SFTime a 1 ] { Group { } }\nP { b 2 }\nDEF I OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] }\n')).toMatchObject({
      ok: true, file: { ignored: expect.arrayContaining(['instance fields not in their prototype\'s interface: b (line 3), which PROTO P does not declare']) },
    });
  });

  it('stops at the depth and size limits with a message at the instance’s line', () => {
    // P0 holds P1 holds … P40: deeper than the limit (declared innermost first, before use).
    let chain = '#VRML V2.0 utf8\nPROTO P40 [ ] { Group { } }\n';
    for (let i = 39; i >= 0; i--) chain += `PROTO P${i} [ ] { Group { children [ P${i + 1} { } ] } }\n`;
    chain += 'P0 { }\n';
    expect(readTracks(chain)).toMatchObject({ ok: false, error: expect.stringMatching(new RegExp(`nested more than ${MAX_PROTO_DEPTH} deep`)) });
    // Each level holds ten of the one below: 10⁶ nodes from a few lines.
    let wide = '#VRML V2.0 utf8\nPROTO L0 [ ] { Group { } }\n';
    for (let i = 1; i <= 6; i++) wide += `PROTO L${i} [ ] { Group { children [ ${Array.from({ length: 10 }, () => `L${i - 1} { }`).join(' ')} ] } }\n`;
    wide += 'L6 { }\n';
    expect(readTracks(wide)).toMatchObject({ ok: false, error: expect.stringMatching(new RegExp(`more than ${MAX_EXPANDED_NODES} nodes`)) });
  }, 60_000); // copies 50 000 nodes before it stops: well under a second alone, longer on a shared, loaded machine

  it('leaves an EXTERNPROTO’s instances unexpanded: refused at its line when nothing else animates, listed otherwise', () => {
    const text = '#VRML V2.0 utf8\nEXTERNPROTO Spinner [ field SFTime rate ] "spinner.wrl#Spinner"\nSpinner { rate 2 }\n';
    expect(readTracks(text)).toMatchObject({ ok: false, line: 2, error: expect.stringMatching(/^line 2: EXTERNPROTO Spinner is defined in another file, which the lab does not load/) });
    const file = read(`${text}DEF I OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] }\n`);
    expect(file.ignored).toContain('an instance of Spinner, an EXTERNPROTO defined in another file, which the lab does not load');
  });
});

describe('ProtoDeclare and ProtoInstance (XML encoding)', () => {
  const XML = `<X3D profile='Immersive' version='3.3'><Scene>
<ProtoDeclare name='Spinner'>
  <ProtoInterface>
    <field accessType='initializeOnly' name='rate' type='SFTime' value='1'/>
    <field accessType='initializeOnly' name='children' type='MFNode'/>
    <field accessType='inputOutput' name='turns' type='MFRotation' value='0 1 0 0, 0 1 0 1.5'/>
  </ProtoInterface>
  <ProtoBody>
    <Transform DEF='F'><IS><connect nodeField='children' protoField='children'/></IS></Transform>
    <TimeSensor DEF='T' loop='true'><IS><connect nodeField='cycleInterval' protoField='rate'/></IS></TimeSensor>
    <OrientationInterpolator DEF='I' key='0 1'><IS><connect nodeField='keyValue' protoField='turns'/></IS></OrientationInterpolator>
    <ROUTE fromNode='T' fromField='fraction_changed' toNode='I' toField='set_fraction'/>
    <ROUTE fromNode='I' fromField='value_changed' toNode='F' toField='set_rotation'/>
  </ProtoBody>
</ProtoDeclare>
<ProtoInstance DEF='A' name='Spinner'>
  <fieldValue name='rate' value='4'/>
  <fieldValue name='children'><Shape><Box/></Shape></fieldValue>
</ProtoInstance>
<Transform rotation='0 0 1 1.5707963267948966'>
  <ProtoInstance DEF='B' name='Spinner'><fieldValue name='turns' value='0 1 0 0, 0 1 0 -1'/></ProtoInstance>
</Transform>
</Scene></X3D>`;

  it('reads the interface, fieldValues and <IS><connect/></IS>, and expands each instance in its place', () => {
    const graph = expandPrototypes(parseX3dXml(XML));
    const file = read(XML);
    expect(file.tracks.map((t) => t.name)).toEqual(['A.I', 'B.I']);
    expect(built(XML, 'A.I').input.keyframes!.map((k) => k.time)).toEqual([0, 4]);
    const b = built(XML, 'B.I');
    expect(b.input.keyframes!.map((k) => k.time)).toEqual([0, 1]);
    // B's Transform F sits in a 90° turn about the file's z, which takes its y to the file's −x:
    // its −1 rad about y is +1 rad about the file's x, the lab's x.
    expect(angleBetween(b.input.keyframes![1]!.q as never, fromAxisAngle(vec3(1, 0, 0), 1))).toBeLessThan(1e-12);
    expect(graph.roots[0]!.type).toBe('Transform');
    expect(graph.roots[0]!.children[0]!.type).toBe('Shape');
  });

  it('expands the same world written in both encodings alike', () => {
    const classic = read(SPINNER);
    const xml = read(XML.replace(/<Transform rotation='0 0 1 1.5707963267948966'>\s*(<ProtoInstance DEF='B'[^]*?<\/ProtoInstance>)\s*<\/Transform>/, '$1'));
    const keys = (file: typeof classic, name: string) => {
      const b = buildImport(file, defaultScene(), { track: name });
      if (!b.ok) throw new Error(b.error);
      return b.input.keyframes!.map((k) => [k.time, k.q!.w, k.q!.x, k.q!.y, k.q!.z]);
    };
    for (const name of ['A.I', 'B.I']) expect(keys(xml, name)).toEqual(keys(classic, name));
  });

  it('parses without expanding when asked: the declaration keeps its body and connections', () => {
    const graph = parseClassic(SPINNER);
    const proto = graph.prototypes[0]!;
    expect(proto.fields.map((f) => [f.access, f.type, f.name])).toEqual([['field', 'SFTime', 'rate'], ['field', 'MFRotation', 'turns'], ['field', 'MFNode', 'children']]);
    expect(proto.body.map((n) => n.def)).toEqual(['F', 'T', 'I']);
    expect([...proto.body[1]!.is!]).toEqual([['cycleInterval', { protoField: 'rate', line: 8 }]]);
    expect(proto.routes.length).toBe(2);
    expect(graph.defs.has('I')).toBe(false);
  });
});

describe('a VRML/X3D Transform’s world orientation', () => {
  // Arm (rest 90° about z) turned about x by one interpolator over 2 s (looping), Elbow inside it
  // turned about y by another over 1 s: Elbow's world orientation is Arm's turn at the same time times its own.
  const WORLD = `#VRML V2.0 utf8
DEF Arm Transform { rotation 0 0 1 1.5707963267948966 children [
  DEF Elbow Transform { }
] }
DEF ArmClock TimeSensor { cycleInterval 2 loop TRUE }
DEF ElbowClock TimeSensor { cycleInterval 1 loop TRUE }
DEF ArmTurn OrientationInterpolator { key [ 0 0.5 1 ] keyValue [ 1 0 0 0, 1 0 0 1, 1 0 0 2 ] }
DEF ElbowTurn OrientationInterpolator { key [ 0 0.3 1 ] keyValue [ 0 1 0 0, 0 1 0 0.6, 0 1 0 1.8 ] }
ROUTE ArmClock.fraction_changed TO ArmTurn.set_fraction
ROUTE ElbowClock.fraction_changed TO ElbowTurn.set_fraction
ROUTE ArmTurn.value_changed TO Arm.set_rotation
ROUTE ElbowTurn.value_changed TO Elbow.set_rotation
`;
  it('composes the Transforms from the root, each turned by its interpolator at the same time, and plays within the reported error', () => {
    const file = read(WORLD);
    expect(file.tracks.map((t) => [t.name, t.chain.join(' → ')])).toEqual([['ArmTurn', 'Arm'], ['ElbowTurn', 'Arm → Elbow']]);
    const b = buildImport(file, defaultScene(), { track: 'ElbowTurn', space: 'world', toleranceDeg: 0.01, eulerFilter: true });
    if (!b.ok) throw new Error(b.error);
    expect(b.report.spaceText).toBe('world orientation: the parent chain composed (Arm → Elbow), in the lab\'s axes');
    expect(b.report.notes.join(' ')).toMatch(/the animated parents \(Arm\) played at the same times as this one \(the clocks taken to start together\)/);
    const player = (t: number) => {
      const arm = t <= 1 ? slerp(fromAxisAngle(vec3(1, 0, 0), 0), fromAxisAngle(vec3(1, 0, 0), 1), t) : fromAxisAngle(vec3(1, 0, 0), 1);
      const elbow = t <= 0.3 ? fromAxisAngle(vec3(0, 1, 0), 2 * t) : slerp(fromAxisAngle(vec3(0, 1, 0), 0.6), fromAxisAngle(vec3(0, 1, 0), 1.8), (t - 0.3) / 0.7);
      return reexpress(multiply(arm, elbow), conjugate(Y_UP_FROM_LAB));
    };
    const scene = applySceneInput(b.input, defaultScene(), 0).scene;
    let worst = 0;
    for (let i = 0; i <= 200; i++) worst = Math.max(worst, angleBetween(orientationAt(scene, 'slerp', i / 200), player(i / 200)));
    // The reported figure is measured at the samples and 4 points between each pair: here within 1e-7 rad of the worst anywhere.
    expect(worst).toBeLessThanOrEqual((b.report.worstErrorDeg * Math.PI) / 180 + CUBIC_FIT_RAD);
    expect(b.report.worstErrorDeg).toBeLessThanOrEqual(0.01);
    // The parent's rest turn (90° about z) is replaced by its interpolator, as players do.
    const local = buildImport(file, defaultScene(), { track: 'ElbowTurn' });
    if (!local.ok) throw new Error(local.error);
    expect(angleBetween(local.input.keyframes!.at(-1)!.q as never, b.input.keyframes!.at(-1)!.q as never)).toBeGreaterThan(0.5);
  });

  it('plays a parent turned by several interpolators by the one on the same TimeSensor', () => {
    const text = WORLD
      .replace('DEF ArmTurn', 'DEF Hold TimeSensor { cycleInterval 5 loop TRUE }\nDEF ArmHold OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 3, 0 0 1 3 ] }\nROUTE Hold.fraction_changed TO ArmHold.set_fraction\nROUTE ArmHold.value_changed TO Arm.set_rotation\nDEF ArmTurn')
      .replace('ROUTE ArmClock.fraction_changed TO ArmTurn.set_fraction', 'ROUTE ElbowClock.fraction_changed TO ArmTurn.set_fraction');
    const b = buildImport(read(text), defaultScene(), { track: 'ElbowTurn', space: 'world' });
    if (!b.ok) throw new Error(b.error);
    // ArmTurn now runs on the elbow's 1 s clock: at 1 s it has turned 2 rad about x.
    const expected = reexpress(multiply(fromAxisAngle(vec3(1, 0, 0), 2), fromAxisAngle(vec3(0, 1, 0), 1.8)), conjugate(Y_UP_FROM_LAB));
    expect(angleBetween(b.input.keyframes!.at(-1)!.q as never, expected)).toBeLessThan(1e-9);
  });
});
