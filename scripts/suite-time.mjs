// The suite's time against another commit's, measured side by side as CI runs it:
//   node scripts/suite-time.mjs <baseline commit> [--candidate <commit>] [--rounds <n>]
// Each round makes a fresh clone of this repository at each commit and runs `CI=true bash .ci/run`
// in it (npm ci, the generated files' check, npm test), one after the other; the order alternates
// from round to round. It prints each run's wall time, the machine's busy CPU meanwhile (Linux:
// /proc/stat, every process's) and the load average, then each round's ratio of the candidate's
// time to the baseline's. The speed of a shared machine drifts (the same commit has taken 326 s and
// 377 s within half an hour here), so only runs next to each other compare, and the ratio of a
// round is the figure. The logs stay in the work folder printed at the start (and a failed run's clone).
import { execFileSync, spawn } from 'node:child_process';
import { createWriteStream, existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const USAGE = 'usage: node scripts/suite-time.mjs <baseline commit> [--candidate <commit>] [--rounds <n>]';

/** The command line's baseline, candidate (HEAD unless given) and rounds (1 unless given); throws with the usage on anything else. */
export function parseArgs(argv) {
  const options = { baseline: null, candidate: 'HEAD', rounds: 1 };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--candidate') options.candidate = argv[++i];
    else if (arg === '--rounds') options.rounds = Number(argv[++i]);
    else if (!arg.startsWith('--') && options.baseline === null) options.baseline = arg;
    else throw new Error(`unknown argument ${arg}\n${USAGE}`);
  }
  if (!options.baseline || !options.candidate) throw new Error(USAGE);
  if (!Number.isInteger(options.rounds) || options.rounds < 1) throw new Error(`--rounds takes a whole number of at least 1\n${USAGE}`);
  return options;
}

/** The full hash of `ref` in this repository (a clear error for one it does not have). */
function commitOf(ref) {
  try {
    return execFileSync('git', ['rev-parse', '--verify', `${ref}^{commit}`], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }).trim();
  } catch {
    throw new Error(`${ref} is not a commit of ${ROOT}`);
  }
}

/** Busy CPU of the whole machine so far, in core-seconds (null where /proc/stat is not there). */
function busySeconds() {
  if (!existsSync('/proc/stat')) return null;
  const fields = readFileSync('/proc/stat', 'utf8').split('\n')[0].trim().split(/\s+/).slice(1).map(Number);
  // user, nice, system, irq, softirq, steal (idle and iowait left out), in clock ticks of 1/100 s.
  const [user, nice, system, , , irq, softirq, steal] = fields;
  return (user + nice + system + irq + softirq + steal) / 100;
}

/** One CI run: a fresh clone at `commit`, `CI=true bash .ci/run` in it, its output in `log`. */
async function ciRun(work, name, commit) {
  const dir = join(work, name);
  execFileSync('git', ['clone', '--quiet', ROOT, dir]);
  execFileSync('git', ['checkout', '--quiet', commit], { cwd: dir });
  const log = join(work, `${name}.log`);
  const out = createWriteStream(log);
  const load = loadavg()[0];
  const busy0 = busySeconds();
  const started = Date.now();
  const code = await new Promise((done) => {
    const child = spawn('bash', ['.ci/run'], { cwd: dir, env: { ...process.env, CI: 'true' } });
    child.stdout.pipe(out, { end: false });
    child.stderr.pipe(out, { end: false });
    child.on('error', (error) => {
      out.write(`${error.message}\n`);
      done(1);
    });
    child.on('close', (exit) => done(exit ?? 1));
  });
  out.end();
  const seconds = (Date.now() - started) / 1000;
  const busy1 = busySeconds();
  // A clone with its node_modules is several hundred MB: a passed run's goes, a failed run's stays to be looked at.
  if (code === 0) rmSync(dir, { recursive: true, force: true });
  return { name, commit, code, seconds, busy: busy0 === null ? null : busy1 - busy0, load, log };
}

const fmt = (v, digits = 0) => (v === null ? '—' : v.toFixed(digits));

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const baseline = commitOf(options.baseline);
  const candidate = commitOf(options.candidate);
  const work = mkdtempSync(join(tmpdir(), 'gimbal-lab-suite-time-'));
  console.log(`candidate ${candidate.slice(0, 10)}, baseline ${baseline.slice(0, 10)}, ${options.rounds} round(s); logs in ${work}`);
  const rounds = [];
  for (let r = 1; r <= options.rounds; r++) {
    const order = r % 2 === 1 ? ['candidate', 'baseline'] : ['baseline', 'candidate'];
    const runs = {};
    for (const which of order) {
      const run = await ciRun(work, `${which}-${r}`, which === 'candidate' ? candidate : baseline);
      runs[which] = run;
      console.log(`round ${r} ${which.padEnd(9)} ${run.commit.slice(0, 10)}  exit ${run.code}  ${fmt(run.seconds)} s  busy ${fmt(run.busy)} core-s  load ${run.load.toFixed(1)} at the start  (${run.log})`);
    }
    rounds.push(runs);
  }
  console.log('\nratio of the candidate\'s time to the baseline\'s, round by round:');
  for (const [i, { candidate: c, baseline: b }] of rounds.entries()) {
    console.log(`round ${i + 1}: ${(c.seconds / b.seconds).toFixed(2)} (wall), ${c.busy === null ? '—' : (c.busy / b.busy).toFixed(2)} (busy CPU)`);
  }
  const failed = rounds.flatMap((runs) => Object.values(runs)).filter((run) => run.code !== 0);
  if (failed.length > 0) {
    console.error(`\nFailed: ${failed.map((run) => `${run.name} (${run.log})`).join(', ')}: a failed run's time is no measure of the suite.`);
    process.exit(1);
  }
}

// Run, not imported (the unit tests read parseArgs).
if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  main().catch((error) => {
    console.error(error.message);
    process.exit(2);
  });
}
