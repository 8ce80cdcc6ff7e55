// The WebAssembly core against the native one (the CLI's --batch mode) on
// random boxes: the same doubles bit for bit and the same messages, numbers
// in them included.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';

const cli = fileURLToPath(new URL('../../build/accel-bounds', import.meta.url));
const skip = existsSync(cli) ? false : `${cli} is not built (cmake -S . -B build && cmake --build build)`;
const core = await loadCore();

// Seeded, so that a failure can be rerun; 53 random bits per uniform draw.
function generator(seed) {
  let state = seed >>> 0;
  const next32 = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = Math.imul(state ^ (state >>> 15), state | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (t ^ (t >>> 14)) >>> 0;
  };
  const uniform = () => (next32() * 2 ** 21 + (next32() >>> 11)) / 2 ** 53;
  const between = (lo, hi) => lo + (hi - lo) * uniform();
  return { uniform, between, sign: () => (next32() & 1 ? 1 : -1) };
}

// Mostly valid boxes, some breaking a rule; both velocity signs; commands
// chosen so that many numerator ranges straddle zero.
function randomCase(r) {
  const jHat = r.between(0.05, 5);
  const bHat = r.between(0, 2);
  const v = r.uniform() < 0.05 ? 0 : r.sign() * r.between(0, 5);
  let box;
  if (r.uniform() < 0.7) {
    const [rJ, rB, dMax] = [r.between(0, 1.1) * jHat, r.between(0, 1.1) * bHat, r.between(-0.1, 2)];
    box = { jHat, bHat, rJ, rB, dMax };
  } else {
    const [jMin, bMin, dMin] = [r.between(-0.1, 3), r.between(-0.1, 2), r.between(-2, 0.1)];
    box = { jHat, bHat, jMin, jMax: jMin + r.between(-0.1, 2), bMin, bMax: bMin + r.between(-0.1, 1),
      dMin, dMax: dMin + r.between(-0.1, 3) };
  }
  // N = tau + offset; between the two offsets' zeros N_min < 0 < N_max.
  const [bLo, bHi] = 'rB' in box ? [bHat - box.rB, bHat + box.rB] : [box.bMin, box.bMax];
  const [dLo, dHi] = 'rB' in box ? [-box.dMax, box.dMax] : [box.dMin, box.dMax];
  const withB = [-bLo * v, -bHi * v];
  const straddling = r.between(-(Math.max(...withB) + dHi), -(Math.min(...withB) + dLo));
  const torque = r.uniform() < 0.6 ? straddling : r.between(-8, 8);
  if (r.uniform() < 0.2) return { ...box, v, torque };
  return { ...box, v, aDes: (torque - bHat * v) / jHat };
}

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
      wasm = { error: error.message };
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
