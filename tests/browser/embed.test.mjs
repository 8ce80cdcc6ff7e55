// Embed mode in an iframe on a host page of another origin, as a course page
// would use it: the host runs under its own strict CSP, listens for the
// documented height message and sizes the frame with it. The embed shows the
// chosen controls and presets, fits 320 px and 720x480, and scrolls nothing
// sideways.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import {
  EVERY_ENGINE, SCREENSHOTS, chromiumOnly, exactBounds, fixtures, openEmbed, readouts, startHost, startLab,
} from './harness.mjs';

let lab;
let host;
before(async () => {
  lab = await startLab();
  host = await startHost(new URL(lab.url).origin);
});
after(async () => {
  await lab?.close();
  await host?.close();
});

// Once the host has sized the frame to the last height it was sent.
async function settledHeight(page) {
  await page.waitForFunction(() => {
    const last = window.heights.at(-1)?.message.height;
    return last !== undefined && document.querySelector('iframe').getBoundingClientRect().height === last + 2;
  });
  return page.evaluate(() => window.heights.at(-1));
}

// Elements that stick out of their panel (a scrolling table's content aside).
const outOfPanels = (frame) => frame.$$eval('.panel *', (elements) => elements
  .filter((element) => !element.closest('.table-scroll') && element.getClientRects().length)
  .filter((element) => element.getBoundingClientRect().right > element.closest('.panel').getBoundingClientRect().right)
  .map((element) => element.className || element.tagName));

// How far the frame's document sticks out of the frame.
const overflow = (frame) => frame.evaluate(() => ({
  x: document.documentElement.scrollWidth - window.innerWidth,
  y: document.documentElement.scrollHeight - window.innerHeight,
}));

test('720x480 with two controls: the chosen parts, the height message, the frame sized to fit', EVERY_ENGINE, async () => {
  const { page, frame } = await openEmbed(lab, host, '?embed=1&controls=aDes,rJ&presets=none', { width: 720, height: 480 });
  await page.screenshot({ path: `${SCREENSHOTS}embed-720x480.png` });
  assert.deepEqual(await frame.$$eval('.control', (controls) => controls.map((c) => c.dataset.key)), ['rJ', 'aDes']);
  for (const absent of ['.presets', '.lesson', '.actions', '.reset', '.position-list']) {
    assert.equal(await frame.locator(absent).count(), 0, absent);
  }
  // The page's title is left for screen readers only.
  assert.ok((await frame.$eval('.page-header', (header) => header.getBoundingClientRect().height)) <= 1);
  assert.equal((await readouts(frame)).acceleration.value, exactBounds(fixtures.defaults).acceleration);
  assert.equal((await overflow(frame)).x <= 0, true);
  assert.deepEqual(await outOfPanels(frame), []);

  // The host fits the frame to the message; then nothing scrolls inside it.
  await page.evaluate(() => window.startFitting());
  const { message, origin } = await settledHeight(page);
  assert.deepEqual(Object.keys(message).sort(), ['height', 'type', 'version']);
  assert.equal(origin, new URL(lab.url).origin);
  assert.ok(message.height > 300, `height ${message.height}`);
  assert.deepEqual(await overflow(frame), { x: 0, y: 0 });
  await page.screenshot({ path: `${SCREENSHOTS}embed-720-fitted.png` });

  // A change of content height sends a new height.
  const count = await page.evaluate(() => window.heights.length);
  await frame.fill('#lab-rJ-box', '1');
  await page.waitForFunction((n) => window.heights.length > n, count);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('320 px wide with every control: no sideways scroll, and it grows with its content', EVERY_ENGINE, async () => {
  const { page, frame } = await openEmbed(lab, host, '?embed=1', { width: 320, height: 480, fit: true });
  const first = await settledHeight(page);
  assert.deepEqual(await overflow(frame), { x: 0, y: 0 });
  // Every control (11 of them in the folded Beyond the box group), and nothing wider than the frame.
  assert.equal(await frame.locator('.control').count(), 30);
  // (The data table for screen readers is laid out out of sight.)
  const wide = await frame.$$eval('.accel-lab *', (elements) => elements
    .filter((element) => !element.closest('.visually-hidden'))
    .filter((element) => element.getBoundingClientRect().right > window.innerWidth + 0.5)
    .map((element) => element.className || element.tagName));
  assert.deepEqual(wide, []);
  assert.deepEqual(await outOfPanels(frame), []);
  await page.screenshot({ path: `${SCREENSHOTS}embed-320.png`, fullPage: true });

  await frame.getByRole('button', { name: 'Show data' }).click();
  await page.waitForFunction((h) => window.heights.at(-1).message.height > h, first.message.height);
  await settledHeight(page);
  assert.deepEqual(await overflow(frame), { x: 0, y: 0 });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a preset list and the actions in an embed; the copied link keeps the embed', chromiumOnly('grants clipboard permissions through Playwright\'s browser context'), async () => {
  const { page, frame } = await openEmbed(lab, host, '?embed=1&controls=aDes,actions&presets=negative-acceleration,zero-acceleration-command',
    { width: 640, height: 480 });
  await frame.click('[data-preset="zero-acceleration-command"]');
  const zero = fixtures.presets.find((p) => p.name === 'Zero acceleration command');
  assert.equal((await readouts(frame)).acceleration.value, exactBounds({ ...fixtures.defaults, ...zero.set }).acceleration);
  for (const { url } of [lab, host]) {
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
  }
  await frame.click('text=Copy link');
  await frame.waitForSelector('text=Link copied.');
  // Read by the host: the frame may write the clipboard (allow="clipboard-write"), not read it.
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()),
    `${lab.url}?preset=zero-acceleration-command&embed=1&controls=aDes,actions&presets=negative-acceleration,zero-acceleration-command`);
  assert.deepEqual(page.problems, []);
  await page.close();
});
