import { availableParallelism } from 'node:os';
import { defineConfig } from '@playwright/test';
// @ts-expect-error -- plain ES module shared with the scripts, no types needed
import { findTestBrowser, LAUNCH_ARGS, HOW_TO_GET_ONE } from './scripts/find-browser.mjs';

// A headless shell where the system has one (scripts/find-browser.mjs), as Playwright runs headless tests itself.
const browser = findTestBrowser() as { path: string } | undefined;
if (!browser) throw new Error(HOW_TO_GET_ONE as string);

// E2E_PORT and E2E_DIST let several checkouts or builds be tested side by side.
const PORT = Number(process.env.E2E_PORT ?? 4173);
const DIST = process.env.E2E_DIST ?? 'dist';

/**
 * Specs about the panels alone (the lessons, their figures and their Spanish, the lesson
 * editor, the key editor, the concept check, the timeline, markup refused, links and the
 * address, importing and exporting files): they run in a browser without WebGL (--disable-3d-apis), so the app starts as it does there, with no 3D views (its
 * notice says so), and a test pays for no drawing it does not look at (a lesson opened costs
 * about a quarter less CPU, a state change half: scripts/action-cost.mjs). Every spec that reads
 * or looks at the views, or the page as a whole (layout, axe on the whole page, labels, presenter
 * mode, the copier in predict.spec), runs with them.
 */
const WITHOUT_VIEWS = ['lessons', 'a11y-figures', 'i18n-lessons', 'authoring', 'editor', 'check', 'timeline', 'injection', 'exchange-import', 'exchange-gltf', 'share'].map((name) => `${name}.spec.ts`);
const launchOptions = { executablePath: browser.path, args: LAUNCH_ARGS as string[] };

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 60_000,
  expect: { timeout: 10_000 },
  // Each spec file runs in one worker, its tests in order: a file's describes share their context
  // options (a phone, 1920×1080, a language), so each set is opened once per file, not once per
  // worker the file's tests were spread over (a context opened and the app loaded cost about
  // 1.8 s of CPU). The files are many and short enough to keep both workers busy to the end.
  fullyParallel: false,
  // One worker per core: each drives a browser that draws WebGL in software, so more only queue.
  workers: availableParallelism(),
  retries: 0,
  reporter: [['list']],
  // Runs on another port (another checkout or build) keep their results apart.
  outputDir: process.env.E2E_PORT ? `test-results-${PORT}` : 'test-results',
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 720 },
    // The app speaks the browser's language (src/app/locale.ts): the specs run in English unless they choose another.
    locale: 'en-US',
    // Each new context would install the service worker, which precaches the whole build (about
    // half a second of CPU beside the page under test). The offline test allows it (robustness.spec).
    serviceWorkers: 'block',
    launchOptions,
    // Recording a trace costs about a fifth of the suite's time; E2E_TRACE=1 keeps one for each failed test.
    trace: process.env.E2E_TRACE ? 'retain-on-failure' : 'off',
    // What the page looked like when a test failed (taken only then).
    screenshot: 'only-on-failure',
  },
  projects: [
    { name: 'views', testIgnore: WITHOUT_VIEWS },
    { name: 'panels', testMatch: WITHOUT_VIEWS, use: { launchOptions: { ...launchOptions, args: [...launchOptions.args, '--disable-3d-apis'] } } },
  ],
  webServer: {
    // The built site, served as a static folder (npm run test:e2e builds it first).
    command: `node scripts/serve-dist.mjs ${PORT} ${DIST}`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 30_000,
  },
});
