// Permalinks: the address holds the whole state (and the view) as it
// changes, without adding history entries; reloading it, or opening the link
// "Copy link" copied, gives the same lab; bad parts of a link are noted and
// ignored.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { PRESETS } from '../../web/lab/state/presets.js';
import {
  EVERY_ENGINE, PORTABLE, UNITS, certifiedBounds, chromiumOnly, datasets, exactBounds, fixtures, openLab, readouts,
  startLab,
} from './harness.mjs';

const defaults = fixtures.defaults;

// Everything a student sees of the lab, to compare before and after a reload.
async function snapshot(page) {
  return {
    readouts: await readouts(page),
    datasets: await datasets(page),
    state: await page.evaluate(() => window.accelLab.getState()),
    boxes: await page.$$eval('input[type="number"]', (inputs) => inputs.map((input) => [input.id, input.value])),
    pressed: await page.$$eval('button[aria-pressed="true"]', (buttons) => buttons.map((b) => b.textContent)),
    checked: await page.$$eval('input[type="radio"]:checked', (radios) => radios.map((r) => r.parentElement.textContent)),
  };
}

// The address is written once the input pauses.
const addressIs = (page, search) => page.waitForURL((url) => url.search === search, { timeout: 2000 });

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('a preset, a named position and the sweep: the link names the preset and reloads the same lab', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  const entries = await page.evaluate(() => history.length);
  await page.getByRole('button', { name: 'Negative acceleration', exact: true }).click();
  await page.getByRole('radio', { name: 'Lower-parameter example' }).check();
  await page.fill('#lab-aFrom-box', '-3');
  await addressIs(page, '?preset=negative-acceleration&sJ=-1&sB=-1&sD=1&aFrom=-3');
  const shown = await snapshot(page);
  assert.equal(shown.state.preset, 'negative-acceleration');

  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.deepEqual(await snapshot(page), shown);
  // replaceState: the back button leaves the lab instead of undoing each drag.
  assert.equal(await page.evaluate(() => history.length), entries);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('every parameter changed off any preset round-trips exactly', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  // In the link's order: the core's parameters, the position, the sweep.
  const values = { jHat: '1.3', bHat: '0.15', rJ: '0.123456789', rB: '0.05', dMax: '0.3', v: '-0.5',
    aDes: '0.75', sJ: '0.2', sB: '-0.4', sD: '0.6', aFrom: '-3', aTo: '2.5' };
  for (const [key, value] of Object.entries(values)) await page.fill(`#lab-${key}-box`, value);
  await addressIs(page, `?${Object.entries(values).map(([key, value]) => `${key}=${value}`).join('&')}`);
  const shown = await snapshot(page);
  assert.equal(shown.state.preset, null);
  assert.deepEqual(shown.readouts.acceleration.value,
    exactBounds({ ...defaults, ...Object.fromEntries(Object.entries(values).slice(0, 7).map(([k, v]) => [k, Number(v)])) }).acceleration);

  const reopened = await openLab(lab, new URL(page.url()).search);
  assert.deepEqual(await snapshot(reopened), shown);
  for (const p of [page, reopened]) {
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('a preset can be named in the link, loosely, with single values on top', PORTABLE, async () => {
  const named = await openLab(lab, '?preset=inertia-uncertainty-only&aDes=0');
  const preset = fixtures.presets.find((p) => p.name === 'Inertia uncertainty only');
  assert.equal((await readouts(named)).acceleration.value, exactBounds({ ...defaults, ...preset.set, aDes: 0 }).acceleration);
  const byName = await openLab(lab, `?preset=${encodeURIComponent('Exact nominal model')}`);
  assert.equal((await readouts(byName))['worst-error'].text, `0.000000 ${UNITS.acceleration}`);
  assert.deepEqual(await byName.$$eval('button[aria-pressed="true"]', (b) => b.map((x) => x.textContent)), ['Exact nominal model']);
  for (const p of [named, byName]) {
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('the certified switch and the view stay in the link', PORTABLE, async () => {
  const page = await openLab(lab, '?certified=1&controls=aDes,rJ&presets=zero-acceleration-command,negative-acceleration');
  assert.equal((await page.evaluate(() => window.accelLab.getState())).certified, true);
  // The lab computes what the link asks for, without the switch the view leaves out.
  assert.equal((await readouts(page)).acceleration.value, certifiedBounds(defaults).acceleration.join(','));
  assert.match(await page.textContent('[data-part="certified-note"]'), /^Certified: a value marked ✓ is the exact value/);
  assert.equal(await page.getByRole('switch', { name: 'Certified' }).count(), 0);
  assert.deepEqual(await page.$$eval('.control', (controls) => controls.map((c) => c.dataset.key)), ['rJ', 'aDes']);
  assert.deepEqual(await page.$$eval('[data-preset]', (buttons) => buttons.map((b) => b.dataset.preset)),
    ['negative-acceleration', 'zero-acceleration-command']);
  await page.fill('#lab-aDes-box', '0.5');
  // Lists are written in the lab's own order.
  await addressIs(page, '?aDes=0.5&certified=1&controls=rJ,aDes&presets=negative-acceleration,zero-acceleration-command');
  const shown = await snapshot(page);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.deepEqual(await snapshot(page), shown);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('"Copy link" copies the permalink, which opens the same lab', chromiumOnly('grants clipboard permissions through Playwright\'s browser context'), async () => {
  const page = await openLab(lab, '?preset=zero-acceleration-command');
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(lab.url).origin });
  await page.fill('#lab-sJ-box', '-1');
  await page.getByRole('button', { name: 'Copy link' }).click();
  await page.getByText('Link copied.').waitFor();
  const link = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(link, `${lab.url}?preset=zero-acceleration-command&sJ=-1`);
  const opened = await openLab(lab, link.slice(lab.url.length));
  assert.deepEqual(await readouts(opened), await readouts(page));
  for (const p of [page, opened]) {
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('without a clipboard, "Copy link" shows the link selected', PORTABLE, async () => {
  const page = await openLab(lab);
  await page.evaluate(() => {
    Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new Error('denied')) } });
  });
  await page.fill('#lab-aDes-box', '-1');
  await page.getByRole('button', { name: 'Copy link' }).click();
  const field = page.getByRole('textbox', { name: 'Link to this setup' });
  await field.waitFor();
  assert.equal(await field.inputValue(), `${lab.url}?preset=negative-acceleration`);
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Link to this setup');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a bad view in the link is noted and ignored', PORTABLE, async () => {
  const page = await openLab(lab, '?controls=aDes,bogus&presets=nope&embed=maybe&certified=2&preset=');
  const note = await page.textContent('#url-note');
  for (const part of ['unknown controls name "bogus"', 'unknown presets name "nope"', 'embed="maybe" is not 0 or 1',
    'certified="2" is not 0 or 1', 'unknown preset ""']) {
    assert.ok(note.includes(part), `note mentions ${part}: ${note}`);
  }
  assert.deepEqual(await page.$$eval('.control', (controls) => controls.map((c) => c.dataset.key)), ['aDes']);
  // The lesson's presets and the named view of the velocity sweep.
  assert.equal(await page.locator('[data-preset]').count(), PRESETS.length);
  assert.equal((await readouts(page)).acceleration.value, exactBounds(defaults).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});
