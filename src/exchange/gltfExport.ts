// glTF 2.0 binary (.glb) export: the bodies of the compared methods (and SLERP), animated as
// the lab plays them. Loaded on demand (import()) so three's exporter stays out of the first
// bundle.
//
// Axes: glTF is Y-up, the lab Z-up. Everything hangs under one root node, “Z-up to Y-up”,
// whose rotation is the change of basis (basis.ts); below it, positions and rotations are the
// lab's own, so a glTF viewer shows the body with its fin up as the lab does.
// Tracks: “SLERP” holds the keys themselves as a LINEAR rotation sampler, which players slerp
// the short way as the lab does (a 'direct' path and near half turns get the extra keys of
// shortArcKeys.ts). The other methods (Euler angles, NLERP, SQUAD) are baked on a grid that holds
// every key time and is refined until slerp between samples is within 0.1° of the lab (bake.ts).
// The tracks are the VRML/X3D worlds' (buildWorld), so every format plays the same segments.
// glTF stores rotations x, y, z, w (ours: [w, (x, y, z)]); times start at 0, shifted by the
// first key's time (glTF times cannot be negative).
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { dot, negate, type Quat } from '../math';
import type { Scene } from '../model/scene';
import { METHOD_LABELS } from '../text/methods';
import { EXPORT_METHOD_COLORS } from '../theme';
import { Y_UP_FROM_LAB } from './basis';
import { BODY_PARTS, PART_COLORS, type BodyPart } from './bodyShape';
import { buildWorld, worldMethods } from './worldExport';

/** Bodies stand this far apart along the lab's y axis, as in the VRML/X3D worlds. */
const SPACING = 2.4;
/** The light shines from here towards the origin (lab axes), as the stage's sun does. */
const LIGHT_FROM = new THREE.Vector3(2, -3, 5);
export const Y_UP_ROOT_NAME = 'Z-up to Y-up';

function partGeometry(part: BodyPart): THREE.BufferGeometry {
  switch (part.shape) {
    case 'box':
      return new THREE.BoxGeometry(...part.size);
    case 'sphere':
      return new THREE.SphereGeometry(part.radius, 16, 10);
    case 'cone':
      // Cones and cylinders stand along +y in three.js; −90° about z lays them along +x.
      return new THREE.ConeGeometry(part.radius, part.height, 16).rotateZ(-Math.PI / 2);
    case 'cylinder':
      return new THREE.CylinderGeometry(part.radius, part.radius, part.height, 16).rotateZ(-Math.PI / 2);
  }
}

function body(name: string, paint: number): THREE.Group {
  const group = new THREE.Group();
  group.name = name;
  const materials = new Map<number, THREE.MeshStandardMaterial>();
  const material = (color: number, label: string) => {
    let m = materials.get(color);
    if (!m) {
      m = new THREE.MeshStandardMaterial({ color, metalness: 0.05, roughness: 0.55, name: `${name} ${label}` });
      materials.set(color, m);
    }
    return m;
  };
  for (const part of BODY_PARTS) {
    const color = part.color === 'paint' ? paint : PART_COLORS[part.color];
    const mesh = new THREE.Mesh(partGeometry(part), material(color, part.color));
    mesh.name = `${name} ${part.name}`;
    mesh.position.set(...part.position);
    group.add(mesh);
  }
  return group;
}

/** x, y, z, w per key, each on the same side of S³ as the one before (what players slerp between). */
export function glTFValues(values: readonly Quat[]): number[] {
  const out: number[] = [];
  let previous: Quat | null = null;
  for (const raw of values) {
    const q: Quat = previous && dot(previous, raw) < 0 ? negate(raw) : raw;
    out.push(q.x, q.y, q.z, q.w);
    previous = q;
  }
  return out;
}

export interface GlbExport {
  readonly data: ArrayBuffer;
  /** In words: what was exported and how. */
  readonly summary: string;
}

export async function exportGlb(scene: Scene): Promise<GlbExport> {
  const root = new THREE.Scene();
  root.name = 'Gimbal Lab';
  const yUp = new THREE.Group();
  yUp.name = Y_UP_ROOT_NAME;
  yUp.quaternion.set(Y_UP_FROM_LAB.x, Y_UP_FROM_LAB.y, Y_UP_FROM_LAB.z, Y_UP_FROM_LAB.w);
  root.add(yUp);

  // The same tracks as the VRML/X3D worlds: keys and baked bodies, no segment near a half turn.
  const world = buildWorld(scene);
  const start = world.start;
  // SLERP first, so that importers which take the first track take the keys.
  const methods = worldMethods(scene).sort((a, b) => Number(b === 'slerp') - Number(a === 'slerp'));
  const tracks: THREE.KeyframeTrack[] = [];
  const parts: string[] = [];
  const added = world.addedNote;
  methods.forEach((method, i) => {
    const label = METHOD_LABELS[method];
    const stand = new THREE.Group();
    stand.name = `${label} stand`;
    stand.position.set(0, (i - (methods.length - 1) / 2) * -SPACING, 0);
    const b = body(label, EXPORT_METHOD_COLORS[method]);
    stand.add(b);
    yUp.add(stand);
    const track = world.bodies.find((w) => w.method === method)!;
    const { times, values } = track;
    parts.push(method === 'slerp'
      ? `${label} as ${times.length} LINEAR keys`
      : `${label} ${track.how.slice(track.how.indexOf('baked'))}`);
    b.quaternion.set(values[0]!.x, values[0]!.y, values[0]!.z, values[0]!.w);
    tracks.push(new THREE.QuaternionKeyframeTrack(`${b.uuid}.quaternion`, times.map((t) => t - start), glTFValues(values)));
  });

  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.name = 'Light';
  light.position.copy(LIGHT_FROM);
  // glTF lights shine along their node's −z: turn −z towards the origin, and keep the target
  // a child at (0, 0, −1), the one place from which the exporter can keep the direction.
  light.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, -1), LIGHT_FROM.clone().negate().normalize());
  light.target.position.set(0, 0, -1);
  light.target.name = 'Light target';
  light.add(light.target);
  yUp.add(light);

  const clip = new THREE.AnimationClip('Gimbal Lab', -1, tracks);
  const data = await new GLTFExporter().parseAsync(root, { binary: true, animations: [clip] });
  if (!(data instanceof ArrayBuffer)) throw new TypeError('the glTF exporter returned JSON where a binary was asked for');
  return { data, summary: `glTF exported, Y-up under the node “${Y_UP_ROOT_NAME}”: ${parts.join('; ')}.${added ? ` ${added}` : ''}` };
}
