import { readFile } from 'node:fs/promises';
import { test, expect } from './fixtures';
test('shot', async ({ app, page }) => {
  await app.open();
  await page.getByRole('tab', { name: 'Share' }).click();
  const panel = page.getByRole('tabpanel', { name: 'Share' });
  for (const [name, file] of [['rigged', 'gltf-sample-models/RiggedSimple/RiggedSimple.gltf'], ['rotor', 'xj3d/Rotor.x3d'], ['nancy', 'xj3d/NancyPrototypes.wrl']]) {
    await panel.getByLabel(/Import from a file/).setInputFiles({ name: file.split('/').pop()!, mimeType: 'application/octet-stream', buffer: await readFile(`tests/fixtures/${file}`) });
    await expect(page.locator('#status')).toHaveText(/Imported/);
    const rotation = panel.getByRole('combobox', { name: 'Rotation' });
    if (await rotation.isVisible()) { await rotation.selectOption('world'); await expect(page.locator('#status')).toHaveText(/Imported/); }
    await panel.getByRole('combobox', { name: 'Track' }).scrollIntoViewIfNeeded();
    await page.screenshot({ path: `/tmp/shot-${name}.png` });
  }
});
