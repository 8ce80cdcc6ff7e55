// Certified mode: the "Certified" switch (click, keyboard, link, embed), the
// readouts rounded outward from the JS API's certified bounds for the
// parameters as decimal text, the band drawn from the certified sweep, the
// note that explains the last digit, and everything else that shows the band
// (caption, data table, live region, CSV) saying certified values. Errors
// behave as in plain mode. Expected values come from the JS API and the seed
// fixture, not from the page's own code.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import {
  EVERY_ENGINE, PORTABLE, SCREENSHOTS, UNITS, assertBandPainted, bandPixels, certifiedBounds, chromiumOnly, core,
  datasets, exactBounds, fixtures, openEmbed, openLab, readouts, startHost, startLab,
} from './harness.mjs';

const defaults = fixtures.defaults;
const down = (x, decimals = 6) => core.formatDown(x, decimals);
const up = (x, decimals = 6) => core.formatUp(x, decimals);
const interval = ([lo, hi], unit) => `${[`[${down(lo)}, ${up(hi)}]`, unit].filter(Boolean).join(' ')}`;
const state = (page) => page.evaluate(() => window.accelLab.getState());
const switchOf = (page) => page.getByRole('switch', { name: 'Certified' });
const noteText = (page) => page.locator('[data-part="certified-note"]').textContent();
const noteShown = (page) => page.locator('[data-part="certified-note"]').isVisible();
// The address is written once the input pauses.
const addressIs = (page, search) => page.waitForURL((url) => url.search === search, { timeout: 2000 });

// [text, data-value] of each bound readout, from the JS API's certified bounds.
function certifiedReadouts(params) {
  const b = certifiedBounds(params);
  return {
    torque: [interval(b.torque, UNITS.torque), b.torque.join(',')],
    numerator: [interval(b.numerator, UNITS.torque), b.numerator.join(',')],
    acceleration: [interval(b.acceleration, UNITS.acceleration), b.acceleration.join(',')],
    'worst-error': [`at most ${up(b.worstError)} ${UNITS.acceleration}`, String(b.worstError)],
  };
}

async function assertCertifiedReadouts(page, params, name = '') {
  const shown = await readouts(page);
  for (const [readout, [text, value]] of Object.entries(certifiedReadouts(params))) {
    assert.deepEqual([shown[readout].text, shown[readout].value], [text, value], `${name} ${readout}`);
  }
  // The four candidates and the box ends, each rounded outward.
  const b = certifiedBounds(params);
  const cells = await page.$$eval('[data-candidate]', (tds) => tds.map((td) => [td.dataset.candidate, td.textContent,
    td.dataset.value, td.dataset.attains]));
  for (const [key, text, value, attains] of cells) {
    const [numerator, inertia] = key.split('-');
    const c = b.candidates.find((x) => x.numerator === numerator && x.inertia === inertia);
    assert.deepEqual([text, value, attains], [interval(c.acceleration), c.acceleration.join(','),
      [c.attainsMin && 'min', c.attainsMax && 'max'].filter(Boolean).join(' ')], `${name} candidate ${key}`);
  }
  const ends = await page.$$eval('[data-box-end]', (spans) => spans.map((s) => [s.dataset.boxEnd, s.textContent, s.dataset.value]));
  assert.deepEqual(ends, [['inertia-min', down(b.box.inertia[0]), String(b.box.inertia[0])],
    ['inertia-max', up(b.box.inertia[1]), String(b.box.inertia[1])]], `${name} box ends`);
}

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('the switch: labelled, off by default, operated by click and by Space, kept in the URL', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  const toggle = switchOf(page);
  assert.equal(await toggle.isChecked(), false);
  assert.equal(await toggle.getAttribute('aria-describedby'), 'lab-certified-hint');
  assert.match(await page.textContent('#lab-certified-hint'), /rounded outward/);
  assert.equal(await noteShown(page), false);

  await toggle.click();
  assert.equal(await toggle.isChecked(), true);
  assert.equal((await state(page)).certified, true);
  await addressIs(page, '?certified=1');
  assert.equal(await noteShown(page), true);

  await toggle.focus();
  await page.keyboard.press('Space');
  assert.equal(await toggle.isChecked(), false);
  assert.equal((await state(page)).certified, false);
  await addressIs(page, '');
  assert.equal(await noteShown(page), false);
  await page.keyboard.press('Space');
  assert.equal((await state(page)).certified, true);
  await addressIs(page, '?certified=1');
  // The reset turns it off with everything else.
  await page.getByRole('button', { name: 'Reset everything' }).click();
  assert.equal(await toggle.isChecked(), false);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the default case: [0.583333, 1.625000] plain, [0.583333, 1.625001] certified, each the JS API\'s', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  const plain = await readouts(page);
  assert.equal(plain.acceleration.text, `[0.583333, 1.625000] ${UNITS.acceleration}`);
  assert.equal(plain.acceleration.value, exactBounds(defaults).acceleration);

  await switchOf(page).check();
  const shown = await readouts(page);
  assert.equal(shown.acceleration.text, `[0.583333, 1.625001] ${UNITS.acceleration}`);
  await assertCertifiedReadouts(page, defaults);
  assert.equal(shown['worst-error'].text, `at most 0.625001 ${UNITS.acceleration}`);
  // One model's acceleration is a value, not a bound: the selected model stays plain.
  for (const name of ['selected-j', 'selected-b', 'selected-d', 'selected-acceleration', 'selected-error']) {
    assert.deepEqual(shown[name], plain[name], name);
  }

  // The note's numbers: the plain a_max is the double 1.6249999999999998, just
  // below the exact 1.3/0.8 = 1.625; the certified end is at or above it.
  const note = await noteText(page);
  assert.match(note, /^Certified: each interval is rounded outward so that it contains the exact value for the numbers as typed/);
  const plainMax = core.bounds(defaults).acceleration[1];
  assert.equal(plainMax, 1.6249999999999998);
  assert.ok(note.includes(`${plainMax.toFixed(6)} is a round-to-nearest display of ${plainMax}, just below the exact 1.625`));
  assert.ok(plainMax < 1.625 && certifiedBounds(defaults).acceleration[1] >= 1.625);
  assert.ok(!note.includes('wider'), 'the default case gets the tightest doubles');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('every preset in certified mode: the JS API\'s bounds, enclosing the seed\'s values', PORTABLE, async () => {
  const page = await openLab(lab, '?certified=1');
  for (const preset of fixtures.presets) {
    await page.getByRole('button', { name: preset.name, exact: true }).click();
    const params = { ...defaults, ...preset.set };
    await assertCertifiedReadouts(page, params, preset.name);
    // Rounded outward, each end lies on its side of the seed's six decimals
    // (the exact value rounded to nearest) and within one and a half units
    // of the last digit of it.
    const shown = (await readouts(page)).acceleration.text.match(/^\[(\S+), (\S+)\]/).slice(1).map(Number);
    const [lo, hi] = preset.expect.acceleration.map(Number);
    assert.ok(shown[0] <= lo && lo - shown[0] < 1.5e-6, `${preset.name}: ${shown[0]} vs the seed's ${lo}`);
    assert.ok(shown[1] >= hi && shown[1] - hi < 1.5e-6, `${preset.name}: ${shown[1]} vs the seed's ${hi}`);
    const worst = Number((await readouts(page))['worst-error'].text.split(' ')[2]);
    assert.ok(worst >= Number(preset.expect.worstError), `${preset.name}: worst error ${worst}`);
  }
  await page.getByRole('button', { name: 'Negative acceleration', exact: true }).click();
  assert.equal((await readouts(page)).acceleration.text, `[-1.625001, -0.583333] ${UNITS.acceleration}`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the band is the certified sweep, and the caption, description and data table say so', chromiumOnly('reads the data table with Playwright\'s locator.evaluateAll'), async () => {
  const page = await openLab(lab, '?certified=1&sJ=-1');
  const position = { ...fixtures.positions.interior, sJ: -1 };
  const model = core.selectedModel(defaults, position);
  const texts = Object.fromEntries(Object.entries(defaults).map(([key, value]) => [key, String(value)]));
  const sweep = core.sweep({ ...texts, certified: true }, { from: -2, to: 2, points: 201, model });
  const sets = await datasets(page);
  assert.deepEqual(sets.a_min, Array.from(sweep.aDes, (x, i) => [x, sweep.lo[i]]));
  assert.deepEqual(sets.a_max, Array.from(sweep.aDes, (x, i) => [x, sweep.hi[i]]));
  // The selected model's line is the sweep's, a plain value at each request.
  assert.deepEqual(sets['selected a'], Array.from(sweep.aDes, (x, i) => [x, sweep.selected[i]]));
  const b = certifiedBounds(defaults);
  assert.deepEqual(sets['band end'], [[1, b.acceleration[0]], [1, b.acceleration[1]]]);
  assertBandPainted(assert, await bandPixels(page));

  const caption = await page.textContent('[data-part="plot-caption"]');
  assert.ok(caption.includes(`the certified band is ${interval(b.acceleration, UNITS.acceleration)}`), caption);
  const description = await page.textContent('[data-part="plot-description"]');
  const last = sweep.aDes.length - 1;
  assert.ok(description.includes(`the certified band goes from ${interval([sweep.lo[0], sweep.hi[0]], UNITS.acceleration)}`
    + ` at a_des = -2.000000 ${UNITS.acceleration} to ${interval([sweep.lo[last], sweep.hi[last]], UNITS.acceleration)}`), description);

  const table = page.getByRole('table', { name: /the certified band \(each end rounded outward\)/ });
  const rows = await table.locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.cells].map((td) => td.textContent)));
  assert.deepEqual(rows.map((row) => row.slice(1, 3)), Array.from(sweep.aDes, (_, i) => [down(sweep.lo[i]), up(sweep.hi[i])]));
  // Switched off, the same table is the plain band's.
  await switchOf(page).uncheck();
  const plainSweep = core.sweep(defaults, { from: -2, to: 2, points: 201, model });
  assert.deepEqual((await datasets(page)).a_max, Array.from(plainSweep.aDes, (x, i) => [x, plainSweep.hi[i]]));
  await page.getByRole('table', { name: /: the band and the selected model/ }).waitFor({ state: 'attached' });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the CSV says its band is certified and holds the certified ends as full doubles', chromiumOnly('downloads through Playwright'), async () => {
  const page = await openLab(lab, '?preset=negative-acceleration&certified=1');
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download CSV' }).click()]);
  assert.equal(file.suggestedFilename(), 'accel-band_negative-acceleration_certified.csv');
  const lines = (await readFile(await file.path(), 'utf8')).split('\r\n').slice(0, -1);
  const comments = lines.filter((line) => line.startsWith('# '));
  assert.ok(comments.some((line) => /^# certified band: .*contains the exact band.*full doubles/.test(line)), comments.join('\n'));
  const rows = lines.slice(comments.length + 1).map((row) => row.split(',').map(Number));
  const params = { ...defaults, aDes: -1 };
  const model = core.selectedModel(params, fixtures.positions.interior);
  const texts = Object.fromEntries(Object.entries(params).map(([key, value]) => [key, String(value)]));
  const sweep = core.sweep({ ...texts, certified: true }, { from: -2, to: 2, points: 201, model });
  assert.deepEqual(rows, Array.from(sweep.aDes, (x, i) => [x, sweep.lo[i], sweep.hi[i], sweep.nominal[i], sweep.selected[i]]));
  const [png] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download PNG' }).click()]);
  assert.equal(png.suggestedFilename(), 'accel-band_negative-acceleration_certified.png');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the live region says the certified range, rounded outward, once the input pauses', PORTABLE, async () => {
  const page = await openLab(lab);
  const live = page.locator('[data-part="announcer"]');
  await switchOf(page).check();
  await page.waitForFunction(() => document.querySelector('[data-part="announcer"]').textContent !== '');
  const b = certifiedBounds(defaults);
  assert.equal(await live.textContent(), `Certified acceleration range now ${down(b.acceleration[0], 3)} to `
    + `${up(b.acceleration[1], 3)} radians per second squared, worst error at most ${up(b.worstError, 3)}.`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a ?certified=1 link opens certified; switching off takes it out of the URL', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?preset=negative-acceleration&certified=1');
  assert.equal(await switchOf(page).isChecked(), true);
  assert.equal(await noteShown(page), true);
  assert.equal((await readouts(page)).acceleration.text, `[-1.625001, -0.583333] ${UNITS.acceleration}`);
  await switchOf(page).uncheck();
  await addressIs(page, '?preset=negative-acceleration');
  assert.equal((await readouts(page)).acceleration.text, `[-1.625000, -0.583333] ${UNITS.acceleration}`);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await switchOf(page).isChecked(), false);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('an input that breaks a rule: the core\'s message beside it and no band, as in plain mode', PORTABLE, async () => {
  const page = await openLab(lab, '?certified=1');
  for (const [key, bad] of [['rJ', 1], ['rB', 0.3], ['dMax', -1]]) {
    const params = { ...defaults, [key]: bad };
    assert.throws(() => certifiedBounds(params), (error) => {
      assert.equal(error.name, 'AccelInputError');
      params.message = error.message;
      return true;
    });
    await page.fill(`#lab-${key}-box`, String(bad));
    assert.equal(await page.textContent(`#lab-${key}-message`), params.message, key);
    assert.equal(await page.getAttribute(`#lab-${key}-box`, 'aria-invalid'), 'true');
    assert.equal((await datasets(page)).a_max.length, 0);
    assert.equal(await page.isVisible('#lab-plot-empty'), true);
    assert.equal((await readouts(page)).acceleration.text, '—');
    // Still certified: the note stays, and the downloads are off.
    assert.equal(await noteShown(page), true);
    assert.equal(await page.getByRole('button', { name: 'Download CSV' }).isDisabled(), true);
    await page.fill(`#lab-${key}-box`, String(defaults[key]));
    assert.equal(await page.textContent(`#lab-${key}-message`), '');
    await assertCertifiedReadouts(page, defaults, `${key} fixed`);
  }
  await page.fill('#lab-v-box', '');
  assert.equal(await page.textContent('#lab-v-message'), 'Enter a number.');
  assert.equal((await datasets(page)).a_max.length, 0);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('where the core cannot give the nearest doubles, the note says the ends may be wider', PORTABLE, async () => {
  const params = { ...defaults, aDes: 1e300, v: 1e-300 };
  assert.equal(certifiedBounds(params).tightest, false);
  const page = await openLab(lab, '?certified=1&aDes=1e300&v=1e-300');
  assert.match(await noteText(page), /wider than the nearest doubles.*still contain the exact value/);
  assert.equal((await readouts(page)).acceleration.value, certifiedBounds(params).acceleration.join(','));
  await page.fill('#lab-aDes-box', '1');
  assert.doesNotMatch(await noteText(page), /wider/);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('embedded: the switch shows when controls= names it, and fits a 320 px frame', chromiumOnly('presses a key on a locator (Playwright\'s locator.press)'), async () => {
  const host = await startHost(new URL(lab.url).origin);
  const { page, frame } = await openEmbed(lab, host, '?embed=1&controls=aDes,certified&presets=none', { width: 320, height: 700 });
  const toggle = frame.getByRole('switch', { name: 'Certified' });
  await toggle.click();
  await assertCertifiedReadouts(frame, defaults, 'embed');
  await frame.locator('[data-part="certified-note"]').waitFor();
  await page.screenshot({ path: `${SCREENSHOTS}embed-certified-320.png`, fullPage: true });
  // Nothing sticks out of the frame or of a panel, certified intervals included.
  const wide = await frame.$$eval('.accel-lab *', (elements) => elements
    .filter((element) => !element.closest('.visually-hidden') && element.getClientRects().length)
    .filter((element) => element.getBoundingClientRect().right > Math.min(window.innerWidth,
      element.closest('.panel')?.getBoundingClientRect().right ?? Infinity) + 0.5)
    .map((element) => element.className || element.tagName));
  assert.deepEqual(wide, []);
  await toggle.press('Space');
  assert.equal(await toggle.isChecked(), false);
  assert.equal((await readouts(frame)).acceleration.value, exactBounds(defaults).acceleration);

  // Without the name, no switch; a certified link is still certified.
  const { page: other, frame: plainFrame } = await openEmbed(lab, host, '?embed=1&certified=1&controls=aDes', { width: 640, height: 480 });
  assert.equal(await plainFrame.getByRole('switch').count(), 0);
  await assertCertifiedReadouts(plainFrame, defaults, 'embed without the switch');
  // The switch alone keeps a controls panel for it.
  const { page: only, frame: onlyFrame } = await openEmbed(lab, host, '?embed=1&controls=certified', { width: 640, height: 480 });
  assert.deepEqual(await onlyFrame.$$eval('.controls .group', (groups) => groups.map((g) => g.dataset.group)), ['rounding']);
  for (const p of [page, other, only]) {
    assert.deepEqual(p.problems, []);
    await p.close();
  }
  await host.close();
});
