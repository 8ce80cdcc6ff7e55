// Inputs larger than the core's memory holds are refused before anything is
// copied into it, with an AccelInputError naming the limit: nothing is left
// allocated, and the core still takes its largest calls afterwards.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { AccelInputError, LIMITS, loadCore } from '../../web/api/index.mjs';
import { fixtures } from './fixtures.mjs';

const { defaults } = fixtures;

function throwsWith(call, message, keys) {
  assert.throws(call, (error) => {
    assert.ok(error instanceof AccelInputError, `${error}`);
    assert.deepEqual([error.message, error.keys], [message, keys]);
    return true;
  });
}

test('the limits: 10^7 samples, decimals of 10^4 characters', () => {
  assert.deepEqual(LIMITS, { samples: 10_000_000, decimalCharacters: 10_000 });
  assert.ok(Object.isFrozen(LIMITS));
});

test('a trajectory beyond the memory is refused, then the largest calls still run', async () => {
  const core = await loadCore();
  const before = core.memoryUsage();
  const huge = new Float64Array(5e7);
  throwsWith(() => core.trajectory(defaults, { v: huge, aDes: huge }),
    'samples v must have at most 10000000 samples, got 50000000', ['v']);
  throwsWith(() => core.trajectory(defaults, { v: [1], aDes: new Float64Array(LIMITS.samples + 1) }),
    'samples aDes must have at most 10000000 samples, got 10000001', ['aDes']);
  // An array's length is refused before its 4 billion holes are read.
  throwsWith(() => core.trajectory(defaults, { v: new Array(2 ** 32 - 1), aDes: [] }),
    'samples v must have at most 10000000 samples, got 4294967295', ['v']);
  assert.deepEqual(core.memoryUsage(), before);

  // The largest sweep, then the largest trajectory: a_max at a_des = 2 is
  // (2.2 - 0.1 + 0.2)/0.8 = 2.875, and every sample of (v, a_des) = (1, 1)
  // has the lesson's [0.583333, 1.625].
  const sweep = core.sweep(defaults, { from: -2, to: 2, points: 10_000_000 });
  assert.ok(sweep.aDes.length >= 10_000_000);
  assert.equal(sweep.hi.at(-1), core.bounds({ ...defaults, aDes: 2 }).acceleration[1]);
  assert.ok(Math.abs(sweep.hi.at(-1) - 2.875) < 1e-15);
  const ones = new Float64Array(LIMITS.samples).fill(1);
  const trajectory = core.trajectory(defaults, { v: ones, aDes: ones });
  assert.equal(trajectory.lo.length, LIMITS.samples);
  assert.deepEqual([trajectory.lo.at(-1), trajectory.hi.at(-1)], [0.5833333333333334, 1.625]);
  assert.equal(core.memoryUsage().mallocBytes, before.mallocBytes);
  assert.equal(core.memoryUsage().valHandles, before.valHandles);
});

test('a decimal longer than the core reads is refused before it is copied', async () => {
  const core = await loadCore();
  const before = core.memoryUsage();
  const long = `0.${'3'.repeat(LIMITS.decimalCharacters - 1)}`;
  assert.equal(long.length, LIMITS.decimalCharacters + 1);
  const certified = { ...defaults, certified: true };
  throwsWith(() => core.bounds({ ...certified, rJ: long }), 'rJ must be a decimal of at most 10000 characters, got 10001', ['rJ']);
  throwsWith(() => core.sweep({ ...certified, aDes: `${long}${'3'.repeat(1e6)}` }, { from: 0, to: 1, points: 2 }),
    'aDes must be a decimal of at most 10000 characters, got 1010001', ['aDes']);
  // At the limit it is read: tau = 1 * 0.333... (9,998 threes) + 0.2 * 1, just below 8/15.
  const [lo, hi] = core.bounds({ ...certified, aDes: long.slice(0, -1) }).torque;
  assert.ok(hi - lo <= 2 * Number.EPSILON && lo <= 8 / 15 && 8 / 15 <= hi, `${lo} ${hi}`);
  assert.deepEqual(core.memoryUsage(), before);
});
