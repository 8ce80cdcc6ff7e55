// Sampled models on the page: the readouts and the drawn models are the core's
// bit for bit (Chromium's core against Node's, which tests/node/model_samples
// holds to the native core), the link round trip, the menu and "Add 100
// more", the samples inside the band on the canvas, and the exports.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { sampleDigest } from '../node/model-samples-digest.mjs';
import {
  EVERY_ENGINE, SCREENSHOTS, VIEWPORTS, chromiumOnly, core, openLab, readouts, startLab,
} from './harness.mjs';

const lesson = { jHat: 1, bHat: 0.2, rJ: 0.2, rB: 0.1, dMax: 0.2, v: 1, aDes: 1 };

// What the page should show for a spec at the lesson's request over the default sweep.
function expected(spec, params = lesson, [from, to] = [-2, 2]) {
  const { v, aDes } = params;
  return core.sampleModels(params, spec, { v: [v, v, v], aDes: [from, to, aDes] });
}

// The page's drawn models, hashed in the page (the digest of model-samples-digest.mjs).
const pageDigest = (page) => page.evaluate(() => {
  const samples = window.accelLab.sampledModels();
  let hash = 0xcbf29ce484222325n;
  for (const values of [samples.atFrom, samples.atTo, samples.atRequest]) {
    for (const byte of new Uint8Array(values.buffer)) hash = ((hash ^ BigInt(byte)) * 0x100000001b3n) & 0xffffffffffffffffn;
  }
  return hash.toString(16).padStart(16, '0');
});

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('a link with 10,000 normal models: readouts and drawn models are the core\'s, bit for bit', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?samples=10000&sampleSeed=7&sampleDist=normal');
  const spec = { samples: 10_000, sampleSeed: 7, sampleDist: 'normal' };
  const r = expected(spec);
  const shown = await readouts(page);
  assert.equal(shown['sampled-range'].value, `${r.sampledLo[2]},${r.sampledHi[2]}`);
  assert.equal(shown['sample-coverage'].value, String(r.coverage[2] * 100));
  assert.match(shown['sample-coverage'].text, /^\d\d\.\d %$/);
  assert.ok(r.coverage[2] < 1 && r.sampledLo[2] > r.bandLo[2] && r.sampledHi[2] < r.bandHi[2]);
  const count = 10_000;
  const slice = (s) => r.acceleration.subarray(s * count, (s + 1) * count);
  assert.equal(await pageDigest(page), sampleDigest([slice(0), slice(1), slice(2)]));
  assert.match(await page.textContent('[data-part="sample-note"]'), /only show the band from inside.*corners of the box/);
  await page.close();
});

test('corners reach the band\'s ends: 100 % of its width', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?preset=negative-acceleration&samples=200&sampleDist=corners');
  const shown = await readouts(page);
  assert.equal(shown['sampled-range'].value, shown.acceleration.value);
  assert.equal(shown['sample-coverage'].text, '100 %');
  assert.match(await page.textContent('[data-part="sample-note"]'), /^Corners only/);
  await page.close();
});

test('the link round trip, the menu and Add 100 more', chromiumOnly('uses Playwright\'s selectOption and getByRole'), async () => {
  const page = await openLab(lab, '?samples=9950&sampleSeed=3');
  assert.equal(await page.inputValue('[data-part="sampleDist"] select'), 'uniform');
  await page.selectOption('[data-part="sampleDist"] select', 'normal');
  const more = page.getByRole('button', { name: 'Add 100 more' });
  const before = await page.evaluate(() => window.accelLab.sampledModels().atRequest.slice(0, 100));
  await more.click();
  // The core's stream keeps the first models: the sample grew, the old ones stayed.
  const grown = await page.evaluate(() => window.accelLab.sampledModels());
  assert.equal(grown.count, 10_000);
  assert.deepEqual([...grown.atRequest.slice(0, 100)], [...expected({ samples: 100, sampleSeed: 3, sampleDist: 'normal' }).acceleration.subarray(200, 300)]);
  assert.deepEqual([...before], [...grown.atRequest.slice(0, 100)]);
  assert.equal(await more.isDisabled(), true);
  const link = await page.evaluate(() => window.accelLab.link());
  assert.match(link, /\?samples=10000&sampleSeed=3&sampleDist=normal$/);
  const reopened = await openLab(lab, new URL(link).search);
  assert.deepEqual(await reopened.evaluate(() => window.accelLab.getState()).then(({ samples, sampleSeed, sampleDist }) => ({ samples, sampleSeed, sampleDist })),
    { samples: 10_000, sampleSeed: 3, sampleDist: 'normal' });
  assert.equal((await readouts(reopened))['sampled-range'].value, (await readouts(page))['sampled-range'].value);
  await reopened.close();
  await page.close();
});

test('a broken spec: the core\'s message beside its control, a bad link value ignored with a note', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?samples=20000&sampleDist=gauss');
  assert.equal(await page.textContent('#lab-samples-message'), 'samples must be an integer from 0 to 10000, got 20000');
  assert.match(await page.textContent('#url-note'), /sampleDist="gauss" is not one of uniform, corners, normal/);
  assert.equal((await readouts(page))['sampled-range'].value, '');
  await page.close();
});

test('hide=band holds the samples back with the band', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?samples=500&hide=band');
  assert.equal(await page.evaluate(() => window.accelLab.sampledModels()), null);
  assert.equal(await page.isVisible('[data-part="sample-readouts"]'), false);
  await page.close();
});

test('the CSV names the samples and the PNG draws them', chromiumOnly('reads downloads through Playwright'), async () => {
  const page = await openLab(lab, '?samples=1000&sampleSeed=2');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download CSV' }).click()]);
  const text = await readFile(await csv.path(), 'utf8');
  const r = expected({ samples: 1000, sampleSeed: 2 });
  assert.ok(text.includes(`# 1,000 uniform models (seed 2) are drawn under the band, not as a bound; at the current request they reach [${r.sampledLo[2].toFixed(6)}, ${r.sampledHi[2].toFixed(6)}] rad/s^2`), text.slice(0, 1200));
  assert.equal(csv.suggestedFilename(), 'accel-band_samples=1000_sampleSeed=2.csv');
  const [png] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download PNG' }).click()]);
  assert.equal(png.suggestedFilename(), 'accel-band_samples=1000_sampleSeed=2.png');
  await page.close();
});

test('screenshots: samples in light and dark, desktop and phone', chromiumOnly('screenshots for a person to look at'), async () => {
  for (const [size, viewport] of Object.entries(VIEWPORTS)) {
    for (const colorScheme of ['light', 'dark']) {
      for (const query of ['?samples=10000', '?samples=300&sampleDist=corners']) {
        const page = await openLab(lab, query, { viewport, colorScheme });
        const name = query.includes('corners') ? 'corners' : 'uniform';
        await page.screenshot({ path: `${SCREENSHOTS}samples-${name}-${size}-${colorScheme}.png`, fullPage: size === 'phone' });
        await page.close();
      }
    }
  }
});
