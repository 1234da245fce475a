import { describe, expect, it } from 'vitest';
import { parseClassic } from '../../../src/exchange/vrmlSyntax';
import { ParseError } from '../../../src/exchange/sceneGraph';

function failure(text: string): ParseError {
  try {
    parseClassic(text);
  } catch (error) {
    if (error instanceof ParseError) return error;
    throw error;
  }
  throw new Error('expected a parse error');
}

describe('parseClassic', () => {
  it('reads nodes, DEF names, nested children, ROUTEs and the header statements of X3D', () => {
    const graph = parseClassic(`#X3D V3.3 utf8
PROFILE Interchange
COMPONENT Interpolation:1
META "title" "a world"
UNIT angle degree 0.017453292519943295
DEF Clock TimeSensor { cycleInterval 4 loop TRUE }
Transform { translation 1 2 3 children [
  DEF Body Transform { children [ Shape { geometry Box { size 1 1 1 } } ] }
] }
ROUTE Clock.fraction_changed TO OI.set_fraction
EXPORT Body AS Plane`);
    expect(graph.encoding).toBe('X3D classic');
    expect(graph.angleUnit).toBeCloseTo(Math.PI / 180, 15);
    expect(graph.roots.map((n) => n.type)).toEqual(['TimeSensor', 'Transform']);
    expect(graph.defs.get('Body')!.children[0]!.type).toBe('Shape');
    expect(graph.routes).toEqual([{ fromNode: 'Clock', fromField: 'fraction_changed', toNode: 'OI', toField: 'set_fraction', line: 10 }]);
    expect(graph.defs.get('Clock')!.fields.get('cycleInterval')!.atoms.map((a) => a.text)).toEqual(['4']);
  });

  it('walks past unknown nodes and Script fields, and reads PROTO and EXTERNPROTO declarations', () => {
    const graph = parseClassic(`#VRML V2.0 utf8
PROTO Robot [ field SFFloat speed 1 ] { Transform { children [ ] } }
EXTERNPROTO Light2 [ ] "light.wrl#Light2"
Robot { speed 2 }
DEF S Script { field SFNode n NULL eventIn SFFloat set_x url "javascript: function set_x(v) { }" }
Anchor { url [ "a.wrl" "b.wrl" ] children [ USE S ] }`);
    expect(graph.encoding).toBe('VRML97');
    expect(graph.skipped).toEqual([]);
    expect(graph.prototypes.map((p) => [p.keyword, p.name, p.line, p.external, p.fields.map((f) => f.name), p.body.map((n) => n.type)]))
      .toEqual([['PROTO', 'Robot', 2, false, ['speed'], ['Transform']], ['EXTERNPROTO', 'Light2', 3, true, [], []]]);
    expect(graph.roots.map((n) => n.type)).toEqual(['Robot', 'Script', 'Anchor']);
    expect(graph.roots[2]!.children[0]).toBe(graph.defs.get('S'));
  });

  it('reads ROUTEs inside node bodies and MF lists, as VRML97 allows', () => {
    const graph = parseClassic('Group { children [ DEF A TimeSensor { } ROUTE A.isActive TO B.on ] ROUTE A.x TO B.y }');
    expect(graph.routes.map((r) => r.fromField)).toEqual(['isActive', 'x']);
  });

  const errors: [string, string, number, RegExp][] = [
    ['VRML 1.0', '#VRML V1.0 ascii\nSeparator { }', 1, /VRML 1\.0, a different language/],
    ['DEF without a name', 'DEF { }', 1, /expected a name after DEF/],
    ['a missing opening brace', 'OrientationInterpolator key [ 0 1 ]', 1, /expected a node.*got “OrientationInterpolator”/],
    ['an unclosed list', 'OrientationInterpolator {\n key [ 0 1\n', 3, /to close key, but the text ends/],
    ['an unclosed node', 'Transform {\n translation 0 0 0\n', 3, /to close Transform, but the text ends/],
    ['a repeated field', 'Transform {\n scale 1 1 1\n scale 2 2 2\n}', 3, /scale is given twice/],
    ['a ROUTE without TO', 'ROUTE A.b B.c', 1, /expected TO/],
    ['a ROUTE end without a field', 'ROUTE A TO B.c', 1, /a node and its output after ROUTE/],
    ['a USE before its DEF', 'Group { children [ USE Body ] }', 1, /USE Body names no node/],
    ['a stray character', 'Transform { translation 1.5.5 0 0 }', 1, /expected a number or a name, got “1\.5\.5”/],
    ['an unclosed string', 'WorldInfo { title "never\n', 1, /never closed/],
    ['an unclosed PROTO', 'PROTO P [ ] {\n Group { }\n', 1, /never closed with “\}”/],
    ['too deep a nesting', `${'Group { children [ '.repeat(150)}`, 1, /nested more than 200 deep/],
  ];
  it.each(errors)('names the line and what was expected for %s', (_what, text, line, message) => {
    const error = failure(text);
    expect(error.line).toBe(line);
    expect(error.message).toMatch(message);
  });
});
