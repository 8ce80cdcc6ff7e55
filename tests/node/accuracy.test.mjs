// The plain bound of the JS API against the exact reference (BigInt): every
// end within the errorBound the result carries (docs/accuracy.md).
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { exactBounds, exactDouble } from './exact-reference.mjs';
import { generator, randomCase } from './random-cases.mjs';

const core = await loadCore();

// |x - q| <= bound, exactly: x and bound doubles, q an exact rational.
function within(x, q, bound) {
  const a = exactDouble(x);
  const b = exactDouble(bound);
  const difference = a.n * q.d - q.n * a.d;  // over a.d * q.d, both positive
  const magnitude = difference < 0n ? -difference : difference;
  return magnitude * b.d <= b.n * a.d * q.d;
}

function boundsOrNothing(params) {
  try {
    return core.bounds(params);
  } catch (error) {
    if (!(error instanceof AccelInputError)) throw error;
    return undefined;
  }
}

test('random boxes: every plain end within its error bound of the exact value', () => {
  const r = generator(314);
  let checked = 0;
  let cancelling = 0;
  for (let i = 0; i < 3000; ++i) {
    const params = randomCase(r);
    // A third of the half-width cases at a request next to N_min's zero, where
    // Jhat a_des and rB |v| + D cancel to a sliver of themselves.
    if (i % 3 === 0 && 'aDes' in params && 'rB' in params) {
      params.aDes = ((params.rB * Math.abs(params.v) + params.dMax) / params.jHat) * (1 + r.between(-1e-9, 1e-9));
    }
    const result = boundsOrNothing(params);
    if (!result) continue;
    const exact = exactBounds(params);
    const { numerator, acceleration, worstError } = result.errorBound;
    const where = JSON.stringify(params);
    assert.ok(within(result.numerator[0], exact.numerator[0], numerator[0]), `N_min ${where}`);
    assert.ok(within(result.numerator[1], exact.numerator[1], numerator[1]), `N_max ${where}`);
    assert.ok(within(result.acceleration[0], exact.acceleration[0], acceleration[0]), `a_min ${where}`);
    assert.ok(within(result.acceleration[1], exact.acceleration[1], acceleration[1]), `a_max ${where}`);
    result.candidates.forEach((candidate, k) => {
      const bound = acceleration[candidate.numerator === 'min' ? 0 : 1];
      assert.ok(within(candidate.acceleration, exact.candidates[k], bound), `candidate ${k} ${where}`);
    });
    if (exact.worstError) assert.ok(within(result.worstError, exact.worstError, worstError), `worst ${where}`);
    checked += 1;
    if (acceleration.some((bound, end) => bound > 1e-12 * Math.abs(result.acceleration[end]))) cancelling += 1;
  }
  assert.ok(checked > 1500 && cancelling > 50, `${checked} checked, ${cancelling} where terms cancel`);
});

test('issue 18: a large Bhat v no longer swamps a small request', () => {
  const small = { jHat: 0.5, bHat: 50, rJ: 0.05, rB: 0, dMax: 0, v: 10, aDes: 0.001 };
  assert.equal(core.bounds(small).acceleration[1], 0.0005 / 0.45);
  assert.deepEqual(core.bounds({ ...small, rJ: 0 }).acceleration, [0.001, 0.001]);
  const large = { jHat: 1, bHat: 1e17, rJ: 0, rB: 0, dMax: 0, v: 1, aDes: 1 };
  assert.deepEqual(core.bounds(large).acceleration, [1, 1]);
  assert.equal(core.bounds(large).worstError, 0);
});
