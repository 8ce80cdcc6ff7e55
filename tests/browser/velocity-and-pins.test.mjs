// The band across velocity and pinned bands on the page: the plotted band and
// the readouts are the core's, the band closes at rest in the named view, the
// CSV follows the axis, pins come back from a link with their differences,
// the y-axis holds still while a pin exists, and the exports carry the pins.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { EVERY_ENGINE, SCREENSHOTS, VIEWPORTS, chromiumOnly, core, datasets, openLab, readouts, startLab } from './harness.mjs';

const defaults = { jHat: 1, bHat: 0.2, rJ: 0.2, rB: 0.1, dMax: 0.2, v: 1, aDes: 1 };

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('Damping error vanishes at rest: the band over v is the core\'s and closes at v = 0', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?preset=damping-error-vanishes-at-rest');
  const params = { ...defaults, rJ: 0, dMax: 0 };
  const band = core.sweep(params, { from: -2, to: 2, points: 201, over: 'v' });
  const sets = await datasets(page);
  assert.deepEqual(sets.a_min.map(([x]) => x), [...band.v]);
  assert.deepEqual(sets.a_min.map(([, y]) => y), [...band.lo]);
  assert.deepEqual(sets.a_max.map(([, y]) => y), [...band.hi]);
  const rest = band.v.indexOf(0);
  assert.deepEqual([band.lo[rest], band.hi[rest]], [1, 1]);
  assert.equal((await readouts(page)).acceleration.value, core.bounds(params).acceleration.join(','));
  assert.match(await page.textContent('[data-part="plot-description"]'), /at v = -2\.000000 rad\/s to .* at v = 2\.000000 rad\/s/);
  assert.equal(await page.evaluate(() => window.accelLab.chart.options.scales.x.title.text), 'joint velocity v (rad/s)');
  await page.close();
});

test('pins from a link: each pinned interval and its difference at the current request are the core\'s', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?rJ=0.3&pin=negative-acceleration,default-example~rJ_0.5');
  const now = core.bounds({ ...defaults, rJ: 0.3 }).acceleration;
  const pinned = [core.bounds({ ...defaults, aDes: 1 }).acceleration, core.bounds({ ...defaults, rJ: 0.5 }).acceleration];
  const shown = await page.$$eval('[data-readout="pinned-acceleration"]', (elements) => elements.map((e) => [e.dataset.pinned, e.dataset.value]));
  assert.deepEqual(shown, pinned.map(([lo, hi]) => [`${lo},${hi}`, `${now[0] - lo},${now[1] - hi}`]));
  // yLock: the y-axis fits the pins, so changing rJ leaves it where it is.
  const limits = () => page.evaluate(() => { const { min, max } = window.accelLab.chart.options.scales.y; return [min, max]; });
  const locked = await limits();
  await page.evaluate(() => window.accelLab.setState({ rJ: 0.9 }));
  assert.deepEqual(await limits(), locked);
  await page.evaluate(() => window.accelLab.setState({ yLock: false }));
  assert.notDeepEqual(await limits(), locked);
  const link = await page.evaluate(() => window.accelLab.link());
  assert.match(link, /pin=negative-acceleration,default-example~rJ_0\.5/);
  assert.match(link, /yLock=0/);
  await page.close();
});

test('Pin this band, up to three, and Clear pins', chromiumOnly('uses Playwright\'s getByRole'), async () => {
  const page = await openLab(lab);
  const pin = page.getByRole('button', { name: 'Pin this band' });
  for (const rJ of [0.1, 0.3, 0.5]) {
    await page.evaluate((value) => window.accelLab.setState({ rJ: value }), rJ);
    await pin.click();
  }
  assert.equal(await pin.isDisabled(), true);
  const state = await page.evaluate(() => window.accelLab.getState());
  assert.deepEqual(state.pin.map(({ rJ }) => rJ), [0.1, 0.3, 0.5]);
  await page.screenshot({ path: `${SCREENSHOTS}pins-desktop-light.png` });
  await page.getByRole('button', { name: 'Clear pins' }).click();
  assert.deepEqual(await page.evaluate(() => window.accelLab.getState().pin), []);
  await page.close();
});

test('locked: the pins, the y-axis switch, the menus and Add 100 more change nothing', chromiumOnly('uses Playwright\'s getByRole'), async () => {
  const page = await openLab(lab, '?lock=pin,yLock,sweep,sampleDist,samples&samples=100&pin=default-example');
  const before = await page.evaluate(() => window.accelLab.getState());
  // force: a locked button is aria-disabled, so Playwright would wait for it.
  for (const name of ['Pin this band', 'Clear pins', 'Add 100 more']) await page.getByRole('button', { name }).click({ force: true });
  await page.locator('[data-part="yLock"] input').click({ force: true });
  // The two locked menus are disabled; Beyond the box's are not locked.
  assert.deepEqual(await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('label.menu[data-part] select')]
    .map((menu) => [menu.closest('[data-part]').dataset.part, menu.disabled]))),
  { sweep: true, sampleDist: true, vFrame: false, jForm: false, bForm: false, dForm: false });
  assert.deepEqual(await page.evaluate(() => window.accelLab.getState()), before);
  assert.equal(await page.getAttribute('[data-part="pin"]', 'aria-disabled'), 'true');
  await page.close();
});

test('the CSV follows the axis and carries the pins', chromiumOnly('reads downloads through Playwright'), async () => {
  const page = await openLab(lab, '?sweep=v&vFrom=-1&vTo=1&pin=negative-acceleration');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download CSV' }).click()]);
  const lines = (await readFile(await csv.path(), 'utf8')).split('\r\n');
  const header = lines.find((line) => !line.startsWith('#'));
  assert.equal(header, 'v [rad/s],a_min [rad/s^2],a_max [rad/s^2],nominal [rad/s^2],selected [rad/s^2],pin1_min [rad/s^2],pin1_max [rad/s^2]');
  assert.ok(lines.includes('# pin 1: Negative acceleration'));
  assert.ok(lines.includes('# aDes = 1 rad/s^2 (requested acceleration)'));
  const band = core.sweep(defaults, { from: -1, to: 1, points: 201, over: 'v' });
  const pinned = core.trajectory(defaults, { v: band.v, aDes: band.v.map(() => -1) });
  const rows = lines.slice(lines.indexOf(header) + 1).filter(Boolean).map((row) => row.split(',').map(Number));
  assert.deepEqual(rows.map((row) => row[0]), [...band.v]);
  assert.deepEqual(rows.map((row) => [row[1], row[2], row[5], row[6]]), [...band.v].map((_, i) => [band.lo[i], band.hi[i], pinned.lo[i], pinned.hi[i]]));
  const [png] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download PNG' }).click()]);
  assert.match(png.suggestedFilename(), /\.png$/);
  await page.close();
});

test('screenshots: the velocity view and pins, light and dark, desktop and phone', chromiumOnly('screenshots for a person to look at'), async () => {
  for (const [size, viewport] of Object.entries(VIEWPORTS)) {
    for (const colorScheme of ['light', 'dark']) {
      for (const [name, query] of [['velocity', '?preset=damping-error-vanishes-at-rest&samples=300'],
        ['pins', '?rJ=0.35&pin=default-example,negative-acceleration~rJ_0.1']]) {
        const page = await openLab(lab, query, { viewport, colorScheme });
        await page.screenshot({ path: `${SCREENSHOTS}${name}-${size}-${colorScheme}.png`, fullPage: size === 'phone' });
        await page.close();
      }
    }
  }
});
