// What the API does with input it cannot use: each mistake is an
// AccelInputError naming it, never a NaN, an abort or a stale module.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { fixtures } from './fixtures.mjs';

const core = await loadCore();
const { defaults } = fixtures;
const ranges = fixtures.cases.find((c) => 'jMin' in c.params).params;
const model = { j: 1.1, b: 0.25, d: -0.1 };
const range = { from: -2, to: 2, points: 5 };
const position = { sJ: 0.5, sB: 0.5, sD: -0.5 };
const expectedAcceleration = [0.5833333333333334, 1.625];

function throwsWith(call, message) {
  assert.throws(call, (error) =>
    error instanceof AccelInputError && error.name === 'AccelInputError' && error.message === message);
}

// Every function that takes the parameters, with valid other arguments.
const calls = [
  (p) => core.bounds(p),
  (p) => core.sweep(p, range),
  (p) => core.actual(p, model),
  (p) => core.selectedModel(p, position),
  (p) => core.trajectory(p, { v: [1], aDes: [1] }),
];
const nonNumbers = [
  ['1', 'string'], [null, 'null'], [true, 'boolean'], [{}, 'object'], [[1], 'object'],
  [1n, 'bigint'], [() => 1, 'function'], [Symbol('x'), 'symbol'], [new Number(1), 'object'],
];

test('a parameter that is not a number is named, in every function', () => {
  for (const params of [defaults, ranges]) {
    for (const key of Object.keys(params)) {
      for (const [value, type] of nonNumbers) {
        for (const call of calls) {
          throwsWith(() => call({ ...params, [key]: value }), `${key} must be a number, got ${type}`);
        }
      }
    }
  }
});

test('the nested arguments name their keys too', () => {
  for (const [value, type] of nonNumbers) {
    throwsWith(() => core.actual(defaults, { ...model, j: value }), `model j must be a number, got ${type}`);
    throwsWith(() => core.sweep(defaults, { ...range, to: value }), `sweep to must be a number, got ${type}`);
    throwsWith(() => core.sweep(defaults, { ...range, model: { ...model, d: value } }),
      `model d must be a number, got ${type}`);
    throwsWith(() => core.selectedModel(defaults, { ...position, sB: value }),
      `position sB must be a number, got ${type}`);
  }
});

test('NaN and infinities are numbers, and the core refuses them', () => {
  throwsWith(() => core.bounds({ ...defaults, v: NaN }), 'v must be a number, got nan');
  throwsWith(() => core.bounds({ ...defaults, jHat: Infinity }), 'Jhat is beyond the largest number this lab can hold (about 1.8e308)');
  throwsWith(() => core.bounds({ ...ranges, dMin: -Infinity }), 'd_min is beyond the largest number this lab can hold (about 1.8e308)');
  throwsWith(() => core.actual(defaults, { ...model, b: NaN }), 'actual B must be a number, got nan');
  throwsWith(() => core.sweep(defaults, { ...range, from: -Infinity }), 'sweep from is beyond the largest number this lab can hold (about 1.8e308)');
});

test('several broken rules: the first in the core\'s one order, as the CLI names it', () => {
  // accel-bounds --v 1e400 --r-j -1, --d-max -1 --r-j -1 and --v abc --r-j xyz say the
  // same, whichever order the keys come in.
  const { v, rJ, dMax, ...rest } = defaults;
  throwsWith(() => core.bounds({ v: Infinity, ...rest, dMax, rJ: -1 }),
    'v is beyond the largest number this lab can hold (about 1.8e308)');
  throwsWith(() => core.bounds({ v, ...rest, dMax: -1, rJ: -1 }), 'rJ = -1 must be >= 0');
  throwsWith(() => core.bounds({ v: 'abc', ...rest, dMax, rJ: 'xyz' }), 'rJ must be a number, got string');
  throwsWith(() => core.bounds({ ...defaults, rJ: 1.2 }), 'J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0');
});

test('an unknown key is named: typos are not ignored', () => {
  for (const call of calls) {
    for (const key of ['rj', 'JHat', 'a_des', 'tau', 'dmax', 'v ', '']) {
      throwsWith(() => call({ ...defaults, [key]: 1 }), `unknown parameter ${key}`);
      throwsWith(() => call({ ...defaults, [key]: undefined }), `unknown parameter ${key}`);
    }
  }
  throwsWith(() => core.actual(defaults, { ...model, J: 1 }), 'unknown model key J');
  throwsWith(() => core.sweep(defaults, { ...range, pts: 3 }), 'unknown sweep key pts');
  throwsWith(() => core.sweep(defaults, { ...range, model: { ...model, x: 0 } }), 'unknown model key x');
  throwsWith(() => core.selectedModel(defaults, { ...position, sj: 0 }), 'unknown position key sj');
});

test('a missing key is reported by the core, also when given as undefined', () => {
  const missing = (params, key) => {
    const { [key]: _, ...rest } = params;
    return [rest, { ...rest, [key]: undefined }];
  };
  for (const key of Object.keys(defaults)) {
    const message = key === 'aDes' ? 'missing parameter aDes (or torque)' : `missing parameter ${key}`;
    for (const params of missing(defaults, key)) throwsWith(() => core.bounds(params), message);
  }
  for (const key of ['jMin', 'jMax', 'bMin', 'bMax', 'dMin', 'dMax']) {
    for (const params of missing(ranges, key)) {
      throwsWith(() => core.bounds(params), `missing parameter ${key}`);
    }
  }
  for (const params of missing(defaults, 'v')) {
    throwsWith(() => core.sweep(params, range), 'missing parameter v');
    throwsWith(() => core.actual(params, model), 'missing parameter v');
  }
  for (const key of ['j', 'b', 'd']) {
    for (const m of missing(model, key)) throwsWith(() => core.actual(defaults, m), `missing model key ${key}`);
  }
  for (const key of ['from', 'to', 'points']) {
    for (const r of missing(range, key)) throwsWith(() => core.sweep(defaults, r), `missing sweep key ${key}`);
  }
  for (const p of missing(position, 'sD')) {
    throwsWith(() => core.selectedModel(defaults, p), 'missing position key sD');
  }
  throwsWith(() => core.bounds({ ...defaults, jMin: 0.8 }), 'give the box either as half-widths ' +
    '(rJ, rB, dMax) or as ranges (jMin, jMax, bMin, bMax, dMin, dMax), not both');
});

test('every argument must be an object', () => {
  for (const [value, type] of [[undefined, 'undefined'], [null, 'null'], [1, 'number'], ['x', 'string']]) {
    for (const call of calls) throwsWith(() => call(value), `parameters must be an object, got ${type}`);
    throwsWith(() => core.sweep(defaults, value), `sweep must be an object, got ${type}`);
    throwsWith(() => core.actual(defaults, value), `model must be an object, got ${type}`);
    throwsWith(() => core.selectedModel(defaults, value), `position must be an object, got ${type}`);
    if (value !== undefined) {
      throwsWith(() => core.sweep(defaults, { ...range, model: value }), `model must be an object, got ${type}`);
    }
  }
});

test('sweep points must be an integer within the core limit, whatever the int range', () => {
  for (const [points, text] of [[2.5, '2.5'], [NaN, 'nan'], [Infinity, 'inf'], [-Infinity, '-inf']]) {
    throwsWith(() => core.sweep(defaults, { ...range, points }), `sweep points = ${text} must be an integer`);
  }
  // Integers beyond a C++ int get the core's rule and the number as given.
  for (const [points, text] of [[10_000_001, '10000001'], [2 ** 31, '2147483648'], [1e10, '1e+10']]) {
    throwsWith(() => core.sweep(defaults, { ...range, points }), `sweep points = ${text} must be <= 10000000`);
  }
  for (const [points, text] of [[1, '1'], [-(2 ** 31) - 1, '-2147483649'], [-3e9, '-3e+09']]) {
    throwsWith(() => core.sweep(defaults, { ...range, points }), `sweep points = ${text} must be >= 2`);
  }
});

test('the API\'s own errors carry the keys they concern, frozen', () => {
  const keysOf = (call) => {
    try {
      call();
    } catch (error) {
      assert.ok(error instanceof AccelInputError);
      assert.ok(Array.isArray(error.keys) && Object.isFrozen(error.keys), error.message);
      return [error.message, error.keys];
    }
    assert.fail('no error');
  };
  const cases = [
    [() => core.bounds({ ...defaults, jHat: '1' }), 'jHat must be a number, got string', ['jHat']],
    [() => core.bounds({ ...defaults, rj: 1 }), 'unknown parameter rj', ['rj']],
    [() => core.bounds({ ...defaults, certified: 1 }), 'certified must be true or false, got number', ['certified']],
    [() => core.bounds({ ...defaults, certified: true, dMax: null }), 'dMax must be a number or a decimal string, got null', ['dMax']],
    [() => core.sweep(defaults, { ...range, from: '-2' }), 'sweep from must be a number, got string', ['from']],
    [() => core.sweep(defaults, { to: 2, points: 5 }), 'missing sweep key from', ['from']],
    [() => core.sweep(defaults, { ...range, model: { ...model, j: undefined } }), 'missing model key j', ['j']],
    [() => core.actual(defaults, { ...model, b: true }), 'model b must be a number, got boolean', ['b']],
    [() => core.selectedModel(defaults, { ...position, sB: 'x' }), 'position sB must be a number, got string', ['sB']],
    [() => core.trajectory(defaults, { v: [1, 'x'], aDes: [1, 1] }), 'samples v[1] must be a number, got string', ['v']],
    [() => core.trajectory(defaults, { v: [1] }), 'missing samples key aDes', ['aDes']],
    [() => core.formatUp(1, 31), 'decimals must be an integer from 0 to 30, got 31', ['decimals']],
    [() => core.formatDown('1', 6), 'value must be a number, got string', ['value']],
    [() => core.bounds(null), 'parameters must be an object, got null', []],
  ];
  for (const [call, message, keys] of cases) assert.deepEqual(keysOf(call), [message, keys]);
  // The core's errors come with the core's keys, as an array too.
  assert.deepEqual(keysOf(() => core.bounds({ ...defaults, rJ: 1 })),
    ['J_min = Jhat - rJ = 1 - 1 = 0 must be > 0', ['jHat', 'rJ']]);
  assert.deepEqual(keysOf(() => core.sweep({ ...defaults, rJ: 1 }, range))[1], ['jHat', 'rJ']);
  assert.deepEqual(keysOf(() => core.sweep(defaults, { ...range, from: 2, to: 1 })),
    ['sweep to = 1 must be > sweep from = 2', ['to', 'from']]);
  assert.equal(new AccelInputError('m', ['rJ']).keys[0], 'rJ');
  assert.deepEqual(new AccelInputError('m').keys, []);
});

test('the core\'s message in the lesson\'s notation too, from the same error', () => {
  const lessonOf = (call) => {
    try {
      call();
    } catch (error) {
      return [error.message, error.lessonMessage, error.keys];
    }
    return assert.fail('no error');
  };
  assert.deepEqual(lessonOf(() => core.bounds({ ...defaults, rJ: 1.2 })), ['J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0',
    'J_min = Ĵ − r_J = 1 − 1.2 = −0.2 must be > 0', ['jHat', 'rJ']]);
  const beyond = ' is beyond the largest number this lab can hold (about 1.8e308)';
  assert.deepEqual(lessonOf(() => core.bounds({ ...defaults, jHat: 1e308, aDes: 10 })),
    [`Jhat*a_des = 1e+308*10${beyond}`, `Ĵ·a_des = 1e+308·10${beyond}`, ['jHat', 'aDes']]);
  assert.deepEqual(lessonOf(() => core.actual(defaults, { ...model, j: -1 })),
    ['actual J = -1 must be > 0', 'actual J = −1 must be > 0', ['j']]);
  assert.deepEqual(lessonOf(() => core.sweep(defaults, { ...range, from: 2, to: -1 })),
    ['sweep to = -1 must be > sweep from = 2', 'sweep to = −1 must be > sweep from = 2', ['to', 'from']]);
  // The API's own messages name keys, which read the same in both.
  assert.deepEqual(lessonOf(() => core.bounds({ ...defaults, rj: 1 })), ['unknown parameter rj', 'unknown parameter rj', ['rj']]);
});

test('the module stays usable after every kind of error', () => {
  assert.throws(() => core.bounds({ ...defaults, jHat: 'x' }), AccelInputError);
  assert.throws(() => core.sweep(defaults, { ...range, points: 10_000_001 }), AccelInputError);
  assert.throws(() => core.actual(defaults, null), AccelInputError);
  assert.throws(() => core.bounds({ ...defaults, jHat: 1e300, aDes: 1e300 }), AccelInputError);
  assert.deepEqual(core.bounds(defaults).acceleration, expectedAcceleration);
  assert.equal(core.sweep(defaults, range).aDes.length, 7);
});

test('loadCore takes the wasm bytes or where to read them, and rejects unknown options', async () => {
  const wasmUrl = new URL('../../build/wasm/accel_core.wasm', import.meta.url);
  for (const options of [
    { wasmBinary: readFileSync(wasmUrl) },
    { wasmUrl },
    { wasmUrl: wasmUrl.href },
    { wasmUrl: wasmUrl.pathname },
  ]) {
    assert.deepEqual((await loadCore(options)).bounds(defaults).acceleration, expectedAcceleration);
  }
  await assert.rejects(loadCore({ wasmURL: wasmUrl }), {
    name: 'TypeError',
    message: 'unknown loadCore option wasmURL',
  });
});
