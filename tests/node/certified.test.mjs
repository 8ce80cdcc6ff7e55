// Certified bounds through the JS API, against an exact rational reference
// (tests/node/exact-reference.mjs) and against the native CLI bit for bit.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { ceilDouble, encloses, exactBounds, floorDouble } from './exact-reference.mjs';
import { fixtures } from './fixtures.mjs';
import { generator, randomCase } from './random-cases.mjs';

const cli = fileURLToPath(new URL('../../build/accel-bounds', import.meta.url));
const skip = existsSync(cli) ? false : `${cli} is not built (cmake -S . -B build && cmake --build build)`;
const core = await loadCore();

const lesson = { jHat: 1, bHat: 0.2, rJ: 0.2, rB: 0.1, dMax: 0.2, v: 1, aDes: 1 };
const certified = (params) => core.bounds({ ...params, certified: true });

// The result, or the message of the rule it broke.
function outcome(call) {
  try {
    return call();
  } catch (error) {
    if (!(error instanceof AccelInputError)) throw error;
    return error.keys === undefined ? { error: error.message } : { error: error.message, keys: error.keys };
  }
}

// Every end of the result against the exact values: enclosing always, and
// the nearest double on its side when the core says `tightest`. Returns the
// first failure, or undefined.
function checkAgainstExact(params, result) {
  const exact = exactBounds(params);
  const ranges = [
    ['torque', result.torque, [exact.torque, exact.torque]],
    ['numerator', result.numerator, exact.numerator],
    ['acceleration', result.acceleration, exact.acceleration],
    ...result.candidates.map((c, i) => [`candidate ${i}`, c.acceleration, [exact.candidates[i], exact.candidates[i]]]),
  ];
  if (exact.worstError) ranges.push(['worstError', [-Infinity, result.worstError], [undefined, exact.worstError]]);
  // Each end enclosed on its own, on both sides.
  const { ends } = result;
  const each = [
    ['N_min', ends.numerator[0], exact.numerator[0]], ['N_max', ends.numerator[1], exact.numerator[1]],
    ['a_min', ends.acceleration[0], exact.acceleration[0]], ['a_max', ends.acceleration[1], exact.acceleration[1]],
    ...(exact.worstError ? [['worst error', ends.worstError, exact.worstError]] : []),
  ];
  for (const [name, enclosure, value] of each) {
    if (!encloses(enclosure, value)) return `${name}'s enclosure [${enclosure}] misses the exact value`;
  }
  for (const [name, [lo, hi], [exactLo, exactHi]] of ranges) {
    if (exactLo && !encloses([lo, Infinity], exactLo)) return `${name} lower end ${lo} is above the exact value`;
    if (!encloses([-Infinity, hi], exactHi)) return `${name} upper end ${hi} is below the exact value`;
    if (result.tightest && exactLo && lo !== floorDouble(exactLo)) return `${name} lower end ${lo} is not the tightest`;
    if (result.tightest && hi !== ceilDouble(exactHi)) return `${name} upper end ${hi} is not the tightest`;
  }
  return undefined;
}

test("the lesson's case: the tightest doubles around the exact ends, rounded outward for display", () => {
  const b = certified(lesson);
  assert.equal(b.tightest, true);
  assert.deepEqual(b.acceleration, [0.5833333333333333, 1.6250000000000002]);
  // 1 + 0.2 for the double 0.2 is just above 1.2 and the double 1.2 below it.
  assert.deepEqual(b.torque, [1.2, 1.2000000000000002]);
  assert.equal(checkAgainstExact(lesson, b), undefined);
  // The seed's 1.625000 is a round-to-nearest display; outward it is 1.625001.
  assert.equal(`[${core.formatDown(b.acceleration[0], 6)}, ${core.formatUp(b.acceleration[1], 6)}]`,
    '[0.583333, 1.625001]');
  assert.equal(core.formatUp(b.worstError, 6), '0.625001');
  assert.deepEqual(b.candidates.map((c) => [c.attainsMin, c.attainsMax]),
    [[false, false], [true, false], [false, true], [false, false]]);
});

test('formatEnclosure: an exact value\'s digits once where its ends agree, else the enclosure outward', () => {
  const b = certified(lesson);
  // The exact 1.2 as 1.200000, not [1.199999, 1.200001]; a_min = 7/12 and a_max = 13/8 likewise.
  assert.deepEqual(core.formatEnclosure(b.torque, 6), { digits: '1.200000', lo: '1.199999', hi: '1.200001' });
  assert.deepEqual(b.ends.acceleration, [[0.5833333333333333, 0.5833333333333334], [1.625, 1.6250000000000002]]);
  assert.deepEqual(b.ends.acceleration.map((end) => core.formatEnclosure(end, 6).digits), ['0.583333', '1.625000']);
  assert.equal(core.formatEnclosure(b.ends.worstError, 6).digits, '0.625000');
  assert.deepEqual(b.ends.inertia.map((end) => core.formatEnclosure(end, 6).digits), ['0.800000', '1.200000']);
  assert.deepEqual(core.formatEnclosure([0.1, 0.3], 6), { digits: null, lo: '0.100000', hi: '0.300000' });
  assert.equal(core.formatEnclosure(b.ends.acceleration[1], 3).digits, '1.625');
  // Bounded width: scientific from 1e6, and below 1e-4 away from zero; around zero fixed.
  const huge = certified({ ...lesson, jHat: '1e300' });
  assert.deepEqual(core.formatEnclosure(huge.torque, 6), { digits: '1.000000e+300', lo: '9.999999e+299', hi: '1.000001e+300' });
  assert.deepEqual(core.formatEnclosure([3.2e-5, 3.2e-5], 6), { digits: '3.200000e-05', lo: '3.199999e-05', hi: '3.200000e-05' });
  assert.deepEqual(core.formatEnclosure([-8.673617379884037e-17, 3.469446951953615e-17], 6),
    { digits: '0.000000', lo: '-0.000001', hi: '0.000001' });
  for (const [args, message] of [[[[2, 1], 6], 'enclosure must be [lo, hi] with lo <= hi, got [2, 1]'],
    [[1, 6], 'enclosure must be [lo, hi], two numbers'], [[[1, '2'], 6], 'enclosure must be [lo, hi], two numbers'],
    [[[1, 2], 31], 'decimals must be an integer from 0 to 30, got 31']]) {
    assert.throws(() => core.formatEnclosure(...args), { name: 'AccelInputError', message });
  }
});

test('decimal strings are the real numbers they spell', () => {
  const b = certified({ ...lesson, rJ: '0.2' });
  // The README's example: J_min = 1 - 0.2 exactly, so a_max = 1.3/0.8 + ...
  assert.deepEqual(b.torque, [1.2, 1.2000000000000002]);
  assert.deepEqual(b.acceleration, [0.5833333333333333, 1.6250000000000002]);
  assert.deepEqual(b.box.inertia, [0.7999999999999999, 1.2000000000000002]);
  const decimals = Object.fromEntries(Object.entries(lesson).map(([k, x]) => [k, String(x)]));
  const all = certified(decimals);
  assert.ok(encloses(all.acceleration, exactBounds(decimals).acceleration[0]));
  assert.ok(encloses(all.acceleration, exactBounds(decimals).acceleration[1]));
  // The real 0.1 is not the double 0.1, but lies between it and the next double below.
  const point = { jHat: 1, bHat: 0, rJ: 0, rB: 0, dMax: 0, v: 0 };
  assert.deepEqual(certified({ ...point, aDes: '0.1' }).torque, [0.09999999999999999, 0.1]);
  assert.deepEqual(certified({ ...point, aDes: 0.1 }).torque, [0.1, 0.1]);
});

test('every seed case: the certified range encloses the exact one and the plain values', () => {
  for (const c of fixtures.cases) {
    const b = certified(c.params);
    assert.equal(checkAgainstExact(c.params, b), undefined, c.name);
    const plain = core.bounds(c.params);
    assert.ok(b.acceleration[0] <= plain.acceleration[0] && plain.acceleration[1] <= b.acceleration[1], c.name);
  }
});

test('random boxes: containment and tightness against the exact reference; the same verdicts', () => {
  const r = generator(20261215);
  const tally = { valid: 0, tightest: 0, straddling: 0, errors: 0 };
  for (let i = 0; i < 3000; i++) {
    const params = randomCase(r);
    const plain = outcome(() => core.bounds(params));
    const result = outcome(() => certified(params));
    if (plain.error) {
      // The same rules, so the same message.
      assert.deepEqual(result, plain, JSON.stringify(params));
      tally.errors += 1;
      continue;
    }
    assert.equal(checkAgainstExact(params, result), undefined, JSON.stringify(params));
    tally.valid += 1;
    if (result.tightest) tally.tightest += 1;
    if (result.numerator[0] < 0 && result.numerator[1] > 0) tally.straddling += 1;
  }
  assert.ok(tally.valid > 1500 && tally.errors > 500 && tally.straddling > 600, JSON.stringify(tally));
  assert.equal(tally.tightest, tally.valid, 'ordinary magnitudes are always tightest');
});

test('random decimal inputs: enclosure of the exact decimal answer, within a few ulps', () => {
  const r = generator(51);
  const ulps = (x) => Math.max(Math.abs(x) * 2 ** -52, Number.MIN_VALUE);
  let checked = 0;
  for (let i = 0; i < 1500; i++) {
    const numbers = randomCase(r);
    // 1 to 17 significant digits: short decimals are rarely doubles.
    const digits = 1 + Math.floor(r.uniform() * 17);
    const params = Object.fromEntries(Object.entries(numbers).map(([k, x]) => [k, x.toPrecision(digits)]));
    const result = outcome(() => certified(params));
    if (result.error) continue;
    const exact = exactBounds(params).acceleration;
    const [lo, hi] = result.acceleration;
    assert.ok(encloses([lo, hi], exact[0]) && encloses([lo, hi], exact[1]), JSON.stringify(params));
    // Tight up to the inputs' own width, one ulp each: amplified by how much
    // the terms of N cancel, and J's (so many ulps allowed as the condition).
    const x = Object.fromEntries(Object.entries(params).map(([k, text]) => [k, Math.abs(Number(text))]));
    const b = result.box;
    const terms = ('aDes' in x ? x.jHat * x.aDes + x.bHat * x.v : x.torque)
      + Math.max(...b.damping.map(Math.abs)) * x.v + Math.max(...b.disturbance.map(Math.abs));
    const condition = terms / Math.min(...result.numerator.map(Math.abs)) + b.inertia[1] / b.inertia[0];
    const slack = (end, exactEnd) => Math.abs(end - exactEnd) / ulps(exactEnd);
    const [exactLo, exactHi] = [floorDouble(exact[0]), ceilDouble(exact[1])];
    const allowed = 4 + 4 * condition;
    assert.ok(slack(lo, exactLo) <= allowed && slack(hi, exactHi) <= allowed,
      JSON.stringify({ params, lo, hi, exactLo, exactHi, condition }));
    checked += 1;
  }
  assert.ok(checked > 700, `${checked} valid decimal cases`);
});

test('edge cases: zero numerators, signed zeros, D = 0, point boxes, huge, tiny and overflowing values', () => {
  const cases = [
    { ...lesson, aDes: 0.2 },                       // N_min = 1.2 - 0.3 - ... crosses zero
    { jHat: 1, bHat: 0.2, rJ: 0, rB: 0, dMax: 0, v: 1, aDes: 1 }, // a point box
    { ...lesson, v: -0, aDes: -0 },
    { ...lesson, dMax: 0, v: -3 },
    { jHat: 1, bHat: 0, rJ: 0.5, rB: 0, dMax: 0, v: 0, torque: 0 },   // N = 0 exactly
    { jHat: 1e200, bHat: 1e200, rJ: 1e199, rB: 1e199, dMax: 1e200, v: 1, aDes: 3 },
    { jHat: 1e-200, bHat: 1e-200, rJ: 1e-201, rB: 1e-201, dMax: 1e-200, v: 1, aDes: 3 },
    { jMin: 1e-300, jMax: 1e-300, bMin: 0, bMax: 0, dMin: 0, dMax: 0, jHat: 1, bHat: 0, v: 0, torque: 1e300 },
    { jMin: 1e300, jMax: 1e300, bMin: 0, bMax: 0, dMin: 0, dMax: 0, jHat: 1, bHat: 0, v: 0, torque: 1e-300 },
    { jMin: 3, jMax: 3, bMin: 0, bMax: 0, dMin: 0, dMax: 0, jHat: 1, bHat: 0, v: 0, torque: 5e-324 },
  ];
  for (const params of cases) {
    const result = certified(params);
    assert.equal(checkAgainstExact(params, result), undefined, JSON.stringify(params));
  }
  // Overflow goes to the outer infinity with DBL_MAX inside, never the wrong side.
  const overflow = certified(cases[7]).acceleration;
  assert.deepEqual(overflow, [Number.MAX_VALUE, Infinity]);
  // An exactly zero numerator gives a zero acceleration, not a sliver around it.
  assert.deepEqual(certified(cases[4]).acceleration.map(Math.abs), [0, 0]);
});

test('the certified sweep: each point bit for bit what bounds gives, enclosing the exact band', () => {
  const numbers = { ...lesson, v: -0.7 };
  const model = core.selectedModel(numbers, { sJ: 0.5, sB: 0.5, sD: -0.5 });
  const range = { from: -2, to: 2, points: 41, model };
  // With double inputs the requests and the lines are the plain sweep's.
  const plain = core.sweep(numbers, range);
  const same = core.sweep({ ...numbers, certified: true }, range);
  for (const key of ['aDes', 'nominal', 'selected']) assert.deepEqual(same[key], plain[key], key);
  const params = { ...numbers, rJ: '0.2', v: '-0.7' };
  const band = core.sweep({ ...params, certified: true }, range);
  band.aDes.forEach((aDes, i) => {
    const b = certified({ ...params, aDes });
    assert.deepEqual([band.lo[i], band.hi[i]], b.acceleration, `at aDes = ${aDes}`);
    const exact = exactBounds({ ...params, aDes }).acceleration;
    assert.ok(encloses([band.lo[i], band.hi[i]], exact[0]) && encloses([band.lo[i], band.hi[i]], exact[1]));
  });
});

test('certified input errors name the parameter and the rule', () => {
  const cases = [
    [{ ...lesson, rJ: 'abc' }, 'rJ: expected a decimal number such as 0.2 or -1.5e-3, got "abc"'],
    [{ ...lesson, rJ: null }, 'rJ must be a number or a decimal string, got null'],
    [{ ...lesson, rJ: '1' }, 'J_min = Jhat - rJ = 1 - 1 = 0 must be > 0'],
    // The typed numbers give J_min = 1e-16; the double above 0.9999999999999999, 1, gives 0.
    [{ ...lesson, rJ: '0.9999999999999999' }, 'J_min = Jhat - rJ = 1 - 0.9999999999999999 = 1e-16, but '
      + 'certified bounds must hold for the doubles next to the typed numbers too, which give '
      + 'J_min = Jhat - rJ = 1 - 1 = 0; J_min must be > 0'],
    [{ ...lesson, certified: 'yes' }, 'certified must be true or false, got string'],
    [{ ...lesson, certified: false, rJ: '0.2' }, 'rJ must be a number, got string'],
  ];
  for (const [params, message] of cases) {
    assert.throws(() => core.bounds({ certified: true, ...params }), { name: 'AccelInputError', message });
  }
  assert.throws(() => core.sweep({ ...lesson, certified: true, aDes: '1.2.3' }, { from: 0, to: 1, points: 3 }),
    { name: 'AccelInputError', message: /^aDes: expected a decimal number/ });
  assert.throws(() => core.actual({ ...lesson, certified: true }, { j: 1, b: 0.2, d: 0 }),
    { name: 'AccelInputError', message: 'unknown parameter certified' });
  assert.throws(() => core.formatUp(1, 31), { name: 'AccelInputError', message: 'decimals must be an integer from 0 to 30, got 31' });
});

const batchKeys = ['torque', 'numerator', 'acceleration', 'worstError', 'tightest'];

test('random boxes, numbers and decimals: the WebAssembly core agrees with the native CLI bit for bit', { skip }, () => {
  const r = generator(7);
  const cases = Array.from({ length: 3000 }, (_, i) => {
    const numbers = randomCase(r);
    const params = i % 3 ? numbers
      : Object.fromEntries(Object.entries(numbers).map(([k, x]) => [k, x.toPrecision(1 + (i % 17))]));
    return { ...params, certified: true };
  });
  const input = cases.map((c) => JSON.stringify(c)).join('\n') + '\n';
  const lines = execFileSync(cli, ['--batch'], { input, encoding: 'utf8', maxBuffer: 1 << 26 }).trimEnd().split('\n');
  assert.equal(lines.length, cases.length);
  const mismatches = [];
  cases.forEach((params, i) => {
    const native = JSON.parse(lines[i]);
    const result = outcome(() => core.bounds(params));
    // The batch line's keys, in its order; an error's keys once the JS error carries them.
    const keys = result.error ? Object.keys(result) : batchKeys.filter((k) => k in result);
    if (result.error && !('keys' in result)) delete native.keys;
    // Object.is: the same double, the sign of zero included.
    const same = (a, b) => (Array.isArray(a)
      ? a.length === b.length && a.every((x, k) => Object.is(x, b[k])) : Object.is(a, b));
    if (keys.join() !== Object.keys(native).join() || !keys.every((k) => same(result[k], native[k]))) {
      mismatches.push({ params, native: lines[i], wasm: result });
    }
  });
  assert.deepEqual(mismatches.slice(0, 3), []);
});
