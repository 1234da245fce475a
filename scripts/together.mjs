// Runs npm scripts side by side and fails if any fails: `node scripts/together.mjs typecheck test:unit build`.
// npm test runs the type check, the unit tests and the build this way. Each of the three leaves
// a core idle part of the time (Vitest waits on imports and start-up; the build bundles in one;
// the type check, TypeScript's native compiler, takes a few seconds), so side by side they end
// sooner on 2 cores than one after another: the unit tests are the longest, the others run beside them.
// Each script's output is printed whole when it ends, under its name, so the three never interleave.
import { spawn } from 'node:child_process';

const names = process.argv.slice(2);
if (names.length === 0) {
  console.error('usage: node scripts/together.mjs <npm script>…');
  process.exit(2);
}

const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const started = Date.now();

function run(name) {
  return new Promise((resolve) => {
    const child = spawn(npm, ['run', '--silent', name], { env: { ...process.env, FORCE_COLOR: process.env.FORCE_COLOR ?? (process.stdout.isTTY ? '1' : '0') } });
    const output = [];
    child.stdout.on('data', (chunk) => output.push(chunk));
    child.stderr.on('data', (chunk) => output.push(chunk));
    child.on('error', (error) => output.push(Buffer.from(`${error.message}\n`)));
    child.on('close', (code, signal) => {
      const seconds = ((Date.now() - started) / 1000).toFixed(1);
      const ok = code === 0;
      process.stdout.write(`\n── npm run ${name}: ${ok ? 'passed' : `failed (${signal ?? `exit ${code}`})`} after ${seconds} s ──\n`);
      process.stdout.write(Buffer.concat(output));
      resolve(ok);
    });
  });
}

const results = await Promise.all(names.map(run));
const failed = names.filter((_, i) => !results[i]);
if (failed.length > 0) {
  console.error(`\nFailed: ${failed.map((name) => `npm run ${name}`).join(', ')}`);
  process.exit(1);
}
