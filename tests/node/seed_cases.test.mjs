// Every number of the lesson through the JS API: the fixture's cases, presets
// and error messages, and the lesson's Python printout line for line.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { fixtures, sixDecimals } from './fixtures.mjs';

const core = await loadCore();
const { defaults, positions } = fixtures;

const sixPair = ([lo, hi]) => [sixDecimals(lo), sixDecimals(hi)];

function assertBounds(result, expect) {
  assert.equal(sixDecimals(result.torque), expect.torque);
  assert.deepEqual(sixPair(result.numerator), expect.numerator);
  assert.deepEqual(sixPair(result.acceleration), expect.acceleration);
  if ('worstError' in expect) assert.equal(sixDecimals(result.worstError), expect.worstError);
}

// The four quotients N/J in the core's order, each tagged by whether it attains an extremum.
function assertCandidates(result, expect) {
  const { numerator, acceleration, box } = result;
  const order = [['min', 'min'], ['min', 'max'], ['max', 'min'], ['max', 'max']];
  assert.deepEqual(result.candidates.map((c) => [c.numerator, c.inertia]), order);
  const end = (range, name) => (name === 'min' ? range[0] : range[1]);
  for (const c of result.candidates) {
    assert.equal(c.acceleration, end(numerator, c.numerator) / end(box.inertia, c.inertia));
    assert.equal(c.attainsMin, c.acceleration === acceleration[0]);
    assert.equal(c.attainsMax, c.acceleration === acceleration[1]);
  }
  const tagged = (tag) => result.candidates.find((c) => c.numerator === tag[0] && c.inertia === tag[1]);
  if (expect.attainsMin) assert.equal(tagged(expect.attainsMin).attainsMin, true);
  if (expect.attainsMax) assert.equal(tagged(expect.attainsMax).attainsMax, true);
}

function expectedBox(params) {
  if ('jMin' in params) {
    const { jMin, jMax, bMin, bMax, dMin, dMax } = params;
    return { inertia: [jMin, jMax], damping: [bMin, bMax], disturbance: [dMin, dMax] };
  }
  const { jHat, bHat, rJ, rB, dMax } = params;
  return {
    inertia: [jHat - rJ, jHat + rJ],
    damping: [bHat - rB, bHat + rB],
    disturbance: [-dMax, dMax],
  };
}

// The fixture's entry: its message, the same in the lesson's notation, its keys.
function assertThrowsInput(call, { message, lessonMessage, keys }) {
  assert.throws(call, (error) => {
    assert.ok(error instanceof AccelInputError);
    assert.equal(error.name, 'AccelInputError');
    assert.deepEqual([error.message, error.lessonMessage, error.keys], [message, lessonMessage, keys]);
    return true;
  });
}

for (const c of fixtures.cases) {
  test(`case: ${c.name}`, () => {
    const result = core.bounds(c.params);
    assert.deepEqual(result.box, expectedBox(c.params));
    assert.equal('worstError' in result, 'aDes' in c.params);
    if (c.expect) {
      assertBounds(result, c.expect);
      assertCandidates(result, c.expect);
    }
    if (!c.selected) return;
    const expect = c.selected.expect;
    const model = c.selected.model ?? core.selectedModel(c.params, positions[c.selected.position]);
    if (c.selected.position) {
      assert.deepEqual([model.j, model.b, model.d].map(sixDecimals), [expect.j, expect.b, expect.d]);
    }
    const response = core.actual(c.params, model);
    assert.equal(sixDecimals(response.acceleration), expect.acceleration);
    assert.equal(sixDecimals(response.error), expect.error);
    assert.equal(response.insideBox, expect.insideBox);
    const { inertia, damping, disturbance } = response.inside;
    assert.equal(inertia && damping && disturbance, expect.insideBox);
  });
}

test('the actual model outside the box says which range it leaves', () => {
  const response = core.actual(defaults, { j: 0.1, b: 0.2, d: 0 });
  assert.deepEqual(response.inside, { inertia: false, damping: true, disturbance: true });
});

test('a torque given directly has no requested acceleration, so no error', () => {
  const { aDes, ...state } = defaults;
  const params = { ...state, torque: 1.2 };
  assert.equal(core.bounds(params).worstError, undefined);
  const response = core.actual(params, { j: 1.1, b: 0.25, d: -0.1 });
  assert.equal(sixDecimals(response.acceleration), '0.772727');
  assert.equal('error' in response, false);
});

for (const preset of fixtures.presets) {
  test(`preset: ${preset.name}`, () => {
    const result = core.bounds({ ...defaults, ...preset.set });
    assert.deepEqual(sixPair(result.acceleration), preset.expect.acceleration);
    assert.equal(sixDecimals(result.worstError), preset.expect.worstError);
  });
}

test('error messages are the core messages, in both notations, with their keys', () => {
  for (const entry of fixtures.errors) assertThrowsInput(() => core.bounds(entry.params), entry);
  for (const entry of fixtures.sweepErrors) assertThrowsInput(() => core.sweep(defaults, entry.sweep), entry);
  for (const entry of fixtures.positionErrors) assertThrowsInput(() => core.selectedModel(defaults, entry.position), entry);
  for (const entry of fixtures.modelErrors) {
    assertThrowsInput(() => core.actual(defaults, entry.model), entry);
    assertThrowsInput(() => core.sweep(defaults, { from: -2, to: 2, points: 5, model: entry.model }), entry);
  }
});

// The lesson's Python example, recomputed through the API and printed its way.
test('the lesson printout, line for line', () => {
  const signed = (x, digits = 6) => (x >= 0 ? '+' : '') + x.toFixed(digits);
  const model = { j: 1.1, b: 0.25, d: -0.1 };
  const lines = [];
  for (const desired of [1.0, -1.0, 0.0]) {
    const params = { ...defaults, aDes: desired };
    const { torque, acceleration, worstError } = core.bounds(params);
    const { acceleration: selected, error } = core.actual(params, model);
    const [low, high] = acceleration;
    lines.push(
      `desired=${signed(desired, 1)}, torque=${signed(torque)}, ` +
        `range=[${signed(low)}, ${signed(high)}]`,
      `selected=${signed(selected)}, error=${signed(error)}, worst=${worstError.toFixed(6)}`,
    );
  }
  const outside = core.actual(defaults, { j: 0.1, b: 0.2, d: 0 }).acceleration;
  lines.push(`outside-box inertia 0.1: acceleration=${outside.toFixed(6)}`);
  const printout = readFileSync(new URL('../fixtures/seed_example_output.txt', import.meta.url), 'utf8');
  assert.deepEqual(lines, printout.trimEnd().split('\n'));
});
