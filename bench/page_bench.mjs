// The page in Chromium (issue #8, part 3): the time from a slider's input
// event to the chart having redrawn, next to Chart.js's own update('none') of
// the same datasets, at the page's sweep and at 1000 points; the cold load to
// the first drawn band; the bytes the page transfers, compressed, split into
// our JS, Chart.js, WASM, CSS and HTML. Needs build/site (scripts/build-site.mjs).
// Prints its tables and writes build/bench/page.json.
import { build } from 'esbuild';
import { cp, mkdir, readFile, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';

import { SITE_DIR, startServer } from '../scripts/serve.mjs';
import { BUNDLE_OPTIONS } from '../scripts/single-file.mjs';
import { VIEWPORTS, startLab } from '../tests/browser/harness.mjs';
import { QUANTITIES, SWEEP_POINTS } from '../web/lab/state/quantities.js';
import { pageTables } from './page_tables.mjs';
import { median } from './timing.mjs';

const root = fileURLToPath(new URL('../', import.meta.url));
const out = `${root}build/bench/`;
// The page's bundle entry, as scripts/build-site.mjs builds build/site/lab.js.
const entry = `${root}web/lab/entry/main.js`;
const MOVES = 300;
const WARMUP_MOVES = 30;
const COLD_LOADS = 7;
const BIG_SWEEP = 1000;

// The lab has no option for its sweep's length, so the 1000-point figures
// come from the same page rebuilt with SWEEP_POINTS replaced, served from
// build/bench/site-1000/.
async function siteWithPoints(points) {
  const dir = `${out}site-${points}`;
  await rm(dir, { recursive: true, force: true });
  // Without the maps and the precompressed files, which are the 201-point bundle's.
  await cp(SITE_DIR, dir, { recursive: true, filter: (path) => !/\.(map|br|gz)$/.test(path) });
  const setPoints = {
    name: 'sweep-points',
    setup(bundler) {
      bundler.onLoad({ filter: /web[\\/]lab[\\/]state[\\/]quantities\.js$/ }, async ({ path }) => {
        const source = await readFile(path, 'utf8');
        const constant = /SWEEP_POINTS = \d+;/;
        if (!constant.test(source)) throw new Error(`page_bench: no "SWEEP_POINTS = <n>;" in ${path}`);
        return { contents: source.replace(constant, `SWEEP_POINTS = ${points};`), loader: 'js' };
      });
    },
  };
  await build({ ...BUNDLE_OPTIONS, entryPoints: [entry], outfile: `${dir}/lab.js`, plugins: [setPoints] });
  return dir;
}

// Runs in the page. Moves the slider of key through values, one move a
// frame as a drag gives them, each a real input event on the real range
// input, and times from dispatching it to the end of the chart's draw (an
// afterDraw plugin added to the page's Chart.js instance; the page draws
// synchronously, animation off), and to Chart.js's beforeUpdate (the page's
// own work before it hands over). A frame after each move it times Chart.js
// alone: update('none') of the same datasets, as fresh arrays of fresh
// points, as the page hands them over.
async function timeMoves({ key, values, warmup }) {
  const { chart } = window.accelLab;
  const slider = document.getElementById(`lab-${key}-slider`);
  let updateAt = null;
  let drawnAt = null;
  chart.config.plugins.push({
    id: 'benchTimes',
    beforeUpdate: () => { updateAt ??= performance.now(); },
    afterDraw: () => { drawnAt = performance.now(); },
  });
  const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  const times = { redraw: [], before: [], alone: [] };
  for (const [i, value] of values.entries()) {
    await frame();
    slider.value = String(value);
    updateAt = drawnAt = null;
    const start = performance.now();
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    if (drawnAt === null) throw new Error(`moving ${key} to ${value} did not redraw the chart`);
    const [redraw, before] = [drawnAt - start, updateAt - start];
    await frame();
    for (const set of chart.data.datasets) set.data = set.data.map(({ x, y }) => ({ x, y }));
    const aloneStart = performance.now();
    chart.update('none');
    const alone = performance.now() - aloneStart;
    if (i >= warmup) Object.entries({ redraw, before, alone }).forEach(([name, ms]) => times[name].push(ms));
  }
  const band = chart.data.datasets.find((set) => set.label === 'a_max').data.length;
  return { times, bandPoints: band };
}

// Nearest rank.
const percentile = (values, p) => [...values].sort((a, b) => a - b)[Math.ceil(p * values.length) - 1];
const summary = (ms) => ({ p50: median(ms), p95: percentile(ms, 0.95), max: Math.max(...ms) });

// The joint velocity's slider: it moves the whole band and the y axis. Back
// and forth over its grid, so every move changes the state.
function sliderPath(key, count) {
  const { min, max, step } = QUANTITIES[key];
  const last = Math.round((max - min) / step);
  return Array.from({ length: count }, (_, i) => {
    const k = i % (2 * last);
    return Number((min + step * (k <= last ? k : 2 * last - k)).toFixed(6));
  });
}

async function redrawFigures(browser, url, points) {
  const page = await browser.newPage({ viewport: VIEWPORTS.desktop });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 10_000 });
  const key = 'v';
  const { times, bandPoints } = await page.evaluate(timeMoves,
    { key, values: sliderPath(key, WARMUP_MOVES + MOVES), warmup: WARMUP_MOVES });
  await page.context().close();
  // The band holds the sweep's points and its kinks.
  if (bandPoints < points) throw new Error(`page_bench: the ${points}-point page drew only ${bandPoints} band points`);
  return {
    points, bandPoints, slider: key, moves: MOVES,
    ...Object.fromEntries(Object.entries(times).map(([name, ms]) => [name, summary(ms)])),
  };
}

// Runs before the page's scripts. The page publishes its lab
// (window.accelLab) right after mountLab's first render has drawn the band;
// that moment, checked to have band data, is the first drawn band.
function watchFirstBand() {
  let lab;
  Object.defineProperty(window, 'accelLab', {
    configurable: true,
    get: () => lab,
    set(value) {
      lab = value;
      const band = value.chart.data.datasets.find((set) => set.label === 'a_max');
      window.firstBand = band.data.length > 0 ? performance.now() : NaN;
    },
  });
}

// A fresh context, so nothing is cached. Times from the navigation's start
// (performance.now()'s origin), by Resource Timing: the HTML and the bundle
// received, the wasm requested (the bundle asks for it) and received; then
// the band drawn. With files, also every file the page loaded.
async function coldLoad(browser, url, { files = false } = {}) {
  const context = await browser.newContext({ viewport: VIEWPORTS.desktop });
  const page = await context.newPage();
  await page.addInitScript(watchFirstBand);
  const responses = [];
  if (files) page.on('response', (response) => responses.push(response));
  await page.goto(url);
  await page.waitForFunction(() => 'firstBand' in window, null, { timeout: 10_000 });
  const timing = await page.evaluate(() => {
    const entry = (suffix) => performance.getEntriesByType('resource').find((e) => e.name.endsWith(suffix));
    return {
      html: performance.getEntriesByType('navigation')[0].responseEnd,
      script: entry('/lab.js').responseEnd,
      // The bare page has no wasm.
      wasmAsked: entry('/accel_core.wasm')?.startTime ?? NaN,
      wasm: entry('/accel_core.wasm')?.responseEnd ?? NaN,
      band: window.firstBand,
    };
  });
  if (!Number.isFinite(timing.band)) throw new Error('page_bench: the first draw had no band');
  const loaded = await Promise.all(responses.map(async (response) => ({
    path: new URL(response.url()).pathname,
    type: response.headers()['content-type'],
    body: await response.body(),
  })));
  await context.close();
  return { timing, files: loaded };
}

// Every resource is compressed on its own, as a server sends it: gzip at
// zlib's default level 6 (also Apache mod_deflate's and Express
// compression's) and at 9 (gzip -9, precompressed files), brotli at 11.
const compressed = (bytes) => ({
  raw: bytes.length,
  gzip6: gzipSync(bytes, { level: 6 }).length,
  gzip9: gzipSync(bytes, { level: 9 }).length,
  brotli: brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } }).length,
});
const minus = (a, b) => Object.fromEntries(Object.keys(a).map((k) => [k, a[k] - b[k]]));
const plus = (a, b) => Object.fromEntries(Object.keys(a).map((k) => [k, a[k] + b[k]]));

// Our JS and Chart.js share the bundle. Rebuilt with Chart.js and its one
// dependency (@kurkle/color) left out, it is our JS; Chart.js is what it
// adds to the compressed bundle. The metafile says which inputs fill it
// (its paths relative to the repository).
async function splitBundle(served) {
  const outfile = `${out}page-bundle/lab.js`;
  const { metafile } = await build({
    ...BUNDLE_OPTIONS, entryPoints: [entry], outfile, sourcemap: true, metafile: true, absWorkingDir: root,
  });
  if (!(await readFile(outfile)).equals(served)) {
    throw new Error('page_bench: build/site/lab.js is not built from the sources as they are; run node scripts/build-site.mjs');
  }
  const ownFile = `${out}page-bundle/own.js`;
  await build({ ...BUNDLE_OPTIONS, entryPoints: [entry], outfile: ownFile, sourcemap: true, external: ['chart.js', '@kurkle/color'] });
  const own = compressed(await readFile(ownFile));
  const inputs = Object.entries(Object.values(metafile.outputs).find((o) => o.entryPoint).inputs);
  const minified = (test) => inputs.filter(([path]) => test(path)).reduce((sum, [, i]) => sum + i.bytesInOutput, 0);
  return {
    own,
    chart: minus(compressed(served), own),
    minified: {
      chartJs: minified((path) => path.startsWith('node_modules/')),
      glue: minified((path) => path.startsWith('build/wasm/')),
      lab: minified((path) => path.startsWith('web/lab/')),
      api: minified((path) => path.startsWith('web/api/')),
    },
  };
}

const KINDS = {
  'text/javascript': 'our JS', 'application/wasm': 'WASM', 'text/css': 'CSS', 'text/html': 'HTML', 'image/svg+xml': 'icon',
};

function pageBytes(files, bundle) {
  const kinds = new Map();
  const add = (kind, size, count = 1) => {
    const before = kinds.get(kind);
    kinds.set(kind, before ? { kind, files: before.files + count, size: plus(before.size, size) } : { kind, files: count, size });
  };
  if (!files.some(({ path }) => path === '/lab.js')) throw new Error('page_bench: the page did not load lab.js');
  for (const { path, type, body } of files) {
    if (path === '/lab.js') {
      add('our JS', bundle.own);
      // No file of its own: it is inside the bundle.
      add('Chart.js', bundle.chart, 0);
    } else add(KINDS[type.split(';')[0]] ?? 'other', compressed(body));
  }
  const rows = [...kinds.values()];
  return { rows, total: rows.map((row) => row.size).reduce(plus), minified: bundle.minified };
}

// The bare baseline: bench/bare_page.js bundled as lab.js with the same
// Chart.js, in a page of one canvas the size of the lab's chart.
async function bareSite() {
  const dir = `${out}bare`;
  await rm(dir, { recursive: true, force: true });
  await mkdir(dir, { recursive: true });
  await build({ ...BUNDLE_OPTIONS, entryPoints: [`${root}bench/bare_page.js`], outfile: `${dir}/lab.js` });
  await writeFile(`${dir}/index.html`, '<!doctype html><meta charset="utf-8"><title>bare</title>'
    + '<div style="width:800px;height:400px"><canvas></canvas></div><script type="module" src="lab.js"></script>\n');
  return dir;
}

await mkdir(out, { recursive: true });
// First, so that a site built from other sources fails before the minutes of measuring.
const bundle = await splitBundle(await readFile(`${SITE_DIR}/lab.js`));
const lab = await startLab();
const bigSite = await startServer({ port: 0, root: await siteWithPoints(BIG_SWEEP) });
const bare = await startServer({ port: 0, root: await bareSite() });
try {
  const redraw = [
    await redrawFigures(lab.browser, lab.url, SWEEP_POINTS),
    await redrawFigures(lab.browser, bigSite.url, BIG_SWEEP),
  ];
  // The lab's loads and the bare page's in turn, so that both meet the machine in the same state.
  const loads = [];
  const bareLoads = [];
  for (let i = 0; i < COLD_LOADS; ++i) {
    loads.push(await coldLoad(lab.browser, lab.url, { files: i === 0 }));
    bareLoads.push((await coldLoad(lab.browser, bare.url)).timing.band);
  }
  const timings = loads.map((load) => load.timing);
  const coldLoads = Object.fromEntries(Object.keys(timings[0]).map((key) => [key, median(timings.map((t) => t[key]))]));
  const bytes = pageBytes(loads[0].files, bundle);
  const result = {
    step: 'page',
    chromium: lab.browser.version(),
    // Other work on the machine moves these figures more than any other step's.
    loadAverage: os.loadavg(),
    redraw,
    coldLoad: { runs: COLD_LOADS, median: coldLoads, band: timings.map((t) => t.band), bareBand: bareLoads },
    bytes: { ...bytes, files: loads[0].files.map(({ path, type }) => ({ path, type })) },
  };
  console.log(pageTables(result));
  await writeFile(`${out}page.json`, `${JSON.stringify(result, null, 2)}\n`);
} finally {
  await bigSite.close();
  await bare.close();
  await lab.close();
}
