// Shared Playwright fixtures. Every test fails on a console error, an uncaught exception or
// an unhandled rejection in the page. `app` is a page object over window.gimbalLab.
import { test as base, expect, type Browser, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

/** WCAG 2.0/2.1 A and AA: the rules every axe check here runs. */
const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
const AXE_SOURCE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

export interface AxeViolation { id: string; help: string; nodes: { target: unknown }[] }

/**
 * Runs axe-core in the page on the elements matching `include` (the whole page by default).
 * axe is injected once per page and run directly: @axe-core/playwright injects it anew for
 * every check, which costs about 1.5 s a call here and made the lesson sweep time out.
 * page.evaluate is used to inject it because the app's CSP forbids inline script tags.
 */
export async function runAxe(page: Page, include: string[] = []): Promise<AxeViolation[]> {
  const loaded = await page.evaluate(() => 'axe' in window);
  if (!loaded) await page.evaluate(AXE_SOURCE);
  return page.evaluate(async ({ include, tags }) => {
    const axe = (window as unknown as { axe: { run: (context: unknown, options: unknown) => Promise<{ violations: { id: string; help: string; nodes: { target: unknown }[] }[] }> } }).axe;
    const context = include.length ? { include: include.map((selector) => [selector]) } : document;
    const results = await axe.run(context, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] });
    return results.violations.map((v) => ({ id: v.id, help: v.help, nodes: v.nodes.map((n) => ({ target: n.target })) }));
  }, { include, tags: AXE_TAGS });
}

export interface AppPage {
  readonly page: Page;
  /** Opens the app (optionally with a URL hash) and waits until every view has drawn. */
  open(hash?: string): Promise<void>;
  state(): Promise<ReturnType<Window['gimbalLab']['getState']>>;
  /** Runs axe on the page, or on the elements matching `include`, and returns the violations (WCAG 2.x A and AA rules). */
  axe(include?: string[]): Promise<AxeViolation[]>;
}

/** Collects the page's console errors, uncaught exceptions and unhandled rejections into `errors`. */
async function watchErrors(page: Page, errors: string[]): Promise<void> {
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console.error: ${message.text()}`);
  });
  page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
  await page.addInitScript(() => {
    window.addEventListener('unhandledrejection', (event) => {
      console.error(`unhandled rejection: ${String(event.reason)}`);
    });
  });
}

function appPage(page: Page, open: AppPage['open']): AppPage {
  return { page, open, state: () => page.evaluate(() => window.gimbalLab.getState()), axe: (include) => runAxe(page, include) };
}

async function load(page: Page, hash = ''): Promise<void> {
  await page.goto(hash ? `./#${hash}` : './');
  await page.waitForFunction(() => window.gimbalLab !== undefined);
  await page.evaluate(() => window.gimbalLab.ready);
}

interface SharedPage { page: Page; errors: string[]; loaded: boolean }

export const test = base.extend<{ app: AppPage; pageErrors: string[]; apiApp: AppPage }, { sharedPage: SharedPage }>({
  /**
   * One page per worker for tests that only talk to window.gimbalLab and set the whole scene
   * they need first (through `apiApp`): opening the app costs 2–5 s a test here.
   */
  sharedPage: [
    async ({ browser }: { browser: Browser }, use, workerInfo) => {
      const { viewport, baseURL } = workerInfo.project.use;
      const context = await browser.newContext({ viewport: viewport ?? { width: 1280, height: 720 }, baseURL });
      const page = await context.newPage();
      const shared: SharedPage = { page, errors: [], loaded: false };
      await watchErrors(page, shared.errors);
      await use(shared);
      await context.close();
    },
    { scope: 'worker' },
  ],
  /**
   * The app on the worker's shared page: open() loads it once, and later only stops playback;
   * each test sets its own scene. Fails the test on errors logged while it ran.
   */
  apiApp: async ({ sharedPage }, use) => {
    sharedPage.errors.length = 0;
    const { page } = sharedPage;
    await use(
      appPage(page, async (hash = '') => {
        if (!sharedPage.loaded || hash) await load(page, hash);
        sharedPage.loaded = true;
        await page.evaluate(() => window.gimbalLab.pause());
      }),
    );
    expect(sharedPage.errors, 'the page logged errors').toEqual([]);
  },

  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    await watchErrors(page, errors);
    await use(errors);
    expect(errors, 'the page logged errors').toEqual([]);
  },
  app: async ({ page, pageErrors }, use) => {
    void pageErrors;
    await use(appPage(page, (hash) => load(page, hash)));
  },
});

/** The default scene's three keys, set explicitly so a test does not depend on the default. */
export const THREE_KEYS = {
  order: 'XYZ',
  frame: 'intrinsic',
  compare: ['euler', 'slerp'],
  keyframes: [
    { time: 0, euler: [0, 0, 0] },
    { time: 2, euler: [90, 60, 0] },
    { time: 4, euler: [-30, 10, 170] },
  ],
  time: 0,
} as const;

export { expect };
