// Sums the page's JavaScript samples that E2E_PROFILE=cpu wrote (cpuprofile.jsonl in the test
// output folder) by function, self time first: where the renderer's script time goes in a run.
// Usage: node scripts/profile-summary.mjs test-results/cpuprofile.jsonl [rows]
import { readFileSync } from 'node:fs';

const [file = 'test-results/cpuprofile.jsonl', rows = '40'] = process.argv.slice(2);
const self = new Map();
const bySpec = new Map();
let total = 0;
for (const line of readFileSync(file, 'utf8').trim().split('\n')) {
  const { test, profile } = JSON.parse(line);
  const nodes = new Map(profile.nodes.map((n) => [n.id, n]));
  const dt = profile.timeDeltas;
  const spec = test.split(':')[0];
  profile.samples.forEach((id, i) => {
    const n = nodes.get(id);
    const f = n.callFrame;
    const where = f.url ? `${f.url.split('/').pop()}:${f.lineNumber + 1}` : '';
    const key = `${f.functionName || '(anonymous)'} ${where}`.trim();
    const ms = (dt[i] ?? 0) / 1000;
    if (f.functionName === '(idle)') return;
    self.set(key, (self.get(key) ?? 0) + ms);
    bySpec.set(spec, (bySpec.get(spec) ?? 0) + ms);
    total += ms;
  });
}
const show = (map, n) => [...map].sort((a, b) => b[1] - a[1]).slice(0, n).map(([k, ms]) => `${(ms / 1000).toFixed(2).padStart(8)} s  ${k}`).join('\n');
console.log(`busy (not idle) samples: ${(total / 1000).toFixed(1)} s\n\nby spec:\n${show(bySpec, 40)}\n\nby function (self):\n${show(self, Number(rows))}`);
