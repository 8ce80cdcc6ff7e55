// Shared by the browser tests: the project's own server on a free port, the
// browser of the engine ENGINE names, pages that record every console error
// and every request to another origin, and the readouts as data.
//
// ENGINE=chromium (the default): Debian's Chromium through playwright-core,
// whose pages have all of Playwright. ENGINE=firefox or webkit: Firefox ESR or
// WebKitGTK, whose pages have the portable page API
// (engines/portable-page.mjs), the part of Playwright's that every engine has.
// A test marked EVERY_ENGINE uses only that API and runs in all three; in a
// file with one, every other test says why it is Chromium-only.
import { mkdir, readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { loadCore } from '../../web/api/index.mjs';
import { startServer } from '../../scripts/serve.mjs';

export const ENGINES = ['chromium', 'firefox', 'webkit'];
export const ENGINE = process.env.ENGINE || 'chromium';
if (!ENGINES.includes(ENGINE)) throw new Error(`ENGINE=${ENGINE}: it is one of ${ENGINES.join(', ')}`);
const engine = await import(`./engines/${ENGINE}.mjs`);

// Test options: test(name, EVERY_ENGINE, fn) runs in every engine;
// test(name, chromiumOnly('why'), fn) is skipped elsewhere, saying why;
// test(name, PORTABLE, fn) runs in every engine too, but in Firefox and
// WebKit only when ENGINE_ALL=1 (test:browser's --all): npm test keeps their
// share short.
export const EVERY_ENGINE = Object.freeze({});
export const chromiumOnly = (reason) => ({ skip: ENGINE !== 'chromium' && `Chromium only: ${reason}` });
export const PORTABLE = Object.freeze({
  skip: ENGINE !== 'chromium' && !process.env.ENGINE_ALL && 'outside the engine subset (ENGINE_ALL=1 runs it)',
});

export { fixtures } from '../node/fixtures.mjs';

export const VIEWPORTS = {
  desktop: { width: 1280, height: 800 },
  phone: { width: 390, height: 844 },
};

// The page's units, as its readouts print them.
export const UNITS = { torque: 'N·m', inertia: 'kg·m²', damping: 'N·m·s/rad', acceleration: 'rad/s²' };

// The same core the page runs, for exact comparisons.
export const core = await loadCore();

// args: more Chromium flags (the fuzz test's memory measurement). browser is
// Playwright's in Chromium, the engine's own elsewhere.
export async function startLab({ args = [] } = {}) {
  if (args.length && ENGINE !== 'chromium') throw new Error(`Chromium flags in ${ENGINE}: ${args.join(' ')}`);
  const server = await startServer({ port: 0 });
  const browser = await engine.launch({ args });
  return {
    url: server.url,
    browser,
    async close() {
      await engine.close(browser);
      await server.close();
    },
  };
}

// The host's script: the docs' snippet, plus a record of what arrived: the
// heights, the lesson's attempts, and anything else.
const HOST_JS = `
const params = new URLSearchParams(location.search);
const frame = document.createElement('iframe');
frame.src = params.get('src');
frame.title = 'Acceleration band lab';
frame.allow = 'clipboard-write';
frame.style.width = params.get('width') + 'px';
frame.style.height = params.get('height') + 'px';
document.body.append(frame);
window.heights = [];
let fit = params.has('fit');
window.attempts = [];
window.otherMessages = [];
addEventListener('message', (event) => {
  const message = event.data;
  if (event.source !== frame.contentWindow) return;
  if (message?.type === 'accel-lab:attempt' && message.version === 1) {
    window.attempts.push({ message, origin: event.origin });
    return;
  }
  if (message?.type !== 'accel-lab:height' || message.version !== 1 || !Number.isInteger(message.height)) {
    window.otherMessages.push(message);
    return;
  }
  window.heights.push({ message, origin: event.origin });
  if (fit) frame.style.height = message.height + 'px';
});
// From now on as with fit: a frame that stops scrolling may lose its
// scroll bar and so change height once more (Firefox's take room).
window.startFitting = () => {
  fit = true;
  if (window.heights.length) frame.style.height = window.heights.at(-1).message.height + 'px';
};
`;
const HOST_CSS = 'body { margin: 16px; background: #e5e7eb; } iframe { display: block; border: 1px solid #9ca3af; }';

// A second origin (another port) serving a course page that embeds the lab:
// host.html?src=<the lab's address>&width=&height=[&fit].
export function startHost(labOrigin) {
  const files = {
    '/host.html': ['text/html', '<!doctype html><html lang="en"><head><title>Host</title><link rel="stylesheet" href="host.css">'
      + '<script type="module" src="host.js"></script></head><body><h1>A lecture page</h1></body></html>'],
    '/host.js': ['text/javascript', HOST_JS],
    '/host.css': ['text/css', HOST_CSS],
  };
  const server = createServer((request, response) => {
    const [type, body] = files[new URL(request.url, 'http://host').pathname] ?? [];
    response.writeHead(body ? 200 : 204, {
      'Content-Type': type ?? 'text/plain',
      'Content-Security-Policy': `default-src 'self'; frame-src ${labOrigin}`,
    });
    response.end(body);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () => new Promise((done) => server.close(done)),
  })));
}

// The lab's server and browser with a host on a second origin, for a test
// file's before(); close() stops all three.
export async function startLabWithHost() {
  const lab = await startLab();
  const host = await startHost(new URL(lab.url).origin);
  return {
    lab,
    host,
    async close() {
      await lab.close();
      await host.close();
    },
  };
}

// Opens the host with one frame of the lab at query, width x height; the
// page's problems include the frame's.
export async function openEmbed(lab, host, query, { width, height, fit = false, initScript }) {
  const own = (url) => url.startsWith(lab.url) || url.startsWith(host.url);
  const page = await watchedPage(lab.browser, own, { viewport: { width: width + 48, height: 1000 }, initScript });
  const search = new URLSearchParams({ src: `${lab.url}${query}`, width, height, ...(fit ? { fit: '' } : {}) });
  await page.goto(`${host.url}host.html?${search}`);
  const frame = await engine.contentFrame(page, 'iframe');
  await frame.waitForSelector('body[data-ready="true"]', { timeout: 10_000 });
  return { page, frame };
}

// The frame of the iframe selector names in page (a page or a frame).
export const contentFrame = (page, selector) => engine.contentFrame(page, selector);

// Screenshots for a person to look at (not committed); Firefox's and WebKit's
// in a folder of their own.
export const SCREENSHOTS = fileURLToPath(new URL(`../../build/screenshots/${ENGINE === 'chromium' ? '' : `${ENGINE}/`}`, import.meta.url));
await mkdir(SCREENSHOTS, { recursive: true });

// A new page whose problems list collects console errors (CSP violations
// among them), uncaught exceptions and every request isOwn refuses.
// initScript runs in every frame before the page's own scripts (in WebKit,
// after: engines/webkit.mjs). options: Playwright's page options; Firefox
// and WebKit take viewport and initScript.
export function watchedPage(browser, isOwn, options = {}) {
  return engine.watchedPage(browser, isOwn, { viewport: VIEWPORTS.desktop, ...options });
}

// An init script recording every securitypolicyviolation in each frame, from
// before the page's first script; cspViolations(frame) reads them.
export function recordViolations() {
  window.cspViolations = [];
  document.addEventListener('securitypolicyviolation', (event) => {
    window.cspViolations.push(`${event.violatedDirective} blocked ${event.blockedURI || 'inline'}`);
  });
}
export const cspViolations = (frame) => frame.evaluate(() => window.cspViolations);

// Opens path (a query, or a page of the site and its query: 'demo.html') and
// waits until it has drawn. options: Playwright's page options (viewport,
// colorScheme, ...) and initScript.
export async function openLab(lab, path = '', options = {}) {
  const page = await watchedPage(lab.browser, (url) => url.startsWith(lab.url), options);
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

// The message beside a control as a student reads it: each hatted letter
// (hats.js) as the letter and its hat (Ĵ), without the name a screen reader
// hears for it.
export function messageText(page, key) {
  return page.evaluate((id) => {
    const shown = document.getElementById(id).cloneNode(true);
    for (const hatted of shown.querySelectorAll('.hatted')) {
      hatted.replaceWith(`${hatted.querySelector('.hat').firstChild.data}\u0302`);
    }
    return shown.textContent.normalize('NFC');
  }, `lab-${key}-message`);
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

// The certified bounds the page must show for params (numbers, as in the
// state): each parameter passed as its decimal text, as the page does.
export function certifiedBounds(params) {
  const texts = Object.fromEntries(Object.entries(params).map(([key, value]) => [key, String(value)]));
  return core.bounds({ ...texts, certified: true });
}

// A downloaded PNG at path, decoded in page: its signature checked, its
// size, its top-left pixel, how many pixels are not opaque and how many have
// the band's light blue (blue well above red, not dark).
export async function pngPixels(page, path) {
  const png = await readFile(path);
  const signature = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!signature.every((byte, i) => png[i] === byte)) throw new Error(`${path} is not a PNG`);
  const counts = await page.evaluate(async (base64) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const image = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(image.width, image.height);
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const { data } = context.getImageData(0, 0, image.width, image.height);
    let transparent = 0;
    let bandFill = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] < 255) transparent += 1;
      if (data[i + 2] > 200 && data[i + 2] - data[i] > 20 && data[i] > 150) bandFill += 1;
    }
    return { corner: Array.from(data.subarray(0, 4)), transparent, bandFill };
  }, png.toString('base64'));
  return { size: [png.readUInt32BE(16), png.readUInt32BE(20)], ...counts };
}

const axeSource = await readFile(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

// axe-core's WCAG 2 A/AA and best-practice rules on the page as it is now,
// one line per violation naming its elements. Run through the DevTools
// protocol, so the page's Content-Security-Policy stays as served.
export async function axeViolations(page) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(axeSource);
  const result = await page.evaluate(() => window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'best-practice'] }));
  return result.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.map((n) => n.target.join(' ')).join(', ')})`);
}
