// Real files written outside this project (tests/fixtures, each one's origin and licence in its
// README), played by the reference players and compared with what the lab imports from them:
// X3D and VRML worlds with prototypes in X_ITE (its own TimeSensors running, nodes inside the
// prototype instances read through its scripting interface), and a glTF skin in three's
// GLTFLoader and AnimationMixer, its joints' local rotations and world orientations.
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { test, expect } from './fixtures';
import { angleBetween, openPlayer } from './exchange-player';
import { writeGlb } from '../unit/exchange/fixtures';

// GLTFLoader reads a .gltf's data: buffers with FileLoader, which reports progress with the
// browser's ProgressEvent; the test runs it in Node, which has Event but not ProgressEvent.
(globalThis as { ProgressEvent?: unknown }).ProgressEvent ??= class ProgressEvent extends Event {
  readonly lengthComputable: boolean;
  readonly loaded: number;
  readonly total: number;
  constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
    super(type);
    this.lengthComputable = init.lengthComputable ?? false;
    this.loaded = init.loaded ?? 0;
    this.total = init.total ?? 0;
  }
};

/** Players store floats: the lab's SLERP between the file's keys matches them this well (rad). */
const KEYS_TOLERANCE_RAD = 1e-5;

type Q = [number, number, number, number];
const mul = (a: Q, b: Q): Q => [
  a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
  a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
  a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
  a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
];
const conj = (q: Q): Q => [q[0], -q[1], -q[2], -q[3]];
/** Y-up from the lab's Z-up: −90° about x, as (w, x, y, z). A file's rotation r is Y_UP · q_lab · Y_UP⁻¹. */
const Y_UP: Q = [Math.SQRT1_2, -Math.SQRT1_2, 0, 0];
const inFile = (q: Q): Q => mul(mul(Y_UP, q), conj(Y_UP));

const fixture = (path: string) => readFile(new URL(`../fixtures/${path}`, import.meta.url));

async function importFile(page: Page, name: string, data: Buffer, track?: string | number, space?: 'local' | 'world', eulerFilter = false) {
  await page.getByRole('tab', { name: 'Share' }).click();
  const panel = page.getByRole('tabpanel', { name: 'Share' });
  await panel.getByLabel(/Import from a file/).setInputFiles({ name, mimeType: 'application/octet-stream', buffer: data });
  await expect.poll(async () => (await page.evaluate(() => window.gimbalLab.lastImport()))?.format ?? null).not.toBeNull();
  if (track !== undefined || space !== undefined) {
    const result = await page.evaluate(({ bytes, track, space, eulerFilter }) => window.gimbalLab.importBytes(bytes, { ...(track === undefined ? {} : { track }), ...(space ? { space } : {}), eulerFilter }), { bytes: [...data], track, space, eulerFilter });
    expect(result).toEqual({ ok: true });
  }
  return page.evaluate(() => window.gimbalLab.lastImport()!);
}

/** The lab's SLERP orientation at each time, (w, x, y, z). */
function labAt(page: Page, times: number[]): Promise<Q[]> {
  return page.evaluate((times) => times.map((t) => {
    const q = window.gimbalLab.sample(t).slerp!;
    return [q.w, q.x, q.y, q.z] as [number, number, number, number];
  }), times);
}

test.describe('real worlds with prototypes in X_ITE', () => {
  for (const [file, clock, transform, track, cycle, touch, what] of [
    ['xj3d/Rotor.x3d', '@0/T', '@0/F', undefined, 1, false, 'the X3D specification’s Rotor (ProtoDeclare, IS, the rate default)'],
    // Nancy walks when touched: the player's clock is started as a touch would.
    ['xj3d/NancyPrototypes.wrl', 'Walk_Time', 'hanim_r_knee/JointTransform', 'r_kneeRotInterp_BasicWalk', 2, true, 'H-Anim Nancy (Joint PROTOs, ROUTEs into instances)'],
  ] as const) {
    test(`${what} plays in X_ITE as the lab imports it`, async ({ app, page, context }) => {
      test.slow();
      await app.open();
      const data = await fixture(file);
      const report = await importFile(page, file.split('/')[1]!, data, track);
      expect(report.notes.join(' ')).toMatch(/prototypes expanded as players expand them/);
      const start = (await app.state()).keyframes[0]!.time;
      const player = await openPlayer(context);
      const samples = await player.playWorld(data.toString('utf8'), clock, [transform], 12, touch);
      const lab = await labAt(page, samples.map((s) => start + s.fraction * cycle));
      const errors = samples.map((s, i) => angleBetween(s.rotations[transform]!, inFile(lab[i]!)));
      const worst = Math.max(...errors);
      console.log(`X_ITE ${file} (${report.label}) against the import: max error ${worst} rad over ${samples.length} frames`);
      expect(samples.length).toBeGreaterThanOrEqual(12);
      // The frames turn: the comparison is not of a still pose.
      expect(Math.max(...samples.map((s) => angleBetween(s.rotations[transform]!, samples[0]!.rotations[transform]!)))).toBeGreaterThan(0.1);
      expect(worst).toBeLessThan(KEYS_TOLERANCE_RAD);
      expect(player.messages.filter((m) => m.startsWith('uncaught'))).toEqual([]);
    });
  }
});

test('H-Anim Nancy: the right knee’s world orientation (five Transforms through the Joint PROTOs, three of them walking) plays in X_ITE as the lab imports it', async ({ app, page, context }) => {
  test.slow();
  await app.open();
  const data = await fixture('xj3d/NancyPrototypes.wrl');
  const report = await importFile(page, 'NancyPrototypes.wrl', data, 'r_kneeRotInterp_BasicWalk', 'world', true);
  const chain = ['Humanoid/HumanoidTransform', 'hanim_HumanoidRoot/JointTransform', 'hanim_sacroiliac/JointTransform', 'hanim_r_hip/JointTransform', 'hanim_r_knee/JointTransform'];
  expect(report.spaceText).toBe(`world orientation: the parent chain composed (${chain.map((c) => c.replace('/', '.')).join(' → ')}), in the lab's axes`);
  expect(report.worstErrorDeg).toBeLessThanOrEqual(report.toleranceDeg);
  const player = await openPlayer(context);
  const samples = await player.playWorld(data.toString('utf8'), 'Walk_Time', chain, 12, true);
  const lab = await labAt(page, samples.map((s) => s.fraction * 2));
  const worlds = samples.map((s) => chain.reduce<Q>((q, c) => mul(q, s.rotations[c]!), [1, 0, 0, 0]));
  const errors = worlds.map((w, i) => angleBetween(w, inFile(lab[i]!)));
  console.log(`X_ITE Nancy right knee world orientation against the import: max error ${Math.max(...errors)} rad over ${samples.length} frames (reported ${report.worstErrorDeg}°)`);
  expect(Math.max(...errors)).toBeLessThan((report.worstErrorDeg * Math.PI) / 180 + KEYS_TOLERANCE_RAD);
  // The parents walk too: the world orientation is not the knee's own rotation.
  expect(Math.max(...samples.map((s, i) => angleBetween(worlds[i]!, s.rotations[chain[4]!]!)))).toBeGreaterThan(0.05);
});

test.describe('a real glTF skin in three’s GLTFLoader and AnimationMixer', () => {
  test('RiggedSimple: the child joint’s local rotation and its world orientation (animated parent) play as the lab imports them', async ({ app, page }) => {
    test.slow();
    await app.open();
    const data = await fixture('gltf-sample-models/RiggedSimple/RiggedSimple.gltf');
    const gltf = await new Promise<Loaded>((resolve, reject) =>
      new GLTFLoader().parse(data.toString('utf8'), '', (g) => resolve(g as unknown as Loaded), reject));
    const joint = findNode(gltf, 3);
    const mixer = new THREE.AnimationMixer(gltf.scene);
    play(mixer, gltf.animations[0]!);
    const clip = gltf.animations[0]!;
    const times = Array.from({ length: 41 }, (_, i) => 0.0416666 + (i / 40) * (2.0833330 - 0.0416666));
    const played = times.map((t) => {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      const local = joint.quaternion;
      const world = joint.getWorldQuaternion(new THREE.Quaternion());
      return { local: [local.w, local.x, local.y, local.z] as Q, world: [world.w, world.x, world.y, world.z] as Q };
    });
    expect(clip.duration).toBeCloseTo(2.083333, 5);

    // Its world orientation: the root's matrix, the parent joint's animated rotation and its own.
    const world = await importFile(page, 'RiggedSimple.gltf', data, 1, 'world');
    expect(world.spaceText).toMatch(/^world orientation: the parent chain composed \(node 0 → node 4 → node 2 → node 3\)/);
    const labWorld = await labAt(page, times);
    const worldErrors = played.map((p, i) => angleBetween(p.world, inFile(labWorld[i]!)));
    const allowed = (world.worstErrorDeg * Math.PI) / 180 + KEYS_TOLERANCE_RAD;
    console.log(`GLTFLoader RiggedSimple node 3 world orientation against the import: max error ${Math.max(...worldErrors)} rad (reported ${world.worstErrorDeg}° at tolerance ${world.toleranceDeg}°)`);
    expect(Math.max(...worldErrors)).toBeLessThan(allowed);
    // The parent chain matters, if little here: the root's +90° about x and the parent joint's
    // −89.6° nearly cancel, and the world orientation is 0.38° from the local rotation.
    expect(Math.max(...played.map((p) => angleBetween(p.world, p.local)))).toBeGreaterThan(0.005);

    // Its local rotation, re-expressed by its parents' fixed rotations (here the parent's channel holds its rest rotation).
    const local = await importFile(page, 'RiggedSimple.gltf', data, 1, 'local');
    expect(local.spaceText).toMatch(/^local: the node’s rotation relative to its parent/);
    const labLocal = await labAt(page, times);
    // The lab holds the local turn about world directions (frame · q · frame⁻¹, frame = the parents' rest turns):
    // undo it with three's own parent world quaternion at rest.
    mixer.setTime(0.0416666);
    gltf.scene.updateMatrixWorld(true);
    const parent = joint.parent!.getWorldQuaternion(new THREE.Quaternion());
    const frame: Q = [parent.w, parent.x, parent.y, parent.z];
    const localErrors = played.map((p, i) => angleBetween(p.local, mul(mul(conj(frame), inFile(labLocal[i]!)), frame)));
    console.log(`GLTFLoader RiggedSimple node 3 local rotation against the import: max error ${Math.max(...localErrors)} rad`);
    expect(Math.max(...localErrors)).toBeLessThan(KEYS_TOLERANCE_RAD);
  });
});

test('a chain whose parent and child both turn, at different key times: the world orientation in GLTFLoader is within the reported error of the import', async ({ app, page }) => {
  test.slow();
  await app.open();
  const s = Math.sin, c = Math.cos;
  // Shoulder (rest turn 90° about y) turns about x at 0, 1, 2 s; Elbow about z at 0, 0.5, 2 s.
  const glb = writeGlb({
    nodes: [{ name: 'Shoulder', children: [1], rotation: [0, Math.SQRT1_2, 0, Math.SQRT1_2] }, { name: 'Elbow' }],
    channels: [
      { node: 0, times: [0, 1, 2], values: [0, 0, 0, 1, s(0.5), 0, 0, c(0.5), s(1), 0, 0, c(1)] },
      { node: 1, times: [0, 0.5, 2], values: [0, 0, 0, 1, 0, 0, s(0.6), c(0.6), 0, 0, s(1.2), c(1.2)] },
    ],
  });
  const data = Buffer.from(glb);
  const gltf = await new Promise<Loaded>((resolve, reject) =>
    new GLTFLoader().parse(new Uint8Array(data).buffer, '', (g) => resolve(g as unknown as Loaded), reject));
  const elbow = findNode(gltf, 1);
  const mixer = new THREE.AnimationMixer(gltf.scene);
  play(mixer, gltf.animations[0]!);
  const times = Array.from({ length: 81 }, (_, i) => (i / 80) * 2);
  const played = times.map((t) => {
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    const w = elbow.getWorldQuaternion(new THREE.Quaternion());
    return [w.w, w.x, w.y, w.z] as Q;
  });
  // The Euler filter keeps the angles continuous, so the reported worst error is that of the reduction (not of a wrap at ±180°).
  const report = await importFile(page, 'chain.glb', data, 'Elbow', 'world', true);
  expect(report.worstErrorDeg).toBeLessThanOrEqual(report.toleranceDeg);
  expect(report.notes.join(' ')).toMatch(/the animated parents \(Shoulder\) played at the same times as this one/);
  const lab = await labAt(page, times);
  const errors = played.map((p, i) => angleBetween(p, inFile(lab[i]!)));
  console.log(`GLTFLoader two animated joints, Elbow's world orientation against the import: max error ${Math.max(...errors)} rad (reported ${report.worstErrorDeg}°, ${report.kept} keys of ${report.frames} samples)`);
  expect(Math.max(...errors)).toBeLessThan((report.worstErrorDeg * Math.PI) / 180 + KEYS_TOLERANCE_RAD);
  expect(report.worstErrorDeg).toBeGreaterThan(0);
  // On the keys of either channel, the import is the product itself.
  for (const t of [0, 0.5, 1, 2]) expect(errors[times.indexOf(t)]!).toBeLessThan((report.worstErrorDeg * Math.PI) / 180 + KEYS_TOLERANCE_RAD);
});

/** Plays a clip once and holds its end (repeating, the mixer would show t = duration as t = 0). */
function play(mixer: THREE.AnimationMixer, clip: THREE.AnimationClip): void {
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
}

interface Loaded {
  scene: THREE.Group;
  animations: THREE.AnimationClip[];
  parser: { associations: Map<THREE.Object3D, { nodes?: number }> };
}

/** The three.js object GLTFLoader made for glTF node `index` (its parser's associations). */
function findNode(gltf: Loaded, index: number): THREE.Object3D {
  let found: THREE.Object3D | null = null;
  gltf.scene.traverse((o) => {
    if (gltf.parser.associations.get(o)?.nodes === index) found = o;
  });
  if (!found) throw new Error(`no object for node ${index}`);
  return found;
}
