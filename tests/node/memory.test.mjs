// No leak across the binding. memoryUsage().mallocBytes counts the bytes
// malloc holds, so a single leaked allocation per call shows; heapBytes would
// only grow once a leak filled the free heap, which these loops would still do
// (each call allocates the core's message strings, each sweep 40 kB of arrays).
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { fixtures } from './fixtures.mjs';

const { defaults } = fixtures;
const model = { j: 1.1, b: 0.25, d: -0.1 };

test('a million bounds calls and ten thousand sweeps leave the memory as it was', async () => {
  const core = await loadCore();
  const range = { from: -2, to: 2, points: 1000, model };
  core.bounds(defaults);
  core.sweep(defaults, range);
  const before = core.memoryUsage();

  let sum = 0;
  for (let i = 0; i < 1_000_000; ++i) {
    // Every hundredth call is an error, whose message the core formats.
    const params =
      i % 100 === 0 ? { ...defaults, rJ: -0.5 - i } : { ...defaults, aDes: (i % 2001) / 1000 - 1 };
    try {
      sum += core.bounds(params).acceleration[1];
    } catch (error) {
      assert.ok(error instanceof AccelInputError);
      assert.equal(error.message, `rJ = ${-0.5 - i} must be >= 0`);
    }
  }
  for (let i = 0; i < 10_000; ++i) sum += core.sweep({ ...defaults, v: i % 7 - 3 }, range).hi[999];

  assert.deepEqual(core.memoryUsage(), before);
  assert.ok(before.heapBytes > 0 && Number.isInteger(before.mallocBytes) && Number.isInteger(before.valHandles));
  // The loops computed real bounds: a_max over a_des in [-1, 1] at v = 1, and at a_des = 2 over v.
  assert.ok(Number.isFinite(sum) && sum > 0);
  assert.deepEqual(core.bounds(defaults).acceleration, [0.5833333333333334, 1.625]);
});

test('certified bounds, sweeps and outward formatting, numbers and decimals, leave the memory as it was', async () => {
  const core = await loadCore();
  const certified = { ...defaults, rJ: '0.2', certified: true };
  const range = { from: -2, to: 2, points: 201, model };
  core.bounds(certified);
  core.sweep(certified, range);
  core.formatUp(1, 6);
  const before = core.memoryUsage();

  let sum = 0;
  for (let i = 0; i < 20_000; ++i) {
    // Every tenth call breaks a rule, in the decimal text or in the box.
    const params = i % 10 === 0 ? { ...certified, dMax: i % 20 ? 'x' : `-${i}` } : { ...certified, aDes: `${i % 2001}e-3` };
    try {
      const b = core.bounds(params);
      sum += b.acceleration[1] + core.formatUp(b.acceleration[1], 6).length;
    } catch (error) {
      assert.ok(error instanceof AccelInputError);
    }
  }
  for (let i = 0; i < 200; ++i) sum += core.sweep({ ...certified, v: `${i % 7 - 3}` }, range).hi[200];

  assert.deepEqual(core.memoryUsage(), before);
  assert.ok(Number.isFinite(sum) && sum > 0);
});
