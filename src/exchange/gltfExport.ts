// glTF 2.0 binary (.glb) export of the current keys: two bodies side by side, animated the two
// ways the lab compares. Loaded on demand (import()) so three's exporter stays out of the
// first bundle.
//  - "SLERP": the keys themselves as a LINEAR rotation sampler, which glTF players interpolate
//    with slerp. Players take the shorter arc, so consecutive keys are sign-aligned first; if
//    the scene asks for the 'direct' path and some pair would go the long way, that body is
//    baked densely instead, so it plays as the lab shows it.
//  - "Euler angles": baked densely (EULER_SAMPLES_PER_S), since no player interpolates
//    Euler angles the way the lab's naive method does.
// glTF rotations are unit quaternions stored x, y, z, w; ours are [w, (x, y, z)]. Times start
// at 0 (glTF times cannot be negative), shifted by the first key's time.
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { dot, type Method, type Quat } from '../math';
import { orientationAt } from '../model/sampling';
import { keyRange, type Scene } from '../model/scene';
import { METHOD_COLORS } from '../theme';

/** Dense baking rate: 30 samples per second keep the Euler path within a fraction of a degree. */
export const EULER_SAMPLES_PER_S = 30;
/** Bodies stand this far apart along x. */
const SPACING = 1.6;

function body(name: string, color: number): THREE.Group {
  const material = new THREE.MeshStandardMaterial({ color, metalness: 0.1, roughness: 0.6, name: `${name} paint` });
  const dark = new THREE.MeshStandardMaterial({ color: 0x222831, roughness: 0.8, name: `${name} trim` });
  const group = new THREE.Group();
  group.name = name;
  // Nose along +x, fin up along +y, wings along ±z: every orientation is unambiguous.
  const hull = new THREE.Mesh(new THREE.BoxGeometry(1, 0.22, 0.3), material);
  hull.name = `${name} hull`;
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.15, 0.35, 16), dark);
  nose.name = `${name} nose`;
  nose.rotation.z = -Math.PI / 2;
  nose.position.x = 0.67;
  const fin = new THREE.Mesh(new THREE.BoxGeometry(0.25, 0.3, 0.04), dark);
  fin.name = `${name} fin`;
  fin.position.set(-0.35, 0.25, 0);
  const wing = new THREE.Mesh(new THREE.BoxGeometry(0.3, 0.04, 1.1), material);
  wing.name = `${name} wing`;
  wing.position.x = 0.05;
  group.add(hull, nose, fin, wing);
  return group;
}

/** x, y, z, w order, as glTF stores rotations. */
function pushQuat(values: number[], q: Quat): void {
  values.push(q.x, q.y, q.z, q.w);
}

/** The scene's orientation for `method`, sampled evenly from the first key to the last. */
export function bakeTrack(scene: Scene, method: Method, samplesPerSecond = EULER_SAMPLES_PER_S): { times: number[]; values: number[] } {
  const { start, end } = keyRange(scene);
  const count = Math.max(2, Math.ceil((end - start) * samplesPerSecond) + 1);
  const times: number[] = [];
  const values: number[] = [];
  let previous: Quat | null = null;
  for (let i = 0; i < count; i++) {
    const t = i === count - 1 ? end : start + ((end - start) * i) / (count - 1);
    let q = orientationAt(scene, method, t);
    // Neighbouring samples on the same side of S³, so the player's slerp between them is short.
    if (previous && dot(previous, q) < 0) q = { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
    times.push(t - start);
    pushQuat(values, q);
    previous = q;
  }
  return { times, values };
}

/** The keys as they are, each sign-aligned with the one before (what 'shortest' slerp does). */
export function keyTrack(scene: Scene): { times: number[]; values: number[] } {
  const start = keyRange(scene).start;
  const times: number[] = [];
  const values: number[] = [];
  let previous: Quat | null = null;
  for (const key of scene.keyframes) {
    let q = key.q;
    if (previous && dot(previous, q) < 0) q = { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
    times.push(key.time - start);
    pushQuat(values, q);
    previous = q;
  }
  return { times, values };
}

/** True when 'direct' SLERP takes a long arc somewhere, which no glTF player would reproduce from the keys. */
function directGoesLong(scene: Scene): boolean {
  return scene.slerpPath === 'direct' && scene.keyframes.some((k, i) => i > 0 && dot(scene.keyframes[i - 1]!.q, k.q) < 0);
}

export interface GlbExport {
  readonly data: ArrayBuffer;
  /** In words: what was exported and how. */
  readonly summary: string;
}

export async function exportGlb(scene: Scene): Promise<GlbExport> {
  const root = new THREE.Scene();
  root.name = 'Gimbal Lab';
  const euler = body('Euler angles', METHOD_COLORS.euler);
  euler.position.x = -SPACING / 2;
  const slerp = body('SLERP', METHOD_COLORS.slerp);
  slerp.position.x = SPACING / 2;
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.name = 'Light';
  light.position.set(2, 4, 3);
  root.add(euler, slerp, light);

  const bakedSlerp = directGoesLong(scene);
  const eulerTrack = bakeTrack(scene, 'euler');
  const slerpTrack = bakedSlerp ? bakeTrack(scene, 'slerp') : keyTrack(scene);
  const clip = new THREE.AnimationClip('Euler angles against SLERP', -1, [
    new THREE.QuaternionKeyframeTrack(`${euler.uuid}.quaternion`, eulerTrack.times, eulerTrack.values),
    new THREE.QuaternionKeyframeTrack(`${slerp.uuid}.quaternion`, slerpTrack.times, slerpTrack.values),
  ]);
  const data = await new GLTFExporter().parseAsync(root, { binary: true, animations: [clip] });
  if (!(data instanceof ArrayBuffer)) throw new TypeError('the glTF exporter returned JSON where a binary was asked for');
  const slerpHow = bakedSlerp
    ? `SLERP baked at ${EULER_SAMPLES_PER_S} samples/s (its direct path goes the long way, which players would not)`
    : `SLERP as ${scene.keyframes.length} linear rotation keys`;
  return {
    data,
    summary: `glTF exported: Euler angles baked at ${EULER_SAMPLES_PER_S} samples/s (${eulerTrack.times.length} samples), ${slerpHow}.`,
  };
}
