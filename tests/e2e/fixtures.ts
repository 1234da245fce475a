// Shared Playwright fixtures. Every test fails on a console error, an uncaught exception or
// an unhandled rejection in the page. `app` is a page object over window.gimbalLab.
import { test as base, expect, type BrowserContext, type BrowserContextOptions, type Page, type TestInfo } from '@playwright/test';
import { appendFileSync, readFileSync } from 'node:fs';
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
  const run = (selectors: boolean) =>
    page.evaluate(async ({ include, tags, selectors }) => {
      const axe = (window as unknown as { axe: { run: (context: unknown, options: unknown) => Promise<{ violations: { id: string; help: string; nodes: { target: unknown }[] }[] }> } }).axe;
      const context = include.length ? { include: include.map((selector) => [selector]) } : document;
      const results = await axe.run(context, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'], selectors });
      return results.violations.map((v) => ({ id: v.id, help: v.help, nodes: v.nodes.map((n) => ({ target: n.target })) }));
    }, { include, tags: AXE_TAGS, selectors });
  // Working out a selector for every node checked is about a quarter of a run's cost (about 0.4 s
  // a run here): the check runs without, and only a page with violations is checked again to name them.
  const violations = await run(false);
  return violations.length ? run(true) : violations;
}

/** The lesson's task card (the region "Your task"). */
export const TASK_CARD = '[aria-labelledby="lesson-task-title"]';

/**
 * The markup of `root` (the whole page by default) outside the task card: what a wrong answer
 * must leave as it was, so an axe check after one need only look at the card (a whole page or
 * the lesson panel costs axe about 0.4–0.6 s here, the card about 30 ms). Where the 3D views
 * place their labels (and the lines leading to them) is left out: a frame drawn again may move
 * them a fraction of a pixel (their words and colours count; labels.spec checks where they sit).
 */
export function outsideTaskCard(page: Page, root = 'body'): Promise<string> {
  return page.locator(root).evaluate((element, card) => {
    const copy = element.cloneNode(true) as Element;
    copy.querySelector(card)?.remove();
    for (const label of copy.querySelectorAll<HTMLElement>('.view-labels > *, .rig-labels > *')) label.style.removeProperty('transform');
    for (const leaders of copy.querySelectorAll('.view-leaders')) leaders.replaceChildren();
    return copy.outerHTML;
  }, TASK_CARD);
}

export interface AppPage {
  readonly page: Page;
  /**
   * Opens the app (optionally with a URL hash) and waits until every view has drawn. On a
   * shared page (the default) the app is already open in a fresh state, so without a hash this
   * only waits for it; with a hash it loads the page with that hash.
   */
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

/** Waits for the app on a page that has just loaded (or reloaded): its test API, then window.gimbalLab.ready. */
export async function appReady(page: Page): Promise<void> {
  await page.waitForFunction(() => window.gimbalLab !== undefined);
  await page.evaluate(() => window.gimbalLab.ready);
}

async function load(page: Page, hash = ''): Promise<void> {
  // A page on the app that only changes its hash would stay the same document (a hashchange, not
  // a load): leave it first, so the app starts with the link as it does when the link is opened.
  if (hash && page.url() !== 'about:blank') await page.goto('about:blank');
  await page.goto(hash ? `./#${hash}` : './');
  await appReady(page);
}

/**
 * What a fresh page shows, in the terms a test can see: the state, the address, the storage
 * the app owns, the page's classes, focus, scroll, open dialogs, the selected tab, and every
 * visible control's value and pressed/expanded/selected/checked state, and which panels are built. reset() must bring the
 * page back to the fingerprint it had when it was first loaded.
 */
function freshFingerprint(): Record<string, unknown> {
  const onApp = window.gimbalLab !== undefined && location.pathname.endsWith('/') && !location.pathname.includes('/sub/');
  if (!onApp) return { onApp };
  const visible = (e: Element) => (e as HTMLElement).checkVisibility?.() ?? true;
  const name = (e: Element) => e.id || e.getAttribute('aria-label') || e.getAttribute('name') || (e.textContent ?? '').trim().slice(0, 40) || e.tagName;
  const controls = [...document.querySelectorAll('input, select, textarea')].filter(visible).map((e) => {
    const c = e as HTMLInputElement;
    return `${name(e)}=${c.type === 'checkbox' || c.type === 'radio' ? c.checked : c.value}${c.disabled ? ' (disabled)' : ''}`;
  });
  const attrs = ['aria-pressed', 'aria-expanded', 'aria-selected', 'aria-checked', 'aria-current', 'aria-invalid'];
  const states = [...document.querySelectorAll(attrs.map((a) => `[${a}]`).join(','))].filter(visible).map((e) => `${name(e)}: ${attrs.filter((a) => e.hasAttribute(a)).map((a) => `${a}=${e.getAttribute(a)}`).join(' ')}`);
  const scrolled = [...document.querySelectorAll('*')].filter((e) => e.scrollTop > 0 || e.scrollLeft > 0).map(name);
  return {
    onApp,
    state: window.gimbalLab.getState(),
    hash: location.hash,
    status: document.getElementById('status')?.textContent ?? '',
    storage: Object.keys(localStorage).filter((k) => k.startsWith('gimbal-lab')).sort(),
    session: Object.keys(sessionStorage).filter((k) => k.startsWith('gimbal-lab')).sort(),
    htmlClass: document.documentElement.className,
    focus: document.activeElement === document.body || document.activeElement === null ? 'body' : name(document.activeElement),
    scroll: [window.scrollX, window.scrollY, ...scrolled],
    dialogs: document.querySelectorAll('dialog[open], :popover-open').length,
    // Panels built on first show are built anew after a reset: how many elements each holds now.
    panels: [...document.querySelectorAll('[role="tabpanel"]')].map((p) => `${p.id}: ${p.childElementCount}`),
    controls,
    states,
  };
}

/**
 * E2E_PROFILE=1: one line of JSON per test in the output folder's profile.jsonl: the fixture's
 * wall time (setup, test, reset), the page loads, and what the page's renderer did meanwhile
 * (CDP Performance metrics: its CPU time, script, layout and style time, and WebGL frames drawn).
 */
async function startProfile(page: Page, testInfo: TestInfo, started: number): Promise<(tidyStarted?: number) => Promise<void>> {
  if (!process.env.E2E_PROFILE) return async () => {};
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  const frames = () => page.evaluate(() => window.gimbalLab?.stats().framesRendered ?? 0).catch(() => 0);
  let loads = 0;
  const onLoad = () => loads++;
  page.on('load', onLoad);
  // E2E_PROFILE=cpu also samples the page's JavaScript (CDP Profiler): each test's profile is
  // added to cpuprofile.jsonl, for scripts/profile-summary.mjs to sum by function.
  const sampling = process.env.E2E_PROFILE === 'cpu';
  if (sampling) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 500 });
    await cdp.send('Profiler.start');
  }
  const before = await metrics();
  const framesBefore = await frames();
  const testStart = Date.now();
  return async (tidyStarted = Date.now()) => {
    page.off('load', onLoad);
    const after = await metrics().catch(() => ({}) as Record<string, number>);
    const d = (name: string) => Math.round(((after[name] ?? 0) - (before[name] ?? 0)) * 1000);
    const line = {
      test: `${testInfo.file.split('/').pop()}:${testInfo.line} ${testInfo.titlePath.slice(1).join(' › ')}`.slice(0, 160),
      ms: Date.now() - started, setupMs: testStart - started, tidyMs: Date.now() - tidyStarted, loads,
      processMs: d('ProcessTime'), threadMs: d('ThreadTime'), scriptMs: d('ScriptDuration'), layoutMs: d('LayoutDuration'), styleMs: d('RecalcStyleDuration'),
      taskMs: d('TaskDuration'), devtoolsMs: d('DevToolsCommandDuration'), layouts: (after.LayoutCount ?? 0) - (before.LayoutCount ?? 0),
      frames: loads ? null : (await frames()) - framesBefore,
    };
    if (sampling) {
      const { profile } = await cdp.send('Profiler.stop').catch(() => ({ profile: null }));
      if (profile) appendFileSync(`${testInfo.project.outputDir}/cpuprofile.jsonl`, `${JSON.stringify({ test: line.test, profile })}\n`);
    }
    await cdp.detach().catch(() => {});
    appendFileSync(`${testInfo.project.outputDir}/profile.jsonl`, `${JSON.stringify(line)}\n`);
  };
}

/** The test's browser-context options, which a shared page must have been opened with. */
interface ContextOptionsUsed {
  viewport: { width: number; height: number } | null;
  hasTouch: boolean; isMobile: boolean; deviceScaleFactor: number | undefined; locale: string | undefined;
  colorScheme: 'light' | 'dark' | 'no-preference' | null; reducedMotion: 'reduce' | 'no-preference' | null;
  forcedColors: 'active' | 'none' | null; contrast: 'more' | 'no-preference' | null;
  serviceWorkers: 'allow' | 'block' | undefined; baseURL: string | undefined; contextOptions: BrowserContextOptions;
}

interface SharedPage {
  key: string; options: ContextOptionsUsed; context: BrowserContext; page: Page; errors: string[]; fresh: Record<string, unknown> | null;
  /** What the test did that the tidy-up must undo (each undoing is a round trip to the browser, so only what was done). */
  touched: Set<'media' | 'routes' | 'keys' | 'permissions'>;
}

/** Notes on `shared.touched` when a test calls the page's and context's methods whose effects outlive the test. */
function watchTouches(shared: SharedPage): void {
  const { page, context, touched } = shared;
  const note = <A extends unknown[], R>(what: 'media' | 'routes' | 'keys' | 'permissions', call: (...args: A) => Promise<R>) =>
    (...args: A): Promise<R> => {
      touched.add(what);
      return call(...args);
    };
  page.emulateMedia = note('media', page.emulateMedia.bind(page));
  page.route = note('routes', page.route.bind(page));
  page.routeFromHAR = note('routes', page.routeFromHAR.bind(page));
  page.keyboard.down = note('keys', page.keyboard.down.bind(page.keyboard));
  context.grantPermissions = note('permissions', context.grantPermissions.bind(context));
}

/**
 * The worker's shared pages, one for each set of context options its tests have asked for (a
 * phone's, presenter mode's 1920×1080, a language), the one used longest ago closed past
 * POOL_SIZE. A page waiting for its options' next test draws nothing (the app renders no frame
 * while still). Opening a context and loading the app costs about 1.8 s of CPU here, and the
 * tests of one worker move between option sets many times (each file's describes, one after
 * another), so a page is kept for when they come back.
 */
interface PagePool { pages: Map<string, SharedPage> }
const POOL_SIZE = 4;

/** Playwright ends a test on failure with the worker, and its shared page with it. */
const passed = (info: TestInfo) => info.status === info.expectedStatus;

export interface GimbalFixtures {
  /**
   * Opt out of the worker's shared page: the test gets a page (and context) of its own. Use it
   * where start-up, the URL, storage, the browser context (permissions, offline) or something
   * reset() cannot undo (page.addInitScript, page.clock, page.route) is what the test is about.
   */
  freshPage: boolean;
  app: AppPage;
  pageErrors: string[];
  /** The same as `app` (kept for specs written when only some tests shared a page). */
  apiApp: AppPage;
}

export const test = base.extend<GimbalFixtures, { pagePool: PagePool }>({
  freshPage: [false, { option: true }],
  pagePool: [
    async ({}, use) => {
      const pool: PagePool = { pages: new Map() };
      await use(pool);
      for (const shared of pool.pages.values()) await shared.context.close();
    },
    { scope: 'worker' },
  ],
  /**
   * The page a test drives. By default the worker's shared page with the app open and reset
   * (window.gimbalLab.reset) after each test, and checked to be as fresh as a new page; with
   * `freshPage` (or a test's own context options, such as a phone viewport, differing from
   * the last test's) a new one. The fresh-state check fails the test that left something behind.
   */
  page: async (
    { browser, pagePool, freshPage, viewport, hasTouch, isMobile, deviceScaleFactor, locale, colorScheme, reducedMotion, forcedColors, contrast, serviceWorkers, baseURL, contextOptions },
    use,
    testInfo,
  ) => {
    const started = Date.now();
    const options: ContextOptionsUsed = { viewport, hasTouch, isMobile, deviceScaleFactor, locale, colorScheme, reducedMotion, forcedColors, contrast, serviceWorkers, baseURL, contextOptions };
    const newContext = () => browser.newContext({ ...contextOptions, viewport, hasTouch, isMobile, deviceScaleFactor, locale, colorScheme, reducedMotion, forcedColors, contrast, serviceWorkers, baseURL });
    if (freshPage) {
      const context = await newContext();
      const page = await context.newPage();
      const errors: string[] = [];
      await watchErrors(page, errors);
      testInfoPages.set(page, { errors, shared: null });
      const profiled = await startProfile(page, testInfo, started);
      await use(page);
      await profiled();
      await context.close();
      if (passed(testInfo)) expect(errors, 'the page logged errors').toEqual([]);
      return;
    }
    const key = JSON.stringify(options);
    let shared = pagePool.pages.get(key);
    if (shared) {
      // The most recently used last: the first is the one to close when the pool is full.
      pagePool.pages.delete(key);
    } else {
      if (pagePool.pages.size >= POOL_SIZE) {
        const [oldest, least] = pagePool.pages.entries().next().value!;
        pagePool.pages.delete(oldest);
        await least.context.close();
      }
      const context = await newContext();
      const page = await context.newPage();
      shared = { key, options, context, page, errors: [], fresh: null, touched: new Set() };
      watchTouches(shared);
      await watchErrors(page, shared.errors);
    }
    pagePool.pages.set(key, shared);
    shared.errors.length = 0;
    testInfoPages.set(shared.page, { errors: shared.errors, shared });
    const profiled = await startProfile(shared.page, testInfo, started);
    await use(shared.page);
    if (!passed(testInfo)) return;
    const tidyStarted = Date.now();
    expect(shared.errors, 'the page logged errors').toEqual([]);
    await tidyShared(shared);
    await profiled(tidyStarted);
  },
  // A test that asks for `context` gets its page's (on a shared page, the shared one: a test
  // that changes the context, say its permissions or offline state, uses `freshPage`).
  context: async ({ page }, use) => {
    await use(page.context());
  },
  pageErrors: async ({ page }, use) => {
    await use(testInfoPages.get(page)!.errors);
  },
  app: async ({ page }, use) => {
    const { shared } = testInfoPages.get(page)!;
    await use(
      appPage(page, async (hash = '') => {
        if (shared && shared.fresh && !hash && (await onApp(page))) return;
        await load(page, hash);
        // What a fresh page shows depends on the window it was loaded in: a page a test opened
        // after resizing it is not the fresh page of the others (the next test loads it again).
        const asOpened = JSON.stringify(page.viewportSize()) === JSON.stringify(shared?.options.viewport);
        if (shared && !hash && !shared.fresh && asOpened) shared.fresh = await page.evaluate(freshFingerprint);
      }),
    );
  },
  apiApp: async ({ app }, use) => {
    await use(app);
  },
});

const testInfoPages = new WeakMap<Page, { errors: string[]; shared: SharedPage | null }>();

/** Whether the page shows the app (at the site's root, with its test API ready). */
async function onApp(page: Page): Promise<boolean> {
  return page.evaluate(() => window.gimbalLab !== undefined && location.pathname.endsWith('/') && !location.pathname.includes('/sub/')).catch(() => false);
}

/**
 * After a test on a shared page: undoes what Playwright set on the page (media emulation, the
 * viewport, routes, held keys), then resets the app and checks it is as fresh as a new page.
 * A page that left the app (another address, a reload with a hash) is loaded afresh by the next open().
 */
async function tidyShared(shared: SharedPage): Promise<void> {
  const { page, options, touched } = shared;
  if (touched.has('media')) await page.emulateMedia({ media: null, colorScheme: options.colorScheme, reducedMotion: options.reducedMotion, forcedColors: options.forcedColors, contrast: options.contrast });
  if (options.viewport && JSON.stringify(page.viewportSize()) !== JSON.stringify(options.viewport)) await page.setViewportSize(options.viewport);
  if (touched.has('routes')) await page.unrouteAll({ behavior: 'ignoreErrors' });
  if (touched.has('keys')) for (const key of ['Shift', 'Control', 'Alt', 'Meta']) await page.keyboard.up(key);
  if (touched.has('permissions')) await shared.context.clearPermissions();
  touched.clear();
  if (!shared.fresh) return;
  // One round trip: reset, then what the page shows (or that it left the app: the next open() loads it again).
  // (An expression, not a function: the fingerprint runs in it as it does on first load, and the app's CSP forbids eval.)
  const onApp = "window.gimbalLab !== undefined && location.pathname.endsWith('/') && !location.pathname.includes('/sub/')";
  // A swipe's fling may still be scrolling the page: reset once it has come to rest (two frames without moving).
  const rest = 'for (let i = 0, y = NaN; i < 60 && y !== window.scrollY; i++) { y = window.scrollY; await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))); }';
  // A page the test loaded again may still be starting (its chunks coming in): reset once it is ready, as open() waits.
  const now = (await page
    .evaluate(`(async () => { ${rest} if (${onApp}) { await window.gimbalLab.ready; await window.gimbalLab.reset(); } return (${freshFingerprint.toString()})(); })()`)
    .catch((error: Error) => {
      // A page still navigating (a test that left it mid-load) is not on the app; a reset that throws is a failure.
      if (/Execution context was destroyed|navigation|has been closed/i.test(error.message)) return { onApp: false };
      throw error;
    })) as Record<string, unknown>;
  if (!now.onApp) {
    shared.fresh = null;
    return;
  }
  expect(shared.errors, 'the page logged errors while it was reset').toEqual([]);
  if (JSON.stringify(now) !== JSON.stringify(shared.fresh)) {
    const before = shared.fresh;
    shared.fresh = null;
    expect(now, 'reset() left the shared page as a fresh page has it (else the test changed something reset() does not undo: use freshPage)').toEqual(before);
  }
}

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
