import { availableParallelism } from 'node:os';
import { defineConfig } from '@playwright/test';
// @ts-expect-error -- plain ES module shared with the scripts, no types needed
import { findBrowser, LAUNCH_ARGS, HOW_TO_GET_ONE } from './scripts/find-browser.mjs';

const browser = findBrowser() as { path: string } | undefined;
if (!browser) throw new Error(HOW_TO_GET_ONE as string);

// E2E_PORT and E2E_DIST let several checkouts or builds be tested side by side.
const PORT = Number(process.env.E2E_PORT ?? 4173);
const DIST = process.env.E2E_DIST ?? 'dist';

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 60_000,
  expect: { timeout: 10_000 },
  fullyParallel: true,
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
    launchOptions: { executablePath: browser.path, args: LAUNCH_ARGS as string[] },
    // Recording a trace costs about a fifth of the suite's time; E2E_TRACE=1 keeps one for each failed test.
    trace: process.env.E2E_TRACE ? 'retain-on-failure' : 'off',
  },
  webServer: {
    // The built site, served as a static folder (npm run test:e2e builds it first).
    command: `node scripts/serve-dist.mjs ${PORT} ${DIST}`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 30_000,
  },
});
