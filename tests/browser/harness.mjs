// Shared by the browser tests: the project's own server on a free port,
// Debian's Chromium through playwright-core, pages that record every console
// error and every request to another origin, and the readouts as data.
import { mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { loadCore } from '../../web/api/index.mjs';
import { startServer } from '../../scripts/serve.mjs';

export { fixtures } from '../node/fixtures.mjs';

export const VIEWPORTS = {
  desktop: { width: 1280, height: 800 },
  phone: { width: 390, height: 844 },
};

// The page's units, as its readouts print them.
export const UNITS = { torque: 'N·m', inertia: 'kg·m²', damping: 'N·m·s/rad', acceleration: 'rad/s²' };

// The same core the page runs, for exact comparisons.
export const core = await loadCore();

export async function startLab() {
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--no-first-run'],
  });
  return {
    url: server.url,
    browser,
    async close() {
      await browser.close();
      await server.close();
    },
  };
}

// Screenshots for a person to look at (not committed).
export const SCREENSHOTS = fileURLToPath(new URL('../../build/screenshots/', import.meta.url));
await mkdir(SCREENSHOTS, { recursive: true });

// A new page whose problems list collects console errors (CSP violations
// among them), uncaught exceptions and every request isOwn refuses.
export async function watchedPage(browser, isOwn, options = {}) {
  const page = await browser.newPage({ viewport: VIEWPORTS.desktop, ...options });
  page.problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') page.problems.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => page.problems.push(`exception: ${error.message}`));
  page.on('request', (request) => {
    if (!isOwn(request.url())) page.problems.push(`foreign request: ${request.url()}`);
  });
  return page;
}

// Opens path (a query, or a page of the site and its query: 'demo.html') and
// waits until it has drawn.
export async function openLab(lab, path = '', viewport = VIEWPORTS.desktop) {
  const page = await watchedPage(lab.browser, (url) => url.startsWith(lab.url), { viewport });
  await page.goto(`${lab.url}${path}`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 10_000 });
  return page;
}

// Every [data-readout] inside scope (a page or a frame, and a selector of one
// lab when there are several) as { text, value }, value being its data-value.
export function readouts(page, scope = ':root') {
  return page.$$eval(`${scope} [data-readout]`, (elements) => Object.fromEntries(elements.map((element) => [
    element.dataset.readout, { text: element.textContent, value: element.dataset.value },
  ])));
}

// Two pixels of the page's plot at a_des = 1.5: one inside the band, between
// the nominal line and a_max and clear of every line, one above the band.
// Proves the band is painted, not only in the datasets.
export function bandPixels(page) {
  return page.evaluate(() => {
    const { chart } = window.accelLab;
    const sets = Object.fromEntries(chart.data.datasets.map((set) => [set.label, set.data]));
    const i = sets.a_max.findIndex(({ x }) => x >= 1.5);
    const x = chart.scales.x.getPixelForValue(sets.a_max[i].x);
    const mid = (sets.a_max[i].y + sets.a_min[i].y) / 2;
    const y = (value) => chart.scales.y.getPixelForValue(value);
    const ratio = chart.currentDevicePixelRatio;
    const pixel = (px, py) => Array.from(chart.ctx.getImageData(Math.round(px * ratio), Math.round(py * ratio), 1, 1).data);
    const inBand = (mid + sets.a_max[i].y) / 2 + 0.15;
    return { inside: pixel(x, y(inBand)), outside: pixel(x, y(sets.a_max[i].y + 0.4)) };
  });
}

// Blue inside the band, clear (or grey) above it.
export function assertBandPainted(assert, { inside, outside }) {
  const [r, , b, alpha] = inside;
  assert.ok(alpha > 0 && b > r + 25, `inside the band: rgba ${inside}`);
  assert.ok(outside[3] === 0 || outside[2] - outside[0] < 10, `above the band: rgba ${outside}`);
}

// The plotted datasets by label ('a_min', 'a_max', 'nominal a', 'selected a', 'band end').
export function datasets(page) {
  return page.evaluate(() => Object.fromEntries(window.accelLab.chart.data.datasets.map((set) => [
    set.label, set.data.map(({ x, y }) => [x, y]),
  ])));
}

// The data-value each bound readout must carry for params: the core's doubles.
export function exactBounds(params) {
  const b = core.bounds(params);
  return {
    torque: String(b.torque),
    numerator: b.numerator.join(','),
    acceleration: b.acceleration.join(','),
    'worst-error': String(b.worstError),
  };
}
