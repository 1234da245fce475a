import { chromium } from '@playwright/test';
import { findBrowser, LAUNCH_ARGS } from './scripts/find-browser.mjs';
const browser = await chromium.launch({ executablePath: findBrowser().path, args: LAUNCH_ARGS });
const page = await browser.newPage({ viewport: { width: 1280, height: 3400 } });
page.on('console', (m) => { if (m.type() === 'error') console.log('console error', m.text()); });
await page.goto('http://127.0.0.1:4431/');
await page.evaluate(() => window.gimbalLab.ready);
const only = process.env.ONLY ? process.env.ONLY.split(',').map(Number) : null;
const n = await page.locator('#lessons-nav button').count();
for (let i = 0; i < n; i++) {
  if (only && !only.includes(i + 1)) continue;
  await page.locator('#lessons-nav button').nth(i).click();
  await page.waitForTimeout(700);
  const box = await page.locator('#panel-lesson article').boundingBox();
  for (let k = 0, top = box.y; top < box.y + box.height; k++, top += 640) {
    await page.screenshot({ path: `/tmp/lshots/panel-${String(i + 1).padStart(2, '0')}-${k}.png`, clip: { x: box.x - 4, y: top, width: box.width + 8, height: Math.min(640, box.y + box.height - top) } });
  }
}
await browser.close();
