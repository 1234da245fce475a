// The lab's VRML97 and X3D exports played in a real X3D browser (X_ITE), by their own
// TimeSensor: the bodies turn as the lab's sample says. And standard worlds written by hand
// import with the timing and turns X_ITE plays them with.
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { angleBetween, HALF_TURNS, openPlayer, type Player } from './exchange-player';
import { STANDARD_WORLD, STANDARD_WORLD_XML } from '../unit/exchange/fixtures';

/** SLERP from the keys must match the lab this well (rad); X_ITE stores fields as floats. */
const KEYS_TOLERANCE_RAD = 1e-5;
/** Baked methods are promised within 0.1°. */
const BAKED_TOLERANCE_RAD = (0.1 * Math.PI) / 180;
/** Y-up from the lab's Z-up: −90° about x, as (w, x, y, z). */
const Y_UP: [number, number, number, number] = [Math.SQRT1_2, -Math.SQRT1_2, 0, 0];

const SHORTEST = {
  order: 'XYZ', frame: 'intrinsic', compare: ['euler', 'slerp'], slerpPath: 'shortest',
  keyframes: [
    { time: 0.5, euler: [0, 0, 0] },
    { time: 1.25, euler: [90, 60, 0] },
    { time: 2.5, euler: [-30, 10, 170] },
  ],
  time: 0.5,
} as const;

/** Keys whose stored signs make 'direct' go the long way round; NLERP and SQUAD compared. */
const DIRECT = {
  order: 'ZYX', frame: 'extrinsic', compare: ['nlerp', 'squad'], slerpPath: 'direct',
  keyframes: [
    { time: 0, q: { w: 1, x: 0, y: 0, z: 0 } },
    { time: 1, q: { w: -0.5, x: 0.5, y: -0.5, z: 0.5 } },
    { time: 2, q: { w: 0.2, x: 0.9, y: 0.1, z: -0.3742 } },
  ],
  time: 0,
} as const;

const FORMATS = [
  ['VRML97', 'Export VRML97 (.wrl)'],
  ['X3D classic', 'Export X3D classic (.x3dv)'],
  ['X3D XML', 'Export X3D XML (.x3d)'],
] as const;

type Q = [number, number, number, number];
const mul = (a: Q, b: Q): Q => [
  a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
  a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
  a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
  a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
];
const conj = (q: Q): Q => [q[0], -q[1], -q[2], -q[3]];

async function exportText(page: Page, button: string): Promise<string> {
  await page.getByRole('tab', { name: 'Share' }).click();
  const download = page.waitForEvent('download');
  await page.getByRole('tabpanel', { name: 'Share' }).getByRole('button', { name: button }).click();
  return readFile((await (await download).path())!, 'utf8');
}

/** The lab's orientation of each method at start + fraction × span, as (w, x, y, z). */
async function labSamples(page: Page, start: number, span: number, fractions: number[]): Promise<Record<string, Q>[]> {
  return page.evaluate(({ start, span, fractions }) => fractions.map((f) => {
    const s = window.gimbalLab.sample(start + f * span);
    return Object.fromEntries(Object.entries(s).map(([m, q]) => [m, [q.w, q.x, q.y, q.z]]));
  }), { start, span, fractions }) as Promise<Record<string, Q>[]>;
}

let player: Player;

test.describe('exported worlds in X_ITE', () => {
  for (const [scene, name, bodies] of [
    [SHORTEST, 'a shortest-path scene', { SLERP_BODY: 'slerp', EULER_BODY: 'euler' }],
    [DIRECT, "a 'direct'-path scene (extra keys)", { SLERP_BODY: 'slerp', NLERP_BODY: 'nlerp', SQUAD_BODY: 'squad' }],
    [HALF_TURNS, 'the half-turn scene (keys flipped as the sampler does)', { SLERP_BODY: 'slerp', EULER_BODY: 'euler' }],
  ] as const) {
    for (const [format, button] of FORMATS) {
      test(`${format}: ${name} plays by its own TimeSensor as the lab samples it`, async ({ app, page, context }) => {
        test.slow(); // X_ITE renders with SwiftShader and plays in real time
        await app.open();
        await page.evaluate((s) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(s))), scene);
        const text = await exportText(page, button);
        player = await openPlayer(context);
        const names = Object.keys(bodies);
        const samples = await player.playWorld(text, 'Clock', names);
        expect(samples.length).toBeGreaterThanOrEqual(12);
        // The wrapper is exactly the change of basis, so the body's world rotation is
        // Y_UP · r and matches Y_UP · q_lab exactly when r matches q_lab.
        expect(angleBetween(await player.rotationOf('Z_UP_TO_Y_UP'), Y_UP)).toBeLessThan(1e-7);
        const start = scene.keyframes[0]!.time;
        const span = scene.keyframes[scene.keyframes.length - 1]!.time - start;
        const lab = await labSamples(page, start, span, samples.map((s) => s.fraction));
        const worst: Record<string, number> = {};
        for (const [body, method] of Object.entries(bodies)) {
          worst[body] = Math.max(...samples.map((s, i) => angleBetween(mul(Y_UP, s.rotations[body]!), mul(Y_UP, lab[i]![method]!))));
        }
        console.log(`X_ITE ${format}, ${name}: max error (rad) ${JSON.stringify(worst)} over ${samples.length} frames`);
        for (const [body, error] of Object.entries(worst)) {
          expect(error, body).toBeLessThan(body === 'SLERP_BODY' ? KEYS_TOLERANCE_RAD : BAKED_TOLERANCE_RAD);
        }
        expect(player.messages.filter((m) => m.startsWith('error') || m.startsWith('uncaught'))).toEqual([]);
      });
    }
  }
});

test.describe('standard worlds written by hand', () => {
  for (const [name, text, file] of [['VRML97', STANDARD_WORLD, 'spin.wrl'], ['X3D XML', STANDARD_WORLD_XML, 'spin.x3d']] as const) {
    test(`a ${name} world with a 4 s TimeSensor imports as X_ITE plays it`, async ({ app, page, context }) => {
      test.slow();
      await app.open();
      await page.getByRole('tab', { name: 'Share' }).click();
      const panel = page.getByRole('tabpanel', { name: 'Share' });
      await panel.getByLabel(/Import from a file/).setInputFiles({ name: file, mimeType: 'model/vrml', buffer: Buffer.from(text) });
      await expect.poll(async () => (await app.state()).keyframes.at(-1)!.time).toBe(4);
      await expect(panel.getByRole('list', { name: 'What was read' })).toContainText('cycleInterval of TimeSensor Clock (4 s)');
      player = await openPlayer(context);
      const samples = await player.playWorld(text, 'Clock', ['Body']);
      const lab = await labSamples(page, 0, 4, samples.map((s) => s.fraction));
      // Body turns in the world's Y-up axes; the lab holds the same turns in its Z-up axes:
      // X_ITE's rotation r is Y_UP · q_lab · Y_UP⁻¹.
      const worst = Math.max(...samples.map((s, i) => angleBetween(s.rotations.Body!, mul(mul(Y_UP, lab[i]!.slerp!), conj(Y_UP)))));
      console.log(`X_ITE ${name} hand-written world against the import: max error ${worst} rad over ${samples.length} frames`);
      expect(worst).toBeLessThan(KEYS_TOLERANCE_RAD);
    });
  }
});
