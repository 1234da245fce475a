// The lab's glTF export checked by the Khronos validator (npm gltf-validator) and read back by
// three's GLTFLoader: it validates, it is Y-up, and every body turns as the lab does.
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import validator from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { test, expect } from './fixtures';
import { writeGlb } from '../unit/exchange/fixtures';
import { angleBetween, HALF_TURNS } from './exchange-player';

/** Angle between two rotations, accurate near 0 (three's angleTo takes acos of a dot that rounding moves off 1). */
function turnBetween(a: THREE.Quaternion, b: THREE.Quaternion): number {
  const n = (q: THREE.Quaternion) => { const l = q.length(); return [q.w / l, q.x / l, q.y / l, q.z / l]; };
  return angleBetween(n(a), n(b));
}

/** glTF stores floats: SLERP from the keys matches the lab to float precision. */
const KEYS_TOLERANCE_RAD = 1e-5;
const BAKED_TOLERANCE_RAD = (0.1 * Math.PI) / 180;
/** Y-up from the lab's Z-up: −90° about x. */
const Y_UP = new THREE.Quaternion(-Math.SQRT1_2, 0, 0, Math.SQRT1_2);

const SCENES = {
  'the default scene': { order: 'XYZ', frame: 'intrinsic', compare: ['euler', 'slerp'], slerpPath: 'shortest', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [90, 60, 0] }, { time: 4, euler: [-30, 10, 170] }], time: 0 },
  "a 'direct'-path scene with NLERP and SQUAD": {
    order: 'ZXZ', frame: 'extrinsic', compare: ['nlerp', 'squad'], slerpPath: 'direct',
    keyframes: [{ time: 0.25, euler: [10, 20, 30] }, { time: 1.75, q: { w: -0.5, x: 0.5, y: -0.5, z: 0.5 } }, { time: 3.125, euler: [370, -45.5, 0.001] }],
    time: 0.25,
  },
  'the half-turn scene (keys flipped as the sampler does)': HALF_TURNS,
} as const;

const METHOD_OF: Record<string, string> = { SLERP: 'slerp', Euler_angles: 'euler', NLERP: 'nlerp', SQUAD: 'squad' };

async function exportGlb(page: Page): Promise<Buffer> {
  await page.getByRole('tab', { name: 'Share' }).click();
  const download = page.waitForEvent('download');
  await page.getByRole('tabpanel', { name: 'Share' }).getByRole('button', { name: 'Export glTF (.glb)' }).click();
  return readFile((await (await download).path())!);
}

function load(data: Buffer): Promise<{ scene: THREE.Group; animations: THREE.AnimationClip[] }> {
  const buffer = new Uint8Array(data).buffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', (gltf) => resolve(gltf), reject));
}

const labVector = (v: THREE.Vector3, q: THREE.Quaternion) => v.clone().applyQuaternion(q).applyQuaternion(Y_UP);

for (const [name, scene] of Object.entries(SCENES)) {
  test(`the glb of ${name} validates, is Y-up and turns every body as the lab does`, async ({ app, page }) => {
    await app.open();
    await page.evaluate((s) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(s))), scene);
    const data = await exportGlb(page);

    const report = await validator.validateBytes(new Uint8Array(data), { maxIssues: 0, writeTimestamp: false });
    console.log(`gltf-validator on ${name}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings, ${report.issues.numInfos} infos, ${report.issues.numHints} hints`);
    expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    expect(report.issues.numErrors).toBe(0);

    // Names as written in the file (three's loader turns spaces into underscores).
    const json = JSON.parse(data.subarray(20, 20 + data.readUInt32LE(12)).toString('utf8')) as { nodes: { name?: string }[] };
    expect(json.nodes.map((n) => n.name)).toEqual(expect.arrayContaining(['Z-up to Y-up', 'SLERP', 'SLERP stand', 'SLERP nose', 'SLERP fin tip', 'Light', 'Light target']));

    const gltf = await load(data);
    const named = (n: string) => gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(n))!;
    expect(turnBetween(named('Z-up to Y-up').quaternion, Y_UP)).toBeLessThan(1e-7);

    // The light keeps its direction: from where the stage's sun is, towards the origin.
    const light = gltf.scene.getObjectByProperty('type', 'DirectionalLight') as THREE.DirectionalLight;
    gltf.scene.updateMatrixWorld(true);
    const from = light.getWorldPosition(new THREE.Vector3());
    const to = light.target.getWorldPosition(new THREE.Vector3());
    expect(to.sub(from).normalize().angleTo(new THREE.Vector3(-2, 3, -5).normalize().applyQuaternion(Y_UP))).toBeLessThan(1e-5);

    const [clip] = gltf.animations;
    const mixer = new THREE.AnimationMixer(gltf.scene);
    // Played once and held at the end, so t = span shows the last key (a repeating clip would wrap to 0).
    const action = mixer.clipAction(clip!);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    const bodies = clip!.tracks.map((t) => gltf.scene.getObjectByName(t.name.split('.')[0]!)!);
    const start = scene.keyframes[0]!.time;
    const span = scene.keyframes[scene.keyframes.length - 1]!.time - start;
    const times = Array.from({ length: 201 }, (_, i) => (span * i) / 200);
    const lab = await page.evaluate(({ start, times }) => times.map((t) => window.gimbalLab.sample(start + t)), { start, times });
    const worst: Record<string, { rotation: number; nose: number; fin: number }> = {};
    times.forEach((t, i) => {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      for (const body of bodies) {
        const method = METHOD_OF[body.name]!;
        const s = lab[i]![method as 'slerp']!;
        const q = new THREE.Quaternion(s.x, s.y, s.z, s.w);
        const world = body.getWorldQuaternion(new THREE.Quaternion());
        const centre = body.getWorldPosition(new THREE.Vector3());
        const nose = body.getObjectByName(`${body.name}_nose`)!.getWorldPosition(new THREE.Vector3()).sub(centre);
        const fin = body.getObjectByName(`${body.name}_fin_tip`)!.getWorldPosition(new THREE.Vector3()).sub(centre);
        // In the lab the nose points along the body's +x and the fin tip sits at (−0.88, 0, 0.5).
        const e = worst[body.name] ?? { rotation: 0, nose: 0, fin: 0 };
        e.rotation = Math.max(e.rotation, turnBetween(world, Y_UP.clone().multiply(q)));
        e.nose = Math.max(e.nose, nose.angleTo(labVector(new THREE.Vector3(1, 0, 0), q)));
        e.fin = Math.max(e.fin, fin.angleTo(labVector(new THREE.Vector3(-0.88, 0, 0.5), q)));
        worst[body.name] = e;
      }
    });
    console.log(`GLTFLoader on ${name}: worst angles (rad) ${JSON.stringify(worst)}`);
    for (const [body, e] of Object.entries(worst)) {
      const tolerance = body === 'SLERP' ? KEYS_TOLERANCE_RAD : BAKED_TOLERANCE_RAD;
      expect(e.rotation, body).toBeLessThan(tolerance);
      expect(e.nose, body).toBeLessThan(tolerance);
      expect(e.fin, body).toBeLessThan(tolerance);
    }
    // At rest the fin points up in glTF's world, as it does in the lab.
    mixer.setTime(0);
    gltf.scene.updateMatrixWorld(true);
    const first = scene.keyframes[0]!;
    if ('euler' in first && first.euler.every((a: number) => a === 0)) {
      const slerp = named('SLERP');
      const up = named('SLERP fin tip').getWorldPosition(new THREE.Vector3()).sub(slerp.getWorldPosition(new THREE.Vector3()));
      expect(up.y).toBeGreaterThan(0.45);
    }
  });
}

test('a glb written by the test imports its rotation channels, and the lab’s own glb comes back as it left', async ({ app, page }) => {
  await app.open();
  await page.evaluate((s) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(s))), SCENES['the default scene']);
  const before = await app.state();
  const data = await exportGlb(page);
  expect(await page.evaluate((bytes) => window.gimbalLab.importBytes(bytes), [...data])).toEqual({ ok: true });
  const after = await app.state();
  expect(after.keyframes.map((k) => k.time)).toEqual([0, 2, 4]);
  after.keyframes.forEach((k, i) => {
    const e = before.keyframes[i]!.q;
    const d = Math.abs(k.q.w * e.w + k.q.x * e.x + k.q.y * e.y + k.q.z * e.z);
    expect(d).toBeGreaterThan(1 - 1e-12);
  });
  const report = await page.evaluate(() => window.gimbalLab.lastImport());
  expect(report!.format).toBe('glTF');
  expect(report!.tracks.map((t) => t.label)).toEqual([
    expect.stringMatching(/^node “SLERP” rotation, animation “Gimbal Lab” \(3 keys, LINEAR\)$/),
    expect.stringMatching(/^node “Euler angles” rotation/),
  ]);

  const glb = writeGlb({
    nodes: [{ name: 'Arm' }, { name: 'Hand' }],
    channels: [
      { node: 0, times: [0, 1], values: [0, 0, 0, 1, 0, 0.7071068, 0, 0.7071068] },
      { node: 1, times: [0, 0.5, 1], values: [0, 0, 0, 1, 0.3826834, 0, 0, 0.9238795, 0.7071068, 0, 0, 0.7071068], interpolation: 'STEP' },
    ],
  });
  expect(await page.evaluate((bytes) => window.gimbalLab.importBytes(bytes, { track: 'Hand' }), [...glb])).toEqual({ ok: true });
  expect((await app.state()).keyframes.map((k) => k.time)).toEqual([0, 0.499, 0.5, 0.999, 1]);
  const broken = glb.slice(0, 60);
  const result = await page.evaluate((bytes) => window.gimbalLab.importBytes(bytes), [...broken]);
  expect(result).toEqual({ ok: false, error: expect.stringMatching(/^byte 8: the header says the file is \d+ bytes, but it is 60/), line: 0, where: 'byte 8' });
});
