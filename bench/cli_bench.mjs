// accel-bounds end to end, as a user runs it, a fresh process each run, so
// wall time (median of 5): --trajectory (reading the CSV, the core's one
// call, writing the CSV) at 10^4 to 10^6 samples, and --batch at 10^6 plain
// lines of the lesson's case and 10^5 certified lines of decimals with
// extreme exponents (whose reading must not cost more as they grow).
// Writes build/bench/cli.json.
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

// The lesson's case, and a certified line whose decimals reach 1e-300 and 1e300.
const plainLine = '{"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":-1}';
function extremeLine(i) {
  const e = 150 + (i * 37) % 150;
  return `{"certified":true,"jHat":"1.5e-${e}","bHat":"2.5e${e}","rJ":"1e-${e + 1}","rB":"1e${e - 1}",`
    + `"dMax":"7e${300 - (i % 150)}","v":"1.25e-${e}","aDes":"3.3e${e - 10}"}`;
}

function wallSeconds(args, input) {
  const start = process.hrtime.bigint();
  const run = spawnSync(cli, args, {
    stdio: [input === undefined ? 'ignore' : 'pipe', 'ignore', 'inherit'], input, maxBuffer: 1 << 30,
  });
  if (run.status !== 0) throw new Error(`cli_bench: ${cli} ${args.join(' ')} failed`);
  return Number(process.hrtime.bigint() - start) / 1e9;
}

function figure(group, variant, n, run) {
  const perSample = Array.from({ length: 5 }, () => (run() / n) * 1e9);
  const middle = median(perSample);
  const spread = (Math.max(...perSample) - Math.min(...perSample)) / middle;
  return { group, variant, n, nsPerSample: middle, spread, repetitions: 5 };
}

const figures = [];
for (const n of [10_000, 100_000, 1_000_000]) {
  const file = fileURLToPath(new URL(`build/bench/trajectory-${n}.csv`, root));
  await writeFile(file, trajectoryCsv(n));
  figures.push(figure('cli-trajectory', 'cli', n, () => wallSeconds(['--trajectory', file])));
}
const plainLines = `${Array.from({ length: 1_000_000 }, () => plainLine).join('\n')}\n`;
figures.push(figure('cli-batch', 'cli', 1_000_000, () => wallSeconds(['--batch'], plainLines)));
const extremeLines = `${Array.from({ length: 100_000 }, (_, i) => extremeLine(i)).join('\n')}\n`;
figures.push(figure('cli-batch', 'cli-certified', 100_000, () => wallSeconds(['--batch'], extremeLines)));

console.log('accel-bounds --trajectory FILE and --batch through a pipe, > /dev/null: wall ns a sample '
  + '(a line), median of 5\n');
console.log(table(['run', 'n', 'ns/sample', 'spread', 'seconds'],
  figures.map((f) => [`${f.group.replace('cli-', '')} ${f.variant}`, f.n, ns(f.nsPerSample), percent(f.spread),
    (f.nsPerSample * f.n / 1e9).toFixed(3)])));
await writeFile(output, `${JSON.stringify({ step: 'cli', figures }, null, 2)}\n`);
