import { describe, expect, it } from 'vitest';
import { looksLikeXml, parseX3dXml } from '../../../src/exchange/x3dXml';
import { ParseError } from '../../../src/exchange/sceneGraph';

const WORLD = `<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "x3d-3.3.dtd" [ <!ENTITY boom "boom boom"> ]>
<X3D profile='Interchange' version='3.3'>
  <head><meta name='title' content='a &amp; b'/><unit category='angle' name='degree' conversionFactor='0.017453292519943295'/></head>
  <Scene>
    <!-- a comment with <Transform> inside -->
    <TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
    <Transform DEF='Body' rotation='0 1 0 90'>
      <Shape><Box size='1 1 1'/></Shape>
    </Transform>
    <OrientationInterpolator DEF='OI' key='0 0.5
      1' keyValue='0 1 0 0, 0 1 0 90, 0 1 0 180'/>
    <ROUTE fromNode='Clock' fromField='fraction_changed' toNode='OI' toField='set_fraction'/>
    <Script DEF='S'><field name='x' type='SFFloat' accessType='initializeOnly' value='1'/><![CDATA[ecmascript: function f() { return 1 < 2; }]]></Script>
    <ProtoDeclare name='Robot'><ProtoBody><Group/></ProtoBody></ProtoDeclare>
    <ProtoInstance name='Robot'/>
  </Scene>
</X3D>`;

function failure(text: string): ParseError {
  try {
    parseX3dXml(text);
  } catch (error) {
    if (error instanceof ParseError) return error;
    throw error;
  }
  throw new Error('expected a parse error');
}

describe('parseX3dXml', () => {
  it('reads elements as nodes, attributes as fields with their lines, ROUTEs and the angle unit', () => {
    const graph = parseX3dXml(WORLD);
    expect(graph.encoding).toBe('X3D XML');
    expect(graph.angleUnit).toBeCloseTo(Math.PI / 180, 15);
    expect(graph.roots.map((n) => n.type)).toEqual(['TimeSensor', 'Transform', 'OrientationInterpolator', 'Script', 'Robot']);
    const key = graph.defs.get('OI')!.fields.get('key')!;
    expect(key.atoms.map((a) => [a.text, a.line])).toEqual([['0', 11], ['0.5', 11], ['1', 12]]);
    expect(graph.routes[0]).toEqual({ fromNode: 'Clock', fromField: 'fraction_changed', toNode: 'OI', toField: 'set_fraction', line: 13 });
    expect(graph.skipped).toEqual([]);
    expect(graph.prototypes.map((p) => [p.keyword, p.name, p.line, p.body.map((n) => n.type)])).toEqual([['ProtoDeclare', 'Robot', 15, ['Group']]]);
  });

  it('tells XML from the classic encoding by its first character', () => {
    expect(looksLikeXml(WORLD)).toBe(true);
    expect(looksLikeXml('\uFEFF  <X3D>')).toBe(true);
    expect(looksLikeXml('#X3D V3.3 utf8')).toBe(false);
  });

  const errors: [string, string, number, RegExp][] = [
    ['another root element', '<svg/>', 1, /expected an <X3D> root element, got <svg>/],
    ['no Scene', "<X3D>\n<head/>\n</X3D>", 1, /has no <Scene>/],
    ['a mismatched end tag', '<X3D><Scene>\n<Group>\n</Transform></Scene></X3D>', 3, /<\/Transform> closes <Group> opened on line 2/],
    ['an unclosed element', '<X3D><Scene>\n<Group>\n', 2, /never closed/],
    ['an unquoted attribute', "<X3D><Scene><Group bboxSize=1/></Scene></X3D>", 1, /expected a quoted value/],
    ['a custom entity (never expanded)', "<X3D><Scene>\n<WorldInfo title='&boom;'/></Scene></X3D>", 2, /unknown entity “&boom;”/],
    ['a bare ampersand', "<X3D><Scene>\n<WorldInfo title='a & b'/></Scene></X3D>", 2, /bare “&”/],
    ['a ROUTE without its nodes', "<X3D><Scene>\n<ROUTE fromField='a' toNode='B' toField='c'/></Scene></X3D>", 2, /needs a fromNode attribute/],
    ['a USE before its DEF', "<X3D><Scene>\n<Group USE='G'/></Scene></X3D>", 2, /USE='G' names no node/],
    ['too deep a nesting', `<X3D><Scene>${'<Group>'.repeat(300)}`, 1, /nested more than 200 deep/],
  ];
  it.each(errors)('names the line for %s', (_what, text, line, message) => {
    const error = failure(text);
    expect(error.message).toMatch(message);
    expect(error.line).toBe(line);
  });
});
