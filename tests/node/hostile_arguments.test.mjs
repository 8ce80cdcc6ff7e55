// Arguments that run code when read: a getter that throws on any key, a
// Proxy whose traps throw, an array whose element getter throws. Each call
// must throw the caller's own exception and leave the core as it was: no
// Embind handle, no malloc byte left behind, and valid calls answering bit for
// bit as before, however often it happens.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from '../../web/api/index.mjs';
import { fixtures } from './fixtures.mjs';

const { defaults } = fixtures;
const certified = { ...defaults, rJ: '0.2', certified: true };
const range = { from: -2, to: 2, points: 11 };
const model = { j: 1.1, b: 0.25, d: -0.1 };
const position = { sJ: 0.5, sB: 0.5, sD: -0.5 };
const samples = { v: [1, -1, 0], aDes: new Float64Array([1, -1, 0]) };

class Thrown extends Error {}
const thrower = () => {
  throw new Thrown('thrown by the caller');
};

// An object like value whose key throws when read.
function withThrowingKey(value, key) {
  const copy = { ...value };
  Object.defineProperty(copy, key, { get: thrower, enumerable: true });
  return copy;
}

// value behind a Proxy whose one trap throws.
const TRAPS = ['ownKeys', 'get', 'getOwnPropertyDescriptor'];
const withThrowingTrap = (value, trap) => new Proxy(value, { [trap]: thrower });

// Every way one argument can throw: a getter on each of its keys (and on keys
// it may have), then each trap.
function hostile(value, extraKeys = []) {
  return [
    ...[...Object.keys(value), ...extraKeys].map((key) => withThrowingKey(value, key)),
    ...TRAPS.map((trap) => withThrowingTrap(value, trap)),
  ];
}

// Each entry with valid arguments; the hostile versions of each argument are
// made from them, with getters also on the parameters' keys it may take.
const ENTRIES = {
  bounds: [(core, p) => core.bounds(p), [defaults]],
  'bounds, certified': [(core, p) => core.bounds(p), [certified]],
  sweep: [(core, p, r) => core.sweep(p, r), [defaults, { ...range, model }]],
  'sweep, certified': [(core, p, r) => core.sweep(p, r), [certified, range]],
  actual: [(core, p, m) => core.actual(p, m), [defaults, model]],
  selectedModel: [(core, p, s) => core.selectedModel(p, s), [defaults, position]],
  trajectory: [(core, p, s) => core.trajectory(p, s), [defaults, samples]],
  'sweep over v': [(core, p, r) => core.sweep(p, r), [defaults, { ...range, model, over: 'v' }]],
  sampleModels: [(core, p, s, t) => core.sampleModels(p, s, t), [defaults, { samples: 50, sampleSeed: 3, sampleDist: 'normal' }, samples]],
};

function hostileCalls() {
  const calls = [];
  for (const [name, [call, args]] of Object.entries(ENTRIES)) {
    args.forEach((arg, i) => {
      const extra = i > 0 ? [] : name.startsWith('bounds') || name.startsWith('sweep') ? ['certified', 'torque'] : ['torque'];
      for (const bad of hostile(arg, extra)) {
        const given = args.map((other, j) => (j === i ? bad : other));
        calls.push([name, (core) => call(core, ...given)]);
      }
    });
  }
  // The arrays themselves, of the samples and of an enclosure: an element
  // getter, a Proxy of the array.
  const element = [1, 2, 3];
  Object.defineProperty(element, 1, { get: thrower });
  for (const v of [element, withThrowingTrap([1, 2, 3], 'get')]) {
    calls.push(['trajectory samples', (core) => core.trajectory(defaults, { v, aDes: [1, 2, 3] })]);
  }
  const end = [1, 2];
  Object.defineProperty(end, 0, { get: thrower });
  for (const enclosure of [end, withThrowingTrap([1, 2], 'get')]) {
    calls.push(['formatEnclosure', (core) => core.formatEnclosure(enclosure, 6)]);
  }
  calls.push(['sweep model', (core) => core.sweep(defaults, { ...range, model: withThrowingKey(model, 'd') })]);
  return calls;
}

// What each entry answers for its valid arguments.
const answers = (core) => ({
  ...Object.fromEntries(Object.entries(ENTRIES).map(([name, [call, args]]) => [name, call(core, ...args)])),
  formatEnclosure: core.formatEnclosure([0.1, 0.30000000000000004], 6),
});

test('10^5 throwing arguments through every entry leave no handle, no byte and the same bits', async () => {
  const core = await loadCore();
  const expected = answers(core);
  const before = core.memoryUsage();
  const calls = hostileCalls();
  assert.ok(calls.length > 50, `${calls.length} kinds of hostile call`);

  for (let i = 0; i < 100_000; ++i) {
    const [name, call] = calls[i % calls.length];
    assert.throws(() => call(core), Thrown, name);
  }

  assert.deepEqual(core.memoryUsage(), before);
  assert.deepStrictEqual(answers(core), expected);
  // And the bits are a fresh core's: the lesson's default case.
  assert.deepEqual(core.bounds(defaults).acceleration, [0.5833333333333334, 1.625]);
  assert.deepStrictEqual(answers(await loadCore()), expected);
});

test('a typed array whose length getter lies is read by its real length', async () => {
  const core = await loadCore();
  class Lying extends Float64Array {
    get length() { return 0; }
  }
  const before = core.memoryUsage();
  const lying = core.trajectory(defaults, { v: new Lying([1, 1]), aDes: new Lying([1, -1]) });
  const honest = core.trajectory(defaults, { v: [1, 1], aDes: [1, -1] });
  assert.deepStrictEqual(lying, honest);
  assert.deepEqual(core.memoryUsage(), before);
});
