import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { angleBetween, openPlayer } from './exchange-player';

const SCENE = {
  order: 'XYZ', frame: 'intrinsic', compare: ['euler', 'slerp'], slerpPath: 'shortest',
  keyframes: [
    { time: 0.5, euler: [0, 0, 0] },
    { time: 1.25, euler: [90, 60, 0] },
    { time: 2.5, euler: [-30, 10, 170] },
  ],
  time: 0.5,
} as const;

async function exportText(page: Page, button: string): Promise<string> {
  await page.getByRole('tab', { name: 'Share' }).click();
  const download = page.waitForEvent('download');
  await page.getByRole('tabpanel', { name: 'Share' }).getByRole('button', { name: button }).click();
  return readFile((await (await download).path())!, 'utf8');
}

test('smoke: X_ITE plays the VRML export', async ({ app, page, context }) => {
  test.slow();
  await app.open();
  await page.evaluate((s) => window.gimbalLab.setScene(JSON.parse(JSON.stringify(s))), SCENE);
  const text = await exportText(page, 'Export VRML97 (.wrl)');
  const player = await openPlayer(context);
  const samples = await player.playWorld(text, 'Clock', ['SLERP_BODY', 'EULER_BODY']);
  const lab = await page.evaluate((fs) => fs.map((f) => { const s = window.gimbalLab.sample(0.5 + 2 * f); return { slerp: [s.slerp.w, s.slerp.x, s.slerp.y, s.slerp.z], euler: [s.euler.w, s.euler.x, s.euler.y, s.euler.z] }; }), samples.map((s) => s.fraction));
  const errS = Math.max(...samples.map((s, i) => angleBetween(s.rotations.SLERP_BODY!, lab[i]!.slerp)));
  const errE = Math.max(...samples.map((s, i) => angleBetween(s.rotations.EULER_BODY!, lab[i]!.euler)));
  console.log(samples.length, errS, errE, player.messages);
});
