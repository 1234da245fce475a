// npm run bench — prints figures; asserts nothing (these machines are noisy).
//   part 1: the math core against three.js and gl-matrix (speed ratios, slerp accuracy)
//   part 2: the built app in headless Chromium at 1280×720 (frame interval, frame CPU time,
//           time to ready, JS size, transfer, idle frames, heap growth while playing)
//   part 3: the app where users meet it beyond that — devicePixelRatio 2 at 1280×720,
//           presenter mode at 1920×1080, the CPU throttled 4× (CDP) — each beside a bare
//           three.js page measured in the same conditions right after it
//   part 4: start-up with the CPU throttled 4×, in rounds (the app, the reference's first frame,
//           and, given BENCH_BASELINE_DIST, another build of the app, one after the other), and
//           the initial JS (the entry script and its modulepreloads, gzip) beside its budget
//   part 5: drag latency: from one pointer move on a ring (and one arrow key on a ring's
//           slider) to the end of the frame that draws it (the pointer in a steady drag, and
//           one move per frame), beside the reference drawing on input, the two measured in
//           alternating rounds
//   and last, one table of every figure of the issue beside the reference measured with it.
// Flags: --math-only, --browser-only, --quick (30 s of playback instead of 120 s for heap),
// --conditions-only (parts 3 to 5 alone), --startup-only, --latency-only (part 4 or 5 alone).
// BENCH_NO_BUILD=1 measures the build in BENCH_DIST as it is, without building it first.
// BENCH_BASELINE_DIST (a folder with another build, e.g. of main) adds that build's start-up
// beside this one's, measured in the same rounds (served on BENCH_PORT + 2).
// BENCH_PORT (default 4390; the reference page uses the next port) and BENCH_DIST (default
// dist) let several checkouts on one machine run the benchmark without sharing a server.
import { build } from 'vite';
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { loadavg } from 'node:os';
import { join, resolve } from 'node:path';

const args = new Set(process.argv.slice(2));
const ROOT = resolve(import.meta.dirname, '..');
const OUT = join(ROOT, 'node_modules', '.cache', 'gimbal-bench');
const PORT = Number(process.env.BENCH_PORT ?? 4390);
const REFERENCE_PORT = PORT + 1;
const DIST = resolve(ROOT, process.env.BENCH_DIST ?? 'dist');
const VIEWPORT = { width: 1280, height: 720 };
const BASELINE_PORT = PORT + 2;
const BASELINE = process.env.BENCH_BASELINE_DIST ? resolve(process.env.BENCH_BASELINE_DIST) : null;

/** The summary table's rows: one figure of the issue, the app's value beside the reference's. */
const summary = [];
/** `better`: 'lower' (times) or 'higher' (throughputs), so the ratio reads "app as good as the reference" at ≥ 1 either way. */
function figure(what, app, reference, unit, budget, better = 'lower') {
  summary.push({ what, app, reference, unit, budget, better, load: loadavg()[0] });
}
async function mathPart() {
  mkdirSync(OUT, { recursive: true });
  await build({
    root: ROOT,
    logLevel: 'warn',
    configFile: false,
    build: {
      ssr: join(ROOT, 'bench', 'math.ts'),
      outDir: OUT,
      emptyOutDir: false,
      target: 'node20',
      minify: false,
      rollupOptions: { output: { entryFileNames: 'math.mjs' } },
    },
    ssr: { noExternal: true },
  });
  // A separate process so the JIT state of the build does not colour the figures.
  const json = join(OUT, 'math.json');
  const run = spawnSync(process.execPath, [join(OUT, 'math.mjs')], { stdio: 'inherit', env: { ...process.env, BENCH_MATH_JSON: json } });
  if (run.status !== 0) throw new Error('math benchmark failed');
  for (const { op, ours, three } of JSON.parse(readFileSync(json, 'utf8'))) {
    figure(`math: ${op} (M ops per CPU second)`, ours / 1e6, three / 1e6, 'M/s', '≥ 1.0× three.js', 'higher');
  }
}

function percentile(sorted, p) {
  if (sorted.length === 0) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.ceil((p / 100) * sorted.length) - 1));
  return sorted[i];
}

/** Median and p95 of the intervals between animation frames over `ms`, measured in the page. */
function frameIntervals(page, ms) {
  return page.evaluate(async (ms) => {
    const stamps = [];
    const start = performance.now();
    await new Promise((ok) => {
      const tick = (now) => {
        stamps.push(now);
        if (now - start < ms) requestAnimationFrame(tick);
        else ok();
      };
      requestAnimationFrame(tick);
    });
    return stamps.slice(1).map((t, i) => t - stamps[i]).sort((a, b) => a - b);
  }, ms);
}

/**
 * The same browser on the same machine at the same moment, drawing a bare three.js page:
 * N lit tori of 1024 triangles each on a full-window canvas. The app's frame interval is
 * only meaningful next to this (a loaded or slower machine slows both).
 */
async function startReference(startServer) {
  const dir = join(OUT, 'reference');
  mkdirSync(dir, { recursive: true });
  copyFileSync(join(ROOT, 'bench', 'reference.html'), join(dir, 'index.html'));
  for (const f of ['three.module.js', 'three.core.js']) copyFileSync(join(ROOT, 'node_modules', 'three', 'build', f), join(dir, f));
  return startServer(REFERENCE_PORT, dir);
}

/**
 * The reference page's frame interval (median, p95) with `tori` tori, in a fresh context of
 * the given conditions: viewport, deviceScaleFactor (the page then draws at that ratio), and
 * a CPU throttling rate (1: none).
 */
async function referenceFrames(browser, { tori = 4, viewport = VIEWPORT, deviceScaleFactor = 1, cpuRate = 1 } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor });
  try {
    const page = await context.newPage();
    if (cpuRate !== 1) await (await context.newCDPSession(page)).send('Emulation.setCPUThrottlingRate', { rate: cpuRate });
    await page.goto(`http://127.0.0.1:${REFERENCE_PORT}/?tori=${tori}&ratio=device`);
    await page.waitForTimeout(1000);
    const intervals = await frameIntervals(page, 4000);
    return { tori, median: percentile(intervals, 50), p95: percentile(intervals, 95) };
  } finally {
    await context.close();
  }
}

/**
 * Intervals between the app's rendered frames over `ms` of playback, measured in the page,
 * after `settleMs` of playing first (the adaptive drawing resolution finds its level), and
 * the pixel ratio the last frame was drawn at. Leaves the app playing.
 */
function playingFrames(page, ms, settleMs = 0) {
  return page.evaluate(async ({ ms, settleMs }) => {
    window.gimbalLab.play();
    const wait = (t) => new Promise((ok) => {
      const start = performance.now();
      const tick = () => (performance.now() - start < t ? requestAnimationFrame(tick) : ok());
      requestAnimationFrame(tick);
    });
    await wait(settleMs);
    const stamps = [];
    let lastCount = window.gimbalLab.stats().framesRendered;
    const start = performance.now();
    await new Promise((ok) => {
      const tick = (now) => {
        const count = window.gimbalLab.stats().framesRendered;
        if (count !== lastCount) stamps.push(now);
        lastCount = count;
        if (now - start < ms) requestAnimationFrame(tick);
        else ok();
      };
      requestAnimationFrame(tick);
    });
    const { frameCpuMs, views, pixelRatio } = window.gimbalLab.stats();
    const intervals = stamps.slice(1).map((t, i) => t - stamps[i]).sort((a, b) => a - b);
    return { intervals, cpu: [...(frameCpuMs ?? [])].sort((a, b) => a - b), views, pixelRatio };
  }, { ms, settleMs });
}

/** The pixel ratio of the frame drawn once the paused app has stood still for a moment. */
function stillPixelRatio(page) {
  return page.evaluate(async () => {
    window.gimbalLab.pause();
    await new Promise((ok) => setTimeout(ok, 600));
    return window.gimbalLab.stats().pixelRatio;
  });
}

/**
 * One condition users meet (part 3): a fresh context with the viewport, deviceScaleFactor and
 * CPU throttling given, the app opened (time to ready on the page clock), optionally put in
 * presenter mode, then played: frame interval after a second of playing, the pixel ratio
 * while playing and once still. The reference page follows in the same conditions.
 */
async function condition(browser, name, { viewport = VIEWPORT, deviceScaleFactor = 1, cpuRate = 1, presenter = false }) {
  const context = await browser.newContext({ viewport, deviceScaleFactor });
  let app;
  try {
    const page = await context.newPage();
    if (cpuRate !== 1) await (await context.newCDPSession(page)).send('Emulation.setCPUThrottlingRate', { rate: cpuRate });
    await page.goto(`http://127.0.0.1:${PORT}/`);
    await page.waitForFunction(() => window.gimbalLab !== undefined);
    await page.evaluate(() => window.gimbalLab.ready);
    const readyMs = await page.evaluate(() => performance.now());
    if (presenter) {
      await page.keyboard.press('p');
      await page.getByRole('button', { name: 'Leave presenter mode' }).waitFor();
    }
    const playing = await playingFrames(page, 5000, 1000);
    const still = await stillPixelRatio(page);
    app = { readyMs, ...playing, still };
  } finally {
    await context.close();
  }
  const reference = await referenceFrames(browser, { viewport, deviceScaleFactor, cpuRate });
  return { name, app, reference };
}

function fileSizes(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...fileSizes(path));
    else out.push(path);
  }
  return out;
}

/** Initial JS: the entry script and its static imports (modulepreload) in `dist`'s index.html, gzip-compressed, in bytes. */
function initialJs(dist) {
  const html = readFileSync(join(dist, 'index.html'), 'utf8');
  const initial = [...html.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.js)"/g)].map((m) => m[1]);
  return initial.reduce((sum, f) => sum + gzipSync(readFileSync(join(dist, f))).length, 0);
}

async function browserPart() {
  const { chromium } = await import('@playwright/test');
  const { findBrowser, LAUNCH_ARGS, HOW_TO_GET_ONE } = await import('./find-browser.mjs');
  const { startServer } = await import('./serve-dist.mjs');
  const found = findBrowser();
  if (!found) {
    console.log(HOW_TO_GET_ONE);
    return;
  }
  const dist = DIST;
  // BENCH_NO_BUILD=1 measures the build already in BENCH_DIST (another checkout's, say) as it is.
  if (!process.env.BENCH_NO_BUILD) await build({ root: ROOT, logLevel: 'warn', build: { outDir: dist, emptyOutDir: true } });

  const initialGzip = initialJs(dist);
  const allJs = fileSizes(dist).filter((f) => f.endsWith('.js'));
  const allJsGzip = allJs.reduce((sum, f) => sum + gzipSync(readFileSync(f)).length, 0);

  const server = await startServer(PORT, dist);
  const reference = await startReference(startServer);
  const baseline = BASELINE ? await startServer(BASELINE_PORT, BASELINE) : null;
  const browser = await chromium.launch({ executablePath: found.path, args: LAUNCH_ARGS });
  try {
    const only = ['--startup-only', '--latency-only'].find((flag) => args.has(flag));
    if (!only && !args.has('--conditions-only')) await basePart(browser, { initialGzip, allJsGzip });
    if (!only) await conditionsPart(browser);
    if (!only || only === '--startup-only') await startupPart(browser, initialGzip);
    if (!only || only === '--latency-only') await latencyPart(browser);
  } finally {
    await browser.close();
    server.close();
    reference.close();
    baseline?.close();
  }
}

const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
const ms = (n) => `${n.toFixed(2)} ms`;
const row = (what, value, budget) => console.log(`  ${what.padEnd(40)} ${value.padStart(12)}   ${budget}`);
const load = () => loadavg().map((l) => l.toFixed(2)).join(' ');

/** Part 2: the app at 1280×720 on a standard screen, then the reference series of 1–8 tori. */
async function basePart(browser, { initialGzip, allJsGzip }) {
  {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    let transfer = 0;
    page.on('response', async (response) => {
      try {
        transfer += (await response.body()).length;
      } catch {
        /* redirects and aborted requests have no body */
      }
    });
    const cdp = await page.context().newCDPSession(page);
    const t0 = Date.now();
    await page.goto(`http://127.0.0.1:${PORT}/`);
    await page.waitForFunction(() => window.gimbalLab !== undefined);
    await page.evaluate(() => window.gimbalLab.ready);
    const readyMs = await page.evaluate(() => performance.now());
    const wallReady = Date.now() - t0;
    const startup = await page.evaluate(() => {
      const nav = performance.getEntriesByType('navigation')[0];
      const mark = (name) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
      return {
        domContentLoaded: nav.domContentLoadedEventEnd,
        mainStart: mark('gimbal:main'),
        mounted: mark('gimbal:mounted'),
        firstFrame: mark('gimbal:first-frame'),
        compileMs: window.gimbalLab.stats().compileMs,
      };
    });

    // Idle: paused and untouched for 2 s of animation frames.
    const idleFrames = await page.evaluate(async () => {
      const before = window.gimbalLab.stats().framesRendered;
      const start = performance.now();
      await new Promise((ok) => {
        const tick = () => (performance.now() - start < 2000 ? requestAnimationFrame(tick) : ok());
        requestAnimationFrame(tick);
      });
      return window.gimbalLab.stats().framesRendered - before;
    });

    // Playing: intervals between rendered frames over 5 s, measured in the page.
    const playing = await playingFrames(page, 5000);
    const { intervals, cpu } = playing;

    // Heap growth: garbage-collected heap before and after a long playback.
    const seconds = args.has('--quick') ? 30 : 120;
    await cdp.send('HeapProfiler.collectGarbage');
    const heapBefore = (await cdp.send('Runtime.getHeapUsage')).usedSize;
    await page.evaluate(
      (ms) =>
        new Promise((ok) => {
          const start = performance.now();
          const tick = () => (performance.now() - start < ms ? requestAnimationFrame(tick) : ok());
          requestAnimationFrame(tick);
        }),
      seconds * 1000,
    );
    await page.evaluate(() => window.gimbalLab.pause());
    await cdp.send('HeapProfiler.collectGarbage');
    const heapAfter = (await cdp.send('Runtime.getHeapUsage')).usedSize;

    console.log(`\nBrowser (headless Chromium, 1280×720, all views visible; load average ${load()})`);
    row('frame interval while playing, median', ms(percentile(intervals, 50)), 'budget ≤ 16.7 ms');
    row('frame interval while playing, p95', ms(percentile(intervals, 95)), '');
    row('frames measured', String(intervals.length + 1), '');
    row('pixel ratio drawn at the end', playing.pixelRatio.toFixed(2), '');
    row('CPU time of one frame (update+render), median', ms(percentile(cpu, 50)), '');
    row('CPU time of one frame, p95', ms(percentile(cpu, 95)), '');
    for (const [view, cost] of Object.entries(playing.views ?? {})) {
      row(`  ${view}: triangles, draw calls, lines`, `${cost.triangles}, ${cost.calls}, ${cost.lines}`, '');
    }
    row('navigation to ready (page clock)', ms(readyMs), 'budget ≤ 1500 ms');
    row('  script starts (main.ts)', ms(startup.mainStart), '');
    row('  panels mounted', ms(startup.mounted), '');
    row('  DOMContentLoaded', ms(startup.domContentLoaded), '');
    row('  first WebGL frame drawn', ms(startup.firstFrame), '');
    row('  of which shader compiles', ms(startup.compileMs), '');
    row('navigation to ready (wall clock)', ms(wallReady), '');
    row('initial JS (gzip)', kb(initialGzip), 'budget ≤ 250 KB');
    row('all JS incl. on-demand chunks (gzip)', kb(allJsGzip), '');
    row('total transfer on load (uncompressed)', kb(transfer), '');
    row('frames rendered in 2 s paused and idle', String(idleFrames), 'budget 0');
    row(`heap growth over ${seconds} s of playback`, kb(heapAfter - heapBefore), 'budget ≤ 5 MB');
    await page.close();
    console.log('\nReference now, same browser: a bare three.js page of N lit tori (1024 triangles each), 1280×720');
    for (const tori of [1, 2, 4, 8]) {
      const r = await referenceFrames(browser, { tori });
      row(`  ${r.tori} tori: frame interval median, p95`, `${ms(r.median)}, ${ms(r.p95)}`, '');
      if (tori === 4) {
        figure('1280×720: frame interval playing, median', percentile(intervals, 50), r.median, 'ms', '≤ 16.7 ms');
        figure('1280×720: frame interval playing, p95', percentile(intervals, 95), r.p95, 'ms', '');
      }
    }
  }
}

/** The conditions of part 3, one after the other, each with its reference (4 tori, same conditions). */
const CONDITIONS = [
  { name: 'devicePixelRatio 2, 1280×720', deviceScaleFactor: 2, budget: 'budget median ≤ 16.7, p95 ≤ 33 ms' },
  { name: 'presenter mode, 1920×1080', viewport: { width: 1920, height: 1080 }, presenter: true, budget: 'budget median ≤ 16.7, p95 ≤ 33 ms' },
  { name: 'CPU throttled 4× (CDP), 1280×720', cpuRate: 4, budget: 'budget median ≤ 33 ms, ready ≤ 3000 ms' },
];

/** Part 3: where users meet the app beyond a standard screen, each beside the bare three.js page. */
async function conditionsPart(browser) {
  for (const { name, budget, ...options } of CONDITIONS) {
    const loadBefore = load();
    const { app, reference } = await condition(browser, name, options);
    console.log(`\n${name} (load average ${loadBefore} before, ${load()} after)`);
    row('navigation to ready (page clock)', ms(app.readyMs), budget.includes('ready') ? 'budget ≤ 3000 ms' : '');
    row('frame interval while playing, median', ms(percentile(app.intervals, 50)), budget.split(',')[0].replace('budget median', 'budget'));
    row('frame interval while playing, p95', ms(percentile(app.intervals, 95)), budget.includes('p95') ? 'budget ≤ 33 ms' : '');
    row('frames measured (after 1 s of playing)', String(app.intervals.length + 1), '');
    row('CPU time of one frame, median', ms(percentile(app.cpu, 50)), '');
    row('pixel ratio while playing (last frame)', app.pixelRatio.toFixed(2), '');
    row('pixel ratio once still', app.still.toFixed(2), 'full sharpness');
    row('reference, 4 tori: frame interval median, p95', `${ms(reference.median)}, ${ms(reference.p95)}`, 'same conditions');
    const [medianBudget, p95Budget] = cpuRateOf(options) === 1 ? ['≤ 16.7 ms', '≤ 33 ms'] : ['≤ 33 ms', ''];
    figure(`${name}: frame interval playing, median`, percentile(app.intervals, 50), reference.median, 'ms', medianBudget);
    figure(`${name}: frame interval playing, p95`, percentile(app.intervals, 95), reference.p95, 'ms', p95Budget);
    figure(`${name}: pixel ratio once still`, app.still, reference.ratio ?? options.deviceScaleFactor ?? 1, '×', 'full sharpness', 'higher');
  }
}

const cpuRateOf = (options) => options.cpuRate ?? 1;
/** How long a throttled start-up may take before the benchmark gives up on it. */
const SLOW_MS = 180_000;

/** Time to ready (page clock) of the app at `port`, in a fresh 1280×720 context with the CPU throttled `cpuRate`×. */
async function timeToReady(browser, port, cpuRate) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  try {
    const page = await context.newPage();
    await (await context.newCDPSession(page)).send('Emulation.setCPUThrottlingRate', { rate: cpuRate });
    // A loaded machine takes far longer than Playwright's 30 s default under a 4× throttle.
    await page.goto(`http://127.0.0.1:${port}/`, { timeout: SLOW_MS });
    await page.waitForFunction(() => window.gimbalLab !== undefined, null, { timeout: SLOW_MS });
    await page.evaluate(() => window.gimbalLab.ready);
    return await page.evaluate(() => {
      const mark = (name) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
      return { ready: performance.now(), main: mark('gimbal:main'), mounted: mark('gimbal:mounted'), firstFrame: mark('gimbal:first-frame') };
    });
  } finally {
    await context.close();
  }
}

/** The reference page's first frame (page clock) in the same conditions. */
async function referenceFirstFrame(browser, cpuRate) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  try {
    const page = await context.newPage();
    await (await context.newCDPSession(page)).send('Emulation.setCPUThrottlingRate', { rate: cpuRate });
    await page.goto(`http://127.0.0.1:${REFERENCE_PORT}/?tori=4`, { timeout: SLOW_MS });
    await page.waitForFunction(() => window.framesRendered > 0, null, { timeout: SLOW_MS });
    return await page.evaluate(() => performance.getEntriesByName('reference:first-frame')[0].startTime);
  } finally {
    await context.close();
  }
}

const median = (values) => percentile([...values].sort((a, b) => a - b), 50);

/** Part 4: start-up with the CPU throttled 4×, in rounds: this build, the reference, and the baseline build if given. */
async function startupPart(browser, initialGzip) {
  const rounds = args.has('--quick') ? 3 : 5;
  const app = [], reference = [], baseline = [];
  const loads = [load()];
  for (let r = 0; r < rounds; r++) {
    app.push(await timeToReady(browser, PORT, 4));
    reference.push(await referenceFirstFrame(browser, 4));
    if (BASELINE) baseline.push(await timeToReady(browser, BASELINE_PORT, 4));
  }
  loads.push(load());
  console.log(`\nStart-up, CPU throttled 4× (CDP), 1280×720, ${rounds} rounds, medians (load average ${loads.join(' before, ')} after)`);
  const phases = (runs) => `${ms(median(runs.map((r) => r.main)))} / ${ms(median(runs.map((r) => r.mounted)))} / ${ms(median(runs.map((r) => r.firstFrame)))}`;
  row('navigation to ready (page clock)', ms(median(app.map((r) => r.ready))), 'budget ≤ 3000 ms');
  row('  every round', app.map((r) => r.ready.toFixed(0)).join(' '), '');
  row('  script starts / mounted / first frame', phases(app), '');
  if (BASELINE) {
    row(`baseline build (${BASELINE.split('/').pop()}): to ready`, ms(median(baseline.map((r) => r.ready))), 'same rounds');
    row('  every round', baseline.map((r) => r.ready.toFixed(0)).join(' '), '');
    row('  script starts / mounted / first frame', phases(baseline), '');
  }
  row('reference: navigation to first frame', ms(median(reference)), 'same conditions');
  row('initial JS (gzip)', kb(initialGzip), 'budget ≤ 250 KB');
  if (BASELINE) row(`  baseline build (${BASELINE.split('/').pop()})`, kb(initialJs(BASELINE)), '');
  figure('CPU 4×: navigation to ready', median(app.map((r) => r.ready)), median(reference), 'ms', '≤ 3000 ms');
  figure('initial JS (gzip; reference: the baseline build)', initialGzip / 1024, BASELINE ? initialJs(BASELINE) / 1024 : NaN, 'KB', '≤ 250 KB');
}

/**
 * Installs in the page a probe of input latency. Each sample is one input event: its timeStamp
 * (when the browser made it), when the browser dispatched it to the page's handlers of its type
 * (`dispatched`), and the frame count when the page first heard of it.
 * A move is heard of first as a raw move (pointerrawupdate, which Chromium sends as the move
 * happens) and dispatched as a pointermove at the start of the next frame (rAF-aligned input);
 * a key is dispatched at once. The probe listens in the capturing phase at the window, before
 * any of the page's own handlers, and asks for an animation frame when it hears of an event;
 * that callback comes first in the frame and posts a message. Every animation frame callback
 * of the frame (the app's render, the reference's draw) runs before the frame's style, layout,
 * paint and commit, and a message posted from one is handled once the main thread has finished
 * that frame; messages are handled in the order posted, so the probe's, posted first, is handled
 * before any work a page itself put after the frame (the app's afterFrame.ts does so with the
 * same message trick). That moment ends the sample if a frame was drawn since the event was
 * heard of (`frames` counts drawn frames; the app draws a ring dragged as the raw move comes,
 * RenderHost.drawNow, and the next frame hands that picture over); else the probe waits for the
 * next frame, up to LATENCY_FRAMES of them (then the event counts as not drawn). Armed for one
 * event type, it takes one sample; in a steady drag (startSteady, endSteady) every move, each
 * coalesced move from its own timestamp.
 *
 * What a sample holds, as a CDP trace of both pages shows (headless Chromium, software GL and
 * software compositing): a pointer move waits for the next tick of the display's 60 Hz clock,
 * where the browser starts a main frame and dispatches the move (`waited`, from the event to
 * its dispatch); a page that handles only pointermove does its drawing after that. The frame's
 * scripts follow, then style, layout and paint, then the commit, in which the compositor reads
 * the WebGL canvas back (GLES2::ReadPixels): the main thread waits there while the GPU process
 * (SwiftShader) executes the draw calls not yet executed. That wait is the picture being drawn,
 * so it is counted, for both pages; it is why the bare reference (4 lit tori on a full-window
 * canvas, drawn on pointermove) needs about 16–20 ms for one move on this machine. The
 * compositor's own draw and the display that follow are counted for neither page. The probe
 * is the same for the app and the reference.
 */
function installLatencyProbe(page, kind) {
  return page.evaluate(({ kind, maxFrames }) => {
    const frames = kind === 'app' ? () => window.gimbalLab.stats().framesRendered : () => window.framesRendered;
    const raw = 'onpointerrawupdate' in window;
    /** One sample armed for (its event type), or null. */
    let armed = null;
    /** A steady drag's samples (null: not measuring one). */
    let steady = null;
    /** Events heard of whose frame has not ended yet. */
    let pending = [];
    let asked = false;
    const channel = new MessageChannel();
    const askFrame = () => {
      if (asked) return;
      asked = true;
      requestAnimationFrame(() => channel.port2.postMessage(null));
    };
    channel.port1.onmessage = () => {
      asked = false;
      const end = performance.now();
      const count = frames();
      const left = [];
      for (const sample of pending) {
        sample.frames++;
        const drawn = count > sample.before;
        if (!drawn && sample.frames < maxFrames) {
          left.push(sample);
          continue;
        }
        const result = { fromInput: end - sample.stamp, frame: end - sample.dispatched, waited: sample.dispatched - sample.stamp, drawn };
        if (sample.done) sample.done(result);
        else steady?.push(result);
      }
      pending = left;
      if (pending.length) askFrame();
    };
    const hear = (stamp, sample = {}) => {
      Object.assign(sample, { stamp, dispatched: NaN, before: frames(), frames: 0 });
      pending.push(sample);
      askFrame();
      return sample;
    };
    const moves = (event) => (event.getCoalescedEvents?.().length ? event.getCoalescedEvents() : [event]);
    /** Moves heard of as raw moves, by timestamp, until their pointermove comes. */
    const heardRaw = new Map();
    const dispatched = (sample) => {
      if (Number.isNaN(sample.dispatched)) sample.dispatched = performance.now();
    };
    window.__latencyProbe = {
      arm(type) {
        armed = { type, sample: null };
        armed.result = new Promise((ok) => (armed.done = ok));
      },
      result: () => armed.result,
      startSteady() {
        steady = [];
      },
      endSteady() {
        const samples = steady;
        steady = null;
        return samples;
      },
    };
    /** An event of `type` heard of (raw: as a raw move): a sample of it, if one is being taken. */
    const heard = (type, event, isRaw) => {
      if (type === 'pointermove' && steady) {
        for (const move of moves(event)) {
          const known = heardRaw.get(move.timeStamp);
          if (known) {
            if (!isRaw) {
              dispatched(known);
              heardRaw.delete(move.timeStamp);
            }
            continue;
          }
          const sample = hear(move.timeStamp);
          if (isRaw) heardRaw.set(move.timeStamp, sample);
          else dispatched(sample);
        }
        return;
      }
      if (armed?.type !== type) return;
      if (!armed.sample) {
        armed.sample = hear(event.timeStamp, { done: armed.done });
        if (isRaw) return;
      }
      if (!isRaw) dispatched(armed.sample);
    };
    for (const type of ['pointermove', 'keydown']) window.addEventListener(type, (event) => heard(type, event, false), true);
    if (raw) window.addEventListener('pointerrawupdate', (event) => heard('pointermove', event, true), true);
  }, { kind, maxFrames: LATENCY_FRAMES });
}

/** How many frames a latency sample waits for one that draws its event before counting it as not drawn. */
const LATENCY_FRAMES = 4;

/** `count` latency samples of `type` events, each caused by `act()` once the frame of the one before is done. */
async function latencySamples(page, type, act, count) {
  const samples = [];
  for (let i = 0; i < count; i++) {
    await page.evaluate((type) => window.__latencyProbe.arm(type), type);
    await act();
    // The next event follows at once, as in a steady drag (one move per frame).
    samples.push(await page.evaluate(() => window.__latencyProbe.result()));
  }
  return samples;
}

/** Where the pointer is over one of the rig's rings (the view marks it), scanning down from the view's centre. */
async function ringPoint(page) {
  const view = page.getByTestId('view-gimbal');
  const box = await view.boundingBox();
  for (const fx of [0.55, 0.5, 0.6, 0.45, 0.65]) {
    for (let y = box.y + box.height / 2; y < box.y + box.height - 10; y += 3) {
      const x = box.x + box.width * fx;
      await page.mouse.move(x, y);
      if (await view.evaluate((element) => element.classList.contains('is-over-ring'))) return { x, y: y + 1 };
    }
  }
  throw new Error('bench: found no ring to drag in the rig view');
}

const summarize = (samples) => {
  // (A move whose frame ended before the browser dispatched it, drawn from its raw move, has no dispatch time: left out of those two.)
  const sorted = (key) => samples.map((s) => s[key]).filter((v) => !Number.isNaN(v)).sort((a, b) => a - b);
  const input = sorted('fromInput'), handler = sorted('frame'), waited = sorted('waited');
  return {
    median: percentile(input, 50), p95: percentile(input, 95), handlerMedian: percentile(handler, 50), handlerP95: percentile(handler, 95),
    waitedMedian: percentile(waited, 50), undrawn: samples.filter((s) => !s.drawn).length, count: samples.length, undispatched: samples.length - waited.length,
  };
};

/** A page of the latency part: the app on a ring, or the reference drawing on input. */
async function latencyPage(browser, kind) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  if (kind === 'app') {
    await page.goto(`http://127.0.0.1:${PORT}/`);
    await page.waitForFunction(() => window.gimbalLab !== undefined);
    await page.evaluate(() => window.gimbalLab.ready);
  } else {
    await page.goto(`http://127.0.0.1:${REFERENCE_PORT}/?tori=4&input=drag`);
    await page.waitForFunction(() => window.framesRendered > 0);
  }
  await installLatencyProbe(page, kind);
  const at = kind === 'app' ? await ringPoint(page) : { x: 640, y: 300 };
  const slider = kind === 'app' ? page.getByRole('slider', { name: /^Outer ring/ }) : page.locator('canvas');
  return { kind, context, page, at, slider, moves: 0, steady: [], pointer: [], key: [] };
}

/**
 * A steady drag: `count` pointer moves on `p`'s ring sent at their own pace, one every `periodMs`
 * plus a random fraction of a refresh interval, without waiting for any frame (CDP
 * Input.dispatchMouseEvent, not awaited), as a hand moves. Chromium dispatches a move at the
 * start of the next frame (rAF-aligned input), so a move waits for it by where it falls in the
 * refresh interval; moves sent at a pace of their own fall anywhere in it, on both pages alike.
 * (Sending each move once the frame of the one before is done ties that phase to the page's own
 * frame time: a frame of 13 ms plus the round trip lands each move just after a refresh began,
 * and it waits a whole interval, 11 ms in a trace, where the reference's 9 ms frame lands its
 * moves 3 ms before one.) Each sample is one move (each coalesced move of a frame counts, from
 * its own timestamp): from the move's timestamp to the main thread done with the frame that
 * shows it, and the two parts of that: the browser's wait to dispatch it, and the frame from there.
 */
async function steadyMoves(p, count, periodMs) {
  await p.page.evaluate(() => window.__latencyProbe.startSteady());
  const sent = [];
  for (let i = 0; i < count; i++) {
    p.moves++;
    sent.push(p.cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: p.at.x, y: p.at.y + 2 * (p.moves % 40), button: 'left', buttons: 1 }));
    await new Promise((resolve) => setTimeout(resolve, periodMs + Math.random() * 1000 / 60));
  }
  await Promise.all(sent);
  // The last move's frame.
  await p.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 50))));
  return p.page.evaluate(() => window.__latencyProbe.endSteady());
}

/**
 * Part 5: from one pointer move on a ring, or one arrow key on its slider, to the end of the
 * frame that draws it. The app and the reference are open side by side and measured in
 * alternating rounds, so a machine that gets busier or quieter meanwhile weighs on both alike.
 * The pointer is measured twice: in a steady drag (moves at their own pace: the issue's
 * figure), and one move per frame, each sent once the frame of the one before is done.
 */
async function latencyPart(browser) {
  const rounds = 6;
  const perRound = args.has('--quick') ? 5 : 10;
  const steadyPerRound = args.has('--quick') ? 20 : 40;
  const loadBefore = load();
  const pages = [await latencyPage(browser, 'app'), await latencyPage(browser, 'reference')];
  try {
    for (const p of pages) p.cdp = await p.context.newCDPSession(p.page);
    // A ring held down through every round (the reference's pointer is down too, as in a drag).
    for (const p of pages) {
      await p.page.mouse.move(p.at.x, p.at.y);
      await p.page.mouse.down();
    }
    for (let round = 0; round < rounds; round++) {
      for (const p of pages) p.steady.push(...await steadyMoves(p, steadyPerRound, 17));
      for (const p of pages) {
        p.pointer.push(...await latencySamples(p.page, 'pointermove', () => p.page.mouse.move(p.at.x, p.at.y + 2 * (++p.moves % 40)), perRound));
      }
    }
    for (const p of pages) {
      await p.page.mouse.up();
      await p.slider.focus();
    }
    for (let round = 0; round < rounds; round++) {
      for (const p of pages) p.key.push(...await latencySamples(p.page, 'keydown', () => p.page.keyboard.down('ArrowRight'), perRound));
    }
    for (const p of pages) await p.page.keyboard.up('ArrowRight');
  } finally {
    for (const p of pages) await p.context.close();
  }
  const [app, reference] = pages;
  const count = rounds * perRound;
  console.log(`\nDrag latency, 1280×720: from the input event's timestamp to the main thread done with the frame that shows it`);
  console.log(`(its scripts, style, layout, paint and the commit that reads the WebGL picture back for the compositor); the app and`);
  console.log(`the reference in ${rounds} alternating rounds (load average ${loadBefore} before, ${load()} after). Chromium dispatches a`);
  console.log('pointer move at the start of the next frame (rAF-aligned input), half an interval (8.3 ms) after the move on average for');
  console.log('moves at their own pace; the app draws a dragged ring as the move happens (pointerrawupdate), within that wait, and');
  console.log('that frame hands the picture over. The reference draws on pointermove, in the frame.');
  const kinds = [
    { what: 'ring dragged by the pointer, steady drag', a: summarize(app.steady), r: summarize(reference.steady), how: `${app.steady.length} and ${reference.steady.length} moves, one every 17–34 ms`, issueFigure: true },
    { what: 'ring dragged by the pointer, one move per frame', a: summarize(app.pointer), r: summarize(reference.pointer), how: `${count} moves, each once the frame before is done (its wait follows the page's frame time)`, issueFigure: false },
    { what: 'ring turned by an arrow key', a: summarize(app.key), r: summarize(reference.key), how: `${count} presses (a key is handled at once, not held for a frame)`, issueFigure: true },
  ];
  for (const { what, a, r, how, issueFigure } of kinds) {
    row(`${what}: median, p95`, `${ms(a.median)}, ${ms(a.p95)}`, how);
    row("  its frame, from the event's dispatch: median, p95", `${ms(a.handlerMedian)}, ${ms(a.handlerP95)}`, 'budget ≤ 16.7 ms');
    row("  event to its dispatch (the browser's wait): median", ms(a.waitedMedian), a.undispatched ? `${a.undispatched} shown before their dispatch` : '');
    row('  events whose frame did not draw', `${a.undrawn} of ${a.count}`, 'budget 0');
    row('  reference (4 tori, drawn on input): median, p95', `${ms(r.median)}, ${ms(r.p95)}`, 'same rounds');
    row('    its frame, from the dispatch: median; the wait: median', `${ms(r.handlerMedian)}; ${ms(r.waitedMedian)}`, '');
    if (!issueFigure) continue;
    figure(`drag latency, ${what}: median`, a.median, r.median, 'ms', '≤ 16.7 ms');
    figure(`  ${what}: its frame alone, median`, a.handlerMedian, r.handlerMedian, 'ms', '≤ 16.7 ms');
    figure(`drag latency, ${what}: p95`, a.p95, r.p95, 'ms', '');
  }
}

/** Every figure of the issue beside the reference measured with it; ratio ≥ 1 means as fast as the reference or faster. */
function printSummary() {
  if (summary.length === 0) return;
  console.log(`\nSummary: every figure beside the bare three.js reference measured at the same moment (load average now ${load()})`);
  console.log('ratio: reference/app for times, app/reference for throughputs and sharpness; ≥ 1 is as good as the reference or better; load: 1-minute load average when measured');
  const head = ['figure'.padEnd(58), 'app'.padStart(11), 'reference'.padStart(11), 'ratio'.padStart(9), 'load'.padStart(6), '  budget'];
  console.log(head.join(''));
  for (const f of summary) {
    const value = (v) => (Number.isNaN(v) ? '—' : `${v.toFixed(f.unit === 'M/s' || f.unit === '×' ? 2 : 1)} ${f.unit}`);
    const ratio = f.better === 'higher' ? f.app / f.reference : f.reference / f.app;
    console.log([f.what.padEnd(58), value(f.app).padStart(11), value(f.reference).padStart(11), (Number.isNaN(ratio) ? "—" : ratio.toFixed(2)).padStart(9), f.load.toFixed(1).padStart(6), `  ${f.budget}`].join(''));
  }
}

if (!args.has('--browser-only')) await mathPart();
if (!args.has('--math-only')) await browserPart();
printSummary();
