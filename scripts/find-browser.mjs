// Finds a Chromium for Playwright, in this order:
//   1. an environment variable naming one (GIMBAL_LAB_BROWSER, then CHROME_PATH),
//   2. a system Chromium or Chrome on the PATH or in the usual places,
//   3. Playwright's own downloaded Chromium, if `npx playwright install chromium` ever ran.
// The end-to-end tests ask for a test browser (findTestBrowser): the same order, with a system
// Chromium headless shell (Debian's chromium-headless-shell) first among the system ones.
// Returns undefined when none is found; ensure-browser.mjs then explains how to get one.
import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { delimiter, join } from 'node:path';

export const ENV_VARS = ['GIMBAL_LAB_BROWSER', 'CHROME_PATH'];

const SYSTEM_NAMES = ['chromium', 'chromium-browser', 'google-chrome', 'google-chrome-stable', 'chrome'];
const SYSTEM_PATHS = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/snap/bin/chromium',
  '/usr/bin/google-chrome',
  '/opt/google/chrome/chrome',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
  '/Applications/Chromium.app/Contents/MacOS/Chromium',
  'C:\\Program Files\\Google\\Chrome\\Application\\chrome.exe',
];

function onPath(name) {
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    if (!dir) continue;
    const candidate = join(dir, name);
    if (existsSync(candidate)) return candidate;
  }
  return undefined;
}

function playwrightsOwn() {
  try {
    const out = execFileSync(
      process.execPath,
      ['-e', "process.stdout.write(require('playwright-core').chromium.executablePath())"],
      { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] },
    );
    return out && existsSync(out) ? out : undefined;
  } catch {
    return undefined;
  }
}

/**
 * Chromium's headless shell: the browser without its window, tabs and address bar, which
 * Playwright itself runs for headless tests. Its pages are the same Blink and V8 as the full
 * browser's; what it leaves out is the browser's own window, which a test never looks at and
 * which costs the full browser's process about half of its CPU here (the end-to-end tests about
 * 7 % less time: tests/README.md).
 */
const HEADLESS_SHELL_NAMES = ['chromium-headless-shell'];
/** Debian's binary itself, before the PATH's launcher script (a shell that stays between Playwright and the browser). */
const HEADLESS_SHELL_PATHS = ['/usr/lib/chromium/chromium-headless-shell'];

function fromEnvironment() {
  for (const name of ENV_VARS) {
    const value = process.env[name];
    if (value) {
      if (existsSync(value)) return { path: value, source: `$${name}` };
      throw new Error(`$${name} is set to ${value}, but no file is there.`);
    }
  }
  return undefined;
}

function onSystem(names, paths, what) {
  for (const name of names) {
    const found = onPath(name);
    if (found) return { path: found, source: `${what} (PATH)` };
  }
  for (const candidate of paths) {
    if (existsSync(candidate)) return { path: candidate, source: what };
  }
  return undefined;
}

/** The browser a user has: for the benchmark and the scripts that measure what users meet. @returns {{ path: string, source: string } | undefined} */
export function findBrowser() {
  const found = fromEnvironment() ?? onSystem(SYSTEM_NAMES, SYSTEM_PATHS, 'system');
  if (found) return found;
  const own = playwrightsOwn();
  return own ? { path: own, source: "Playwright's own" } : undefined;
}

/** The browser for the end-to-end tests: a headless shell where the system has one, else findBrowser's. @returns {{ path: string, source: string } | undefined} */
export function findTestBrowser() {
  return fromEnvironment() ?? onSystem([], HEADLESS_SHELL_PATHS, 'system headless shell') ?? onSystem(HEADLESS_SHELL_NAMES, [], 'system headless shell') ?? findBrowser();
}

/**
 * The features Playwright turns off in Chromium (1.65: its chromiumSwitches.ts), repeated here:
 * Chromium reads only the last --disable-features on its command line, so ours would otherwise
 * switch Playwright's back on. tests/unit/scripts/findBrowser.test.ts checks this copy against
 * the Playwright installed.
 */
export const PLAYWRIGHT_DISABLED_FEATURES = [
  'AvoidUnnecessaryBeforeUnloadCheckSync', 'DestroyProfileOnBrowserClose', 'HttpsUpgrades', 'HttpsFirstBalancedModeAutoEnable',
  'LensOverlay', 'MediaRouter', 'PaintHolding', 'ThirdPartyStoragePartitioning', 'AvoidCorsURLLoaderRestartOnRedirect',
  'TcpPortRandomizationWin', 'OptimizationHints', 'NetworkTimeServiceQuerying', 'AimEnabled', 'PreconnectToSearch',
  'msForceBrowserSignIn', 'msEdgeUpdateLaunchServicesPreferredVersion',
];

/**
 * Chromium builds its address bar's two popups (the suggestions and the AI-mode box) as WebUI
 * pages for every new browser window, a browser context here, each in a renderer of its own. A
 * headless browser shows no address bar; here they cost about half a second of CPU per context,
 * spent beside the page under test while it starts (chrome://omnibox-popup.top-chrome in
 * CDP's Target.getTargets; none with these off).
 */
export const NO_ADDRESS_BAR_POPUPS = ['WebUIOmniboxPopup', 'WebUIOmniboxAimPopup'];

/** Flags that keep Chromium quiet on a machine with a closed network. */
export const LAUNCH_ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  `--disable-features=${[...PLAYWRIGHT_DISABLED_FEATURES, ...NO_ADDRESS_BAR_POPUPS].join(',')}`,
];

export const HOW_TO_GET_ONE = `No Chromium or Chrome was found for the end-to-end tests.
Get one of these, then run npm test again:
  - Debian/Ubuntu:  sudo apt-get update && sudo apt-get install -y chromium chromium-headless-shell
  - macOS:          brew install --cask chromium   (or install Google Chrome)
  - any machine with internet: npx playwright install chromium
  - or point to a browser you have:  GIMBAL_LAB_BROWSER=/path/to/chrome npm test`;
