// The scene as a complete, playable world in VRML97 (.wrl), X3D classic (.x3dv) or X3D XML
// (.x3d): what a VRML or X3D browser opens and plays as the lab does.
//
//   Viewpoint, NavigationInfo, Background
//   DEF Z_UP_TO_Y_UP Transform { rotation 1 0 0 −π/2          the lab's Z-up world in Y-up
//     Transform { translation … DEF SLERP_BODY Transform { the body } }   one per method
//   }
//   DEF Clock TimeSensor { cycleInterval T loop TRUE }           T = last key − first key
//   DEF OI OrientationInterpolator { key [ (tᵢ − t₀)/T … ] keyValue [ the keys ] }
//   ROUTE Clock.fraction_changed TO OI.set_fraction
//   ROUTE OI.value_changed TO SLERP_BODY.set_rotation
//   EXPORT OI                                                   X3D: an Inline can reuse it
//
// OI holds the keys themselves: a player's OrientationInterpolator is piecewise SLERP the
// short way, the lab's SLERP. A 'direct'-path scene, and any segment of nearly 180°, gets extra
// keys (shortArcKeys.ts) so the player goes the lab's way round. The other compared methods
// (Euler angles, NLERP, SQUAD) are baked into interpolators of their own (bake.ts), within 0.1°
// of the lab, with the same extra keys in their near half turns.
import { fromMatrix, rotate, type Method, type Quat } from '../math';
import { keyRange, type Scene } from '../model/scene';
import { METHOD_LABELS } from '../text/methods';
import { exactNumber as num } from '../model/exactNumber';
import { EXPORT_METHOD_COLORS } from '../theme';
import { bakeMethod, BAKE_TOLERANCE_RAD } from './bake';
import { Y_UP_FROM_LAB, Y_UP_FROM_LAB_AXIS_ANGLE } from './basis';
import { BODY_PARTS, PART_COLORS, rgb, type BodyPart } from './bodyShape';
import { describeAddedKeys, shortArcKeys, unambiguousTrack } from './shortArcKeys';

export type WorldFormat = 'vrml97' | 'x3d-classic' | 'x3d-xml';

export const WORLD_FILES: Readonly<Record<WorldFormat, { readonly name: string; readonly mime: string; readonly label: string }>> = {
  'vrml97': { name: 'gimbal-lab.wrl', mime: 'model/vrml', label: 'VRML97' },
  'x3d-classic': { name: 'gimbal-lab.x3dv', mime: 'model/x3d+vrml', label: 'X3D classic' },
  'x3d-xml': { name: 'gimbal-lab.x3d', mime: 'model/x3d+xml', label: 'X3D XML' },
};

/** Bodies stand this far apart along the lab's y axis (the body is 2 long, 1.7 wide). */
const SPACING = 2.4;
/** The viewpoint: the stage's view direction (src/views/stage.ts), far enough to see every body. */
const VIEW_DIRECTION_LAB = [0.42, -1, 0.5] as const;
const VIEW_DISTANCE = 8.5;

export interface WorldBody {
  readonly method: Method;
  /** DEF of the body's Transform, e.g. SLERP_BODY. */
  readonly body: string;
  /** DEF of its OrientationInterpolator, e.g. OI. */
  readonly interpolator: string;
  /** Key times in the lab (s), from the first key to the last. */
  readonly times: readonly number[];
  readonly values: readonly Quat[];
  /** Along the lab's y axis. */
  readonly offset: number;
  /** How the keys were made, in words. */
  readonly how: string;
}

export interface World {
  readonly start: number;
  readonly span: number;
  readonly bodies: readonly WorldBody[];
  /** Keys inserted so players follow the lab's SLERP (0 when none), and why, in words. */
  readonly addedKeys: number;
  readonly addedNote: string;
}

/** The methods a world shows: SLERP (the keys) and every other compared method. */
export function worldMethods(scene: Scene): Method[] {
  const methods: Method[] = [];
  for (const m of [...scene.compare, 'slerp' as const]) if (!methods.includes(m)) methods.push(m);
  return methods;
}

export function buildWorld(scene: Scene): World {
  const { start, end } = keyRange(scene);
  const methods = worldMethods(scene);
  let addedKeys = 0;
  let addedNote = '';
  let bakedAdded = 0;
  const bodies = methods.map((method, i): WorldBody => {
    const offset = (i - (methods.length - 1) / 2) * -SPACING;
    const id = method.toUpperCase();
    if (method === 'slerp') {
      const arcs = shortArcKeys(scene.keyframes, scene.slerpPath);
      const { keys } = arcs;
      addedKeys = arcs.addedForDirect + arcs.addedForHalfTurns;
      addedNote = describeAddedKeys(arcs);
      const how = addedKeys > 0
        ? `the ${scene.keyframes.length} keys and ${addedKeys} more on the lab's path (${scene.slerpPath}), so that players, which take the short arc, follow it`
        : `the ${scene.keyframes.length} keys, which players interpolate by SLERP as the lab does`;
      return { method, body: `${id}_BODY`, interpolator: 'OI', times: keys.map((k) => k.time), values: keys.map((k) => k.q), offset, how };
    }
    const baked = bakeMethod(scene, method);
    const track = unambiguousTrack(baked.times, baked.values);
    bakedAdded += track.added;
    const what = method === 'euler' ? `${METHOD_LABELS.euler} (${scene.frame} ${scene.order})` : METHOD_LABELS[method];
    return {
      method, body: `${id}_BODY`, interpolator: `${id}_OI`, times: track.times, values: track.values, offset,
      how: `${what} baked into ${track.times.length} keys, every key time among them, within ${fmtDeg(Math.max(baked.worstError, BAKE_TOLERANCE_RAD) * 2)} of the lab`,
    };
  });
  if (bakedAdded > 0) {
    const note = `${bakedAdded} key${bakedAdded === 1 ? ' was' : 's were'} added to the baked bodies in turns of nearly 180°, which a player could otherwise take either way round.`;
    addedNote = addedNote ? `${addedNote} ${note}` : note;
  }
  return { start, span: end - start, bodies, addedKeys, addedNote };
}

function fmtDeg(rad: number): string {
  return `${+((rad * 180) / Math.PI).toFixed(2)}°`;
}

/**
 * The rotation as a VRML keyValue (x, y, z, θ) with θ in [0, 2π], so that q and −q stay apart:
 * q = [cos θ/2, n sin θ/2] with θ/2 = atan2(|v|, w) ∈ [0, π].
 */
export function toVrmlRotation(q: Quat): [number, number, number, number] {
  const s = Math.hypot(q.x, q.y, q.z);
  if (s === 0) return [0, 0, 1, q.w < 0 ? 2 * Math.PI : 0];
  return [q.x / s, q.y / s, q.z / s, 2 * Math.atan2(s, q.w)];
}

const rotationText = (q: Quat) => toVrmlRotation(q).map(num).join(' ');
const colorText = (color: number) => rgb(color).map((c) => num(+c.toFixed(4))).join(' ');

/** The viewpoint in the Y-up world: its position and the orientation that looks at the origin, y up. */
function viewpoint(): { position: [number, number, number]; orientation: Quat } {
  const [lx, ly, lz] = VIEW_DIRECTION_LAB;
  const length = Math.hypot(lx, ly, lz);
  const p = rotate(Y_UP_FROM_LAB, { x: (lx / length) * VIEW_DISTANCE, y: (ly / length) * VIEW_DISTANCE, z: (lz / length) * VIEW_DISTANCE });
  // Camera axes: it looks down its −z, so +z (back) points from the origin to the camera.
  const back = [p.x / VIEW_DISTANCE, p.y / VIEW_DISTANCE, p.z / VIEW_DISTANCE] as const;
  const rightRaw = [back[2], 0, -back[0]] as const; // (0, 1, 0) × back
  const r = Math.hypot(rightRaw[0], rightRaw[2]);
  const right = [rightRaw[0] / r, 0, rightRaw[2] / r] as const;
  const up = [
    back[1] * right[2] - back[2] * right[1],
    back[2] * right[0] - back[0] * right[2],
    back[0] * right[1] - back[1] * right[0],
  ] as const;
  const orientation = fromMatrix([right[0], up[0], back[0], right[1], up[1], back[1], right[2], up[2], back[2]]);
  return { position: [p.x, p.y, p.z], orientation };
}

interface Writer {
  header(world: World, scene: Scene): string[];
  open(type: string, fields: [string, string][], def?: string): string[];
  close(type: string): string;
  leaf(type: string, fields: [string, string][], def?: string): string;
  /** A node with fields and a node-valued field (appearance + geometry). */
  shape(appearance: [string, string][], geometry: string, geometryFields: [string, string][]): string[];
  interpolator(body: WorldBody, fractions: string[], values: string[]): string[];
  route(from: string, fromField: string, to: string, toField: string): string;
  export(def: string): string | null;
  footer(): string[];
  string(value: string): string;
  strings(values: string[]): string;
  bool(value: boolean): string;
}

function indent(lines: string[], by = '  '): string[] {
  return lines.map((l) => (l === '' ? l : by + l));
}

function classicWriter(x3d: boolean): Writer {
  const fieldText = (fields: [string, string][]) => fields.map(([n, v]) => `${n} ${v}`).join(' ');
  return {
    header: (world, scene) => [
      x3d ? '#X3D V3.3 utf8' : '#VRML V2.0 utf8',
      ...(x3d ? ['PROFILE Interchange', 'META "generator" "Gimbal Lab"'] : []),
      ...comments(world, scene).map((c) => `# ${c}`),
    ],
    open: (type, fields, def) => [`${def ? `DEF ${def} ` : ''}${type} {${fields.length ? ` ${fieldText(fields)}` : ''} children [`],
    close: () => '] }',
    leaf: (type, fields, def) => `${def ? `DEF ${def} ` : ''}${type} { ${fieldText(fields)} }`,
    shape: (appearance, geometry, geometryFields) => [
      `Shape { appearance Appearance { material Material { ${fieldText(appearance)} } } geometry ${geometry} { ${fieldText(geometryFields)} } }`,
    ],
    interpolator: (body, fractions, values) => [
      `DEF ${body.interpolator} OrientationInterpolator {`,
      `  key [ ${fractions.join(', ')} ]`,
      '  keyValue [',
      ...values.map((v, i) => `    ${v}${i < values.length - 1 ? ',' : ''}`),
      '  ]',
      '}',
    ],
    route: (from, fromField, to, toField) => `ROUTE ${from}.${fromField} TO ${to}.${toField}`,
    export: (def) => (x3d ? `EXPORT ${def}` : null),
    footer: () => [],
    string: (value) => JSON.stringify(value),
    strings: (values) => `[ ${values.map((v) => JSON.stringify(v)).join(' ')} ]`,
    bool: (value) => (value ? 'TRUE' : 'FALSE'),
  };
}

function xmlAttr(value: string): string {
  return value.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/'/g, '&apos;');
}

function xmlWriter(): Writer {
  const attrs = (fields: [string, string][], def?: string) =>
    [...(def ? [['DEF', def] as [string, string]] : []), ...fields].map(([n, v]) => ` ${n}='${xmlAttr(v)}'`).join('');
  return {
    header: (world, scene) => [
      '<?xml version="1.0" encoding="UTF-8"?>',
      '<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "http://www.web3d.org/specifications/x3d-3.3.dtd">',
      "<X3D profile='Interchange' version='3.3' xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' xsd:noNamespaceSchemaLocation='http://www.web3d.org/specifications/x3d-3.3.xsd'>",
      '<head>',
      "  <meta name='generator' content='Gimbal Lab'/>",
      ...comments(world, scene).map((c) => `  <meta name='description' content='${xmlAttr(c)}'/>`),
      '</head>',
      '<Scene>',
    ],
    open: (type, fields, def) => [`<${type}${attrs(fields, def)}>`],
    close: (type) => `</${type}>`,
    leaf: (type, fields, def) => `<${type}${attrs(fields, def)}/>`,
    shape: (appearance, geometry, geometryFields) => [
      `<Shape><Appearance><Material${attrs(appearance)}/></Appearance><${geometry}${attrs(geometryFields)}/></Shape>`,
    ],
    interpolator: (body, fractions, values) => [
      `<OrientationInterpolator DEF='${body.interpolator}'`,
      `  key='${fractions.join(' ')}'`,
      `  keyValue='${values.join(', ')}'/>`,
    ],
    route: (from, fromField, to, toField) => `<ROUTE fromNode='${from}' fromField='${fromField}' toNode='${to}' toField='${toField}'/>`,
    export: (def) => `<EXPORT localDEF='${def}'/>`,
    footer: () => ['</Scene>', '</X3D>'],
    string: (value) => value,
    strings: (values) => values.map((v) => `"${v}"`).join(' '),
    bool: (value) => (value ? 'true' : 'false'),
  };
}

function comments(world: World, scene: Scene): string[] {
  return [
    `Gimbal Lab: ${scene.keyframes.length} keys over ${num(world.span)} s, played by the TimeSensor Clock (loop).`,
    "The lab's world is Z-up (nose +x, fin +z), VRML and X3D are Y-up: the Transform Z_UP_TO_Y_UP turns one into the other, so the bodies move as in the lab.",
    `key: (t − ${num(world.start)} s) / ${num(world.span)} s, the fraction of the cycle; keyValue: axis x y z and angle in radians.`,
    ...world.bodies.map((b) => `${b.interpolator} turns ${b.body}: ${b.how}.`),
  ];
}

function partLines(w: Writer, part: BodyPart, paint: number): string[] {
  const color = part.color === 'paint' ? paint : PART_COLORS[part.color];
  const material: [string, string][] = [['diffuseColor', colorText(color)], ['specularColor', '0.2 0.2 0.2']];
  let shape: string[];
  let turn = false;
  switch (part.shape) {
    case 'box':
      shape = w.shape(material, 'Box', [['size', part.size.map(num).join(' ')]]);
      break;
    case 'sphere':
      shape = w.shape(material, 'Sphere', [['radius', num(part.radius)]]);
      break;
    case 'cone':
      shape = w.shape(material, 'Cone', [['bottomRadius', num(part.radius)], ['height', num(part.height)]]);
      turn = true;
      break;
    case 'cylinder':
      shape = w.shape(material, 'Cylinder', [['radius', num(part.radius)], ['height', num(part.height)]]);
      turn = true;
      break;
  }
  // Cones and cylinders stand along y in VRML; a turn of −90° about z lays them along +x.
  const fields: [string, string][] = [['translation', part.position.map(num).join(' ')]];
  if (turn) fields.push(['rotation', `0 0 1 ${num(-Math.PI / 2)}`]);
  return [...w.open('Transform', fields), ...indent(shape), w.close('Transform')];
}

function bodyLines(w: Writer, body: WorldBody): string[] {
  const paint = EXPORT_METHOD_COLORS[body.method];
  const parts = BODY_PARTS.flatMap((part) => partLines(w, part, paint));
  return [
    ...w.open('Transform', [['translation', `0 ${num(body.offset)} 0`]]),
    ...indent([
      ...w.open('Transform', [['rotation', rotationText(body.values[0]!)]], body.body),
      ...indent(parts),
      w.close('Transform'),
    ]),
    w.close('Transform'),
  ];
}

export interface WorldExport {
  readonly text: string;
  readonly world: World;
  /** In words: what was exported and how. */
  readonly summary: string;
}

export function exportWorld(scene: Scene, format: WorldFormat): WorldExport {
  const world = buildWorld(scene);
  const w = format === 'x3d-xml' ? xmlWriter() : classicWriter(format === 'x3d-classic');
  const view = viewpoint();
  const lines: string[] = [
    ...w.header(world, scene),
    w.leaf('WorldInfo', [['title', w.string('Gimbal Lab')]]),
    w.leaf('NavigationInfo', [['type', w.strings(['EXAMINE', 'ANY'])]]),
    w.leaf('Background', [['skyColor', '0.08 0.09 0.11']]),
    w.leaf('Viewpoint', [
      ['description', w.string('The stage')],
      ['position', view.position.map(num).join(' ')],
      ['orientation', rotationText(view.orientation)],
    ]),
    ...w.open('Transform', [['rotation', Y_UP_FROM_LAB_AXIS_ANGLE.map(num).join(' ')]], 'Z_UP_TO_Y_UP'),
    ...indent(world.bodies.flatMap((b) => bodyLines(w, b))),
    w.close('Transform'),
    w.leaf('TimeSensor', [['cycleInterval', num(world.span)], ['loop', w.bool(true)]], 'Clock'),
  ];
  // OI (the keys) first, so that importers which take the first interpolator take the keys.
  const ordered = [...world.bodies].sort((a, b) => Number(b.method === 'slerp') - Number(a.method === 'slerp'));
  for (const body of ordered) {
    const fractions = body.times.map((t) => num((t - world.start) / world.span));
    fractions[fractions.length - 1] = '1';
    lines.push(...w.interpolator(body, fractions, body.values.map(rotationText)));
  }
  for (const body of ordered) {
    lines.push(w.route('Clock', 'fraction_changed', body.interpolator, 'set_fraction'));
    lines.push(w.route(body.interpolator, 'value_changed', body.body, 'set_rotation'));
  }
  for (const body of ordered) {
    const line = w.export(body.interpolator);
    if (line) lines.push(line);
  }
  lines.push(...w.footer(), '');
  const label = WORLD_FILES[format].label;
  const direct = world.addedNote ? ` ${world.addedNote}` : '';
  const summary = `Exported ${/^[AEIOUX]/.test(label) ? 'an' : 'a'} ${label} world: ${world.bodies.map((b) => `${METHOD_LABELS[b.method]} (${b.times.length} keys)`).join(', ')} over ${num(+world.span.toFixed(6))} s.${direct}`;
  return { text: lines.join('\n'), world, summary };
}
