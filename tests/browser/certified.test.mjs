// Certified mode: the "Certified" switch (click, keyboard, link, embed), the
// readouts from the JS API's certified bounds for the parameters as decimal
// text (an exact value's digits once with a certified mark where its
// enclosure fixes them, else the enclosure rounded outward), the band drawn
// from the certified sweep, the note that explains the mark, and everything
// else that shows the band (caption, data table, live region, CSV) saying
// certified values. Errors behave as in plain mode. Expected values come from
// the JS API and the seed fixture, not from the page's own code.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { encloses, exactDecimal } from '../node/exact-reference.mjs';
import {
  EVERY_ENGINE, PORTABLE, SCREENSHOTS, UNITS, assertBandPainted, bandPixels, certifiedBounds, chromiumOnly, core,
  datasets, exactBounds, fixtures, messageText, openEmbed, openLab, readouts, startHost, startLab,
} from './harness.mjs';

const defaults = fixtures.defaults;
const withUnit = (text, unit) => [text, unit].filter(Boolean).join(' ');
const outward = (pair, decimals = 6) => {
  const { lo, hi } = core.formatEnclosure(pair, decimals);
  return [lo, hi];
};
const interval = (pair, unit) => withUnit(`[${outward(pair).join(', ')}]`, unit);
// [text, mark's enclosure or null] of one certified value, by the JS API's formatter.
function certain(enclosure, unit) {
  const { digits } = core.formatEnclosure(enclosure, 6);
  return digits === null ? [interval(enclosure, unit), null] : [withUnit(digits, unit), interval(enclosure, unit)];
}
// The same for a range: the ends' digits where both are certain.
function certainRange(hull, [min, max], unit) {
  const [low, high] = [core.formatEnclosure(min, 6).digits, core.formatEnclosure(max, 6).digits];
  if (low === null || high === null) return [interval(hull, unit), null];
  return [withUnit(`[${low}, ${high}]`, unit), interval(hull, unit)];
}
// [text, data-value, mark's enclosure] of every element matching selector.
const shownIn = (page, selector) => page.$$eval(selector, (elements) => elements.map((element) => [
  element.textContent, element.dataset.value, element.querySelector('.certified-mark')?.dataset.enclosure ?? null]));
const state = (page) => page.evaluate(() => window.accelLab.getState());
const switchOf = (page) => page.getByRole('switch', { name: 'Certified' });
const noteText = (page) => page.locator('[data-part="certified-note"]').textContent();
const noteShown = (page) => page.locator('[data-part="certified-note"]').isVisible();
// The address is written once the input pauses.
const addressIs = (page, search) => page.waitForURL((url) => url.search === search, { timeout: 2000 });

// [text, data-value, mark's enclosure] of each bound readout, from the JS API's certified bounds.
function certifiedReadouts(params) {
  const b = certifiedBounds(params);
  const { torque, acceleration } = UNITS;
  const { digits, hi } = core.formatEnclosure(b.ends.worstError, 6);
  const worst = digits === null ? [`at most ${withUnit(hi, acceleration)}`, null] : certain(b.ends.worstError, acceleration);
  return {
    torque: [...certain(b.torque, torque), b.torque.join(',')],
    numerator: [...certainRange(b.numerator, b.ends.numerator, torque), b.numerator.join(',')],
    acceleration: [...certainRange(b.acceleration, b.ends.acceleration, acceleration), b.acceleration.join(',')],
    'worst-error': [...worst, String(b.worstError)],
  };
}

async function assertCertifiedReadouts(page, params, name = '') {
  const expected = certifiedReadouts(params);
  for (const [readout, [text, enclosure, value]] of Object.entries(expected)) {
    const [shown] = await shownIn(page, `[data-readout="${readout}"]`);
    assert.deepEqual(shown, [text, value, enclosure], `${name} ${readout}`);
  }
  // The four candidates and the box ends, each by its own enclosure.
  const b = certifiedBounds(params);
  const cells = await page.$$eval('[data-candidate]', (tds) => tds.map((td) => [td.dataset.candidate, td.dataset.attains]));
  const cellTexts = await shownIn(page, '[data-candidate]');
  for (const [i, [key, attains]] of cells.entries()) {
    const [numerator, inertia] = key.split('-');
    const c = b.candidates.find((x) => x.numerator === numerator && x.inertia === inertia);
    const [text, enclosure] = certain(c.acceleration);
    assert.deepEqual([...cellTexts[i], attains], [text, c.acceleration.join(','), enclosure,
      [c.attainsMin && 'min', c.attainsMax && 'max'].filter(Boolean).join(' ')], `${name} candidate ${key}`);
  }
  const endRow = (i) => {
    const [text, enclosure] = certain(b.ends.inertia[i]);
    return [text, String(b.box.inertia[i]), enclosure];
  };
  assert.deepEqual(await shownIn(page, '[data-box-end]'), [endRow(0), endRow(1)], `${name} box ends`);
}

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('the switch: labelled, off by default, operated by click and by Space, kept in the URL', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  const toggle = switchOf(page);
  assert.equal(await toggle.isChecked(), false);
  assert.equal(await toggle.getAttribute('aria-describedby'), 'lab-certified-hint');
  assert.match(await page.textContent('#lab-certified-hint'), /Exact digits marked ✓.*rounded outward/);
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

test('the default case certified: the lesson\'s digits, each marked, the enclosures on hover and focus', chromiumOnly('hovers and focuses the readouts for their enclosures'), async () => {
  const page = await openLab(lab);
  const plain = await readouts(page);
  assert.equal(plain.acceleration.text, `[0.583333, 1.625000] ${UNITS.acceleration}`);
  assert.equal(plain.acceleration.value, exactBounds(defaults).acceleration);
  assert.equal(await page.locator('.certified-mark').count(), 0);

  await switchOf(page).check();
  await assertCertifiedReadouts(page, defaults);
  // The exact values of the lesson: the torque 1.2, the range [7/12, 13/8],
  // the worst error 0.625, J_min 0.8, each once, marked, its enclosure behind it.
  const shown = Object.fromEntries(await Promise.all(['torque', 'numerator', 'acceleration', 'worst-error']
    .map(async (name) => [name, (await shownIn(page, `[data-readout="${name}"]`))[0]])));
  assert.deepEqual(shown.torque.filter((_, i) => i !== 1), [`1.200000 ${UNITS.torque}`, `[1.199999, 1.200001] ${UNITS.torque}`]);
  assert.deepEqual(shown.numerator.filter((_, i) => i !== 1), [`[0.700000, 1.300000] ${UNITS.torque}`, `[0.699999, 1.300001] ${UNITS.torque}`]);
  assert.deepEqual(shown.acceleration.filter((_, i) => i !== 1),
    [`[0.583333, 1.625000] ${UNITS.acceleration}`, `[0.583333, 1.625001] ${UNITS.acceleration}`]);
  assert.deepEqual(shown['worst-error'].filter((_, i) => i !== 1),
    [`0.625000 ${UNITS.acceleration}`, `[0.624999, 0.625001] ${UNITS.acceleration}`]);
  assert.deepEqual((await shownIn(page, '[data-box-end]')).map(([text, , enclosure]) => [text, enclosure]),
    [['0.800000', '[0.799999, 0.800001]'], ['1.200000', '[1.199999, 1.200001]']]);
  // One model's acceleration is a value, not a bound: the selected model stays plain.
  const now = await readouts(page);
  for (const name of ['selected-j', 'selected-b', 'selected-d', 'selected-acceleration', 'selected-error']) {
    assert.deepEqual(now[name], plain[name], name);
  }
  // The mark: a Tab stop named by its enclosure, which shows on focus and on hover.
  const mark = page.locator('[data-readout="torque"] .certified-mark');
  assert.equal(await mark.getAttribute('aria-label'), `certified; the exact value lies in [1.199999, 1.200001] ${UNITS.torque}`);
  const tooltip = () => mark.evaluate((element) => getComputedStyle(element, '::after').content);
  assert.equal(await tooltip(), 'none');
  await mark.focus();
  assert.equal(await tooltip(), `"[1.199999, 1.200001] ${UNITS.torque}"`);
  await page.locator('[data-readout="numerator"] .certified-mark').hover();
  assert.equal(await page.locator('[data-readout="numerator"] .certified-mark')
    .evaluate((element) => getComputedStyle(element, '::after').content), `"[0.699999, 1.300001] ${UNITS.torque}"`);
  await page.locator('[data-part="readouts"]').screenshot({ path: `${SCREENSHOTS}certified-mark-hover.png` });

  const note = await noteText(page);
  assert.match(note, /^Certified: a value marked ✓ is the exact value for the numbers as typed, to the digits shown; hover over or focus a ✓ for the interval that encloses it/);
  assert.ok(!note.includes('wider'), 'the default case gets the tightest doubles');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a Jhat of 1e300: scientific readouts, the page no wider than its window', PORTABLE, async () => {
  const page = await openLab(lab, '?certified=1&jHat=1e300');
  await assertCertifiedReadouts(page, { ...defaults, jHat: 1e300 });
  const [torque] = await shownIn(page, '[data-readout="torque"]');
  assert.deepEqual([torque[0], torque[2]], [`1.000000e+300 ${UNITS.torque}`, `[9.999999e+299, 1.000001e+300] ${UNITS.torque}`]);
  assert.equal((await shownIn(page, '[data-box-end]'))[0][0], '1.000000e+300');
  assert.equal(await page.evaluate(() => document.documentElement.scrollWidth), 1280);
  await page.screenshot({ path: `${SCREENSHOTS}certified-jhat-1e300.png`, fullPage: true });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('at the kink a_des = -0.3: a_max and its candidates read 0.000000, not their rounding noise', PORTABLE, async () => {
  const page = await openLab(lab, '?certified=1&aDes=-0.3');
  await assertCertifiedReadouts(page, { ...defaults, aDes: -0.3 });
  const [acceleration] = await shownIn(page, '[data-readout="acceleration"]');
  assert.equal(acceleration[0], `[-0.750000, 0.000000] ${UNITS.acceleration}`);
  const cells = Object.fromEntries((await page.$$eval('[data-candidate]', (tds) => tds.map((td) => [td.dataset.candidate, td.textContent]))));
  assert.deepEqual([cells['max-min'], cells['max-max']], ['0.000000', '0.000000']);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('every preset in certified mode: the JS API\'s bounds, the seed\'s digits, each marked certified', PORTABLE, async () => {
  const page = await openLab(lab, '?certified=1');
  for (const preset of fixtures.presets) {
    await page.getByRole('button', { name: preset.name, exact: true }).click();
    const params = { ...defaults, ...preset.set };
    await assertCertifiedReadouts(page, params, preset.name);
    // The exact values rounded to nearest are the seed's six decimals, shown once.
    const [[acceleration, , range], [worst, , error]] = [await shownIn(page, '[data-readout="acceleration"]'),
      await shownIn(page, '[data-readout="worst-error"]')].map(([row]) => row);
    assert.equal(acceleration, `[${preset.expect.acceleration.join(', ')}] ${UNITS.acceleration}`, preset.name);
    assert.equal(worst, `${preset.expect.worstError} ${UNITS.acceleration}`, preset.name);
    assert.ok(range && error, `${preset.name}: marked certified`);
  }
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
  assert.ok(caption.includes(`the certified band is [0.583333, 1.625000] ${UNITS.acceleration} ✓`), caption);
  const description = await page.textContent('[data-part="plot-description"]');
  const last = sweep.aDes.length - 1;
  assert.ok(description.includes(`the certified band goes from ${interval([sweep.lo[0], sweep.hi[0]], UNITS.acceleration)}`
    + ` at a_des = -2.000000 ${UNITS.acceleration} to ${interval([sweep.lo[last], sweep.hi[last]], UNITS.acceleration)}`), description);

  const table = page.getByRole('table', { name: /the certified band \(each end rounded outward\)/ });
  const rows = await table.locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.cells].map((td) => td.textContent)));
  assert.deepEqual(rows.map((row) => row.slice(1, 3)), Array.from(sweep.aDes, (_, i) => outward([sweep.lo[i], sweep.hi[i]])));
  // Each request's decimal; the kink at a_des = -0.3 once.
  assert.equal(rows.length, 201);
  assert.deepEqual(rows.filter((row) => row[0] === '-0.300000').length, 1);
  assert.deepEqual(rows[85].slice(1, 3), ['-0.750001', '0.000001']);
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

test('the live region says the certified range once the input pauses, in the exact digits where certain', PORTABLE, async () => {
  const page = await openLab(lab);
  const live = page.locator('[data-part="announcer"]');
  await switchOf(page).check();
  await page.waitForFunction(() => document.querySelector('[data-part="announcer"]').textContent !== '');
  assert.equal(await live.textContent(),
    'Certified acceleration range now 0.583 to 1.625 radians per second squared, worst error 0.625.');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a ?certified=1 link opens certified; switching off takes it out of the URL', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?preset=negative-acceleration&certified=1');
  assert.equal(await switchOf(page).isChecked(), true);
  assert.equal(await noteShown(page), true);
  assert.equal((await readouts(page)).acceleration.text, `[-1.625000, -0.583333] ${UNITS.acceleration}`);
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
      params.message = error.lessonMessage;
      return true;
    });
    await page.fill(`#lab-${key}-box`, String(bad));
    assert.equal(await messageText(page, key), params.message, key);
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

// The exact nominal model at v = 0 makes a = a_des, so the certified range at
// the request must contain the typed a_des itself.
const TINY = '?certified=1&preset=exact-nominal-model&v=0';
const exactlyNominal = { ...defaults, rJ: 0, rB: 0, dMax: 0, v: 0 };
const certifiedFor = (aDes) => core.bounds({ ...Object.fromEntries(Object.entries(exactlyNominal)
  .map(([key, value]) => [key, String(value)])), aDes, certified: true });
const readoutRange = async (page) => (await readouts(page)).acceleration.value.split(',').map(Number);

test('a tiny entry is certified as typed, from the link and from the box, and the note says so', async () => {
  for (const typed of ['1.23456789e-320', '1e-400', '-2.5000000000000001e-310']) {
    const page = await openLab(lab, `${TINY}&aDes=${typed}`);
    const range = await readoutRange(page);
    assert.ok(encloses(range, exactDecimal(typed)), `${typed}: [${range}]`);
    assert.deepEqual(range, certifiedFor(typed).acceleration);
    assert.equal(await page.inputValue('#lab-aDes-box'), typed);
    assert.match(await noteText(page), new RegExp(`Read exactly as typed: a_des = ${typed} \\(as a double, ${Number(typed)}\\)`));
    // The link keeps the text, so that it reopens the same certified case.
    await page.fill('#lab-sJ-box', '0.25');
    await page.waitForURL((url) => url.search.includes(`aDes=${typed}`) && url.search.includes('sJ=0.25'), { timeout: 2000 });
    assert.deepEqual(page.problems, []);
    await page.close();
  }
  // Typed into the box; the shortest text of its double would miss it.
  const page = await openLab(lab, TINY);
  await page.fill('#lab-aDes-box', '1.23456789e-320');
  const range = await readoutRange(page);
  assert.ok(encloses(range, exactDecimal('1.23456789e-320')), `[${range}]`);
  assert.ok(!encloses(certifiedFor(String(1.23456789e-320)).acceleration, exactDecimal('1.23456789e-320')));
  // A typed "0.50" says no more than 0.5: the note names no entry.
  await page.fill('#lab-aDes-box', '0.50');
  assert.deepEqual(await readoutRange(page), certifiedFor('0.5').acceleration);
  assert.doesNotMatch(await noteText(page), /Read exactly as typed/);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a nonzero entry that would round to 0 is refused where the lab holds it as a double', async () => {
  const page = await openLab(lab, TINY);
  await switchOf(page).uncheck();
  await page.fill('#lab-aDes-box', '1e-400');
  assert.equal(await page.textContent('#lab-aDes-message'), '1e-400 rounds to 0, the nearest number the lab holds; Certified reads it as typed.');
  assert.equal(await page.getAttribute('#lab-aDes-box', 'aria-invalid'), 'true');
  assert.equal((await datasets(page)).a_max.length, 0);
  await switchOf(page).check();
  assert.equal(await page.textContent('#lab-aDes-message'), '');
  assert.ok(encloses(await readoutRange(page), exactDecimal('1e-400')));
  // The selected model's position stays a double in certified mode too.
  await page.fill('#lab-sJ-box', '-1e-400');
  assert.equal(await page.textContent('#lab-sJ-message'), '-1e-400 rounds to 0, the nearest number the lab holds.');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('an error the JS API refuses itself is placed by its keys: a decimal too long to read', async () => {
  const page = await openLab(lab, '?certified=1');
  const long = `0.${'1'.repeat(10_000)}`;
  const message = 'aDes must be a decimal of at most 10000 characters, got 10002';
  assert.throws(() => certifiedFor(long), (error) => error.message === message && error.keys.join() === 'aDes');
  await page.fill('#lab-aDes-box', long);
  assert.equal(await page.textContent('#lab-aDes-message'), message);
  assert.equal(await page.getAttribute('#lab-aDes-box', 'aria-invalid'), 'true');
  assert.equal(await page.textContent('[data-part="global-error"]'), '');
  await page.fill('#lab-aDes-box', '1');
  assert.equal(await page.textContent('#lab-aDes-message'), '');
  await assertCertifiedReadouts(page, defaults, 'fixed');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a band beyond the doubles is drawn to the plot\'s edge, certified, and the note says why', async () => {
  const query = '?rJ=0.9999999999999998&aFrom=-1e300&aTo=1e300&certified=1';
  const page = await openLab(lab, query);
  const params = { ...defaults, rJ: 0.9999999999999998 };
  const texts = Object.fromEntries(Object.entries(params).map(([key, value]) => [key, String(value)]));
  const model = core.selectedModel(params, fixtures.positions.interior);
  const sweep = core.sweep({ ...texts, certified: true }, { from: -1e300, to: 1e300, points: 201, model });
  assert.equal(sweep.lo[0], -Infinity);
  assert.equal(sweep.hi.at(-1), Infinity);
  // Only the two numbers: the scale object is cyclic, which WebDriver cannot return.
  const { min, max } = await page.evaluate(() => {
    const { min: low, max: high } = window.accelLab.chart.scales.y;
    return { min: low, max: high };
  });
  const drawn = (ends) => Array.from(sweep.aDes, (x, i) => [x, ends[i] === Infinity ? max : ends[i] === -Infinity ? min : ends[i]]);
  const sets = await datasets(page);
  assert.deepEqual(sets.a_min, drawn(sweep.lo));
  assert.deepEqual(sets.a_max, drawn(sweep.hi));
  assert.ok(Number.isFinite(min) && Number.isFinite(max) && min < -1e299 && max > 1e299, `${min} ${max}`);
  assert.match(await noteText(page), /meets the top or bottom of the plot, its exact end is beyond the largest double/);
  assert.equal(await page.textContent('[data-part="global-error"]'), '');
  // Plain, the band cannot be drawn there.
  await switchOf(page).uncheck();
  assert.equal((await datasets(page)).a_max.length, 0);
  assert.deepEqual(page.problems, []);
  await page.close();
});
