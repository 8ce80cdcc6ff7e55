// The readouts against the lesson: every seed case the lab can express, opened
// as a permalink, and every preset, clicked. Text must be the seed's six
// decimals; data-value must be the core's double, unrounded.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { EVERY_ENGINE, UNITS, core, exactBounds, fixtures, openLab, readouts, startLab } from './harness.mjs';

const LAB_KEYS = new Set(['jHat', 'bHat', 'rJ', 'rB', 'dMax', 'v', 'aDes']);

// The lab takes the half-width form with a requested acceleration; the cases
// with explicit ranges, a direct torque or an outside-box model are the CLI's
// and the API's to check.
const labCases = fixtures.cases.filter((c) => Object.keys(c.params).every((key) => LAB_KEYS.has(key))
  && 'aDes' in c.params && (!c.selected || c.selected.position));

const interval = ([lo, hi], unit) => `[${lo}, ${hi}] ${unit}`;

function assertBoundsText(shown, expect) {
  assert.equal(shown.acceleration.text, interval(expect.acceleration, UNITS.acceleration));
  if (expect.worstError) assert.equal(shown['worst-error'].text, `${expect.worstError} ${UNITS.acceleration}`);
  if (expect.torque) assert.equal(shown.torque.text, `${expect.torque} ${UNITS.torque}`);
  if (expect.numerator) assert.equal(shown.numerator.text, interval(expect.numerator, UNITS.torque));
}

function assertExact(shown, params) {
  for (const [name, value] of Object.entries(exactBounds(params))) assert.equal(shown[name].value, value, name);
}

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

describe('seed cases opened as permalinks', () => {
  test('covers the lab-expressible cases', EVERY_ENGINE, () => {
    assert.ok(labCases.length >= 9, `only ${labCases.length} cases`);
  });

  for (const c of labCases) {
    test(c.name, EVERY_ENGINE, async () => {
      const position = c.selected ? fixtures.positions[c.selected.position] : {};
      const query = new URLSearchParams(Object.entries({ ...c.params, ...position }).map(([k, v]) => [k, String(v)]));
      const page = await openLab(lab, `?${query}`);
      const shown = await readouts(page);

      if (c.expect) {
        assertBoundsText(shown, c.expect);
        assertExact(shown, c.params);
        // The highlighted candidates are the ones the lesson says attain a_min, a_max.
        const attains = await page.$$eval('[data-candidate]', (cells) =>
          Object.fromEntries(cells.map((cell) => [cell.dataset.candidate, cell.dataset.attains.split(' ')])));
        if (c.expect.attainsMin) assert.ok(attains[c.expect.attainsMin.join('-')].includes('min'));
        if (c.expect.attainsMax) assert.ok(attains[c.expect.attainsMax.join('-')].includes('max'));
      }
      if (c.selected) {
        const e = c.selected.expect;
        assert.equal(shown['selected-j'].text, `${e.j} ${UNITS.inertia}`);
        assert.equal(shown['selected-b'].text, `${e.b} ${UNITS.damping}`);
        assert.equal(shown['selected-d'].text, `${e.d} ${UNITS.torque}`);
        assert.equal(shown['selected-acceleration'].text, `${e.acceleration} ${UNITS.acceleration}`);
        assert.equal(shown['selected-error'].text, `${e.error} ${UNITS.acceleration}`);
      }
      assert.deepEqual(page.problems, []);
      await page.close();
    });
  }
});

describe('presets', () => {
  test('each button sets the state the seed describes', EVERY_ENGINE, async () => {
    const page = await openLab(lab);
    for (const preset of fixtures.presets) {
      await page.getByRole('button', { name: preset.name, exact: true }).click();
      const shown = await readouts(page);
      assertBoundsText(shown, preset.expect);
      assertExact(shown, { ...fixtures.defaults, ...preset.set });
      const pressed = await page.$$eval('button[aria-pressed="true"]', (buttons) => buttons.map((b) => b.textContent));
      assert.deepEqual(pressed, [preset.name]);
    }
    assert.deepEqual(page.problems, []);
    await page.close();
  });

  test('a preset keeps the selected position, so the selected joint moves with the box', EVERY_ENGINE, async () => {
    const page = await openLab(lab);
    await page.getByRole('radio', { name: 'Upper-parameter example' }).check();
    assert.equal((await readouts(page))['selected-j'].text, `1.200000 ${UNITS.inertia}`);
    await page.getByRole('button', { name: 'Exact nominal model', exact: true }).click();
    const shown = await readouts(page);
    assert.equal(shown['selected-j'].text, `1.000000 ${UNITS.inertia}`);
    assert.equal(shown['selected-b'].text, `0.200000 ${UNITS.damping}`);
    assert.equal(shown['selected-d'].text, `0.000000 ${UNITS.torque}`);
    assert.ok(await page.getByRole('radio', { name: 'Upper-parameter example' }).isChecked());
    assert.deepEqual(page.problems, []);
    await page.close();
  });

  test('named positions give the seed\'s selected models', EVERY_ENGINE, async () => {
    const page = await openLab(lab);
    const names = { interior: 'Interior example', upper: 'Upper-parameter example',
      lower: 'Lower-parameter example', nominal: 'Nominal model' };
    for (const c of fixtures.cases.filter((x) => x.selected?.position && !x.expect && x.params.aDes === 1)) {
      await page.getByRole('radio', { name: names[c.selected.position] }).check();
      const shown = await readouts(page);
      const e = c.selected.expect;
      assert.equal(shown['selected-j'].text, `${e.j} ${UNITS.inertia}`, c.name);
      assert.equal(shown['selected-acceleration'].text, `${e.acceleration} ${UNITS.acceleration}`, c.name);
      assert.equal(shown['selected-error'].text, `${e.error} ${UNITS.acceleration}`, c.name);
    }
    await page.getByRole('radio', { name: 'Nominal model' }).check();
    const nominal = await readouts(page);
    assert.equal(nominal['selected-j'].text, `1.000000 ${UNITS.inertia}`);
    assert.equal(nominal['selected-acceleration'].text, `1.000000 ${UNITS.acceleration}`);
    assert.deepEqual(page.problems, []);
    await page.close();
  });
});

describe('rounding', () => {
  const note = (page) => page.locator('[data-part="certified-note"]');

  test('where plain rounding could change the digits shown, a note beside the readouts says so', async () => {
    // N_min = 1e10 - 0.1 * 1e11 - 0.2: terms of 1e10 cancel to -0.2.
    const params = { ...fixtures.defaults, v: -1e11, aDes: 1e10 };
    const page = await openLab(lab, `?${new URLSearchParams(Object.entries(params).map(([k, v]) => [k, String(v)]))}`);
    const { acceleration, worstError } = core.bounds(params).errorBound;
    const largest = Math.max(...acceleration, worstError);
    assert.ok(largest > 1e-5, `the core's bound ${largest}`);
    assert.equal(await note(page).textContent(), `Rounding: here the plain a_min, a_max and worst error may be off by `
      + `up to ${largest.toPrecision(2)} rad/s², as the terms of N cancel, which can change the digits shown; switch `
      + 'on Certified for intervals that contain the exact values.');
    assert.ok(await note(page).isVisible());
    // The lesson's own cases round far below the digits shown: no note.
    await page.getByRole('button', { name: 'Default example', exact: true }).click();
    assert.ok(core.bounds(fixtures.defaults).errorBound.acceleration[1] < 1e-14);
    assert.equal(await note(page).isVisible(), false);
    assert.deepEqual(page.problems, []);
    await page.close();
  });
});
