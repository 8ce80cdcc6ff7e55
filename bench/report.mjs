// Combines the benchmark steps' JSON files into one table of the targets of
// issue 15 (printed), with every figure and the older targets of issue #8
// below it in build/bench/results.md; writes build/bench/results.json too.
//
// Usage: node bench/report.mjs STEP.json...  A step file is Google Benchmark's
// JSON (core_bench), { step, figures: [{ group, variant, n, nsPerSample,
// spread }] } (the JS API and CLI steps), or the page step's (page_bench.mjs),
// whose milliseconds and bytes get tables of their own (page_tables.mjs).
import { execFileSync } from 'node:child_process';
import { readFile, writeFile } from 'node:fs/promises';
import os from 'node:os';

import { pageTables, pageTargets } from './page_tables.mjs';
import { median } from './timing.mjs';
import { table, ns, percent } from './table.mjs';

const root = new URL('../', import.meta.url);

// core_bench's runs are named group_variant/n, e.g. sweep_core/201, or group_variant.
function fromGoogleBenchmark({ benchmarks }) {
  const runs = new Map();
  for (const run of benchmarks.filter((b) => b.run_type === 'iteration')) {
    const perSample = 1e9 / run.items_per_second;
    runs.set(run.run_name, [...(runs.get(run.run_name) ?? []), perSample]);
  }
  return [...runs].map(([name, perSample]) => {
    // A run without an argument (bounds_certified) handles one case a call.
    const [, group, variant, n = 1] = name.match(/^(\w+?)_(\w+)(?:\/(\d+))?$/);
    const middle = median(perSample);
    const spread = (Math.max(...perSample) - Math.min(...perSample)) / middle;
    return { group, variant, n: Number(n), nsPerSample: middle, spread, repetitions: perSample.length };
  });
}

const steps = await Promise.all(
  process.argv.slice(2).map(async (file) => JSON.parse(await readFile(file, 'utf8'))),
);
const native = steps.find((s) => s.benchmarks);
const costs = steps.find((s) => s.costs)?.costs;
const page = steps.find((s) => s.step === 'page');
const figures = steps.flatMap((s) => (s.benchmarks ? fromGoogleBenchmark(s) : s.figures ?? []));
const find = (group, variant, n) =>
  figures.find((f) => f.group === group && f.variant === variant && f.n === n);

const version = (command, args) => {
  try {
    return execFileSync(command, args, { encoding: 'utf8' }).split('\n')[0];
  } catch {
    return `${command}: not found`;
  }
};
const machine = {
  cpu: `${os.cpus().length} x ${os.cpus()[0].model}`,
  loadAverage: os.loadavg().map((x) => x.toFixed(1)).join(' '),
  freshPageMicroseconds: Number(native?.context.fresh_page_us),
  compiler: version('c++', ['--version']),
  emscripten: `Emscripten ${version('emcc', ['--version']).match(/\d+\.\d+\.\d+/)?.[0]}`,
  node: process.version,
};

// One row a benchmark and size, one column a contender (a new step's own
// variants get columns of their names); the CLI's trajectory shares the
// trajectory rows.
const titles = new Map([['hand', 'native loop'], ['core', 'native core'], ['certified', 'native certified'],
  ['js', 'plain JS'], ['wasm', 'JS API (wasm)'], ['wasm-simd', 'JS API (wasm SIMD)'], ['cli', 'CLI']]);
for (const { variant } of figures) if (!titles.has(variant)) titles.set(variant, variant);
const rowOf = (f) => `${f.group.replace('cli-', '')} ${f.n}`;
const rows = [...new Set(figures.map(rowOf))].map((key) => {
  const inRow = figures.filter((f) => rowOf(f) === key);
  const cell = (variant) => inRow.find((f) => f.variant === variant);
  return [...key.split(' '), ...[...titles.keys()].map((v) => (cell(v) ? ns(cell(v).nsPerSample) : '')),
    percent(Math.max(...inRow.map((f) => f.spread)))];
});
const figureTable = table(['benchmark', 'n', ...titles.values(), 'largest spread'], rows);

// Linear time is a slope of 1 in log(time) over log(n), fitted by least
// squares over the sizes; a fixed cost per call (a process start for the CLI)
// pulls it below 1, arrays outgrowing the caches push it above.
const sizes = [10_000, 100_000, 1_000_000];
function slope(group, variant) {
  const points = sizes.map((n) => [Math.log(n), Math.log(n * find(group, variant, n).nsPerSample)]);
  const mean = (k) => points.reduce((sum, p) => sum + p[k], 0) / points.length;
  const [x, y] = [mean(0), mean(1)];
  const covariance = points.reduce((sum, p) => sum + (p[0] - x) * (p[1] - y), 0);
  return covariance / points.reduce((sum, p) => sum + (p[0] - x) ** 2, 0);
}
const scaled = [['trajectory', 'core'], ['trajectory', 'wasm'], ['trajectory', 'wasm-simd'],
  ['trajectory', 'js'], ['cli-trajectory', 'cli']].filter(([g, v]) => sizes.every((n) => find(g, v, n)));
const scalingTable = table(
  ['trajectory by', ...sizes.map((n) => `ns/sample at ${n}`), 'seconds at 10^6', 'slope of log t over log n'],
  scaled.map(([g, v]) => [titles.get(v), ...sizes.map((n) => ns(find(g, v, n).nsPerSample)),
    (find(g, v, sizes[2]).nsPerSample / 1e3).toFixed(3), slope(g, v).toFixed(2)]),
);

// A target is met when each of its checks (one a size) holds.
function target(name, checks) {
  const met = checks.length > 0 && checks.every((c) => c.holds);
  return { target: name, measured: checks.map((c) => c.text).join(', '), met };
}
const pairs = (group, variant, other, counts) =>
  counts.map((n) => [find(group, variant, n), find(group, other, n)]).filter(([a, b]) => a && b);
const withinOfHand = (group, counts) =>
  pairs(group, 'core', 'hand', counts).map(([core, hand]) => ({
    holds: core.nsPerSample <= 1.2 * hand.nsPerSample,
    text: `${core.n}: ${(core.nsPerSample / hand.nsPerSample).toFixed(2)}x the loop's time`,
  }));
const speedOf = (group, variant, other, counts, at) =>
  pairs(group, variant, other, counts).map(([a, b]) => ({
    holds: b.nsPerSample / a.nsPerSample >= at,
    text: `${a.n}: ${(b.nsPerSample / a.nsPerSample).toPrecision(2)}x`,
  }));
const targets = [
  target('native sweep within 20 % of the hand-written loop', withinOfHand('sweep', [201, 10_000])),
  target('native trajectory within 20 % of the hand-written loop', withinOfHand('trajectory', sizes)),
  target('certified sweep at least 0.25x plain', speedOf('sweep', 'certified', 'core', [201, 10_000], 0.25)),
  ...['wasm', 'wasm-simd'].map((variant) =>
    target(`WASM (${variant}) sweep at least 2x plain JS`, speedOf('sweep', variant, 'js', [201, 10_000], 2))),
  target('trajectory time linear in n (slope <= 1.1)',
    scaled.map(([g, v]) => ({ holds: slope(g, v) <= 1.1, text: `${titles.get(v)} ${slope(g, v).toFixed(2)}` }))),
  ...(page ? pageTargets(page).map(([name, checks]) => target(name, checks)) : []),
];
const targetTable = table(['target', 'measured', 'met'],
  targets.map((t) => [t.target, t.measured, t.met ? 'yes' : 'NO']));

// The targets of issue 15, every one a row: its figure, the spread of the
// figures it comes from, the ratio it is judged by, the target, met or missed.
const spreadOf = (...fs) => (fs.every(Boolean) ? percent(Math.max(...fs.map((f) => f.spread))) : '');
const perCall = (f) => (f ? `${(f.nsPerSample * f.n / 1e3).toPrecision(3)} µs` : 'not measured');
function speedRow(what, mine, other, atLeast) {
  if (!mine || !other) return [what, 'not measured', '', '', `>= ${atLeast}x`, 'missed'];
  const speed = other.nsPerSample / mine.nsPerSample;
  return [what, `${perCall(mine)} against ${perCall(other)}`, spreadOf(mine, other), `${speed.toPrecision(2)}x`,
    `>= ${atLeast}x`, speed >= atLeast ? 'met' : 'missed'];
}
const loadSpread = (values) => percent((Math.max(...values) - Math.min(...values)) / median(values));
const pageRows = [];
if (page) {
  const { coldLoad, bytes, redraw } = page;
  if (coldLoad.bareBand) {
    const [lab, bare] = [median(coldLoad.band), median(coldLoad.bareBand)];
    pageRows.push(['first band drawn vs a bare page with the same Chart.js', `${lab.toFixed(0)} ms against ${bare.toFixed(0)} ms`,
      `${loadSpread(coldLoad.band)}, ${loadSpread(coldLoad.bareBand)}`, `${(lab / bare).toFixed(2)}x`, '<= 1.2x',
      lab / bare <= 1.2 ? 'met' : 'missed']);
  }
  const kB = (x) => (x / 1000).toFixed(1);
  pageRows.push(['whole page, gzip -6 over every file it loads', `${kB(bytes.total.gzip6)} kB`, '', '', '<= 110 kB',
    bytes.total.gzip6 <= 110_000 ? 'met' : 'missed']);
  pageRows.push(['whole page, brotli', `${kB(bytes.total.brotli)} kB`, '', '', '<= 90 kB',
    bytes.total.brotli <= 90_000 ? 'met' : 'missed']);
  for (const r of redraw) {
    const ratio = r.redraw.p95 / r.alone.p95;
    pageRows.push([`slider input to redrawn, p95, vs Chart.js's update('none'), ${r.points} points`,
      `${r.redraw.p95.toFixed(1)} ms against ${r.alone.p95.toFixed(1)} ms`, `p50 ${r.redraw.p50.toFixed(1)}, max ${r.redraw.max.toFixed(1)}`,
      `${ratio.toFixed(2)}x`, '<= 1.2x', ratio <= 1.2 ? 'met' : 'missed']);
  }
}
const plainCall = find('bounds', 'wasm', 1);
const [certifiedCall, peerCall] = [find('bounds', 'wasm-certified', 1), find('bounds', 'interval-arithmetic', 1)];
const certifiedBand = find('sweep', 'certified', 201);
const plainBand = find('sweep', 'core', 201);
const issueRows = [
  speedRow('JS API sweep, 201 points, vs the same formula in plain JS', find('sweep', 'wasm', 201), find('sweep', 'js', 201), 2),
  speedRow('  the same with into (arrays the caller reuses)', find('sweep', 'wasm-into', 201), find('sweep', 'js', 201), 2),
  speedRow('JS API sweep, 10^6 points, vs plain JS (copies included)', find('sweep', 'wasm', 1_000_000), find('sweep', 'js', 1_000_000), 1),
  ['plain bounds() per call through the JS API', perCall(plainCall), spreadOf(plainCall), '', '<= 1 µs',
    plainCall && plainCall.nsPerSample <= 1000 ? 'met' : 'missed'],
  speedRow('certified bounds() per call vs interval-arithmetic, same case', certifiedCall, peerCall, 1),
  certifiedBand && plainBand
    ? ['certified band point vs a plain one (native, 201 points)', `${ns(certifiedBand.nsPerSample)} ns against ${ns(plainBand.nsPerSample)} ns`,
      spreadOf(certifiedBand, plainBand), `${(plainBand.nsPerSample / certifiedBand.nsPerSample).toPrecision(2)}x`, '>= 0.1x',
      plainBand.nsPerSample / certifiedBand.nsPerSample >= 0.1 ? 'met' : 'missed']
    : ['certified band point vs a plain one (native)', 'not measured', '', '', '>= 0.1x', 'missed'],
  ...pageRows,
  speedRow('boundsMany, 10^6 cases, vs the CLI --batch of 10^6 lines', find('many', 'wasm', 1_000_000), find('cli-batch', 'cli', 1_000_000), 1),
];
const issueTable = table(['what', 'figure', 'spread', 'ratio', 'target', 'met'], issueRows);

const header = `Machine: ${machine.cpu}, load average ${machine.loadAverage}; a fresh page costs ` +
  `${machine.freshPageMicroseconds.toFixed(1)} µs. ${machine.compiler}; ${machine.emscripten}; Node ${machine.node}` +
  `${page ? `; Chromium ${page.chromium}` : ''}.\nFigures: CPU time, median of the repetitions (the CLI: wall time, ` +
  'a process each run; the page: wall time in Chromium); spread: (max - min) / median; ratio: how many times faster ' +
  '(or, for the page, how many times longer).';
const details = [
  '', 'ns a sample:', '', figureTable, '', scalingTable, '',
  ...(page ? [`The page in Chromium ${page.chromium}:`, pageTables(page), ''] : []),
  targetTable, '',
  ...(costs ? [`WebAssembly costs: a sweep call at 2 points ${ns(costs.sweepCallNs)} ns; at 10^4, copying ` +
    `four arrays out of the heap ${ns(costs.copyOutNsPerSample)} ns a sample, allocating plain JS's ` +
    `three ${ns(costs.jsAllocationNsPerSample)} ns a sample.`, ''] : []),
];
const report = [header, '', issueTable, ''].join('\n');
console.log(report);
console.log('Every figure behind it: build/bench/results.md');
await writeFile(new URL('build/bench/results.md', root), [report, ...details].join('\n'));
await writeFile(new URL('build/bench/results.json', root),
  `${JSON.stringify({ machine, figures, page, targets, issueRows, costs }, null, 2)}\n`);
