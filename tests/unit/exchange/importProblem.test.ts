// A failed import: English in the result (window.gimbalLab.importText), the page's language in the panel.
import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { importErrorText } from '../../../src/text/importProblem';
import { buildImport, readFiles, readTracks } from '../../../src/exchange/trackImport';
import { describeImport } from '../../../src/exchange/importReport';

afterEach(() => setLocale('en'));

describe('import problems', () => {
  it('keep the English error and say it in Spanish', () => {
    setLocale('es');
    const none = readTracks('#VRML V2.0 utf8\nTransform {}\n');
    expect(none).toMatchObject({ ok: false, error: 'line 3: expected an OrientationInterpolator or PositionInterpolator node, but found none' });
    if (none.ok) return;
    expect(importErrorText(none)).toBe('línea 3: se esperaba un nodo OrientationInterpolator o PositionInterpolator, pero no hay ninguno');
    const buffers = readFiles([{ name: 'a.bin', bytes: new Uint8Array(1) }]);
    if (buffers.ok) throw new Error('read');
    expect(importErrorText(buffers)).toBe('solo se dieron búferes o imágenes (a.bin); dé el .gltf con ellos');
    const broken = readTracks('#VRML V2.0 utf8\nOrientationInterpolator { key [ 0 TRUE ] }');
    if (broken.ok) throw new Error('read');
    expect(importErrorText(broken)).toMatch(/^línea 2: /);
  });
});

describe('a parser\'s own problem', () => {
  /** The English error for the API and the Spanish words beside the text, for one input. */
  function both(data: string | Uint8Array): [string, string] {
    const result = readTracks(data);
    if (result.ok) throw new Error('read');
    setLocale('es');
    const spanish = importErrorText(result);
    setLocale('en');
    return [result.error, spanish];
  }

  it('is a code with values, said in Spanish inside the frame, the file\'s own tokens as written', () => {
    expect(both('HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n')).toEqual(['line 4: OFFSET takes three numbers', 'línea 4: OFFSET lleva tres números']);
    // What the VRML parser expected is a problem of its own, inside the one it throws.
    expect(both('#VRML V2.0 utf8\nDEF "OI" Transform {}\n')).toEqual(['line 2: expected a name after DEF, got “OI”', 'línea 2: se esperaba un nombre después de DEF, pero hay “OI”']);
    expect(both('#VRML V2.0 utf8\nDEF OI OrientationInterpolator { key [ 0 0.5 0.25 ] keyValue [ 0 0 1 0, 0 0 1 1, 0 0 1 2 ] }\n')).toEqual([
      'line 2: keys must increase: key 3 (0.25) is not after key 2 (0.5)',
      'línea 2: las claves deben crecer: la clave 3 (0.25) no es posterior a la clave 2 (0.5)',
    ]);
    expect(both('<X3D><Scene><Transform></Scene></X3D>')).toEqual(['line 1: </Scene> closes <Transform> opened on line 1', 'línea 1: </Scene> cierra <Transform>, abierto en la línea 1']);
    // A glTF's place is its JSON path (or a glb's byte), kept as the file names it.
    expect(both('{"asset":{"version":"1.0"}}')).toEqual(['asset.version: this is glTF 1.0; only glTF 2 is read', 'asset.version: esto es glTF 1.0; solo se lee glTF 2']);
  });
});

describe('an import report in Spanish', () => {
  it('names the track, the keys and the choices in Spanish, numbers with a decimal comma', () => {
    setLocale('es');
    const read = readTracks('#VRML V2.0 utf8\nDEF Turn OrientationInterpolator { key [ 0 0.5 1 ] keyValue [ 0 0 1 0, 0 0 1 1.5, 0 0 1 3 ] }\n');
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks[0]!.label).toBe('OrientationInterpolator Turn (3 claves, sin TimeSensor: 1 s)');
    const built = buildImport(read.file, { order: 'XYZ', frame: 'intrinsic' });
    if (!built.ok) throw new Error(built.error);
    expect(built.summary).toBe('Se importó OrientationInterpolator Turn de VRML97: 3 claves, en 1 s');
    const lines = describeImport(built.report);
    expect(lines.map(([term]) => term)).toEqual(expect.arrayContaining(['Leído', 'Tiempos', 'Claves', 'Ángulos de Euler', 'Cerca del bloqueo', 'Saltos de ángulo']));
    expect(lines.find(([term]) => term === 'Ángulos de Euler')![1]).toMatch(/^XYZ intrínseco, el de la escena que estaba abierta: .*; bloqueo de cardán cuando el ángulo central vale ±90°$/);
    expect(lines.find(([term]) => term === 'Claves')![1]).toBe('los 3, como en el archivo (las pistas de 32 claves o menos no se reducen)');
  });
});
