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

  it('proto_route.wrl: the PROTO is expanded; its only interpolator is a PositionInterpolator, listed and not used', () => {
    const read = readTracks(fixture('xj3d/proto_route.wrl'));
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks.map((t) => [t.name, t.line, t.unusable !== null])).toEqual([['MoveyBox@33.Mover', 19, true]]);
    expect(read.file.tracks[0]!.label).toBe('PositionInterpolator MoveyBox@33.Mover (3 keys, TimeSensor Time, 5 s → Trans.set_translation) in PROTO MoveyBox (the instance on line 33)');
    expect(read.file.unused).toEqual(['PositionInterpolator MoveyBox@33.Mover (line 19): positions']);
    expect(buildImport(read.file, defaultScene())).toMatchObject({ ok: false, error: expect.stringMatching(/none of the 1 track is an orientation/) });
  });

  it('Rotor.x3d (the X3D specification’s rotor): the ProtoDeclare is expanded, its rate default 1 s reaches the TimeSensor by IS', () => {
    const read = readTracks(fixture('xj3d/Rotor.x3d'));
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks.map((t) => t.label)).toEqual(['OrientationInterpolator Rotor@44.I (5 keys, TimeSensor T, 1 s → F.set_rotation) in ProtoDeclare Rotor (the instance on line 44)']);
    const built = buildImport(read.file, defaultScene());
    if (!built.ok) throw new Error(built.error);
    expect(built.input.keyframes!.map((k) => k.time)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(built.report.notes).toContain('prototypes expanded as players expand them: Rotor');
    // F is a root Transform: turns about the file's y are turns about the lab's z.
    const scene = applySceneInput(built.input, defaultScene(), 0).scene;
    expect(angleBetween(orientationAt(scene, 'slerp', 0.375), fromAxisAngle(vec3(0, 0, 1), (1.57 + 3.14) / 2))).toBeLessThan(1e-9);
  });

  it('Chopper.x3d: its Rotor is an ExternProtoDeclare (another file), refused at its line', () => {
    expect(readTracks(fixture('xj3d/Chopper.x3d'))).toMatchObject({
      ok: false, line: 16, error: expect.stringMatching(/^line 16: ExternProtoDeclare Rotor is defined in another file, which the lab does not load/),
    });
  });

  it('NancyPrototypes.wrl (H-Anim 1.1 with Joint prototypes): interpolators routed to Joint instances reach the Transform inside by IS', () => {
    const read = readTracks(fixture('xj3d/NancyPrototypes.wrl'));
    if (!read.ok) throw new Error(read.error);
    const orientations = read.file.tracks.filter((t) => t.unusable === null);
    expect(orientations.length).toBe(68);
    const knee = read.file.tracks.find((t) => t.name === 'r_kneeRotInterp_BasicWalk')!;
    expect(knee.label).toMatch(/→ hanim_r_knee\.rotation\)$/);
    expect(read.file.notes).toEqual(['prototypes expanded as players expand them: Joint ×17, Segment ×16, Humanoid']);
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

describe('NancyPrototypes.wrl: a joint’s world orientation', () => {
  it('plays each parent joint by its interpolator on the same TimeSensor (stand, walk, run and jump all turn the same joints)', () => {
    const read = readTracks(fixture('xj3d/NancyPrototypes.wrl'));
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene(), { track: 'r_kneeRotInterp_BasicWalk', space: 'world', eulerFilter: true });
    if (!built.ok) throw new Error(built.error);
    expect(built.report.spaceText).toBe('world orientation: the parent chain composed (Humanoid.HumanoidTransform → hanim_HumanoidRoot.JointTransform → hanim_sacroiliac.JointTransform → hanim_r_hip.JointTransform → hanim_r_knee.JointTransform), in the lab\'s axes');
    const note = built.report.notes.find((n) => n.startsWith('world orientation'))!;
    expect(note).toMatch(/^world orientation: the animated parents \(hanim_HumanoidRoot\.JointTransform, hanim_sacroiliac\.JointTransform, hanim_r_hip\.JointTransform\) played at the same times as this one/);
    // Stand, walk, run and jump interpolators all turn the hip; the walk's (the same TimeSensor as the knee's) is played.
    expect(built.report.worstErrorDeg).toBeLessThanOrEqual(0.5);
    expect(built.report.notes.some((n) => n.startsWith('rotations re-expressed'))).toBe(false);
  });
});
