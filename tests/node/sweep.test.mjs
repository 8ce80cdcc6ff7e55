// The band over requested accelerations: its grid, its kinks, its agreement
// with single bounds, and its arrays surviving the heap's growth.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from '../../web/api/index.mjs';
import { fixtures, sixDecimals } from './fixtures.mjs';

const core = await loadCore();
const { defaults } = fixtures;
const model = { j: 1.1, b: 0.25, d: -0.1 };

// The requests where N_min or N_max is zero: N = Jhat a + (Bhat - B) v + d,
// Bhat - B = -+rB for the half-widths.
function kinks(params) {
  const { jHat, rB, dMax, v } = params;
  const withB = [-rB * v, rB * v];
  const offsets = [Math.min(...withB) - dMax, Math.max(...withB) + dMax];
  return offsets.map((offset) => -offset / jHat);
}

function assertBand(params, range, band) {
  const { aDes, lo, hi, nominal } = band;
  for (const values of [aDes, lo, hi, nominal]) {
    assert.ok(values instanceof Float64Array);
    assert.equal(values.length, aDes.length);
  }
  assert.equal(aDes[0], range.from);
  assert.equal(aDes[aDes.length - 1], range.to);
  for (let i = 1; i < aDes.length; ++i) assert.ok(aDes[i - 1] < aDes[i], `aDes rises at ${i}`);
  for (let i = 0; i < aDes.length; ++i) assert.ok(lo[i] <= hi[i], `lo <= hi at ${aDes[i]}`);
  assert.deepEqual(nominal, aDes);
  // The grid, plus the kinks that fall between its points; a kink that is a
  // grid point up to its rounding is that point, so no two requests are that close.
  assert.ok(aDes.length >= range.points && aDes.length <= range.points + 2);
  const near = (a, b) => Math.abs(a - b) <= 1e-15 * (1 + Math.abs(b));
  for (const kink of kinks(params)) {
    if (kink > range.from && kink < range.to) assert.ok(aDes.some((a) => near(a, kink)), `kink ${kink}`);
  }
  for (let i = 1; i < aDes.length; ++i) assert.ok(!near(aDes[i - 1], aDes[i]), `${aDes[i - 1]} and ${aDes[i]}`);
}

for (const v of [1, -2, 0]) {
  test(`the band at v = ${v} is the bounds at each request`, () => {
    const params = { ...defaults, v };
    const range = { from: -2, to: 2, points: 401, model };
    const band = core.sweep(params, range);
    assertBand(params, range, band);
    for (let i = 0; i < band.aDes.length; ++i) {
      const request = { ...params, aDes: band.aDes[i] };
      assert.deepEqual(core.bounds(request).acceleration, [band.lo[i], band.hi[i]]);
      assert.equal(band.selected[i], core.actual(request, model).acceleration);
    }
  });
}

test('the kinks of the default box are at a_des = -0.3 and +0.3', () => {
  const { aDes, lo, hi } = core.sweep(defaults, { from: -2, to: 2, points: 5 });
  const requests = ['-2.000000', '-1.000000', '-0.300000', '0.000000', '0.300000', '1.000000', '2.000000'];
  assert.deepEqual([...aDes].map(sixDecimals), requests);
  // N_max = -0.3 + 0.1 + 0.2 = 0 at -0.3 and N_min = 0.3 - 0.1 - 0.2 = 0 at +0.3.
  assert.equal(sixDecimals(hi[2]), '0.000000');
  assert.equal(sixDecimals(lo[4]), '0.000000');
});

test('each request is the double nearest to its decimal: -1.86, not -1.8599999999999999', () => {
  // The page's sweep: -2 to 2 in steps of 0.02, where both kinks (-0.3, 0.3) are grid points.
  const { aDes } = core.sweep(defaults, { from: -2, to: 2, points: 201 });
  assert.equal(aDes.length, 201);
  for (let i = 0; i < 201; ++i) assert.equal(aDes[i], Number((-2 + 0.02 * i).toFixed(2)), `request ${i}`);
  assert.equal(String(aDes[7]), '-1.86');
  assert.deepEqual([...aDes].filter((a) => Math.abs(Math.abs(a) - 0.3) < 1e-9), [-0.3, 0.3]);
  // Endpoints that are no doubles: every request is its decimal's double.
  assert.deepEqual([...core.sweep(defaults, { from: 0.1, to: 0.7, points: 7 }).aDes], [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]);
  assert.deepEqual([...core.sweep(defaults, { from: -1.3, to: 2.7, points: 9 }).aDes],
    [-1.3, -0.8, -0.3, 0.2, 0.3, 0.7, 1.2, 1.7, 2.2, 2.7]);
});

test('aDes and torque in the parameters are ignored; the selected line only with a model', () => {
  const { aDes, ...state } = defaults;
  const range = { from: -1, to: 3, points: 9 };
  const band = core.sweep(state, range);
  assert.equal('selected' in band, false);
  assert.deepEqual(core.sweep({ ...state, aDes: 7 }, range), band);
  assert.deepEqual(core.sweep({ ...state, torque: -3 }, range), band);
  assert.deepEqual(core.sweep({ ...state, aDes: 1, torque: 2 }, range), band);
});

test('the exact nominal model collapses the band onto the nominal and selected lines', () => {
  const params = { ...defaults, rJ: 0, rB: 0, dMax: 0 };
  const selected = core.selectedModel(params, fixtures.positions.interior);
  const band = core.sweep(params, { from: -2, to: 2, points: 41, model: selected });
  for (let i = 0; i < band.aDes.length; ++i) {
    const expected = sixDecimals(band.aDes[i]);
    assert.deepEqual([band.lo[i], band.hi[i], band.selected[i]].map(sixDecimals),
      [expected, expected, expected]);
  }
});

test('arrays are copies that survive the heap growing, and a 5e6-point band is right', () => {
  const range = { from: -2, to: 2, points: 1001, model };
  const small = core.sweep(defaults, range);
  const before = small.lo.slice();
  const heapBefore = core.memoryUsage().heapBytes;

  const bigRange = { from: -3, to: 3, points: 5_000_000, model };
  const big = core.sweep(defaults, bigRange);
  assert.ok(core.memoryUsage().heapBytes > heapBefore, 'the big band grows the heap');
  assert.deepEqual(small.lo, before);
  assert.deepEqual(core.sweep(defaults, range), small);

  assert.equal(big.aDes.length, 5_000_002);
  assertBand(defaults, bigRange, big);
  for (let i = 0; i < big.aDes.length; i += 99_991) {
    const request = { ...defaults, aDes: big.aDes[i] };
    assert.deepEqual(core.bounds(request).acceleration, [big.lo[i], big.hi[i]]);
    assert.equal(big.selected[i], core.actual(request, model).acceleration);
  }
});
