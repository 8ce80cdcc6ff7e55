// Hide until reveal: a hidden part's numbers are nowhere in the page (its
// text, its attributes, the inputs, the chart's data, the table, the caption,
// the live region, the CSV), only the lab's note that it waits for a
// prediction; the Reveal button (mouse or keyboard) or the handle shows
// them, 'reveal' listeners hear it, hide() holds parts back again, and the
// link keeps what is hidden. axe finds nothing in either state.
import assert from 'node:assert/strict';
import { copyFile, readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import {
  SCREENSHOTS, axeViolations, core, exactBounds, fixtures, openLab, pngPixels, readouts, startLab,
} from './harness.mjs';

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

const six = (x) => x.toFixed(6);

// For the negative request swept over [from, to], strings each part shows,
// as the page prints them (six) and as the CSV does (full): the band's ends
// at both ends of the sweep; the torque, numerator and worst error with
// their units; the two candidates no range end repeats; the selected
// model's acceleration, error and line ends. Checked to be there when the
// part is shown, so each test of an absence can fail.
function tellTales(from = -2, to = 2) {
  const params = { ...fixtures.defaults, aDes: -1 };
  const model = core.selectedModel(params, { sJ: 0.5, sB: 0.5, sD: -0.5 });
  const sweep = core.sweep(params, { from, to, points: 201, model });
  const bounds = core.bounds(params);
  const actual = core.actual(params, model);
  const candidate = (numerator, inertia) => bounds.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
  const ends = (values) => [values[0], values.at(-1)];
  return {
    six: {
      band: [...ends(sweep.lo), ...ends(sweep.hi)].map(six),
      readouts: [`${six(bounds.torque)} N·m`, `[${bounds.numerator.map(six).join(', ')}] N·m`, `${six(bounds.worstError)} rad/s²`],
      candidates: [candidate('min', 'max'), candidate('max', 'min')].map((c) => six(c.acceleration)),
      selected: [actual.acceleration, actual.error, ...ends(sweep.selected)].map(six),
    },
    full: { band: [...ends(sweep.lo), ...ends(sweep.hi)].map(String), selected: ends(sweep.selected).map(String) },
  };
}

// Everything of the lab a reader or a script could find: the document with
// its attributes, the inputs' values and the chart's datasets and ticks.
const everything = (page) => page.evaluate(() => [
  document.documentElement.outerHTML,
  ...[...document.querySelectorAll('input')].map((input) => input.value),
  JSON.stringify(window.accelLab.chart.data.datasets.map((set) => set.data)),
  JSON.stringify(window.accelLab.chart.scales.y.ticks.map((tick) => tick.value)),
].join('\n'));

async function downloaded(page, button) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: button }).click()]);
  return file.path();
}
const csvText = async (page) => readFile(await downloaded(page, 'Download CSV'), 'utf8');

// The band's pixels in the downloaded figure; saved as name to look at.
async function pngBand(page, name) {
  const path = await downloaded(page, 'Download PNG');
  await copyFile(path, `${SCREENSHOTS}${name}`);
  return (await pngPixels(page, path)).bandFill;
}

// form: 'six' for the page, 'full' for the CSV; range: the sweep's.
function assertParts(text, hidden, where, { form = 'six', range = [] } = {}) {
  for (const [part, strings] of Object.entries(tellTales(...range)[form])) {
    for (const string of strings) {
      assert.equal(text.includes(string), !hidden.includes(part), `${where}: ${part} ${string} ${hidden.includes(part) ? 'hidden' : 'shown'}`);
    }
  }
}

test('hidden parts are not rendered anywhere, and the Reveal button shows them', async () => {
  const query = '?preset=negative-acceleration&hide=band,readouts,candidates';
  const page = await openLab(lab, query);
  await page.screenshot({ path: `${SCREENSHOTS}hidden.png`, fullPage: true });
  const hidden = ['band', 'readouts', 'candidates'];
  const before = await everything(page);
  assert.ok(!before.includes('1.625'), 'no 1.625 before the reveal');
  assert.ok(!before.includes('0.583'), 'no 0.583 before the reveal');
  assertParts(before, hidden, 'page');
  assert.equal(await page.textContent('[data-part="waiting-text"]'),
    'Waiting for your prediction: the band, the readouts at a_des and the four candidates are hidden until you reveal them.');
  const sets = await page.evaluate(() => Object.fromEntries(window.accelLab.chart.data.datasets.map((s) => [s.label, s.data.length])));
  const points = core.sweep({ ...fixtures.defaults, aDes: -1 }, { from: -2, to: 2, points: 201 }).aDes.length;
  assert.deepEqual(sets, { 'band end': 0, 'nominal a': points, 'selected a': points, a_max: 0, a_min: 0 });
  assert.equal(await page.textContent('[data-part="plot-caption"] .caption-request'),
    'At a_des = -1.000000 rad/s² the selected model gives -1.045455 rad/s²; the band is hidden until you reveal it. ');
  assert.deepEqual(await page.$$eval('#lab-plot-data thead th', (ths) => ths.map((th) => th.textContent)), ['ades', 'selected a']);
  const csv = await csvText(page);
  assertParts(csv, hidden, 'CSV', { form: 'full' });
  assert.ok(csv.includes('# hidden until revealed: the band\r\n'), csv.slice(0, 400));
  assert.ok(csv.includes('a_des [rad/s^2],nominal [rad/s^2],selected [rad/s^2]\r\n'));
  // A few hundred pale pixels are the anti-aliased edges of the dashed request line; a band has 50,000.
  assert.ok(await pngBand(page, 'hidden-figure.png') < 1_000, 'no band in the figure');
  // A change while hidden is announced without the band.
  await page.focus('#lab-sJ-slider');
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => document.querySelector('[data-part="announcer"]').textContent !== '');
  assert.match(await page.textContent('[data-part="announcer"]'), /^Selected model now minus [\d.]+ radians per second squared\.$/);
  await page.keyboard.press('ArrowRight');
  assert.equal((await page.evaluate(() => window.accelLab.getState())).sJ, 0.5);
  assert.deepEqual(await axeViolations(page), [], 'hidden');

  // The link keeps what is hidden.
  assert.equal(await page.evaluate(() => window.accelLab.link()), `${lab.url}${query}`);

  // Reveal from the keyboard: focus lands on the caption, which now has the band.
  await page.focus('[data-action="reveal"]');
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement.dataset.part), 'plot-caption');
  assert.ok((await page.textContent('[data-part="plot-caption"]')).includes('the band is [-1.625000, -0.583333] rad/s²'));
  const after = await everything(page);
  assert.ok(after.includes('1.625'), '1.625 after the reveal');
  assertParts(after, [], 'page after the reveal');
  assertParts(await csvText(page), [], 'CSV after the reveal', { form: 'full' });
  assert.ok(await pngBand(page, 'revealed-figure.png') > 50_000, 'the band in the figure');
  assert.equal(await page.isVisible('[data-part="waiting"]'), false);
  const shown = await readouts(page);
  for (const [name, value] of Object.entries(exactBounds({ ...fixtures.defaults, aDes: -1 }))) assert.equal(shown[name].value, value, name);
  assert.deepEqual((await page.evaluate(() => window.accelLab.getState())).hide, []);
  await page.waitForFunction(() => location.search === '?preset=negative-acceleration');
  assert.deepEqual(await axeViolations(page), [], 'revealed');
  await page.screenshot({ path: `${SCREENSHOTS}revealed.png`, fullPage: true });

  // Hidden again from the handle, after the band was announced: at once, not
  // at the next pause, neither the live region nor the table (out of sight,
  // refreshed at pauses) holds a number of the band.
  await page.focus('#lab-sJ-slider');
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => document.querySelector('[data-part="announcer"]').textContent.includes('Acceleration range'));
  await page.keyboard.press('ArrowRight');
  const rehidden = await page.evaluate(() => {
    window.accelLab.hide(['band', 'readouts', 'candidates']);
    return document.documentElement.outerHTML;
  });
  assertParts(rehidden, hidden, 'hidden again');
  assert.ok(!rehidden.includes('1.625'), 'no 1.625 once hidden again');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('each part hides alone, certified too; hide=all in a small embed with its Reveal button', async () => {
  // Swept over [0, 2], where the band repeats no number of the negative
  // request's readouts and candidates, so each part is seen alone.
  for (const part of ['band', 'readouts', 'candidates', 'selected']) {
    const query = `?preset=negative-acceleration&aFrom=0&aTo=2&hide=${part}`;
    const page = await openLab(lab, query);
    assertParts(await everything(page), [part], query, { range: [0, 2] });
    assertParts(await csvText(page), [part], `${query} CSV`, { form: 'full', range: [0, 2] });
    assert.deepEqual(page.problems, [], query);
    await page.close();
  }
  // Certified, a hidden readouts group takes its note (it quotes 1.625) with it.
  const certified = await openLab(lab, '?certified=1&hide=band,readouts,candidates');
  const text = await everything(certified);
  assert.ok(!text.includes('1.625') && !text.includes('0.583'), 'certified, nothing of the band');
  assert.deepEqual(await axeViolations(certified), [], 'certified, hidden');
  await certified.close();

  const embed = await openLab(lab, '?embed=1&preset=negative-acceleration&hide=all&controls=aDes,reveal&presets=none',
    { viewport: { width: 480, height: 700 } });
  await embed.screenshot({ path: `${SCREENSHOTS}hidden-embed.png`, fullPage: true });
  assertParts(await everything(embed), ['band', 'readouts', 'candidates', 'selected'], 'embed');
  assert.deepEqual(await axeViolations(embed), [], 'embed, all hidden');
  await embed.getByRole('button', { name: 'Reveal' }).click();
  assertParts(await everything(embed), [], 'embed after the reveal');
  assert.deepEqual(embed.problems, []);
  await embed.close();
  // Without reveal in controls= there is no button: the host reveals.
  const hostDriven = await openLab(lab, '?embed=1&hide=band&controls=aDes');
  assert.equal(await hostDriven.locator('[data-action="reveal"]').count(), 0);
  assert.ok(await hostDriven.isVisible('[data-part="waiting"]'));
  await hostDriven.close();
});

test('the handle: hide, reveal, on("reveal"), setState with hide, and a link that round-trips', async () => {
  const page = await openLab(lab, 'demo.html');
  const outcome = await page.evaluate(async () => {
    const { mountLab } = await import('./accel-lab.js');
    const host = document.body.appendChild(document.createElement('div'));
    const lab = await mountLab(host, { id: 'task', preset: 'zero-acceleration-command', hide: ['selected', 'band'] });
    const heard = [];
    const stop = lab.on('reveal', (event) => heard.push(event));
    const changes = [];
    lab.on('change', (state) => changes.push(state.hide));
    const hiddenLink = lab.link();
    const initial = lab.getState().hide;
    const readout = () => host.querySelector('[data-readout="acceleration"]').textContent;
    const shownBefore = readout();
    lab.reveal();
    const afterReveal = { hide: lab.getState().hide, band: host.querySelector('[data-readout="selected-acceleration"]').textContent };
    lab.reveal();
    lab.hide(['readouts']);
    const rehidden = { hide: lab.getState().hide, readout: readout(), link: lab.link() };
    host.querySelector('[data-action="reveal"]').click();
    lab.hide();
    const all = lab.getState().hide;
    lab.setState(lab.getState());
    lab.setState({ hide: 'none' });
    stop();
    lab.hide('all');
    lab.reveal();
    const errors = [];
    for (const call of [() => lab.hide('some'), () => lab.hide(['band', 'x']), () => lab.setState({ hide: 'band' }),
      () => lab.on('reveal', 1)]) {
      try {
        call();
        errors.push('no error');
      } catch (error) {
        errors.push(`${error.name}: ${error.message}`);
      }
    }
    lab.destroy();
    return { hiddenLink, initial, shownBefore, afterReveal, rehidden, all, heard, changes, errors };
  });
  assert.equal(outcome.hiddenLink, `${lab.url}?preset=zero-acceleration-command&hide=band,selected`);
  // Listed in the lab's order, whatever order they were given in.
  assert.deepEqual(outcome.initial, ['band', 'selected']);
  assert.equal(outcome.shownBefore, '[-0.375000, 0.375000] rad/s²');
  assert.deepEqual(outcome.afterReveal, { hide: [], band: `${(-3 / 22).toFixed(6)} rad/s²` });
  assert.deepEqual(outcome.rehidden, { hide: ['readouts'], readout: '—',
    link: `${lab.url}?preset=zero-acceleration-command&hide=readouts` });
  assert.deepEqual(outcome.all, ['band', 'readouts', 'candidates', 'selected']);
  assert.deepEqual(outcome.heard, [
    { revealed: ['band', 'selected'], by: 'handle' },
    { revealed: ['readouts'], by: 'button' },
    { revealed: ['band', 'readouts', 'candidates', 'selected'], by: 'handle' },
  ]);
  // A second reveal() and setState(getState()) change nothing, so no change event.
  assert.deepEqual(outcome.changes, [[], ['readouts'], [], ['band', 'readouts', 'candidates', 'selected'], [],
    ['band', 'readouts', 'candidates', 'selected'], []]);
  assert.deepEqual(outcome.errors, [
    "TypeError: hide must be 'all', 'none' or an array of names, got string",
    'TypeError: unknown hide name x',
    "TypeError: hide must be 'all', 'none' or an array of names, got string",
    "TypeError: on('reveal', listener) needs a function",
  ]);

  // The link opens the same task.
  const again = await openLab(lab, '?preset=zero-acceleration-command&hide=band,selected');
  assert.deepEqual((await again.evaluate(() => window.accelLab.getState())).hide, ['band', 'selected']);
  assert.equal(await again.locator('.readout-group[data-shows="selected"]').isHidden(), true);
  await again.close();
  assert.deepEqual(page.problems, []);
  await page.close();
});
