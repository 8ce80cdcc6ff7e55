// The WebAssembly core against the native one (the CLI's --batch mode) on
// random boxes: the same doubles bit for bit and the same messages, numbers
// in them included.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { generator, randomCase } from './random-cases.mjs';

const cli = fileURLToPath(new URL('../../build/accel-bounds', import.meta.url));
const skip = existsSync(cli) ? false : `${cli} is not built (cmake -S . -B build && cmake --build build)`;
const core = await loadCore();

// A rule broken by a number of any size, so that the messages compare the two
// number formatters (std::to_chars natively, the fallback in WebAssembly).
function formattingCase(r) {
  const magnitudes = [
    () => r.uniform() * 10 ** Math.round(r.between(-323, 308)),
    () => 2 ** Math.round(r.between(-1074, 1023)),
    () => Math.round(r.uniform() * 10 ** Math.round(r.between(0, 22))),
    () => Math.round(r.between(1, 1e6)) / 10 ** Math.round(r.between(0, 12)),
  ];
  const magnitude = magnitudes[Math.floor(r.uniform() * magnitudes.length)]();
  return { jHat: 1, bHat: 0.2, rJ: -magnitude || -5e-324, rB: 0.1, dMax: 0.2, v: 1, aDes: 1 };
}

// Numbers compared with Object.is: the same double, the sign of zero included.
function same(a, b) {
  if (Array.isArray(a)) return Array.isArray(b) && a.length === b.length && a.every((x, k) => same(x, b[k]));
  return Object.is(a, b);
}

test('random boxes: the WebAssembly core agrees with the native CLI bit for bit', { skip }, () => {
  const r = generator(20260612);
  const cases = [
    ...Array.from({ length: 4000 }, () => randomCase(r)),
    ...Array.from({ length: 1000 }, () => formattingCase(r)),
  ];
  const input = cases.map((c) => JSON.stringify(c)).join('\n') + '\n';
  const lines = execFileSync(cli, ['--batch'], { input, encoding: 'utf8', maxBuffer: 1 << 26 })
    .trimEnd()
    .split('\n');
  assert.equal(lines.length, cases.length);

  const mismatches = [];
  const tally = { valid: 0, errors: 0, straddling: 0, negativeV: 0, torque: 0 };
  cases.forEach((params, i) => {
    const native = JSON.parse(lines[i]);
    let wasm;
    try {
      const { torque, numerator, acceleration, worstError } = core.bounds(params);
      wasm = worstError === undefined ? { torque, numerator, acceleration }
        : { torque, numerator, acceleration, worstError };
    } catch (error) {
      if (!(error instanceof AccelInputError)) throw error;
      // An error's keys are compared once the JS error carries them.
      wasm = error.keys === undefined ? { error: error.message } : { error: error.message, keys: error.keys };
      if (!('keys' in wasm)) delete native.keys;
    }
    const keys = Object.keys(native);
    if (keys.join() !== Object.keys(wasm).join() || !keys.every((k) => same(native[k], wasm[k]))) {
      mismatches.push({ params, native: lines[i], wasm });
    }
    if (wasm.error) {
      tally.errors += 1;
      return;
    }
    tally.valid += 1;
    if (wasm.numerator[0] < 0 && wasm.numerator[1] > 0) tally.straddling += 1;
    if (params.v < 0) tally.negativeV += 1;
    if ('torque' in params) tally.torque += 1;
  });
  assert.deepEqual(mismatches.slice(0, 5), []);
  // The sample covers what it claims to.
  assert.ok(tally.valid > 2500 && tally.errors > 1500, JSON.stringify(tally));
  assert.ok(tally.straddling > 1000 && tally.negativeV > 1000 && tally.torque > 400, JSON.stringify(tally));
});
