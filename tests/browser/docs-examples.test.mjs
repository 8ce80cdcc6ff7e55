// Every HTML block of the README and docs/ runs as a course page would run it:
// the block is the body of a page on a host of its own (no CSP), the site
// copied beside it as accel-lab/, and https://example.org/accel-lab/ standing
// for the served lab (another origin). Each lab in it must draw its band, each
// frame be sized by the height message, and nothing may fail.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname } from 'node:path';
import { after, before, test } from 'node:test';
import { DOC_BLOCKS, ROOT, blockName } from '../node/doc-blocks.mjs';
import { startLab, watchedPage } from './harness.mjs';

const EXAMPLES = DOC_BLOCKS.filter((block) => block.language === 'html');
const LAB_ADDRESS = 'https://example.org/accel-lab/';
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml' };

// /example-N.html is the Nth block; /accel-lab/FILE is build/site/FILE.
function startHost(labUrl) {
  const server = createServer(async (request, response) => {
    const path = new URL(request.url, 'http://host').pathname;
    const example = /^\/example-(\d+)\.html$/.exec(path);
    const file = /^\/accel-lab\/([\w.-]+)$/.exec(path);
    try {
      const body = example
        ? `<!doctype html><html lang="en"><head><title>A lecture page</title><link rel="icon" href="data:,"></head><body>${
          EXAMPLES[Number(example[1])].text.replaceAll(LAB_ADDRESS, labUrl)}</body></html>`
        : await readFile(`${ROOT}build/site/${file?.[1]}`);
      response.writeHead(200, { 'Content-Type': TYPES[extname(path)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () => new Promise((done) => server.close(done)),
  })));
}

let lab;
let host;
before(async () => {
  lab = await startLab();
  host = await startHost(lab.url);
});
after(async () => {
  await host?.close();
  await lab?.close();
});

// The acceleration readout of every lab in a frame (a band drawn shows numbers).
const accelerations = (frame) => frame.$$eval('.accel-lab[data-ready="true"] [data-readout="acceleration"]',
  (elements) => elements.map((element) => element.dataset.value));

test('the docs have HTML examples', () => assert.ok(EXAMPLES.length >= 2, EXAMPLES.map(blockName).join(', ')));

for (const [index, block] of EXAMPLES.entries()) {
  test(blockName(block), async () => {
    const own = (url) => url.startsWith(lab.url) || url.startsWith(host.url);
    const page = await watchedPage(lab.browser, own);
    await page.goto(`${host.url}example-${index}.html`);
    const frames = await page.$$('iframe');
    const labs = frames.length > 0 ? await Promise.all(frames.map((f) => f.contentFrame())) : [page.mainFrame()];
    for (const frame of labs) {
      await frame.waitForSelector('.accel-lab[data-ready="true"]', { timeout: 10_000 });
      const shown = await accelerations(frame);
      assert.ok(shown.length > 0 && shown.every((value) => /^-?[\d.e-]+,-?[\d.e-]+$/.test(value)), `${shown}`);
    }
    // A frame grows to its lab's height, by the snippet's listener.
    for (const [i, frame] of labs.entries()) {
      if (frame === page.mainFrame()) continue;
      const height = await frame.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
      await page.waitForFunction(([n, h]) => document.querySelectorAll('iframe')[n].style.height === `${h}px`,
        [i, height], { timeout: 5_000 });
    }
    assert.deepEqual(page.problems, []);
    await page.close();
  });
}
