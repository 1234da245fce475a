// Run before the e2e tests: makes sure a browser exists, and says how to get one if not.
// As root on Debian/Ubuntu it installs what is missing itself: Debian's chromium when there is
// no browser at all, and its headless shell (the tests' browser, scripts/find-browser.mjs)
// beside a system Chromium that came without one.
import { execSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { findTestBrowser, HOW_TO_GET_ONE } from './find-browser.mjs';

/** Written when apt-get could not install the headless shell, so later runs do not try again (offline, say). */
const NO_SHELL_MARK = new URL('../node_modules/.cache/gimbal-lab/no-headless-shell', import.meta.url);

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
const canInstall = isRoot && existsSync('/usr/bin/apt-get');

function aptInstall(packages) {
  try {
    execSync(`apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq ${packages}`, { stdio: 'inherit' });
    return true;
  } catch {
    console.error(`apt-get could not install ${packages}.`);
    return false;
  }
}

let found = findTestBrowser();
if (!found && canInstall) {
  console.log('No browser found; installing Debian\'s chromium and its headless shell (running as root)…');
  aptInstall('chromium chromium-headless-shell');
  found = findTestBrowser();
} else if (found && canInstall && found.source.startsWith('system') && !found.source.includes('headless shell') && found.path.includes('chromium') && !existsSync(NO_SHELL_MARK)) {
  // Debian's Chromium without its headless shell: the tests run with the full browser if it cannot be had.
  console.log('Installing Debian\'s chromium-headless-shell for the tests (running as root)…');
  if (aptInstall('chromium-headless-shell')) found = findTestBrowser();
  else {
    mkdirSync(new URL('.', NO_SHELL_MARK), { recursive: true });
    writeFileSync(NO_SHELL_MARK, 'apt-get could not install chromium-headless-shell; the tests use the full browser. Delete this file to try again.\n');
  }
}
if (!found) {
  console.error(HOW_TO_GET_ONE);
  process.exit(1);
}
console.log(`e2e browser: ${found.path} (${found.source})`);
