// Sampled models through the JS API: the shared fixture's models bit for bit
// (the native core's, tests/cpp/model_samples_test.cpp), every sampled
// acceleration inside the band, a growing sample that keeps its first models,
// and errors that name the key.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { AccelInputError, loadCore } from '../../web/api/index.mjs';
import { sampleDigest } from './model-samples-digest.mjs';

const core = await loadCore();
const fixture = JSON.parse(readFileSync(new URL('../fixtures/model_samples.json', import.meta.url), 'utf8'));
const lesson = { jHat: 1, bHat: 0.2, rJ: 0.2, rB: 0.1, dMax: 0.2 };

test('the same seed draws the native core\'s models bit for bit', () => {
  for (const entry of fixture.cases) {
    const { samples, sampleSeed, sampleDist } = entry;
    const result = core.sampleModels(entry.params, { samples, sampleSeed, sampleDist }, fixture.states);
    const first = [0, 1, 2].map((m) => [result.j[m], result.b[m], result.d[m]]);
    assert.deepEqual(first, entry.first, sampleDist);
    assert.deepEqual([...result.sampledLo], entry.sampledLo);
    assert.deepEqual([...result.sampledHi], entry.sampledHi);
    assert.deepEqual([...result.coverage], entry.coverage);
    assert.equal(sampleDigest([result.j, result.b, result.d, result.acceleration]), entry.digest);
  }
});

test('every sampled acceleration lies in the band, and only corners reach its ends', () => {
  const v = [];
  const aDes = [];
  for (let i = -6; i <= 6; ++i) for (let k = -8; k <= 8; ++k) v.push(i / 2), aDes.push(k / 4);
  for (const sampleDist of ['uniform', 'corners', 'normal']) {
    const r = core.sampleModels(lesson, { samples: 10_000, sampleSeed: 2026, sampleDist }, { v, aDes });
    for (let s = 0; s < v.length; ++s) {
      const band = core.bounds({ ...lesson, v: v[s], aDes: aDes[s] }).acceleration;
      assert.deepEqual([r.bandLo[s], r.bandHi[s]], band);
      const at = r.acceleration.subarray(s * 10_000, (s + 1) * 10_000);
      assert.ok(at.every((a) => a >= band[0] && a <= band[1]), `${sampleDist} at v = ${v[s]}, a_des = ${aDes[s]}`);
      assert.equal(r.sampledLo[s], Math.min(...at));
      assert.equal(r.sampledHi[s], Math.max(...at));
      assert.equal(r.coverage[s], (r.sampledHi[s] - r.sampledLo[s]) / (band[1] - band[0]));
      if (sampleDist === 'corners') assert.deepEqual([r.sampledLo[s], r.sampledHi[s]], band);
      else assert.ok(r.coverage[s] < 1, `${sampleDist} covers ${r.coverage[s]}`);
    }
  }
});

test('the lesson\'s request: 10,000 uniform models stop short of [0.583333, 1.625000]', () => {
  const r = core.sampleModels(lesson, { samples: 10_000, sampleSeed: 0 }, { v: [1], aDes: [1] });
  assert.deepEqual([r.bandLo[0], r.bandHi[0]], core.bounds({ ...lesson, v: 1, aDes: 1 }).acceleration);
  assert.ok(r.sampledLo[0] > 0.5834 && r.sampledHi[0] < 1.62);
  assert.ok(r.coverage[0] > 0.9 && r.coverage[0] < 1);
});

test('a hundred more models keep the first ones', () => {
  for (const sampleDist of ['uniform', 'corners', 'normal']) {
    const small = core.sampleModels(lesson, { samples: 100, sampleSeed: 5, sampleDist }, { v: [1], aDes: [1] });
    const grown = core.sampleModels(lesson, { samples: 200, sampleSeed: 5, sampleDist }, { v: [1], aDes: [1] });
    for (const key of ['j', 'b', 'd']) assert.deepEqual(grown[key].subarray(0, 100), small[key]);
  }
});

test('broken specs name their key', () => {
  const cases = [
    [{ samples: 10_001 }, 'samples must be an integer from 0 to 10000, got 10001', 'samples'],
    [{ samples: 2.5 }, 'samples must be an integer from 0 to 10000, got 2.5', 'samples'],
    [{ samples: '5' }, 'samples must be a number, got string', 'samples'],
    [{ samples: 5, sampleSeed: -3 }, 'sampleSeed must be an integer from 0 to 9007199254740991, got -3', 'sampleSeed'],
    [{ samples: 5, sampleSeed: 2 ** 53 }, 'sampleSeed must be an integer from 0 to 9007199254740991, got 9007199254740992', 'sampleSeed'],
    [{ samples: 5, sampleDist: 'gauss' }, 'sampleDist must be uniform, corners or normal, got "gauss"', 'sampleDist'],
    [{ samples: 5, seed: 1 }, 'unknown sample spec key seed', 'seed'],
  ];
  for (const [spec, message, key] of cases) {
    assert.throws(() => core.sampleModels(lesson, spec, { v: [1], aDes: [1] }),
      (error) => error instanceof AccelInputError && error.message === message && error.keys[0] === key);
  }
  assert.throws(() => core.sampleModels({ ...lesson, rJ: 1 }, { samples: 5 }, { v: [1], aDes: [1] }),
    /J_min/);
  assert.throws(() => core.sampleModels(lesson, { samples: 5 }, { v: [1, NaN], aDes: [1, 1] }), /sample 1: v must be a number/);
});
