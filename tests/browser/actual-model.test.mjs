// The selected model given outright (actualJ, actualB, actualD): the lesson's
// outside-box joint, J = 0.1, reads 10 rad/s² and is named outside the box,
// with the sentence that it does not contradict the bound; an inside model
// reads as inside; J <= 0 is the core's message beside the J box and the band
// stays; explicit values take precedence over the position, a position or a
// named position releases them, presets keep them, the reset clears them.
// Every number is the core's (actual, selectedModel, sweep).
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { SCREENSHOTS, axeViolations, core, datasets, fixtures, openLab, readouts, startLab } from './harness.mjs';

const defaults = fixtures.defaults;
const state = (page) => page.evaluate(() => window.accelLab.getState());

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

// What the selected model's readouts and line must be for params and model, from the core.
async function assertModel(page, params, model) {
  const actual = core.actual(params, model);
  const shown = await readouts(page);
  assert.deepEqual(shown['selected-acceleration'], { text: `${actual.acceleration.toFixed(6)} rad/s²`, value: String(actual.acceleration) });
  assert.deepEqual(shown['selected-j'].value, String(model.j));
  assert.deepEqual(shown['selected-inside'].value, String(actual.insideBox));
  const sweep = core.sweep(params, { from: -2, to: 2, points: 201, model });
  assert.deepEqual((await datasets(page))['selected a'], Array.from(sweep.aDes, (x, i) => [x, sweep.selected[i]]));
  return { actual, shown };
}

test('the lesson\'s outside-box model: 10.000000 rad/s², J below J_min, and why that does not contradict the bound', async () => {
  const page = await openLab(lab, '?actualJ=0.1&actualB=0.2&actualD=0');
  const { shown } = await assertModel(page, defaults, { j: 0.1, b: 0.2, d: 0 });
  assert.equal(shown['selected-acceleration'].text, '10.000000 rad/s²');
  assert.equal(shown['selected-inside'].text, 'J = 0.1 is below J_min = 0.8');
  const note = page.locator('[data-part="outside-note"]');
  assert.equal(await note.isVisible(), true);
  assert.match(await note.textContent(), /violates the assumptions of the bound, so its acceleration does not contradict/);
  assert.ok((await page.textContent('[data-part="plot-caption"]')).includes('the selected model (outside the box) gives 10.000000 rad/s²'));
  assert.ok((await page.textContent('[data-part="plot-description"]')).includes('the selected model (diamonds) lies outside the box'));
  // The band is the box's, whatever the model.
  assert.equal(shown.acceleration.value, core.bounds(defaults).acceleration.join(','));
  // No named position is the model now; the boxes show the values.
  assert.equal(await page.locator('input[type="radio"]:checked').count(), 0);
  assert.deepEqual(await Promise.all(['actualJ', 'actualB', 'actualD'].map((key) => page.inputValue(`#lab-${key}-box`))), ['0.1', '0.2', '0']);
  assert.deepEqual(await axeViolations(page), [], 'outside the box');
  await page.screenshot({ path: `${SCREENSHOTS}outside-box.png`, fullPage: true });

  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download CSV' }).click()]);
  assert.equal(file.suggestedFilename(), 'accel-band_actualJ=0.1_actualB=0.2_actualD=0.csv');
  assert.ok((await readFile(await file.path(), 'utf8')).includes('# selected model: J = 0.1 kg*m^2, B = 0.2 N*m*s/rad, d = 0 N*m '
    + '(actualJ = 0.1, actualB = 0.2, actualD = 0); outside the box: J = 0.1 is below J_min = 0.8\r\n'));
  assert.equal(await page.evaluate(() => window.accelLab.link()), `${lab.url}?actualJ=0.1&actualB=0.2&actualD=0`);

  // Certified, the band is certified and the model the same value.
  await page.getByRole('switch', { name: 'Certified' }).check();
  assert.equal((await readouts(page))['selected-acceleration'].text, '10.000000 rad/s²');
  assert.equal((await readouts(page))['selected-inside'].text, 'J = 0.1 is below J_min = 0.8');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('inside the box, every range named that a model leaves, and a model partly given', async () => {
  const inside = await openLab(lab, '?actualJ=1.1&actualB=0.25&actualD=-0.1');
  const { shown } = await assertModel(inside, defaults, { j: 1.1, b: 0.25, d: -0.1 });
  assert.equal(shown['selected-acceleration'].text, '0.772727 rad/s²');
  assert.equal(shown['selected-inside'].text, 'inside the box');
  assert.equal(await inside.locator('[data-part="outside-note"]').isVisible(), false);
  await inside.close();

  const everywhere = await openLab(lab, '?preset=negative-acceleration&actualJ=2&actualB=0.05&actualD=-0.5');
  await assertModel(everywhere, { ...defaults, aDes: -1 }, { j: 2, b: 0.05, d: -0.5 });
  assert.equal((await readouts(everywhere))['selected-inside'].text,
    'J = 2 is above J_max = 1.2; B = 0.05 is below B_min = 0.1; d = -0.5 is below -D = -0.2');
  await everywhere.close();

  // Only J given: B and d are the position's (the interior example's 0.25 and -0.1).
  const partly = await openLab(lab, '?actualJ=0.1');
  await assertModel(partly, defaults, { j: 0.1, b: 0.25, d: -0.1 });
  assert.equal((await readouts(partly))['selected-acceleration'].text, `${(8.5).toFixed(6)} rad/s²`);
  assert.deepEqual(partly.problems, []);
  await partly.close();
});

test('J <= 0 is the core\'s message beside the J box; the band stays, without the model\'s line', async () => {
  // Placed by the core's keys: with B given too, the message names only J.
  for (const [query, message] of [['?actualJ=0', 'actual J = 0 must be > 0'], ['?actualJ=-1&actualB=0.2', 'actual J = −1 must be > 0'],
    ['?actualB=-0.5', 'actual B = −0.5 must be >= 0']]) {
    const page = await openLab(lab, query);
    const key = query.slice(1).split('=')[0];
    assert.equal(await page.textContent(`#lab-${key}-message`), message, query);
    assert.equal(await page.getAttribute(`#lab-${key}-box`, 'aria-invalid'), 'true');
    if (query.includes('&actualB')) {
      assert.equal(await page.textContent('#lab-actualB-message'), '');
      assert.equal(await page.getAttribute('#lab-actualB-box', 'aria-invalid'), 'false');
    }
    assert.equal(await page.textContent('[data-part="global-error"]'), '');
    const sets = await datasets(page);
    const band = core.sweep(defaults, { from: -2, to: 2, points: 201 });
    assert.deepEqual(sets.a_max, Array.from(band.aDes, (x, i) => [x, band.hi[i]]), 'the band is drawn');
    assert.equal(sets['selected a'].length, 0);
    assert.equal((await readouts(page))['selected-acceleration'].text, '—');
    assert.deepEqual(await axeViolations(page), [], query);
    assert.deepEqual(page.problems, [], query);
    await page.close();
  }
  const page = await openLab(lab, 'demo.html');
  const errors = await page.evaluate(async () => {
    const { mountLab } = await import('./accel-lab.js');
    const lab = await mountLab(document.body.appendChild(document.createElement('div')), { actualJ: 0.1 });
    const found = [lab.getState().actualJ];
    for (const patch of [{ actualJ: '1' }, { actualB: undefined, actualD: false }]) {
      try {
        lab.setState(patch);
        found.push('no error');
      } catch (error) {
        found.push(`${error.name}: ${error.message}`);
      }
    }
    lab.setState({ actualJ: null });
    found.push(lab.getState().actualJ);
    return found;
  });
  assert.deepEqual(errors, [0.1, 'TypeError: actualJ must be a number or null, got string',
    'TypeError: actualD must be a number or null, got boolean', null]);
  await page.close();
});

test('explicit values take precedence; a position releases its own, a named position all; presets keep them; reset clears', async () => {
  const page = await openLab(lab);
  await page.fill('#lab-actualJ-box', '0.1');
  assert.equal((await state(page)).actualJ, 0.1);
  await assertModel(page, defaults, { j: 0.1, b: 0.25, d: -0.1 });
  await page.fill('#lab-actualD-box', '0.3');
  // The sB slider moves B only; J and d stay given.
  await page.focus('#lab-sB-slider');
  await page.keyboard.press('ArrowRight');
  await assertModel(page, defaults, { j: 0.1, b: core.selectedModel(defaults, { sJ: 0.5, sB: 0.55, sD: -0.5 }).b, d: 0.3 });
  // The sJ slider releases J.
  await page.focus('#lab-sJ-slider');
  await page.keyboard.press('ArrowLeft');
  const afterSlider = await state(page);
  assert.deepEqual([afterSlider.actualJ, afterSlider.actualD], [null, 0.3]);
  assert.equal(await page.inputValue('#lab-actualJ-box'), '');
  // A preset keeps an explicit value; the position of the model follows the box.
  await page.getByRole('button', { name: 'Negative acceleration', exact: true }).click();
  assert.equal((await state(page)).actualD, 0.3);
  // A named position releases every explicit value.
  await page.fill('#lab-actualJ-box', '3');
  await page.getByLabel('Upper-parameter example').check();
  const named = await state(page);
  assert.deepEqual([named.actualJ, named.actualB, named.actualD, named.sJ], [null, null, null, 1]);
  // Emptying a box gives the component back to its position; Reset clears the rest.
  await page.fill('#lab-actualB-box', '0.5');
  await page.fill('#lab-actualB-box', '');
  assert.equal((await state(page)).actualB, null);
  await page.fill('#lab-actualJ-box', '0.1');
  await page.getByRole('button', { name: 'Reset everything' }).click();
  assert.equal((await state(page)).actualJ, null);
  assert.deepEqual(page.problems, []);
  await page.close();
});
