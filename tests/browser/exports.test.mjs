// Exports: the CSV's rows are exactly the JS API's sweep for the case on
// screen, under a header naming the parameters and units; the PNG is the
// figure on white at a fixed size; both are named after the case and off
// while there is no band; the print stylesheet keeps the chart and the
// readouts and drops everything to click.
import assert from 'node:assert/strict';
import { copyFile, readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { SCREENSHOTS, core, fixtures, openLab, pngPixels, startLab } from './harness.mjs';

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

async function download(page, button) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: button }).click()]);
  return { name: file.suggestedFilename(), path: await file.path() };
}

test('the CSV holds the sweep on screen, double for double, with the case in its header', async () => {
  const query = '?preset=negative-acceleration&sJ=-0.3&aFrom=-3&aTo=1.5';
  const page = await openLab(lab, query);
  const { name, path } = await download(page, 'Download CSV');
  assert.equal(name, 'accel-band_negative-acceleration_sJ=-0.3_aFrom=-3_aTo=1.5.csv');

  const lines = (await readFile(path, 'utf8')).split('\r\n');
  assert.equal(lines.pop(), '');
  const comments = lines.filter((line) => line.startsWith('# '));
  const [columns, ...rows] = lines.slice(comments.length);
  for (const line of ['# jHat = 1 kg*m^2 (nominal inertia)', '# bHat = 0.2 N*m*s/rad (nominal damping)',
    '# rJ = 0.2 kg*m^2 (inertia half-width)', '# rB = 0.1 N*m*s/rad (damping half-width)',
    '# dMax = 0.2 N*m (disturbance bound)', '# v = 1 rad/s (joint velocity)', `# link: ${lab.url}${query}`]) {
    assert.ok(comments.includes(line), `header has ${line}`);
  }
  assert.equal(columns, 'a_des [rad/s^2],a_min [rad/s^2],a_max [rad/s^2],nominal [rad/s^2],selected [rad/s^2]');

  const params = { ...fixtures.defaults, aDes: -1 };
  const model = core.selectedModel(params, { sJ: -0.3, sB: 0.5, sD: -0.5 });
  assert.ok(comments.includes(`# selected model: J = ${model.j} kg*m^2, B = ${model.b} N*m*s/rad, d = ${model.d} N*m `
    + '(position sJ = -0.3, sB = 0.5, sD = -0.5)'));
  const sweep = core.sweep(params, { from: -3, to: 1.5, points: 201, model });
  assert.deepEqual(rows.map((row) => row.split(',').map(Number)),
    Array.from(sweep.aDes, (x, i) => [x, sweep.lo[i], sweep.hi[i], sweep.nominal[i], sweep.selected[i]]));
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the CSV\'s requests read as decimals (-1.86), and the kink at -0.3 is one row', async () => {
  const page = await openLab(lab);
  const { path } = await download(page, 'Download CSV');
  const rows = (await readFile(path, 'utf8')).split('\r\n').filter((line) => /^-?\d/.test(line));
  const requests = rows.map((row) => row.split(',')[0]);
  assert.equal(requests.length, 201);
  // -2, -1.98, ..., 2, each the decimal as written, no float noise.
  assert.deepEqual(requests, Array.from({ length: 201 }, (_, i) => String(Number((-2 + 0.02 * i).toFixed(2)))));
  assert.equal(requests[7], '-1.86');
  // a_max there is the plain end, off the exact 3.469446951953614e-17 by less than an ulp of the
  // terms (0.3): within its error bound (docs/accuracy.md), which is what Certified is for.
  assert.deepEqual(rows.filter((row) => row.startsWith('-0.3,')), ['-0.3,-0.7500000000000001,6.938893903907228e-17,-0.3,-0.409090909090909']);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// Runs before the page's scripts: counts what the load must not do, as it
// stood the moment the lab was ready: Intl number formats made (Chart.js's
// tick labels used to), numbers written by toLocaleString, and draws of the
// lab's chart (Chart.js clears its canvas at each one).
function countLoadWork() {
  const work = { numberFormats: 0, localeStrings: 0, draws: 0 };
  const { NumberFormat } = Intl;
  Intl.NumberFormat = function counted(...args) {
    work.numberFormats += 1;
    return new NumberFormat(...args);
  };
  const { toLocaleString } = Number.prototype;
  Number.prototype.toLocaleString = function counted(...args) {
    work.localeStrings += 1;
    return toLocaleString.apply(this, args);
  };
  const { clearRect } = CanvasRenderingContext2D.prototype;
  CanvasRenderingContext2D.prototype.clearRect = function counted(...args) {
    if (this.canvas.closest('#lab')) work.draws += 1;
    return clearRect.apply(this, args);
  };
  new MutationObserver((_changes, observer) => {
    if (document.body?.dataset.ready !== 'true') return;
    window.loadWork = { ...work };
    observer.disconnect();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
}

test('the load asks for the core first, draws the chart once, with the band, and formats no number with Intl; German ticks have a comma', async () => {
  // A short sweep, so that the ticks' steps are tenths.
  const page = await openLab(lab, '?aFrom=0.5&aTo=1', { initScript: countLoadWork });
  assert.deepEqual(await page.evaluate(() => window.loadWork), { numberFormats: 0, localeStrings: 0, draws: 1 });
  // The page's preload link fetched the core, and the core's loader took that response rather than fetch it again.
  assert.deepEqual(await page.evaluate(() => performance.getEntriesByType('resource')
    .filter((entry) => entry.name.endsWith('/accel_core.wasm')).map((entry) => entry.initiatorType)), ['link']);
  // Each tick's label is its value to the decimals of the ticks' step, as Chart.js's own labels were.
  const ticks = () => page.evaluate(() => ['x', 'y'].map((axis) => window.accelLab.chart.scales[axis].ticks
    .map(({ value, label }) => ({ value, label }))));
  const english = await ticks();
  for (const axis of english) {
    assert.ok(axis.length >= 5, JSON.stringify(axis));
    const decimals = Math.max(0, -Math.floor(Math.log10(axis[2].value - axis[1].value)));
    assert.ok(decimals >= 1, JSON.stringify(axis));
    for (const { value, label } of axis) assert.equal(label, value === 0 ? '0' : value.toFixed(decimals));
  }
  await page.evaluate(() => window.accelLab.setState({ lang: 'de' }));
  assert.deepEqual(await ticks(), english.map((axis) => axis.map(({ value, label }) => ({ value, label: label.replace('.', ',') }))));
  assert.deepEqual(page.problems, []);
  await page.close();
});

for (const colorScheme of ['light', 'dark']) test(`the PNG is the figure on white, 1920x1200, with the band in it (${colorScheme} screen)`, async () => {
  const page = await openLab(lab, '', { colorScheme });
  const { name, path } = await download(page, 'Download PNG');
  assert.equal(name, 'accel-band_default-example.png');
  await copyFile(path, `${SCREENSHOTS}export-figure-${colorScheme}.png`);
  const pixels = await pngPixels(page, path);
  assert.deepEqual(pixels.size, [1920, 1200]);
  assert.deepEqual(pixels.corner, [255, 255, 255, 255]);
  assert.equal(pixels.transparent, 0);
  assert.ok(pixels.bandFill > 50_000, `band pixels: ${pixels.bandFill}`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('no band, no download', async () => {
  const page = await openLab(lab, '?rJ=1');
  for (const name of ['Download PNG', 'Download CSV']) {
    assert.equal(await page.getByRole('button', { name }).isDisabled(), true, name);
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('printing keeps the chart, the readouts and the questions, on the paper\'s width, in the light palette', async () => {
  // About A4's printable width at 96 dpi; a reader in dark mode.
  const page = await openLab(lab, '', { viewport: { width: 720, height: 1000 }, colorScheme: 'dark' });
  await page.emulateMedia({ media: 'print' });
  const shown = await page.evaluate(() => Object.fromEntries(
    ['.presets', '.controls', '.actions', '.lesson', '.plot-data', '.lede', '.figure', '.readouts', 'canvas', '.plot-caption']
      .map((selector) => [selector, getComputedStyle(document.querySelector(selector)).display !== 'none']),
  ));
  assert.deepEqual(shown, {
    '.presets': false, '.controls': false, '.actions': false, '.lesson': true, '.plot-data': false, '.lede': false,
    '.figure': true, '.readouts': true, canvas: true, '.plot-caption': true,
  });
  const canvas = await page.$eval('canvas', (element) => element.getBoundingClientRect().right);
  assert.ok(canvas <= 720, `canvas ends at ${canvas}`);
  // A handout: the plot at least 9 cm tall (96 px an inch), the questions with a line to answer on each.
  const plotHeight = await page.$eval('canvas', (element) => element.getBoundingClientRect().height);
  assert.ok(plotHeight >= (9 / 2.54) * 96 - 0.5, `the plot is ${plotHeight} px tall`);
  assert.equal(await page.$$eval('.lesson .try li', (items) => items.filter((item) => getComputedStyle(item, '::after').borderBottomStyle === 'solid').length), 4);
  await page.screenshot({ path: `${SCREENSHOTS}print.png`, fullPage: true });
  // Drawn at three times the pixel density while printing, then back.
  const density = () => page.$eval('canvas', (element) => element.width / element.getBoundingClientRect().width);
  const bandColour = () => page.evaluate(() => window.accelLab.chart.data.datasets.find((set) => set.label === 'a_max').borderColor);
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  assert.ok(Math.abs(await density() - 3) < 0.01, `print density ${await density()}`);
  assert.equal(await bandColour(), '#2563eb');
  await page.emulateMedia({ media: 'screen' });
  await page.evaluate(() => dispatchEvent(new Event('afterprint')));
  assert.ok(Math.abs(await density() - 1) < 0.01, `screen density ${await density()}`);
  assert.equal(await bandColour(), '#6ea8ff');
  assert.deepEqual(page.problems, []);
  await page.close();
});
