import { describe, expect, it } from 'vitest';
import { angleBetween, fromAxisAngle, fromEuler, multiply, quat, vec3 } from '../../../src/math';
import { jointAngles, parseBvh } from '../../../src/exchange/bvhImport';
import { buildImport, readTracks } from '../../../src/exchange/trackImport';
import { DEG, defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';
import { orientationAt } from '../../../src/model/sampling';
import { writeBvh } from './fixtures';

const JOINTS = [
  { name: 'Hips', order: 'ZXY', parent: -1 },
  { name: 'Chest', order: 'ZXY', parent: 0 },
  { name: 'Neck', order: 'XZY', parent: 1 },
];

/** Frame f: Hips position, Hips ZXY, Chest ZXY, Neck XZY (degrees). */
function frame(f: number): number[] {
  return [0, 90, 0, 10 * f, 5, -3, 170 + 4 * f, 20, 0, 0, 45, f];
}

describe('reading BVH motion capture', () => {
  it('reads the hierarchy, each joint’s rotation channels in the file’s own order, and the frames', () => {
    const motion = parseBvh(writeBvh(JOINTS, 1 / 30, [frame(0), frame(1), frame(2)]));
    expect(motion.joints.map((j) => [j.name, j.order, j.depth])).toEqual([['Hips', 'ZXY', 0], ['Chest', 'ZXY', 1], ['Neck', 'XZY', 2]]);
    expect(motion.channelCount).toBe(12);
    expect(motion.frameCount).toBe(3);
    const chest = motion.joints.find((j) => j.name === 'Chest')!;
    expect(jointAngles(motion, chest)[2]).toEqual([178, 20, 0]);
  });

  it('makes the joint’s channel order the scene’s order, intrinsic, with the angles as the Euler keys', () => {
    const read = readTracks(writeBvh(JOINTS, 0.5, [frame(0), frame(1)]));
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene(), { track: 'Neck' });
    if (!built.ok) throw new Error(built.error);
    expect(built.input.order).toBe('XZY');
    expect(built.input.frame).toBe('intrinsic');
    expect(built.input.keyframes).toEqual([{ time: 0, euler: [0, 45, 0] }, { time: 0.5, euler: [0, 45, 1] }]);
    // Zrotation Xrotation Yrotation is M = Rz·Rx·Ry, the lab's intrinsic ZXY.
    const hips = buildImport(read.file, defaultScene(), { track: 'Hips' });
    if (!hips.ok) throw new Error(hips.error);
    const scene = applySceneInput(hips.input, defaultScene(), 0).scene;
    expect(scene.order).toBe('ZXY');
    expect(angleBetween(orientationAt(scene, 'euler', 0.5), fromEuler([10 * DEG, 5 * DEG, -3 * DEG], 'ZXY'))).toBeLessThan(1e-12);
  });

  it('reports near-lock stretches and the angle jumps, and the Euler filter removes the jumps', () => {
    // The middle angle climbs to 89° and back; the first angle wraps from 179° to −179°.
    const frames = Array.from({ length: 9 }, (_, f) => [0, 0, 0, f < 4 ? 170 + 3 * f : -190 + 3 * f, 60 + 29 * Math.sin((f * Math.PI) / 8), 0]);
    const read = readTracks(writeBvh([{ name: 'Hips', order: 'ZXY', parent: -1 }], 0.1, frames));
    if (!read.ok) throw new Error(read.error);
    const raw = buildImport(read.file, defaultScene());
    if (!raw.ok) throw new Error(raw.error);
    expect(raw.report.nearLock).toHaveLength(1);
    expect(raw.report.nearLock[0]!.closestDeg).toBeCloseTo(1, 3);
    expect(raw.report.nearLock[0]!.at).toBeCloseTo(0.4, 9);
    expect(raw.report.jumps.map((j) => [j.kind, j.index, j.angles])).toEqual([['wrap', 4, [0]]]);
    const filtered = buildImport(read.file, defaultScene(), { eulerFilter: true });
    if (!filtered.ok) throw new Error(filtered.error);
    const first = filtered.input.keyframes!.map((k) => k.euler![0]);
    first.forEach((a, i) => i > 0 && expect(Math.abs(a - first[i - 1]!)).toBeLessThan(10));
  });

  const errors: [string, string, number, RegExp][] = [
    ['a JOINT where the ROOT belongs', 'HIERARCHY\nJOINT Hips\n{\n}', 2, /expected ROOT/],
    ['an unknown channel', 'HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\n', 5, /unknown channel “Wrotation”/],
    ['two rotations about one axis', 'HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Xrotation Yrotation\n}\n', 5, /three about different axes/],
    ['a channel count that lies', 'HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Yrotation\n}\n', 5, /CHANNELS says 3 but names 2/],
    ['a short frame', `${writeBvh(JOINTS, 0.1, [frame(0)]).trimEnd().replace(/ 0$/, '')}\n`, 24, /frame 1 has 11 numbers; the hierarchy has 12 channels/],
    ['fewer frames than declared', writeBvh(JOINTS, 0.1, [frame(0)]).replace('Frames: 1', 'Frames: 3'), 25, /says 3 frames but has 1/],
    ['a bad frame time', writeBvh(JOINTS, 0.1, [frame(0)]).replace('Frame Time: 0.1', 'Frame Time: -1'), 23, /frame time must be a positive number/],
    ['a word among the numbers', writeBvh(JOINTS, 0.1, [frame(0)]).replace(/\n0 90 /, '\n0 ninety '), 24, /“ninety” is not a number/],
    ['an unclosed joint', 'HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n', 5, /never closed/],
  ];
  it.each(errors)('names the line for %s', (_what, text, line, message) => {
    const read = readTracks(text);
    expect(read.ok).toBe(false);
    if (read.ok) return;
    expect(read.error).toMatch(message);
    expect(read.line).toBe(line);
    expect(read.error).toMatch(new RegExp(`^line ${line}: `));
  });
});

describe('a joint’s world orientation', () => {
  // Hips turns 90° about z, Spine 30° about x below it; Spine's world orientation is Rz(90°)·Rx(30°).
  const bvh = writeBvh([{ name: 'Hips', order: 'ZXY', parent: -1 }, { name: 'Spine', order: 'ZXY', parent: 0 }], 0.5,
    [[0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 90, 0, 0, 0, 30, 0]]);

  it('composes the parent chain, says so, and keeps the joint’s order for its angles', () => {
    const read = readTracks(bvh);
    if (!read.ok) throw new Error(read.error);
    const built = buildImport(read.file, defaultScene(), { track: 'Spine', space: 'world' });
    if (!built.ok) throw new Error(built.error);
    const q = built.input.keyframes![1]!.q!;
    const expected = multiply(fromAxisAngle(vec3(0, 0, 1), Math.PI / 2), fromAxisAngle(vec3(1, 0, 0), Math.PI / 6));
    expect(angleBetween(quat(q.w, q.x, q.y, q.z), expected)).toBeLessThan(1e-12);
    expect(built.report.space).toBe('world');
    expect(built.report.spaceText).toBe("world orientation: the parent chain composed (Hips → Spine), in the file's axes");
    expect(built.report.orderReason).toMatch(/world orientation, not the file’s channels/);
    expect(built.report.tracks.map((t) => [t.depth, t.chain])).toEqual([[0, ['Hips']], [1, ['Hips', 'Spine']]]);
    const local = buildImport(read.file, defaultScene(), { track: 'Spine' });
    if (!local.ok) throw new Error(local.error);
    expect(local.report.spaceText).toMatch(/^local: relative to its parent joint/);
    expect(local.input.keyframes![1]!.euler).toEqual([0, 30, 0]);
  });

  it('is refused for a VRML or X3D track (neither a BVH joint nor a glTF node)', () => {
    const read = readTracks('DEF OI OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1 ] }');
    if (!read.ok) throw new Error(read.error);
    expect(buildImport(read.file, defaultScene(), { space: 'world' })).toMatchObject({ ok: false, error: expect.stringMatching(/world orientation is composed for BVH joints, glTF nodes and interpolators routed to a Transform's rotation/) });
  });
});
