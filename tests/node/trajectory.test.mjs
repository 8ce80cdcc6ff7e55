// The bound along a trajectory: every sample is bounds() of that sample bit
// for bit, in one call; bad samples are named; nothing leaks.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { fixtures } from './fixtures.mjs';

const core = await loadCore();
const { v: _v, aDes: _aDes, ...box } = fixtures.defaults;
const ranges = fixtures.cases.find((c) => 'jMin' in c.params).params;

// A reproducible stream of samples in [-5, 5], zeros and both signs included.
function samples(count, seed) {
  let state = seed;
  const next = () => {
    state = (state * 1103515245 + 12345) % 2 ** 31;
    return (state / 2 ** 31) * 10 - 5;
  };
  const v = new Float64Array(count).map((_, i) => (i % 50 === 0 ? 0 : next()));
  const aDes = new Float64Array(count).map((_, i) => (i % 70 === 0 ? 0 : next()));
  return { v, aDes };
}

function throwsWith(call, message) {
  assert.throws(call, (error) => error instanceof AccelInputError && error.message === message);
}

for (const [name, params] of [['half-widths', box], ['explicit ranges', ranges]]) {
  test(`with the box as ${name}, every sample is bounds() of that sample, bit for bit`, () => {
    const given = samples(2000, 11);
    const result = core.trajectory(params, given);
    for (const key of ['torque', 'lo', 'hi', 'worstError']) {
      assert.ok(result[key] instanceof Float64Array);
      assert.equal(result[key].length, 2000);
    }
    for (let i = 0; i < 2000; ++i) {
      const single = core.bounds({ ...params, v: given.v[i], aDes: given.aDes[i] });
      const got = [result.torque[i], result.lo[i], result.hi[i], result.worstError[i]];
      const expected = [single.torque, ...single.acceleration, single.worstError];
      assert.ok(got.every((x, k) => Object.is(x, expected[k])), `sample ${i}: ${got} vs ${expected}`);
    }
  });
}

test('arrays of numbers give what Float64Arrays give; v and aDes of the parameters are ignored', () => {
  const given = samples(100, 5);
  const expected = core.trajectory(box, given);
  const asArrays = { v: Array.from(given.v), aDes: Array.from(given.aDes) };
  assert.deepEqual(core.trajectory(box, asArrays), expected);
  assert.deepEqual(core.trajectory({ ...box, v: 3, aDes: -2 }, given), expected);
  assert.deepEqual(core.trajectory(box, { v: [], aDes: [] }).lo, new Float64Array(0));
});

test('a bad sample or argument is named', () => {
  throwsWith(() => core.trajectory(box, { v: [1, 2], aDes: [1] }),
    'v and a_des must have the same length, got 2 and 1');
  throwsWith(() => core.trajectory(box, { v: [1, 1, NaN], aDes: [1, 1, 1] }), 'sample 2: v must be a number, got nan');
  throwsWith(() => core.trajectory(box, { v: [1], aDes: new Float64Array([Infinity]) }),
    'sample 0: a_des is beyond the largest number this lab can hold (about 1.8e308)');
  throwsWith(() => core.trajectory(box, { v: [1, '2'], aDes: [1, 1] }),
    'samples v[1] must be a number, got string');
  throwsWith(() => core.trajectory(box, { v: new Float32Array(1), aDes: [1] }),
    'samples v must be a Float64Array or an array of numbers, got object');
  throwsWith(() => core.trajectory(box, { v: [1], aDes: 1 }),
    'samples aDes must be a Float64Array or an array of numbers, got number');
  throwsWith(() => core.trajectory(box, { v: [1] }), 'missing samples key aDes');
  throwsWith(() => core.trajectory(box, { v: [1], aDes: [1], t: [0] }), 'unknown samples key t');
  throwsWith(() => core.trajectory(box, null), 'samples must be an object, got null');
  throwsWith(() => core.trajectory({ ...box, rJ: 1 }, { v: [1], aDes: [1] }),
    'J_min = Jhat - rJ = 1 - 1 = 0 must be > 0');
});

test('a thousand trajectories and their errors leave the memory as it was', () => {
  const given = samples(10_000, 3);
  const bad = { v: given.v.map((x, i) => (i === 9_999 ? NaN : x)), aDes: given.aDes };
  core.trajectory(box, given);
  const before = core.memoryUsage();
  let sum = 0;
  for (let i = 0; i < 1000; ++i) {
    sum += core.trajectory({ ...box, dMax: i / 1000 }, given).hi[i];
    assert.throws(() => core.trajectory(box, bad), AccelInputError);
  }
  assert.deepEqual(core.memoryUsage(), before);
  assert.ok(Number.isFinite(sum));
});
