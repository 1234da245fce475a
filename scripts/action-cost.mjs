// What one test action costs in CPU time, summed over every process of the browser (its own, the
// page's renderer, the GPU process, utilities) and the Node process driving it: the end-to-end
// suite is CPU-bound on a 2-core machine, so this, not a test's wall time, is what a faster
// suite has to cut. CPU time is read from /proc (Linux), so it holds on a loaded machine too.
//
// Usage: node scripts/action-cost.mjs [DIST] [-- extra Chromium flags …]
//   DIST: a built site (default dist; `npx vite build` first). Extra flags are added to the
//   launch flags the tests use (scripts/find-browser.mjs), replacing one of the same name, so a
//   flag's effect can be read off beside a run without it.
import { readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { chromium } from '@playwright/test';
import { findTestBrowser, LAUNCH_ARGS, HOW_TO_GET_ONE } from './find-browser.mjs';
import { startServer } from './serve-dist.mjs';

if (process.platform !== 'linux') throw new Error('action-cost reads CPU times from /proc: Linux only');
const split = process.argv.indexOf('--');
const dist = (split < 0 ? process.argv.slice(2) : process.argv.slice(2, split))[0] ?? 'dist';
const extra = split < 0 ? [] : process.argv.slice(split + 1);
// The end-to-end tests' browser (their headless shell where the system has one; GIMBAL_LAB_BROWSER names another).
const found = findTestBrowser();
if (!found) throw new Error(HOW_TO_GET_ONE);

/** CPU milliseconds of the process tree whose root's command line holds `tag`, by process type. */
function treeCpu(tag) {
  const procs = new Map();
  for (const pid of readdirSync('/proc').filter((name) => /^\d+$/.test(name))) {
    try {
      const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
      // utime and stime, in clock ticks (100 a second on Linux).
      procs.set(pid, { parent: fields[1], ms: (Number(fields[11]) + Number(fields[12])) * 10, cmd: readFileSync(`/proc/${pid}/cmdline`, 'utf8') });
    } catch {
      // The process ended meanwhile.
    }
  }
  const children = new Map();
  for (const [pid, p] of procs) children.set(p.parent, [...(children.get(p.parent) ?? []), pid]);
  const out = {};
  const walk = (pid) => {
    const p = procs.get(pid);
    const type = p.cmd.match(/--type=([a-z-]+)/)?.[1] ?? 'browser';
    out[type] = (out[type] ?? 0) + p.ms;
    for (const child of children.get(pid) ?? []) walk(child);
  };
  const root = [...procs].find(([, p]) => p.cmd.includes(tag) && !p.cmd.includes('--type='));
  if (root) walk(root[0]);
  return out;
}

const nodeMs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};

const server = await startServer(0, resolve(dist));
const port = server.address().port;
const tag = `--gimbal-lab-action-cost=${process.pid}`;
const names = new Set(extra.map((flag) => flag.split('=')[0]));
const browser = await chromium.launch({ executablePath: found.path, args: [...LAUNCH_ARGS.filter((flag) => !names.has(flag.split('=')[0])), ...extra, tag] });
const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, locale: 'en-US', serviceWorkers: 'block' });
const page = await context.newPage();
/** Loads the app in `into` and waits until it is ready and drawn. */
async function openApp(into) {
  await into.goto(`http://127.0.0.1:${port}/`);
  await into.waitForFunction(() => window.gimbalLab !== undefined);
  await into.evaluate(() => window.gimbalLab.ready.then(() => window.gimbalLab.settled()));
}
await openApp(page);

console.log(`CPU ms per action (1280×720, ${found.path}, ${extra.length ? extra.join(' ') : 'the tests\' launch flags'}), by process:`);
async function measure(name, count, action) {
  const before = treeCpu(tag);
  const node = nodeMs();
  const started = performance.now();
  for (let i = 0; i < count; i++) await action(i);
  const after = treeCpu(tag);
  const per = Object.fromEntries(Object.keys(after).filter((k) => k !== 'zygote').map((k) => [k, (after[k] - (before[k] ?? 0)) / count]));
  per.node = (nodeMs() - node) / count;
  const total = Object.values(per).reduce((sum, ms) => sum + ms, 0);
  const parts = Object.entries(per).sort((a, b) => b[1] - a[1]).map(([k, ms]) => `${k} ${ms.toFixed(1)}`).join(', ');
  console.log(`  ${name.padEnd(44)} ${total.toFixed(1).padStart(6)}  (${parts}; wall ${((performance.now() - started) / count).toFixed(0)} ms)`);
}

await measure('a round trip (page.evaluate of nothing)', 200, () => page.evaluate(() => 0));
await measure('a locator read (textContent)', 100, () => page.locator('#status').textContent());
await measure('a write of the address (history.replaceState)', 100, (i) =>
  page.evaluate((i) => history.replaceState(history.state, '', `${location.hash.replace(/&cost=\d+$/, '')}&cost=${i}`), i));
await measure('a state change drawn (seek, then settled)', 40, (i) =>
  page.evaluate((t) => {
    window.gimbalLab.seek(t);
    return window.gimbalLab.settled();
  }, (i % 10) * 0.37));
await measure('a lesson opened (setScene, then settled)', 14, async (i) => {
  const ids = await page.locator('#lessons-nav button').evaluateAll((buttons) => buttons.map((b) => b.dataset.lesson).filter(Boolean));
  await page.evaluate((lesson) => {
    window.gimbalLab.setScene({ lesson });
    return window.gimbalLab.settled();
  }, ids[i % ids.length]);
});
await measure('a screenshot (the viewport, as a PNG)', 10, () => page.screenshot());
// axe, injected once as the specs do (tests/e2e/fixtures.ts), then run on the whole page.
await page.evaluate(readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8'));
await measure('an axe run on the whole page (WCAG 2.x A, AA)', 5, () =>
  page.evaluate(() => window.axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] }, resultTypes: ['violations'] }).then(() => 0)));
await measure('a page load (the app opened anew, ready, settled)', 4, async () => {
  await page.goto('about:blank');
  await openApp(page);
});
// Closed after the measurement: a closed page's renderer leaves /proc, and its CPU time with it.
const opened = [];
await measure('a browser context and page opened, the app loaded', 3, async () => {
  const other = await browser.newContext({ viewport: { width: 1280, height: 720 }, locale: 'en-US', serviceWorkers: 'block' });
  opened.push(other);
  await openApp(await other.newPage());
});
await measure('a reset (reset, then settled)', 10, () => page.evaluate(() => window.gimbalLab.reset().then(() => window.gimbalLab.settled())));

for (const other of opened) await other.close();
await browser.close();
server.close();
