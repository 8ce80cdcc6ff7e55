// The single file (build/dist/accel-lab.html), copied alone into an empty
// folder and opened by file://, with no server: it draws the band, gives the
// seed's readouts, reads and writes its link, and fetches nothing. Its own
// CSP (a meta tag with the inline script's and styles' hashes) is in force,
// so a wrong hash would show here as a blocked script.
import assert from 'node:assert/strict';
import { copyFile, mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';
import {
  EVERY_ENGINE, UNITS, assertBandPainted, bandPixels, chromiumOnly, core, cspViolations, datasets, exactBounds,
  fixtures, readouts, recordViolations, startLab, watchedPage,
} from './harness.mjs';

const built = new URL('../../build/dist/accel-lab.html', import.meta.url);
const seed = fixtures.cases.find((c) => c.name === 'table row a_des = +1');

let lab;
let folder;
let fileUrl;
before(async () => {
  lab = await startLab();
  folder = await mkdtemp(join(tmpdir(), 'accel-lab-'));
  await copyFile(built, join(folder, 'accel-lab.html'));
  fileUrl = pathToFileURL(join(folder, 'accel-lab.html')).href;
});
after(async () => {
  await lab?.close();
  await rm(folder, { recursive: true, force: true });
});

async function openFile(query = '') {
  // Only the file itself; data: is the inlined icon.
  const page = await watchedPage(lab.browser, (url) => url.startsWith(fileUrl) || url.startsWith('data:'),
    { initScript: recordViolations });
  await page.goto(`${fileUrl}${query}`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 10_000 });
  return page;
}

test('opened from disk it draws the band and gives the seed\'s readouts', EVERY_ENGINE, async () => {
  const page = await openFile();
  const shown = await readouts(page);
  assert.equal(shown.acceleration.text, `[${seed.expect.acceleration.join(', ')}] ${UNITS.acceleration}`);
  assert.equal(shown.torque.text, `${seed.expect.torque} ${UNITS.torque}`);
  assert.equal(shown['worst-error'].text, `${seed.expect.worstError} ${UNITS.acceleration}`);
  assert.equal(shown['selected-acceleration'].text, `${seed.selected.expect.acceleration} ${UNITS.acceleration}`);
  assert.equal(shown.acceleration.value, exactBounds(fixtures.defaults).acceleration);
  const sweep = core.sweep(fixtures.defaults, { from: -2, to: 2, points: 201 });
  assert.deepEqual((await datasets(page)).a_max, Array.from(sweep.aDes, (x, i) => [x, sweep.hi[i]]));
  assertBandPainted(assert, await bandPixels(page));
  assert.deepEqual(await cspViolations(page), []);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a link to the file opens that setup and is rewritten as the lab changes', EVERY_ENGINE, async () => {
  const page = await openFile('?preset=negative-acceleration');
  const negative = fixtures.presets.find((p) => p.name === 'Negative acceleration');
  assert.equal((await readouts(page)).acceleration.text, `[${negative.expect.acceleration.join(', ')}] ${UNITS.acceleration}`);
  await page.fill('#lab-sD-box', '1');
  await page.waitForURL(`${fileUrl}?preset=negative-acceleration&sD=1`, { timeout: 2000 });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('everything is inline, under a hash-based CSP without unsafe-inline or unsafe-eval', chromiumOnly('reads the built file, with no browser: once is enough'), async () => {
  const html = await readFile(built, 'utf8');
  const policy = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)">/)[1];
  assert.match(policy, /default-src 'none'/);
  assert.match(policy, /script-src 'sha256-[A-Za-z0-9+/]+=*' 'wasm-unsafe-eval'/);
  assert.match(policy, /style-src 'sha256-[A-Za-z0-9+/=]+'( 'sha256-[A-Za-z0-9+/=]+')*;/);
  assert.doesNotMatch(policy, /'unsafe-inline'|'unsafe-eval'|\*/);
  // No src= or href= that would need the network or a sibling file (links
  // within the file, between its two pages and to the lesson's sections, aside).
  const links = [...html.matchAll(/\b(?:src|href)="([^"]*)"/g)].map((m) => m[1]);
  assert.deepEqual(links.filter((url) => !url.startsWith('data:') && !/^[?#]/.test(url)), []);
  assert.ok(links.includes('?page=lesson') && links.includes('?'), 'the links between the lab and the lesson');
});
