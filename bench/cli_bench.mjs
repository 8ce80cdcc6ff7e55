// accel-bounds --trajectory end to end, as a user runs it: reading the CSV,
// the core's one call, writing the CSV, at 10^4 to 10^6 samples. A fresh
// process each run, so wall time (median of 5). Writes build/bench/cli.json.
import { spawnSync } from 'node:child_process';
import { mkdir, writeFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

import { median } from './timing.mjs';
import { table, ns, percent } from './table.mjs';

const root = new URL('../', import.meta.url);
const cli = fileURLToPath(new URL(process.argv[2] ?? 'build/accel-bounds', root));
const output = new URL('build/bench/cli.json', root);
await mkdir(new URL('build/bench/', root), { recursive: true });

// As in core_bench.cpp: five periods of v = 2 sin(w t) with its acceleration.
function trajectoryCsv(n) {
  const lines = ['v,a_des'];
  for (let i = 0; i < n; ++i) {
    const phase = (10 * Math.PI * i) / n;
    lines.push(`${2 * Math.sin(phase)},${2 * Math.cos(phase)}`);
  }
  return `${lines.join('\n')}\n`;
}

function wallSeconds(file) {
  const start = process.hrtime.bigint();
  const run = spawnSync(cli, ['--trajectory', file], { stdio: ['ignore', 'ignore', 'inherit'] });
  if (run.status !== 0) throw new Error(`cli_bench: ${cli} --trajectory ${file} failed`);
  return Number(process.hrtime.bigint() - start) / 1e9;
}

const figures = [];
for (const n of [10_000, 100_000, 1_000_000]) {
  const file = fileURLToPath(new URL(`build/bench/trajectory-${n}.csv`, root));
  await writeFile(file, trajectoryCsv(n));
  const perSample = Array.from({ length: 5 }, () => (wallSeconds(file) / n) * 1e9);
  const middle = median(perSample);
  const spread = (Math.max(...perSample) - Math.min(...perSample)) / middle;
  figures.push({ group: 'cli-trajectory', variant: 'cli', n, nsPerSample: middle, spread, repetitions: 5 });
}

console.log('accel-bounds --trajectory FILE > /dev/null: wall ns a sample, median of 5\n');
console.log(table(['n', 'ns/sample', 'spread', 'seconds'],
  figures.map((f) => [f.n, ns(f.nsPerSample), percent(f.spread), (f.nsPerSample * f.n / 1e9).toFixed(3)])));
await writeFile(output, `${JSON.stringify({ step: 'cli', figures }, null, 2)}\n`);
