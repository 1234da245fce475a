import { describe, expect, it } from 'vitest';
import { angleBetween, conjugate, fromAxisAngle, multiply, normalize, quat, slerp, vec3, type Quat } from '../../../src/math';
import { orientationAt } from '../../../src/model/sampling';
import { applySceneInput } from '../../../src/model/sceneInput';
import { CUBIC_FIT_RAD, readGltfAnimations } from '../../../src/exchange/gltfImport';
import { buildImport, readTracks } from '../../../src/exchange/trackImport';
import { Y_UP_FROM_LAB, reexpress } from '../../../src/exchange/basis';
import { defaultScene } from '../../../src/model/scene';
import { writeGlb, writeGltfJson, type GltfSpec } from './fixtures';

const xyzw = (q: Quat) => [q.x, q.y, q.z, q.w];
const aboutY = (deg: number) => fromAxisAngle(vec3(0, 1, 0), (deg * Math.PI) / 180);

/** A node turning about glTF's y (up) through 0°, 90°, 180° at 0, 1, 2 s. */
const SPEC: GltfSpec = {
  nodes: [{ name: 'Root', children: [1] }, { name: 'Plane' }],
  channels: [
    { node: 1, times: [0, 1, 2], values: [0, 90, 180].flatMap((d) => xyzw(aboutY(d))) },
    { node: 0, times: [0, 1], values: [0, 0, 0, 1, 0, 0], path: 'translation' },
  ],
  animationName: 'Turn',
};

describe('reading glTF animations', () => {
  it('reads a LINEAR rotation channel of a .glb, re-expressed from Y-up in the lab’s Z-up axes', () => {
    const { tracks, ignored, unused } = readGltfAnimations(writeGlb(SPEC));
    expect(tracks).toHaveLength(1);
    const [track] = tracks;
    expect(track).toMatchObject({ nodeName: 'Plane', animationName: 'Turn', interpolation: 'LINEAR', keyCount: 3, times: [0, 1, 2], reexpressed: true });
    // glTF's up (y) is the lab's z.
    expect(angleBetween(track!.values[1]!, fromAxisAngle(vec3(0, 0, 1), Math.PI / 2))).toBeLessThan(1e-6);
    expect(ignored).toEqual([]);
    expect(unused).toEqual(['1 translation channel (positions, root motion)']);
  });

  it('reads the same from a .gltf with its buffer embedded', () => {
    const a = readGltfAnimations(writeGltfJson(SPEC)).tracks[0]!;
    const b = readGltfAnimations(writeGlb(SPEC)).tracks[0]!;
    a.values.forEach((q, i) => expect(angleBetween(q, b.values[i]!)).toBe(0));
  });

  it('keeps the rotations of a node under the lab’s own “Z-up to Y-up” root as they are', () => {
    const labQ = normalize(quat(0.3, 0.5, -0.2, 0.7));
    const spec: GltfSpec = {
      nodes: [{ name: 'Z-up to Y-up', children: [1], rotation: xyzw(Y_UP_FROM_LAB) as [number, number, number, number] }, { name: 'SLERP' }],
      channels: [{ node: 1, times: [0, 1], values: [...xyzw(labQ), ...xyzw(labQ)] }],
    };
    const track = readGltfAnimations(writeGlb(spec)).tracks[0]!;
    expect(track.reexpressed).toBe(false);
    expect(angleBetween(track.values[0]!, labQ)).toBeLessThan(1e-6);
  });

  it('holds each STEP value until just before the next key', () => {
    const spec: GltfSpec = { nodes: [{}], channels: [{ node: 0, times: [0, 1, 2], values: [0, 90, 180].flatMap((d) => xyzw(aboutY(d))), interpolation: 'STEP' }] };
    const track = readGltfAnimations(writeGlb(spec)).tracks[0]!;
    expect(track.times).toEqual([0, 0.999, 1, 1.999, 2]);
    expect(angleBetween(track.values[1]!, track.values[0]!)).toBe(0);
    expect(angleBetween(track.values[2]!, track.values[1]!)).toBeGreaterThan(1.5);
  });

  it('samples a CUBICSPLINE by the spec’s Hermite formula (in-tangent, value, out-tangent per key), as finely as it needs', () => {
    const a = aboutY(0);
    const b = aboutY(90);
    // Tangents of the slerp's chord (b − a per second): the cubic then follows the straight chord, normalised.
    const t = [b.x - a.x, b.y - a.y, b.z - a.z, b.w - a.w];
    const spec: GltfSpec = { nodes: [{}], channels: [{ node: 0, times: [0, 1], values: [...t, ...xyzw(a), ...t, ...t, ...xyzw(b), ...t], interpolation: 'CUBICSPLINE' }] };
    const track = readGltfAnimations(writeGlb(spec)).tracks[0]!;
    expect(track.times.length).toBeGreaterThan(2);
    // Every sample, and the curve between samples, is the chord a + s(b − a) normalised: NLERP.
    const nlerp = (s: number) => reexpress(normalize(quat(a.w + s * (b.w - a.w), a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.z + s * (b.z - a.z))), conjugate(Y_UP_FROM_LAB));
    track.times.forEach((s, i) => expect(angleBetween(track.values[i]!, nlerp(s))).toBeLessThan(1e-6));
    for (let k = 0; k <= 100; k++) expect(angleBetween(track.curve!(k / 100), nlerp(k / 100))).toBeLessThan(1e-6);
    // Slerp between neighbouring samples stays within CUBIC_FIT_RAD of the cubic.
    let worst = 0;
    for (let i = 1; i < track.times.length; i++) {
      for (let p = 1; p < 8; p++) {
        const u = p / 8;
        const time = track.times[i - 1]! + u * (track.times[i]! - track.times[i - 1]!);
        worst = Math.max(worst, angleBetween(slerp(track.values[i - 1]!, track.values[i]!, u), nlerp(time)));
      }
    }
    expect(worst).toBeLessThan(2 * CUBIC_FIT_RAD);
  });

  it('measures a CUBICSPLINE import’s worst error against the continuous cubic, not its samples', () => {
    // Keys 0°, 90°, 20° about y with large tangents: the cubic bulges between keys.
    const keys = [0, 90, 20].map(aboutY);
    const tangent = [0, 3, 0, 0];
    const values = keys.flatMap((q) => [...tangent, ...xyzw(q), ...tangent]);
    const spec: GltfSpec = { nodes: [{}], channels: [{ node: 0, times: [0, 1, 2], values, interpolation: 'CUBICSPLINE' }] };
    const read = readTracks(writeGlb(spec));
    if (!read.ok) throw new Error(read.error);
    const hermite = (time: number): Quat => {
      // An independent evaluation of glTF 2.0's formula, for the check.
      const k = Math.min(1, Math.floor(time));
      const s = time - k;
      const h = [2 * s ** 3 - 3 * s ** 2 + 1, s ** 3 - 2 * s ** 2 + s, -2 * s ** 3 + 3 * s ** 2, s ** 3 - s ** 2];
      const v0 = xyzw(keys[k]!), v1 = xyzw(keys[k + 1]!);
      const c = [0, 1, 2, 3].map((i) => h[0]! * v0[i]! + h[1]! * tangent[i]! + h[2]! * v1[i]! + h[3]! * tangent[i]!);
      return reexpress(normalize(quat(c[3]!, c[0]!, c[1]!, c[2]!)), conjugate(Y_UP_FROM_LAB));
    };
    for (const toleranceDeg of [0.05, 0.5, 5]) {
      const built = buildImport(read.file, defaultScene(), { toleranceDeg });
      if (!built.ok) throw new Error(built.error);
      const keysIn = built.input.keyframes!;
      const kq = keysIn.map((k) => quat(k.q!.w, k.q!.x, k.q!.y, k.q!.z));
      let worst = 0;
      for (let j = 0; j <= 4000; j++) {
        const time = (2 * j) / 4000;
        let i = 1;
        while (i < keysIn.length - 1 && keysIn[i]!.time < time) i++;
        const u = (time - keysIn[i - 1]!.time) / (keysIn[i]!.time - keysIn[i - 1]!.time);
        worst = Math.max(worst, angleBetween(slerp(kq[i - 1]!, kq[i]!, u), hermite(time)));
      }
      const worstDeg = (worst * 180) / Math.PI;
      // The report's figure is the continuous curve's (SLERP and Euler playback), within the tolerance.
      expect(built.report.worstErrorDeg).toBeGreaterThanOrEqual(worstDeg - 1e-4);
      expect(built.report.worstErrorDeg).toBeLessThanOrEqual(toleranceDeg * 1.0001);
    }
  });

  const errors: [string, () => Uint8Array | string, RegExp][] = [
    ['a truncated glb', () => writeGlb(SPEC).subarray(0, 40), /^byte 8: the header says the file is \d+ bytes, but it is 40/],
    ['a glb of version 1', () => { const b = writeGlb(SPEC); new DataView(b.buffer).setUint32(4, 1, true); return b; }, /^byte 4: this glb is version 1/],
    ['JSON that does not parse', () => '{\n  "asset": { "version": "2.0" },\n  "nodes": [ }\n', /^line 3: the JSON could not be read/],
    ['glTF 1', () => JSON.stringify({ asset: { version: '1.0' } }), /^asset\.version: this is glTF 1\.0/],
    ['a sampler pointing nowhere', () => { const j = JSON.parse(writeGltfJson(SPEC)); j.animations[0].samplers[0].output = 99; return JSON.stringify(j); }, /^animations\[0\]\.samplers\[0\]\.output: accessors\[99\] does not exist/],
    ['times that go back', () => writeGlb({ nodes: [{}], channels: [{ node: 0, times: [0, 2, 1], values: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1] }] }), /^animations\[0\]\.samplers\[0\]\.input: times must increase: time 2/],
    ['an accessor past its view', () => { const j = JSON.parse(writeGltfJson(SPEC)); j.accessors[1].count = 1000; return JSON.stringify(j); }, /^accessors\[1\]: 1000 elements from byte 0 do not fit/],
    ['an external buffer', () => { const j = JSON.parse(writeGltfJson(SPEC)); j.buffers[0].uri = 'anim.bin'; return JSON.stringify(j); }, /^buffers\[0\]\.uri: the buffer is in another file, “anim\.bin”, which was not given: pick or drop it together with the \.gltf/],
    ['a node hierarchy with a loop', () => { const j = JSON.parse(writeGltfJson(SPEC)); j.nodes[1].children = [0]; return JSON.stringify(j); }, /the node hierarchy loops/],
  ];
  it.each(errors)('names the byte offset or JSON path for %s, and imports nothing', (_what, make, message) => {
    const read = readTracks(make());
    expect(read.ok).toBe(false);
    if (!read.ok) expect(read.error).toMatch(message);
  });

  it('imports a long glTF track through keyframe reduction, with the worst error reported', () => {
    // 10 s at 60 Hz, a wobbling turn: 601 keys.
    const times = Array.from({ length: 601 }, (_, i) => i / 60);
    const values = times.flatMap((t) => xyzw(normalize(slerp(aboutY(0), fromAxisAngle(vec3(1, 0.3, 0), 2.5), 0.5 + 0.5 * Math.sin(t)))));
    const read = readTracks(writeGlb({ nodes: [{ name: 'Arm' }], channels: [{ node: 0, times, values }] }));
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene(), { toleranceDeg: 0.5 });
    if (!built.ok) throw new Error(built.error);
    expect(built.report.frames).toBe(601);
    expect(built.report.reduced).toBe(true);
    expect(built.report.kept).toBeLessThan(120);
    expect(built.report.worstErrorDeg).toBeLessThanOrEqual(0.5);
    expect(built.summary).toMatch(/of 601 frames kept, worst error 0\.\d+° \(tolerance 0\.5°\)/);
  });
});

describe('a glTF node’s world orientation', () => {
  // A (rest turn 90° about y) animated about x at 0, 1, 2 s; its child B animated about z at 0, 0.5, 2 s.
  const s = Math.SQRT1_2;
  const WORLD_SPEC: GltfSpec = {
    nodes: [{ name: 'A', children: [1], rotation: [0, s, 0, s] }, { name: 'B' }],
    channels: [
      { node: 0, times: [0, 1, 2], values: [0, 0, 0, 1, Math.sin(0.5), 0, 0, Math.cos(0.5), Math.sin(1), 0, 0, Math.cos(1)] },
      { node: 1, times: [0, 0.5, 2], values: [0, 0, 0, 1, 0, 0, Math.sin(0.6), Math.cos(0.6), 0, 0, Math.sin(1.2), Math.cos(1.2)] },
    ],
  };
  /** What a player shows: A's channel slerped, times B's, in the Y-up world, seen in the lab's axes. */
  const playerWorld = (t: number): Quat => {
    const seg = (times: number[], qs: Quat[]) => {
      if (t >= times[times.length - 1]!) return qs[qs.length - 1]!;
      let k = 0;
      while (times[k + 1]! <= t) k++;
      return slerp(qs[k]!, qs[k + 1]!, (t - times[k]!) / (times[k + 1]! - times[k]!));
    };
    const a = seg([0, 1, 2], [0, 1, 2].map((i) => fromAxisAngle(vec3(1, 0, 0), i)));
    const b = seg([0, 0.5, 2], [0, 1.2, 2.4].map((angle) => fromAxisAngle(vec3(0, 0, 1), angle)));
    const q = normalize(multiply(a, b));
    return reexpress(q, conjugate(Y_UP_FROM_LAB));
  };

  it('composes the parent chain, animated parents played at the same times, and plays within the reported error of what a player shows', () => {
    const read = readTracks(writeGltfJson(WORLD_SPEC));
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks.map((t) => [t.depth, t.chain])).toEqual([[0, ['A']], [1, ['A', 'B']]]);
    const built = buildImport(read.file, defaultScene(), { track: 'B', space: 'world', toleranceDeg: 0.01, eulerFilter: true });
    if (!built.ok) throw new Error(built.error);
    expect(built.report.spaceText).toBe('world orientation: the parent chain composed (A → B), in the lab\'s axes');
    expect(built.report.notes.join(' ')).toMatch(/the animated parents \(A\) played at the same times as this one/);
    expect(built.report.worstErrorDeg).toBeLessThanOrEqual(0.01);
    const scene = applySceneInput(built.input, defaultScene(), 0).scene;
    let worst = 0;
    for (let i = 0; i <= 400; i++) {
      const t = (2 * i) / 400;
      worst = Math.max(worst, angleBetween(orientationAt(scene, 'slerp', t), playerWorld(t)));
    }
    expect(worst).toBeLessThanOrEqual((built.report.worstErrorDeg * Math.PI) / 180 + 1e-9);
    expect(worst).toBeGreaterThan(0); // a product of slerps is not a slerp: the lab's keys approximate it
    // Sampled at the keys of both channels (and between), each sample the product itself.
    const world = readGltfAnimations(writeGltfJson(WORLD_SPEC)).tracks[1]!.world();
    expect(world.animated).toEqual(['A', 'B']);
    for (const t of [0, 0.5, 1, 2]) expect(world.times).toContain(t);
    world.times.forEach((t, i) => expect(angleBetween(world.values[i]!, playerWorld(t))).toBeLessThan(1e-6));
  });

  it('for a node whose parents do not move, is the fixed parent turn times its own, and differs from the local rotation by it', () => {
    const spec: GltfSpec = { nodes: WORLD_SPEC.nodes, channels: [WORLD_SPEC.channels[1]!] };
    const read = readTracks(writeGltfJson(spec));
    if (!read.ok) throw new Error(read.error);
    const world = buildImport(read.file, defaultScene(), { space: 'world' });
    const local = buildImport(read.file, defaultScene(), { space: 'local' });
    if (!world.ok || !local.ok) throw new Error('import failed');
    expect(world.report.notes.join(' ')).toMatch(/no parent is animated, so the parent nodes turn it by their fixed rotations/);
    expect(local.report.spaceText).toMatch(/^local: the node’s rotation relative to its parent/);
    const rest = reexpress(fromAxisAngle(vec3(0, 1, 0), Math.PI / 2), conjugate(Y_UP_FROM_LAB));
    const last = world.input.keyframes!.at(-1)!.q as Quat;
    expect(angleBetween(last, reexpress(multiply(fromAxisAngle(vec3(0, 1, 0), Math.PI / 2), fromAxisAngle(vec3(0, 0, 1), 2.4)), conjugate(Y_UP_FROM_LAB)))).toBeLessThan(1e-6);
    expect(angleBetween(last, local.input.keyframes!.at(-1)!.q as Quat)).toBeGreaterThan(1);
    expect(angleBetween(world.input.keyframes![0]!.q as Quat, rest)).toBeLessThan(1e-6);
  });
});

describe('the track list of a glTF', () => {
  it('follows the file’s hierarchy (a parent before its children, indented by depth), whatever the channels’ order', () => {
    const spec: GltfSpec = {
      nodes: [{ name: 'Hand' }, { name: 'Shoulder', children: [2] }, { name: 'Elbow', children: [0] }],
      channels: [0, 2, 1].map((node) => ({ node, times: [0, 1], values: [0, 0, 0, 1, 0, 0, 0.6, 0.8] })),
    };
    const read = readTracks(writeGltfJson(spec));
    if (!read.ok) throw new Error(read.error);
    expect(read.file.tracks.map((t) => [t.name, t.depth, t.chain.join(' → ')])).toEqual([
      ['Shoulder', 0, 'Shoulder'], ['Elbow', 1, 'Shoulder → Elbow'], ['Hand', 2, 'Shoulder → Elbow → Hand'],
    ]);
  });
});
