// Files written outside this project (tests/fixtures/README.md says where each comes from and
// its licence), imported as players play them.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { angleBetween, fromAxisAngle, vec3 } from '../../../src/math';
import { buildImport, readFiles, readTracks, type NamedFile } from '../../../src/exchange/trackImport';
import { orientationAt } from '../../../src/model/sampling';
import { defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';

const fixture = (path: string) => new Uint8Array(readFileSync(new URL(`../../fixtures/${path}`, import.meta.url)));
const named = (path: string): NamedFile => ({ name: path.slice(path.lastIndexOf('/') + 1), bytes: fixture(path) });
const TRIANGLE = 'gltf-sample-assets/AnimatedTriangle/';

describe('Xj3D test worlds', () => {
  it('time_trigger.x3dv: a full turn about y in four quarter turns over the 10 s TimeSensor', () => {
    const read = readTracks(fixture('xj3d/time_trigger.x3dv'));
    if (!read.ok) throw new Error(read.error);
    expect(read.file.format).toBe('X3D classic');
    expect(read.file.ignored.join(' ')).toMatch(/TouchSensor/);
    expect(read.file.ignored.join(' ')).toMatch(/TimeTrigger/);
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    expect(built.input.keyframes!.map((k) => k.time)).toEqual([0, 2.5, 5, 7.5, 10]);
    const scene = applySceneInput(built.input, defaultScene(), 0).scene;
    // Y-up's y is the lab's z; a player slerps 1.571 → 3.142 rad about it the short way.
    const angles = [0, 1.571, 3.142, 4.712, 6.2831];
    for (const t of [1.25, 3.75, 6.25, 8.75]) {
      const i = Math.floor(t / 2.5);
      const angle = (angles[i]! + angles[i + 1]!) / 2;
      expect(angleBetween(orientationAt(scene, 'slerp', t), fromAxisAngle(vec3(0, 0, 1), angle))).toBeLessThan(1e-9);
    }
  });

  it('proto_route.wrl: its only interpolator is inside a PROTO, said at the prototype’s line', () => {
    expect(readTracks(fixture('xj3d/proto_route.wrl'))).toMatchObject({
      ok: false, line: 3,
      error: 'line 3: the PositionInterpolator on line 19 is inside PROTO MoveyBox, a prototype the lab does not expand; only interpolators outside prototypes are read',
    });
  });
});

describe('glTF Sample Assets: AnimatedTriangle, a .gltf with separate .bin files', () => {
  const files = ['AnimatedTriangle.gltf', 'AnimatedTriangle_geometry.bin', 'AnimatedTriangle_animation.bin'].map((f) => named(TRIANGLE + f));

  it('reads with its .bin files given together, and turns a full 360° about z as players do', () => {
    const read = readFiles(files);
    if (!read.ok) throw new Error(read.error);
    expect(read.name).toBe('AnimatedTriangle.gltf');
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    expect(built.input.keyframes!.map((k) => k.time)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    const scene = applySceneInput(built.input, defaultScene(), 0).scene;
    // glTF's z is Y-up's z, the lab's −y. The last segment (a·b = −0.707) goes on round, the short way.
    for (const t of [0.125, 0.375, 0.625, 0.875]) {
      expect(angleBetween(orientationAt(scene, 'slerp', t), fromAxisAngle(vec3(0, -1, 0), 2 * Math.PI * t))).toBeLessThan(1e-6);
    }
  });

  it('names the missing .bin when it is not given', () => {
    const read = readFiles(files.slice(0, 2));
    expect(read).toMatchObject({ ok: false, error: expect.stringMatching(/^buffers\[1\]\.uri: the buffer is in another file, “AnimatedTriangle_animation\.bin”, which was not given: pick or drop it together with the \.gltf .*“AnimatedTriangle_geometry\.bin”/) });
  });

  it('refuses two models at once, or buffers without their model', () => {
    expect(readFiles([...files, named('xj3d/time_trigger.x3dv')])).toMatchObject({ ok: false, error: expect.stringMatching(/^2 models were given/) });
    expect(readFiles(files.slice(1))).toMatchObject({ ok: false, error: expect.stringMatching(/^only buffers or images were given/) });
  });

  it('matches a buffer URI by its file name when it names a folder or escapes characters', () => {
    const text = new TextDecoder().decode(files[0]!.bytes).replace('"AnimatedTriangle_animation.bin"', '"./buffers/AnimatedTriangle%5Fanimation.bin"');
    const read = readFiles([{ name: 'a.gltf', bytes: new TextEncoder().encode(text) }, files[2]!]);
    expect(read.ok).toBe(true);
  });
});
