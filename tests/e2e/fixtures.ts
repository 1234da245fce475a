// Shared Playwright fixtures. Every test fails on a console error, an uncaught exception or
// an unhandled rejection in the page. `app` is a page object over window.gimbalLab.
import { test as base, expect, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';

export interface AppPage {
  readonly page: Page;
  /** Opens the app (optionally with a URL hash) and waits until every view has drawn. */
  open(hash?: string): Promise<void>;
  state(): Promise<ReturnType<Window['gimbalLab']['getState']>>;
  /** Runs axe on the page and returns the violations (WCAG 2.x A and AA rules). */
  axe(): Promise<{ id: string; help: string; nodes: { target: unknown }[] }[]>;
}

export const test = base.extend<{ app: AppPage; pageErrors: string[] }>({
  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(`console.error: ${message.text()}`);
    });
    page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
    await page.addInitScript(() => {
      window.addEventListener('unhandledrejection', (event) => {
        console.error(`unhandled rejection: ${String(event.reason)}`);
      });
    });
    await use(errors);
    expect(errors, 'the page logged errors').toEqual([]);
  },
  app: async ({ page, pageErrors }, use) => {
    void pageErrors;
    const app: AppPage = {
      page,
      async open(hash = '') {
        await page.goto(hash ? `./#${hash}` : './');
        await page.waitForFunction(() => window.gimbalLab !== undefined);
        await page.evaluate(() => window.gimbalLab.ready);
      },
      state: () => page.evaluate(() => window.gimbalLab.getState()),
      async axe() {
        const results = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze();
        return results.violations.map((v) => ({ id: v.id, help: v.help, nodes: v.nodes.map((n) => ({ target: n.target })) }));
      },
    };
    await use(app);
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
