// Small synthetic glTF and BVH files, written by the tests themselves (unit and e2e), so
// nothing outside the repo is needed.

export interface GltfChannelSpec {
  readonly node: number;
  readonly times: readonly number[];
  /** x, y, z, w per element (×3 elements per key for CUBICSPLINE: in-tangent, value, out-tangent). */
  readonly values: readonly number[];
  readonly interpolation?: 'LINEAR' | 'STEP' | 'CUBICSPLINE';
  readonly path?: 'rotation' | 'translation';
}

export interface GltfSpec {
  readonly nodes: readonly { name?: string; children?: number[]; rotation?: [number, number, number, number] }[];
  readonly channels: readonly GltfChannelSpec[];
  readonly animationName?: string;
}

function align4(n: number): number {
  return (n + 3) & ~3;
}

/** The document and its one binary buffer (times and values as FLOAT accessors). */
function build(spec: GltfSpec): { json: Record<string, unknown>; bin: Uint8Array } {
  const chunks: Float32Array[] = [];
  const accessors: Record<string, unknown>[] = [];
  const bufferViews: Record<string, unknown>[] = [];
  let offset = 0;
  const add = (data: readonly number[], type: 'SCALAR' | 'VEC4' | 'VEC3') => {
    const array = Float32Array.from(data);
    chunks.push(array);
    bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: array.byteLength });
    const width = type === 'SCALAR' ? 1 : type === 'VEC3' ? 3 : 4;
    const accessor: Record<string, unknown> = { bufferView: bufferViews.length - 1, componentType: 5126, count: data.length / width, type };
    if (type === 'SCALAR') Object.assign(accessor, { min: [Math.min(...data)], max: [Math.max(...data)] });
    accessors.push(accessor);
    offset += align4(array.byteLength);
    return accessors.length - 1;
  };
  const samplers = spec.channels.map((c) => ({
    input: add(c.times, 'SCALAR'),
    output: add(c.values, c.path === 'translation' ? 'VEC3' : 'VEC4'),
    interpolation: c.interpolation ?? 'LINEAR',
  }));
  const bin = new Uint8Array(offset);
  let at = 0;
  for (const chunk of chunks) {
    bin.set(new Uint8Array(chunk.buffer), at);
    at += align4(chunk.byteLength);
  }
  const json = {
    asset: { version: '2.0', generator: 'Gimbal Lab tests' },
    scene: 0,
    scenes: [{ nodes: spec.nodes.map((_, i) => i).filter((i) => !spec.nodes.some((n) => n.children?.includes(i))) }],
    nodes: spec.nodes,
    animations: [{ name: spec.animationName ?? 'Take', samplers, channels: spec.channels.map((c, i) => ({ sampler: i, target: { node: c.node, path: c.path ?? 'rotation' } })) }],
    accessors,
    bufferViews,
    buffers: [{ byteLength: offset }],
  };
  return { json, bin };
}

/** A .glb: 12-byte header, the JSON chunk (space-padded), the BIN chunk (zero-padded). */
export function writeGlb(spec: GltfSpec): Uint8Array {
  const { json, bin } = build(spec);
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = align4(text.length);
  const binLength = align4(bin.length);
  const out = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.fill(0x20, 20, 20 + jsonLength);
  out.set(text, 20);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true);
  out.set(bin, 28 + jsonLength);
  return out;
}

/** A .gltf text with its buffer embedded as a base64 data URI. */
export function writeGltfJson(spec: GltfSpec): string {
  const { json, bin } = build(spec);
  let binary = '';
  for (const byte of bin) binary += String.fromCharCode(byte);
  (json.buffers as Record<string, unknown>[])[0]!.uri = `data:application/octet-stream;base64,${btoa(binary)}`;
  return JSON.stringify(json, null, 2);
}

export interface BvhJointSpec {
  readonly name: string;
  /** Rotation channel order, e.g. 'ZXY'. */
  readonly order: string;
  /** Index of the parent joint, or -1 for the root. */
  readonly parent: number;
}

/** A BVH file: the root gets position channels first, every joint its three rotation channels. */
export function writeBvh(joints: readonly BvhJointSpec[], frameTime: number, frames: readonly (readonly number[])[]): string {
  const lines: string[] = ['HIERARCHY'];
  const write = (index: number, depth: number) => {
    const joint = joints[index]!;
    const pad = '  '.repeat(depth);
    lines.push(`${pad}${joint.parent < 0 ? 'ROOT' : 'JOINT'} ${joint.name}`, `${pad}{`, `${pad}  OFFSET 0 ${depth === 0 ? 0 : 10} 0`);
    const rotations = [...joint.order].map((a) => `${a}rotation`).join(' ');
    lines.push(joint.parent < 0 ? `${pad}  CHANNELS 6 Xposition Yposition Zposition ${rotations}` : `${pad}  CHANNELS 3 ${rotations}`);
    const children = joints.map((j, i) => [j, i] as const).filter(([j]) => j.parent === index);
    for (const [, i] of children) write(i, depth + 1);
    if (children.length === 0) lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET 0 5 0`, `${pad}  }`);
    lines.push(`${pad}}`);
  };
  write(0, 0);
  lines.push('MOTION', `Frames: ${frames.length}`, `Frame Time: ${frameTime}`);
  for (const frame of frames) lines.push(frame.map((v) => String(+v.toFixed(4))).join(' '));
  return lines.join('\n') + '\n';
}

/** A hand-written standard world: a 4 s TimeSensor, keys as fractions, other nodes, ROUTEs. */
export const STANDARD_WORLD = `#VRML V2.0 utf8
# A half turn about y over a 4 s cycle.
Viewpoint { position 0 1 6 description "front" }
NavigationInfo { type [ "EXAMINE" ] }
DEF Clock TimeSensor { cycleInterval 4 loop TRUE startTime 0 }
DEF Body Transform {
  translation 0 1 0
  children [ Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { size 2 0.2 0.5 } } ]
}
DEF Spin OrientationInterpolator {
  key [ 0 0.5 1 ]
  keyValue [ 0 1 0 0, 0 1 0 1.5707963267948966, 0 1 0 3.141592653589793 ]
}
DEF Move PositionInterpolator { key [ 0 1 ] keyValue [ 0 1 0, 0 2 0 ] }
ROUTE Clock.fraction_changed TO Spin.set_fraction
ROUTE Clock.fraction_changed TO Move.set_fraction
ROUTE Spin.value_changed TO Body.set_rotation
ROUTE Move.value_changed TO Body.set_translation
`;

/** A world in X3D's XML encoding: three turns about different axes, the Body inside a Transform that moves but does not turn. */
export const STANDARD_WORLD_XML = `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Interchange' version='3.3'>
  <head><meta name='title' content='A half turn about y over a 4 s cycle'/></head>
  <Scene>
    <Viewpoint position='0 1 6' description='front'/>
    <NavigationInfo type='"EXAMINE"'/>
    <TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
    <Transform translation='1 0 0'>
      <Transform DEF='Body'>
        <Shape><Appearance><Material diffuseColor='1 0 0'/></Appearance><Box size='2 0.2 0.5'/></Shape>
      </Transform>
    </Transform>
    <OrientationInterpolator DEF='Spin' key='0 0.25 1' keyValue='0 1 0 0, 1 0 0 1.2, 0 0 1 2.5'/>
    <ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Spin' toField='set_fraction'/>
    <ROUTE fromNode='Spin' fromField='value_changed' toNode='Body' toField='set_rotation'/>
  </Scene>
</X3D>
`;
