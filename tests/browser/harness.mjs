// Shared by the browser tests: the project's own server on a free port,
// Debian's Chromium through playwright-core, pages that record every console
// error and every request to another origin, and the readouts as data.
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

// Opens the lab at query and waits until it has drawn. page.problems lists
// console errors, uncaught exceptions and requests that left the server.
export async function openLab(lab, query = '', viewport = VIEWPORTS.desktop) {
  const page = await lab.browser.newPage({ viewport });
  page.problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') page.problems.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => page.problems.push(`exception: ${error.message}`));
  page.on('request', (request) => {
    if (!request.url().startsWith(lab.url)) page.problems.push(`foreign request: ${request.url()}`);
  });
  await page.goto(`${lab.url}${query}`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 10_000 });
  return page;
}

// Every [data-readout] as { text, value }, value being its data-value.
export function readouts(page) {
  return page.$$eval('[data-readout]', (elements) => Object.fromEntries(elements.map((element) => [
    element.dataset.readout, { text: element.textContent, value: element.dataset.value },
  ])));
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
