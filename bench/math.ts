/**
 * Math benchmark: throughput of our slerp, multiply, fromEuler and toEuler against three.js
 * and gl-matrix, and the worst slerp error of each near the angles where common libraries
 * switch to linear interpolation. Run with `node scripts/bench.mjs --math-only`.
 *
 * Our functions return a fresh object per call; three.js and gl-matrix write into a target
 * reused across calls (their usual hot-loop style). three.js is also timed allocating a new
 * Quaternion/Euler per result, which is what an immutable API costs there. Every loop reads
 * all components of each result, so no competitor can skip work the others do. The "kept"
 * columns store each result in an array, as an app keeping its results does: then every
 * fresh object is really allocated (a JIT may elide one that is only read).
 *
 * Time is the process's CPU time (user + system), not the wall clock: on a shared, loaded
 * machine the wall clock mostly measures the other processes.
 */
import { writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import * as THREE from 'three';
import { quat as glQuat } from 'gl-matrix';
import { type Quat, fromEuler, multiply, slerp, toEuler } from '../src/math/index.ts';
import { slerpDD } from '../tests/unit/math/reference.ts';

const N = 1024;
const WARMUP_MS = 150;
const RUN_MS = 400;
const ROUNDS = 10;

/** Deterministic pseudo-random numbers (mulberry32), so every run sees the same inputs. */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const random = rng(7);

function randomUnit(): Quat {
  for (;;) {
    const w = random() * 2 - 1, x = random() * 2 - 1, y = random() * 2 - 1, z = random() * 2 - 1;
    const n = Math.hypot(w, x, y, z);
    if (n > 0.1 && n < 1) return { w: w / n, x: x / n, y: y / n, z: z / n };
  }
}

const A: Quat[] = [], B: Quat[] = [], T: number[] = [], E: [number, number, number][] = [];
for (let i = 0; i < N; i++) {
  A.push(randomUnit()); B.push(randomUnit()); T.push(random());
  E.push([(random() * 2 - 1) * Math.PI, (random() - 0.5) * Math.PI, (random() * 2 - 1) * Math.PI]);
}
const toThree = (q: Quat) => new THREE.Quaternion(q.x, q.y, q.z, q.w);
const toGl = (q: Quat) => Float64Array.of(q.x, q.y, q.z, q.w);
const tA = A.map(toThree), tB = B.map(toThree);
const gA = A.map(toGl), gB = B.map(toGl);
const tE = E.map(([a, b, c]) => new THREE.Euler(a, b, c, 'XYZ'));
const gE = E.map(([a, b, c]) => [(a * 180) / Math.PI, (b * 180) / Math.PI, (c * 180) / Math.PI] as const);

let sink = 0;

/** CPU time of this process in ms (includes the garbage collector's helper threads). */
function cpuMs(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/** Operations per CPU second of `batch` (N operations each) repeated for `ms` of CPU time. */
function run(batch: () => number, ms: number): number {
  let ops = 0;
  const start = cpuMs();
  let now = start;
  while (now - start < ms) {
    sink += batch();
    ops += N;
    now = cpuMs();
  }
  return (ops / (now - start)) * 1000;
}

/**
 * Throughput of several competitors, measured in interleaved rounds (so a burst of load on
 * a shared machine hits all of them alike), best round of each: after a warm-up, ROUNDS
 * rounds of RUN_MS / ROUNDS each, so RUN_MS of measurement per competitor.
 */
function measureAll(batches: (() => number)[]): number[] {
  for (const b of batches) run(b, WARMUP_MS);
  const best = batches.map(() => 0);
  for (let r = 0; r < ROUNDS; r++) {
    batches.forEach((b, i) => { best[i] = Math.max(best[i]!, run(b, RUN_MS / ROUNDS)); });
  }
  return best;
}

const tOut = new THREE.Quaternion();
const tEuler = new THREE.Euler();
const gOut = new Float64Array(4);

const kept: unknown[] = new Array(N);
/** A weighted sum of all four components, so that none of them can be skipped. */
const use = (w: number, x: number, y: number, z: number) => w + 2 * x + 3 * y + 4 * z;

interface Bench {
  op: string;
  ours: () => number; three: () => number; threeAlloc: () => number; gl: (() => number) | null;
  oursKept: () => number; threeKept: () => number;
}
const benches: Bench[] = [
  {
    op: 'slerp',
    ours: () => { let s = 0; for (let i = 0; i < N; i++) { const r = slerp(A[i]!, B[i]!, T[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    three: () => { let s = 0; for (let i = 0; i < N; i++) { const r = tOut.slerpQuaternions(tA[i]!, tB[i]!, T[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    threeAlloc: () => { let s = 0; for (let i = 0; i < N; i++) { const r = new THREE.Quaternion().slerpQuaternions(tA[i]!, tB[i]!, T[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    gl: () => { let s = 0; for (let i = 0; i < N; i++) { const r = glQuat.slerp(gOut, gA[i]!, gB[i]!, T[i]!); s += use(r[3]!, r[0]!, r[1]!, r[2]!); } return s; },
    oursKept: () => { for (let i = 0; i < N; i++) kept[i] = slerp(A[i]!, B[i]!, T[i]!); return 1; },
    threeKept: () => { for (let i = 0; i < N; i++) kept[i] = new THREE.Quaternion().slerpQuaternions(tA[i]!, tB[i]!, T[i]!); return 1; },
  },
  {
    op: 'multiply',
    ours: () => { let s = 0; for (let i = 0; i < N; i++) { const r = multiply(A[i]!, B[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    three: () => { let s = 0; for (let i = 0; i < N; i++) { const r = tOut.multiplyQuaternions(tA[i]!, tB[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    threeAlloc: () => { let s = 0; for (let i = 0; i < N; i++) { const r = new THREE.Quaternion().multiplyQuaternions(tA[i]!, tB[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    gl: () => { let s = 0; for (let i = 0; i < N; i++) { const r = glQuat.multiply(gOut, gA[i]!, gB[i]!); s += use(r[3]!, r[0]!, r[1]!, r[2]!); } return s; },
    oursKept: () => { for (let i = 0; i < N; i++) kept[i] = multiply(A[i]!, B[i]!); return 1; },
    threeKept: () => { for (let i = 0; i < N; i++) kept[i] = new THREE.Quaternion().multiplyQuaternions(tA[i]!, tB[i]!); return 1; },
  },
  {
    op: 'fromEuler',
    ours: () => { let s = 0; for (let i = 0; i < N; i++) { const r = fromEuler(E[i]!, 'XYZ'); s += use(r.w, r.x, r.y, r.z); } return s; },
    three: () => { let s = 0; for (let i = 0; i < N; i++) { const r = tOut.setFromEuler(tE[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    threeAlloc: () => { let s = 0; for (let i = 0; i < N; i++) { const r = new THREE.Quaternion().setFromEuler(tE[i]!); s += use(r.w, r.x, r.y, r.z); } return s; },
    gl: () => { let s = 0; for (let i = 0; i < N; i++) { const e = gE[i]!; const r = glQuat.fromEuler(gOut, e[0], e[1], e[2], 'xyz'); s += use(r[3]!, r[0]!, r[1]!, r[2]!); } return s; },
    oursKept: () => { for (let i = 0; i < N; i++) kept[i] = fromEuler(E[i]!, 'XYZ'); return 1; },
    threeKept: () => { for (let i = 0; i < N; i++) kept[i] = new THREE.Quaternion().setFromEuler(tE[i]!); return 1; },
  },
  {
    op: 'toEuler',
    ours: () => { let s = 0; for (let i = 0; i < N; i++) { const a = toEuler(A[i]!, 'XYZ').angles; s += use(a[0], a[1], a[2], 0); } return s; },
    three: () => { let s = 0; for (let i = 0; i < N; i++) { const e = tEuler.setFromQuaternion(tA[i]!, 'XYZ'); s += use(e.x, e.y, e.z, 0); } return s; },
    threeAlloc: () => { let s = 0; for (let i = 0; i < N; i++) { const e = new THREE.Euler().setFromQuaternion(tA[i]!, 'XYZ'); s += use(e.x, e.y, e.z, 0); } return s; },
    gl: null,
    oursKept: () => { for (let i = 0; i < N; i++) kept[i] = toEuler(A[i]!, 'XYZ'); return 1; },
    threeKept: () => { for (let i = 0; i < N; i++) kept[i] = new THREE.Euler().setFromQuaternion(tA[i]!, 'XYZ'); return 1; },
  },
];

const fmt = (opsPerSec: number) => `${(opsPerSec / 1e6).toFixed(1)} M/s`;
const pad = (s: string, n: number) => s.padStart(n);

console.log('Gimbal Lab math benchmark (node ' + process.version + ')');
console.log(`${N} inputs per batch, ${WARMUP_MS} ms warm-up, ${RUN_MS} ms per measurement in ${ROUNDS} interleaved rounds (best round), CPU time; ratio = ours / theirs`);
const load = () => loadavg().map((l) => l.toFixed(1)).join(' ');
console.log(`load average at start (1, 5, 15 min): ${load()}`);
console.log('');
const heads = ['op', 'ours', 'three.js', 'ratio', 'three new obj', 'ratio', 'gl-matrix', 'ratio', 'ours kept', 'three kept', 'ratio'];
console.log(heads.map((h, i) => (i === 0 ? h.padEnd(10) : pad(h, 14))).join(''));
/** Per op, ours and three.js's throughput (reused target), for the summary table of scripts/bench.mjs. */
const summary: { op: string; ours: number; three: number }[] = [];
for (const b of benches) {
  const batches = [b.ours, b.three, b.threeAlloc, b.oursKept, b.threeKept, ...(b.gl ? [b.gl] : [])];
  const [ours, three, threeAlloc, oursKept, threeKept, gl = null] = measureAll(batches) as [number, number, number, number, number, number?];
  summary.push({ op: b.op, ours, three });
  console.log([
    b.op.padEnd(10), pad(fmt(ours), 14), pad(fmt(three), 14), pad((ours / three).toFixed(2), 14),
    pad(fmt(threeAlloc), 14), pad((ours / threeAlloc).toFixed(2), 14),
    pad(gl === null ? 'n/a' : fmt(gl), 14), pad(gl === null ? 'n/a' : (ours / gl).toFixed(2), 14),
    pad(fmt(oursKept), 14), pad(fmt(threeKept), 14), pad((oursKept / threeKept).toFixed(2), 14),
  ].join(''));
}
console.log(`load average at end (1, 5, 15 min): ${load()}`);
if (process.env.BENCH_MATH_JSON) writeFileSync(process.env.BENCH_MATH_JSON, JSON.stringify(summary));

// ---- accuracy: worst orientation error of slerp vs a double-double reference ----

/** Rotation angle between unit-normalised p and the reference r (sign-folded chord → angle). */
function orientationError(p: readonly [number, number, number, number], r: Quat): number {
  const n = Math.hypot(p[0], p[1], p[2], p[3]);
  const w = p[0] / n, x = p[1] / n, y = p[2] / n, z = p[3] / n;
  const minus = Math.hypot(w - r.w, x - r.x, y - r.y, z - r.z), plus = Math.hypot(w + r.w, x + r.x, y + r.y, z + r.z);
  return 4 * Math.asin(Math.min(1, Math.min(minus, plus) / 2));
}

/** b = a · exp(rotation by `angle` about a random axis). */
function apart(a: Quat, angle: number): Quat {
  const u = randomUnit();
  const s = Math.hypot(u.x, u.y, u.z), h = angle / 2, k = Math.sin(h) / s;
  const e = { w: Math.cos(h), x: u.x * k, y: u.y * k, z: u.z * k };
  const q = multiply(a, e);
  const n = Math.hypot(q.w, q.x, q.y, q.z);
  return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
}

const ANGLES: [string, number][] = [
  ['10°', (10 * Math.PI) / 180], ['3.7° (above three.js cut)', (3.7 * Math.PI) / 180], ['3.5° (below three.js cut)', (3.5 * Math.PI) / 180],
  ['2.8e-3 rad (at gl-matrix cut)', 2.8e-3], ['1e-3 rad', 1e-3], ['1e-6 rad', 1e-6], ['1e-9 rad', 1e-9],
];
const TS = [0.1, 0.25, 0.5, 0.75, 0.9];

console.log('');
console.log('slerp: worst orientation error (rad) vs a double-double reference, 200 pairs × 5 t per angle');
console.log(['rotation between keys', 'ours', 'three.js', 'gl-matrix', 'three/ours', 'gl/ours'].map((h, i) => (i === 0 ? h.padEnd(31) : pad(h, 12))).join(''));
for (const [label, angle] of ANGLES) {
  let ours = 0, three = 0, gl = 0;
  for (let k = 0; k < 200; k++) {
    const a = randomUnit();
    const b = apart(a, angle);
    const qa = toThree(a), qb = toThree(b), ga = toGl(a), gb = toGl(b);
    for (const t of TS) {
      const ref = slerpDD(a, b, t);
      const o = slerp(a, b, t);
      ours = Math.max(ours, orientationError([o.w, o.x, o.y, o.z], ref));
      const th = new THREE.Quaternion().slerpQuaternions(qa, qb, t);
      three = Math.max(three, orientationError([th.w, th.x, th.y, th.z], ref));
      const g = glQuat.slerp(new Float64Array(4), ga, gb, t);
      gl = Math.max(gl, orientationError([g[3]!, g[0]!, g[1]!, g[2]!], ref));
    }
  }
  const ratio = (x: number) => (ours === 0 ? (x === 0 ? '1' : '∞ (ours 0)') : (x / ours).toExponential(1));
  console.log([label.padEnd(31), pad(ours.toExponential(1), 12), pad(three.toExponential(1), 12), pad(gl.toExponential(1), 12), pad(ratio(three), 12), pad(ratio(gl), 12)].join(''));
}
console.log('');
console.log(`(checksum ${sink.toExponential(3)})`);
