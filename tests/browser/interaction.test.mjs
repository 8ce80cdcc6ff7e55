// Driving the lab as a student does: drag a slider, type a precise value, use
// the keyboard, follow the seed's "Try these comparisons". Each change must
// reach the readouts and the plotted datasets. (Links: permalink.test.mjs.)
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import {
  EVERY_ENGINE, PORTABLE, UNITS, assertBandPainted, bandPixels, chromiumOnly, core, datasets, exactBounds, fixtures,
  openLab, readouts, startLab,
} from './harness.mjs';

const defaults = fixtures.defaults;

// The readouts' data-values for the bound part of the state.
async function shownBounds(page) {
  const shown = await readouts(page);
  return Object.fromEntries(Object.keys(exactBounds(defaults)).map((name) => [name, shown[name].value]));
}

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('dragging the a_des slider moves the number box, the readouts and the marker', chromiumOnly('drags the thumb with Playwright\'s mouse'), async () => {
  const page = await openLab(lab);
  const before = await datasets(page);
  const slider = page.locator('#lab-aDes-slider');
  const box = await slider.boundingBox();
  const xFor = (fraction) => box.x + 8 + fraction * (box.width - 16);
  // From the thumb at a_des = 1 (3/4 of [-2, 2]) to about a_des = -1.
  await page.mouse.move(xFor(0.75), box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(xFor(0.25), box.y + box.height / 2, { steps: 12 });
  await page.mouse.up();

  const aDes = Number(await page.inputValue('#lab-aDes-box'));
  assert.ok(aDes < -0.5 && aDes > -1.5, `a_des after the drag: ${aDes}`);
  assert.equal(await slider.inputValue(), String(aDes));
  assert.deepEqual(await shownBounds(page), exactBounds({ ...defaults, aDes }));
  const after = await datasets(page);
  assert.notDeepEqual(after['band end'], before['band end']);
  assert.ok(after['band end'].every(([x]) => x === aDes));
  // The band over the sweep does not depend on the current request.
  assert.deepEqual(after.a_max, before.a_max);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('typing a precise value in a number box moves the slider, the readouts and the band', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  const before = await datasets(page);
  await page.fill('#lab-rJ-box', '0.123456');
  // The thumb sits on the slider's fine grid (a tenth of a step).
  assert.equal(await page.inputValue('#lab-rJ-slider'), '0.123');
  assert.deepEqual(await shownBounds(page), exactBounds({ ...defaults, rJ: 0.123456 }));
  const after = await datasets(page);
  assert.notDeepEqual(after.a_max, before.a_max);
  assert.notDeepEqual(after['selected a'], before['selected a']);
  // The plotted band is the core's sweep, kinks included.
  const sweep = core.sweep({ ...defaults, rJ: 0.123456 }, { from: -2, to: 2, points: 201 });
  assert.deepEqual(after.a_min, Array.from(sweep.aDes, (x, i) => [x, sweep.lo[i]]));
  assert.deepEqual(after.a_max, Array.from(sweep.aDes, (x, i) => [x, sweep.hi[i]]));
  // The selected model moved with the box: J = Jhat + 0.5 rJ.
  assert.equal((await readouts(page))['selected-j'].value, String(core.selectedModel(
    { ...defaults, rJ: 0.123456 }, fixtures.positions.interior).j));
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the keyboard steps a slider and the reset restores the default example', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  await page.focus('#lab-v-slider');
  await page.keyboard.press('ArrowLeft');
  assert.equal(await page.inputValue('#lab-v-box'), '0.95');
  assert.equal(await page.getAttribute('#lab-v-slider', 'aria-valuetext'), 'joint velocity 0.95 radians per second');
  assert.deepEqual(await shownBounds(page), exactBounds({ ...defaults, v: 0.95 }));
  await page.getByRole('button', { name: 'Reset everything' }).click();
  assert.deepEqual(await shownBounds(page), exactBounds(defaults));
  assert.equal(await page.inputValue('#lab-v-box'), '1');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the band is drawn shaded: a pixel inside it is blue, one above it is not', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  assertBandPainted(assert, await bandPixels(page));
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the seed\'s "Try these comparisons" work', PORTABLE, async () => {
  const page = await openLab(lab);
  const press = (name) => page.getByRole('button', { name, exact: true }).click();
  const candidates = () => page.$$eval('[data-candidate]', (cells) =>
    Object.fromEntries(cells.map((cell) => [cell.dataset.candidate, cell.dataset.attains])));

  // 1. The most negative result uses the smaller inertia, J_min.
  await press('Negative acceleration');
  assert.equal((await candidates())['min-min'], 'min');
  assert.equal(await page.textContent('[data-readout="extremes"]'), 'amin from Nmin/Jmin; amax from Nmax/Jmax.');

  // 2. Zero command: the nominal prediction is 0, both signs are allowed.
  await press('Zero acceleration command');
  const [lo, hi] = (await readouts(page)).acceleration.value.split(',').map(Number);
  assert.ok(lo < 0 && hi > 0);

  // 3. Inertia uncertainty only, then a_des = 0: the interval collapses.
  await press('Inertia uncertainty only');
  await page.fill('#lab-aDes-box', '0');
  assert.equal((await readouts(page)).acceleration.text, `[0.000000, 0.000000] ${UNITS.acceleration}`);

  // 4. Exact nominal model: the band collapses onto the nominal and selected lines.
  await press('Exact nominal model');
  const sets = await datasets(page);
  assert.ok(sets.a_min.length > 200);
  for (const name of ['a_max', 'nominal a', 'selected a']) {
    sets[name].forEach(([, y], i) => assert.ok(Math.abs(y - sets.a_min[i][1]) < 1e-12, `${name} at ${i}`));
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the sweep range sets the x axis and the a_des slider', PORTABLE, async () => {
  const page = await openLab(lab);
  await page.fill('#lab-aFrom-box', '-4');
  await page.fill('#lab-aTo-box', '3');
  const scales = await page.evaluate(() => {
    const { x } = window.accelLab.chart.scales;
    return [x.min, x.max];
  });
  assert.deepEqual(scales, [-4, 3]);
  assert.equal(await page.getAttribute('#lab-aDes-slider', 'min'), '-4');
  assert.equal(await page.getAttribute('#lab-aDes-slider', 'max'), '3');
  const sets = await datasets(page);
  assert.deepEqual([sets.a_min[0][0], sets.a_min.at(-1)[0]], [-4, 3]);
  assert.deepEqual(page.problems, []);
  await page.close();
});
