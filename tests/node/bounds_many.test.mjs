// Many cases in one call (boundsMany) and a band written into the caller's
// arrays (sweep's into): each value bit for bit what the single calls give,
// errors naming the case or the array, and no memory left held.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { AccelInputError, loadCore } from '../../web/api/index.mjs';
import { fixtures } from './fixtures.mjs';

const core = await loadCore();
const { defaults } = fixtures;
const box = { jHat: 1, bHat: 0.2, rJ: 0.2, rB: 0.1, dMax: 0.2 };
const model = { j: 1.1, b: 0.25, d: -0.1 };

function throwsWith(run, message, keys) {
  assert.throws(run, (error) => {
    assert.ok(error instanceof AccelInputError);
    assert.equal(error.message, message);
    assert.deepEqual(error.keys, keys);
    return true;
  });
}

// Case i of the columns as the parameters of a single bounds() call.
const caseOf = (columns, i) =>
  Object.fromEntries(Object.entries(columns).map(([key, value]) => [key, typeof value === 'number' ? value : value[i]]));

function assertEachCase(columns, many) {
  const count = many.lo.length;
  for (let i = 0; i < count; ++i) {
    const single = core.bounds(caseOf(columns, i));
    assert.equal(many.torque[i], single.torque, `torque ${i}`);
    assert.equal(many.lo[i], single.acceleration[0], `lo ${i}`);
    assert.equal(many.hi[i], single.acceleration[1], `hi ${i}`);
    if (single.worstError === undefined) assert.ok(Number.isNaN(many.worstError[i]), `worstError ${i}`);
    else assert.equal(many.worstError[i], single.worstError, `worstError ${i}`);
  }
}

test('boundsMany: each case bit for bit bounds() of its values, from columns or objects', () => {
  const count = 500;
  const columns = {
    ...box,
    rJ: Float64Array.from({ length: count }, (_, i) => 0.05 + (i % 7) * 0.1),
    v: Float64Array.from({ length: count }, (_, i) => 3 * Math.sin(i)),
    aDes: Float64Array.from({ length: count }, (_, i) => 2 * Math.cos(i / 3)),
  };
  const many = core.boundsMany(columns);
  for (const key of ['torque', 'lo', 'hi', 'worstError']) {
    assert.ok(many[key] instanceof Float64Array);
    assert.equal(many[key].length, count);
  }
  assertEachCase(columns, many);
  // The lesson's case: [0.583333, 1.625] and worst error 0.625 at a_des = 1.
  const lesson = core.boundsMany({ ...box, v: 1, aDes: Float64Array.of(1) });
  assert.deepEqual([lesson.lo[0], lesson.hi[0], lesson.worstError[0]], [0.5833333333333334, 1.625, 0.625]);

  const objects = Array.from({ length: 50 }, (_, i) => ({ ...box, v: 1, aDes: i / 10 - 2 }));
  const fromObjects = core.boundsMany(objects);
  objects.forEach((params, i) => assert.equal(fromObjects.hi[i], core.bounds(params).acceleration[1]));

  // A case given by its torque has no worst error.
  const byTorque = { ...box, v: 1, torque: Float64Array.of(-0.8, 0, 1.2) };
  assertEachCase(byTorque, core.boundsMany(byTorque));
});

test('boundsMany into: the caller\'s arrays written, the same doubles', () => {
  const count = 300;
  const columns = { ...box, v: 1, aDes: Float64Array.from({ length: count }, (_, i) => i / 100 - 1.5) };
  const fresh = core.boundsMany(columns);
  const into = Object.fromEntries(['torque', 'lo', 'hi', 'worstError'].map((key) => [key, new Float64Array(count + 5)]));
  const written = core.boundsMany(columns, { into });
  for (const key of Object.keys(into)) {
    assert.equal(written[key].buffer, into[key].buffer);
    assert.equal(written[key].length, count);
    assert.deepEqual(written[key], fresh[key]);
  }
  throwsWith(() => core.boundsMany(columns, { into: { ...into, lo: new Float64Array(3) } }),
    'into lo must be a Float64Array of at least count = 300 values, got 3 values', ['into']);
  throwsWith(() => core.boundsMany(columns, { into: { ...into, hi: [1, 2] } }),
    'into hi must be a Float64Array of at least count = 300 values, got object', ['into']);
});

test('boundsMany errors name the case, the column or the rule', () => {
  throwsWith(() => core.boundsMany({ ...box, v: 1, rJ: Float64Array.of(0.1, 2), aDes: Float64Array.of(1, 2) }),
    'case 1: J_min = Jhat - rJ = 1 - 2 = -1 must be > 0', ['jHat', 'rJ']);
  throwsWith(() => core.boundsMany({ ...box, v: Float64Array.of(1, 2, 3), aDes: Float64Array.of(1, 2) }),
    'aDes must have as many cases as v, 3, got 2', ['aDes']);
  throwsWith(() => core.boundsMany({ ...box, v: 1, aDes: [1, 2] }), 'aDes must be a number or a Float64Array, got object', ['aDes']);
  throwsWith(() => core.boundsMany({ ...box, v: 1, aDes: 1 }), 'cases must have at least one Float64Array column', []);
  throwsWith(() => core.boundsMany({ ...defaults, certified: true, aDes: Float64Array.of(1) }), 'unknown parameter certified', ['certified']);
  throwsWith(() => core.boundsMany([{ ...defaults }, { ...defaults, v: 'x' }]), 'case 1: v must be a number, got string', ['v']);
  throwsWith(() => core.boundsMany([]), 'cases must have at least one case', []);
});

test('sweep into: the band in the caller\'s arrays, bit for bit the fresh band, nominal left out', () => {
  const range = { from: -2, to: 2, points: 201, model };
  const fresh = core.sweep(defaults, range);
  const into = Object.fromEntries(['aDes', 'lo', 'hi', 'selected'].map((key) => [key, new Float64Array(203)]));
  const band = core.sweep(defaults, range, { into });
  assert.deepEqual(Object.keys(band), ['aDes', 'lo', 'hi', 'selected']);
  // The default box's kinks, -0.3 and 0.3, are grid points: 201, in arrays of room 203.
  assert.equal(band.aDes.length, 201);
  for (const key of Object.keys(into)) {
    assert.equal(band[key].buffer, into[key].buffer);
    assert.deepEqual(band[key], fresh[key]);
  }
  assert.deepEqual(fresh.nominal, fresh.aDes);
  throwsWith(() => core.sweep(defaults, { from: -2, to: 2, points: 201 }, { into: { aDes: into.aDes, lo: new Float64Array(201), hi: into.hi } }),
    'into lo must be a Float64Array of at least points + 2 = 203 values, got 201 values', ['into']);
  throwsWith(() => core.sweep(defaults, range, { into: { aDes: into.aDes, lo: into.lo, hi: into.hi } }),
    'into selected must be a Float64Array of at least points + 2 = 203 values, got undefined', ['into']);
  throwsWith(() => core.sweep(defaults, { from: -2, to: 2, points: 5, over: 'v' }, { into }),
    "sweep option into is for sweeps over aDes, got over 'v'", ['into']);
  throwsWith(() => core.sweep(defaults, range, { onto: into }), 'unknown sweep option onto', ['onto']);
  // A count the core refuses is named first.
  throwsWith(() => core.sweep(defaults, { from: -2, to: 2, points: 1.5, model }, { into }), 'sweep points = 1.5 must be an integer', ['points']);
});

test('boundsMany and sweep into leave the memory as it was', () => {
  const columns = { ...box, v: 1, aDes: Float64Array.from({ length: 10_000 }, (_, i) => i / 5000 - 1) };
  const into = { aDes: new Float64Array(203), lo: new Float64Array(203), hi: new Float64Array(203) };
  core.boundsMany(columns);
  core.sweep(defaults, { from: -2, to: 2, points: 201 }, { into });
  const before = core.memoryUsage();
  for (let i = 0; i < 200; ++i) {
    core.boundsMany(columns);
    core.sweep(defaults, { from: -2, to: 2, points: 201 }, { into });
    assert.throws(() => core.boundsMany({ ...columns, rJ: Float64Array.of(-1) }), AccelInputError);
  }
  assert.deepEqual(core.memoryUsage(), before);
});
