// Run before the e2e tests: makes sure a browser exists, and says how to get one if not.
// As root on Debian/Ubuntu it installs Debian's chromium itself.
import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { findBrowser, HOW_TO_GET_ONE } from './find-browser.mjs';

let found = findBrowser();
const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
if (!found && isRoot && existsSync('/usr/bin/apt-get')) {
  console.log('No browser found; installing Debian\'s chromium (running as root)…');
  try {
    execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', {
      stdio: 'inherit',
    });
  } catch {
    console.error('apt-get could not install chromium.');
  }
  found = findBrowser();
}
if (!found) {
  console.error(HOW_TO_GET_ONE);
  process.exit(1);
}
console.log(`e2e browser: ${found.path} (${found.source})`);
