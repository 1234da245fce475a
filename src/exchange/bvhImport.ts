// BVH motion capture (Biovision Hierarchy): a skeleton of joints, each with its channels, and
// one line of numbers per frame.
//
//   HIERARCHY
//   ROOT Hips
//   {
//     OFFSET 0 0 0
//     CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
//     JOINT Chest { OFFSET 0 5 0  CHANNELS 3 Zrotation Xrotation Yrotation  End Site { OFFSET 0 5 0 } }
//   }
//   MOTION
//   Frames: 2
//   Frame Time: 0.033333
//   0 0 0 0 0 0 0 0 0
//   …
//
// A joint's rotation channels, read left to right, are Euler angles in degrees about the
// joint's own moved axes: Zrotation Xrotation Yrotation is M = Rz(z)·Rx(x)·Ry(y), the lab's
// intrinsic order ZXY. Each joint turns relative to its parent. The file's axes are kept (most
// motion capture is Y-up): the angles and their order are the lesson, and re-expressing them in
// the lab's Z-up axes would rename the axes and so change the order and the angles shown.
import { fromEuler, IDENTITY, multiply, type EulerOrder, type Quat } from '../math';
import { DEG, type Degrees3 } from '../model/scene';
import { ParseError } from './sceneGraph';
import { problem } from '../text/importProblem';

export interface BvhJoint {
  readonly name: string;
  /** Line of the joint's ROOT or JOINT, 1-based. */
  readonly line: number;
  /** Depth in the skeleton, 0 for the root. */
  readonly depth: number;
  /** The order of its three rotation channels, e.g. 'ZXY'; null when it has none. */
  readonly order: EulerOrder | null;
  /** Index of each rotation channel (first, second, third) in a frame line; empty without rotation. */
  readonly columns: readonly number[];
  /** How many position channels it has (Xposition…): root motion at the root, not used by the lab. */
  readonly positions: number;
  /** Index of its parent joint in `joints`, −1 for a root. */
  readonly parent: number;
}

export interface BvhMotion {
  readonly joints: readonly BvhJoint[];
  readonly frameTime: number;
  readonly frameCount: number;
  /** Line of the first frame. */
  readonly firstFrameLine: number;
  /** Every frame's numbers, frame after frame (frameCount × channel count). */
  readonly data: Float64Array;
  readonly channelCount: number;
}

/** Most frames read: over three hours at 120 Hz; each frame's numbers are stored as doubles. */
export const MAX_BVH_FRAMES = 1_500_000;
/** Most numbers read (frames × channels): 160 MB of doubles. */
export const MAX_BVH_VALUES = 20_000_000;
/** Most joints: a full body with hands and face has a few hundred. */
export const MAX_BVH_JOINTS = 2_000;

const ROTATIONS: Readonly<Record<string, 'X' | 'Y' | 'Z'>> = { Xrotation: 'X', Yrotation: 'Y', Zrotation: 'Z' };
const POSITIONS = new Set(['Xposition', 'Yposition', 'Zposition']);
const TAIT_BRYAN = new Set(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);

interface Line {
  readonly words: string[];
  readonly line: number;
}

/** True when the text starts like a BVH file. */
export function looksLikeBvh(text: string): boolean {
  return /^\uFEFF?\s*HIERARCHY\b/.test(text.slice(0, 200));
}

export function parseBvh(text: string): BvhMotion {
  const rawLines = text.replace(/^\uFEFF/, '').split('\n');
  let at = 0;
  const next = (): Line | null => {
    while (at < rawLines.length) {
      const line = at + 1;
      const words = rawLines[at++]!.trim().split(/\s+/).filter((w) => w !== '');
      if (words.length > 0) return { words, line };
    }
    return null;
  };
  const lastLine = rawLines.length;
  const expectWord = (word: 'HIERARCHY' | 'ROOT'): Line => {
    const line = next();
    const what = word === 'HIERARCHY' ? 'hierarchy' : 'root';
    if (!line) throw new ParseError(problem('bvh.expected', { what, end: 'yes', got: '' }), lastLine);
    if (line.words[0] !== word) throw new ParseError(problem('bvh.expected', { what, end: 'no', got: line.words[0]!.slice(0, 24) }), line.line);
    return line;
  };
  expectWord('HIERARCHY');

  // In file order (a joint before the joints inside it): each takes its place when it opens.
  const joints: (BvhJoint | null)[] = [];
  let channelCount = 0;
  /** The lines of one joint's block, after its ROOT/JOINT line; recursion depth is the skeleton's. */
  const joint = (header: Line, depth: number, parent: number): void => {
    if (depth > 200) throw new ParseError(problem('bvh.deep', { depth: 200 }), header.line);
    const isEnd = header.words[0] === 'End';
    const name = isEnd ? 'End Site' : header.words.slice(1).join(' ');
    if (!isEnd && name === '') throw new ParseError(problem('bvh.name', { word: header.words[0]! }), header.line);
    const slot = joints.length;
    if (!isEnd) {
      if (slot >= MAX_BVH_JOINTS) throw new ParseError(problem('bvh.joints', { max: MAX_BVH_JOINTS }), header.line);
      joints.push(null);
    }
    const open = next();
    if (!open || open.words[0] !== '{') throw new ParseError(problem('bvh.open', { header: header.words.join(' ') }), open?.line ?? lastLine);
    let columns: number[] = [];
    let positions = 0;
    let order: EulerOrder | null = null;
    for (;;) {
      const line = next();
      if (!line) throw new ParseError(problem('bvh.unclosed', { name, line: open.line }), lastLine);
      const word = line.words[0]!;
      if (word === '}') break;
      if (word === 'OFFSET') {
        if (line.words.length !== 4 || line.words.slice(1).some((w) => !Number.isFinite(Number(w)))) {
          throw new ParseError(problem('bvh.offset'), line.line);
        }
      } else if (word === 'CHANNELS') {
        if (isEnd) throw new ParseError(problem('bvh.endChannels'), line.line);
        const count = Number(line.words[1]);
        const names = line.words.slice(2);
        if (!Number.isInteger(count) || count < 0 || count !== names.length) {
          throw new ParseError(problem('bvh.channelCount', { said: line.words[1] ?? '', given: line.words[1] === undefined ? 'no' : 'yes', count: names.length }), line.line);
        }
        const axes: string[] = [];
        names.forEach((channel, i) => {
          const axis = ROTATIONS[channel];
          if (axis) {
            axes.push(axis);
            columns.push(channelCount + i);
          } else if (POSITIONS.has(channel)) {
            positions++;
          } else {
            throw new ParseError(problem('bvh.channel', { channel: channel.slice(0, 24) }), line.line);
          }
        });
        channelCount += count;
        if (axes.length === 3 && TAIT_BRYAN.has(axes.join(''))) order = axes.join('') as EulerOrder;
        else if (axes.length > 0) {
          throw new ParseError(problem('bvh.rotations', { name, axes: axes.join(', ') }), line.line);
        } else columns = [];
      } else if (word === 'JOINT' || (word === 'End' && line.words[1] === 'Site')) {
        if (isEnd) throw new ParseError(problem('bvh.endJoints'), line.line);
        joint(line, depth + 1, isEnd ? parent : slot);
      } else {
        throw new ParseError(problem('bvh.word', { got: word.slice(0, 24) }), line.line);
      }
    }
    if (!isEnd) joints[slot] = { name, line: header.line, depth, order, columns, positions, parent };
  };
  const root = expectWord('ROOT');
  joint(root, 0, -1);
  let line = next();
  while (line && line.words[0] === 'ROOT') {
    joint(line, 0, -1);
    line = next();
  }
  if (!line || line.words[0] !== 'MOTION') throw new ParseError(problem('bvh.motion'), line?.line ?? lastLine);
  const framesLine = next();
  if (!framesLine || framesLine.words[0] !== 'Frames:' || framesLine.words.length !== 2) {
    throw new ParseError(problem('bvh.frames'), framesLine?.line ?? lastLine);
  }
  const frameCount = Number(framesLine.words[1]);
  if (!Number.isInteger(frameCount) || frameCount < 1) throw new ParseError(problem('bvh.frameCount', { got: framesLine.words[1]! }), framesLine.line);
  if (frameCount > MAX_BVH_FRAMES) throw new ParseError(problem('bvh.tooManyFrames', { count: frameCount, max: MAX_BVH_FRAMES }), framesLine.line);
  if (frameCount * channelCount > MAX_BVH_VALUES) {
    throw new ParseError(problem('bvh.tooManyValues', { frames: frameCount, channels: channelCount, count: frameCount * channelCount, max: MAX_BVH_VALUES }), framesLine.line);
  }
  const timeLine = next();
  if (!timeLine || timeLine.words[0] !== 'Frame' || timeLine.words[1] !== 'Time:' || timeLine.words.length !== 3) {
    throw new ParseError(problem('bvh.frameTime'), timeLine?.line ?? lastLine);
  }
  const frameTime = Number(timeLine.words[2]);
  if (!(frameTime > 0) || !Number.isFinite(frameTime)) throw new ParseError(problem('bvh.frameTimeValue', { got: timeLine.words[2]! }), timeLine.line);

  const data = new Float64Array(frameCount * channelCount);
  let firstFrameLine = 0;
  for (let f = 0; f < frameCount; f++) {
    const frame = next();
    if (!frame) throw new ParseError(problem('bvh.fewFrames', { said: frameCount, count: f }), lastLine);
    if (f === 0) firstFrameLine = frame.line;
    if (frame.words.length !== channelCount) {
      throw new ParseError(problem('bvh.frameWidth', { frame: f + 1, count: frame.words.length, channels: channelCount }), frame.line);
    }
    for (let c = 0; c < channelCount; c++) {
      const value = Number(frame.words[c]);
      if (!Number.isFinite(value)) throw new ParseError(problem('bvh.notNumber', { frame: f + 1, got: frame.words[c]!.slice(0, 24) }), frame.line);
      data[f * channelCount + c] = value;
    }
  }
  const extra = next();
  if (extra) throw new ParseError(problem('bvh.extraFrames', { count: frameCount }), extra.line);
  return { joints: joints as BvhJoint[], frameTime, frameCount, firstFrameLine, data, channelCount };
}

/** One joint's rotation channels, frame by frame, in degrees (its order's first, second, third angle). */
/**
 * A joint's world orientation in each frame, in the file's axes: its parents' rotations and its
 * own composed, root first (q = q_root · … · q_parent · q_joint; offsets only move, never turn).
 */
export function jointWorld(motion: BvhMotion, joint: BvhJoint): Quat[] {
  const chain: BvhJoint[] = [];
  for (let j: BvhJoint | undefined = joint; j; j = j.parent >= 0 ? motion.joints[j.parent] : undefined) chain.unshift(j);
  const angles = chain.map((j) => (j.order ? jointAngles(motion, j) : null));
  const out: Quat[] = [];
  for (let f = 0; f < motion.frameCount; f++) {
    let q = IDENTITY;
    chain.forEach((j, k) => {
      const a = angles[k]?.[f];
      if (a && j.order) q = multiply(q, fromEuler([a[0] * DEG, a[1] * DEG, a[2] * DEG], j.order, 'intrinsic'));
    });
    out.push(q);
  }
  return out;
}

export function jointAngles(motion: BvhMotion, joint: BvhJoint): Degrees3[] {
  const [a, b, c] = joint.columns as [number, number, number];
  const out: Degrees3[] = [];
  for (let f = 0; f < motion.frameCount; f++) {
    const base = f * motion.channelCount;
    out.push([motion.data[base + a]!, motion.data[base + b]!, motion.data[base + c]!]);
  }
  return out;
}
