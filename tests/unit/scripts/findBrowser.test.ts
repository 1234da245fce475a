// The browser's launch flags: our --disable-features replaces Playwright's (Chromium reads the
// last one), so it must still hold every feature the installed Playwright turns off.
import { existsSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
// @ts-expect-error -- plain ES module shared with the scripts, no types needed
import { findBrowser, findTestBrowser, LAUNCH_ARGS, NO_ADDRESS_BAR_POPUPS, PLAYWRIGHT_DISABLED_FEATURES } from '../../../scripts/find-browser.mjs';

/** The features Playwright's Chromium launcher disables, read from its bundle (chromiumSwitches.ts). */
function playwrightsDisabledFeatures(): string[] {
  const root = dirname(createRequire(import.meta.url).resolve('playwright-core/package.json'));
  const bundle = readFileSync(join(root, 'lib', 'coreBundle.js'), 'utf8');
  const start = bundle.indexOf('disabledFeatures = [', bundle.indexOf('server/chromium/chromiumSwitches.ts'));
  const end = bundle.indexOf('].filter(Boolean)', start);
  if (start < 0 || end < 0) throw new Error("Playwright's list of disabled features was not found in its bundle: check scripts/find-browser.mjs by hand");
  return [...bundle.slice(start, end).matchAll(/^\s*"([A-Za-z0-9]+)",?\s*$/gm)].map((m) => m[1]!);
}

describe('launch flags', () => {
  it("keep every feature Playwright disables, and turn off the address bar's WebUI popups", () => {
    const theirs = playwrightsDisabledFeatures();
    expect(theirs.length).toBeGreaterThan(5);
    const flags = (LAUNCH_ARGS as string[]).filter((a) => a.startsWith('--disable-features='));
    expect(flags).toHaveLength(1);
    const ours = flags[0]!.slice('--disable-features='.length).split(',');
    expect(ours).toEqual(expect.arrayContaining([...theirs, ...NO_ADDRESS_BAR_POPUPS]));
    expect(new Set(PLAYWRIGHT_DISABLED_FEATURES)).toEqual(new Set(theirs));
  });
});

describe('finding a browser', () => {
  const saved = { GIMBAL_LAB_BROWSER: process.env.GIMBAL_LAB_BROWSER, CHROME_PATH: process.env.CHROME_PATH };
  afterEach(() => {
    for (const [name, value] of Object.entries(saved)) {
      if (value === undefined) delete process.env[name];
      else process.env[name] = value;
    }
  });

  it('takes the browser an environment variable names, for the tests and the benchmark alike, and refuses a missing file', () => {
    process.env.GIMBAL_LAB_BROWSER = process.execPath;
    expect(findBrowser()).toEqual({ path: process.execPath, source: '$GIMBAL_LAB_BROWSER' });
    expect(findTestBrowser()).toEqual({ path: process.execPath, source: '$GIMBAL_LAB_BROWSER' });
    process.env.GIMBAL_LAB_BROWSER = join(process.execPath, 'no-such-browser');
    expect(() => findTestBrowser()).toThrow(/GIMBAL_LAB_BROWSER is set to .*no-such-browser, but no file is there/);
  });

  it("runs the tests in Debian's headless shell where it is installed, else in the browser the benchmark uses", () => {
    delete process.env.GIMBAL_LAB_BROWSER;
    delete process.env.CHROME_PATH;
    const shell = '/usr/lib/chromium/chromium-headless-shell';
    const found = findTestBrowser();
    if (existsSync(shell)) expect(found).toEqual({ path: shell, source: 'system headless shell' });
    else expect(found).toEqual(findBrowser());
    // The benchmark measures what users meet: never the headless shell.
    expect(findBrowser()?.path ?? '').not.toMatch(/headless-shell/);
  });
});
