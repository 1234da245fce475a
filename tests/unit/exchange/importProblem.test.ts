// A failed import: English in the result (window.gimbalLab.importText), the page's language in the panel.
import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { importErrorText } from '../../../src/exchange/importProblem';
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
