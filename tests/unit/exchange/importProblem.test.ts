// A failed import: English in the result (window.gimbalLab.importText), the page's language in the panel.
import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { importErrorText } from '../../../src/exchange/importProblem';
import { readFiles, readTracks } from '../../../src/exchange/trackImport';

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
