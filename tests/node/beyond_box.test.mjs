// Beyond the box through the JS API: the shared fixture's cases and errors,
// today's answers unchanged, the sweep's compact pieces, and the WebAssembly
// core against the native CLI (--batch) bit for bit, plain and certified.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { loadCore, AccelInputError } from '../../web/api/index.mjs';
import { fixtures as seed, sixDecimals } from './fixtures.mjs';
import { generator } from './random-cases.mjs';

const fixture = JSON.parse(readFileSync(new URL('../fixtures/beyond_box_cases.json', import.meta.url), 'utf8'));
const cli = fileURLToPath(new URL('../../build/accel-bounds', import.meta.url));
const skip = existsSync(cli) ? false : `${cli} is not built (cmake -S . -B build && cmake --build build)`;
const core = await loadCore();

const six = (pair) => pair.map(sixDecimals);
// The same doubles, the sign of zero included.
const same = (a, b) => (Array.isArray(a) ? Array.isArray(b) && a.length === b.length && a.every((x, k) => same(x, b[k])) : Object.is(a, b));

test('the fixture cases: pieces, hull, torque and worst error', () => {
  for (const c of fixture.cases) {
    const b = core.bounds(c.params);
    const e = c.expect;
    assert.deepEqual(b.pieces.map(six), e.pieces, c.name);
    assert.deepEqual(six(b.acceleration), e.acceleration, c.name);
    assert.equal(sixDecimals(b.torque), e.torque, c.name);
    assert.equal(b.worstError === undefined ? undefined : sixDecimals(b.worstError), e.worstError, c.name);
    assert.deepEqual(b.torqueRange && six(b.torqueRange), e.torqueRange, c.name);
    // Certified pieces enclose the plain ones' six decimals, piece for piece.
    const cb = core.bounds({ ...c.params, certified: true });
    assert.equal(cb.tightest, true);
    assert.equal(cb.pieces.length, b.pieces.length);
    cb.pieces.forEach(([lo, hi], k) => assert.ok(lo <= b.pieces[k][0] + 1e-15 && b.pieces[k][1] - 1e-15 <= hi, c.name));
    if (c.gap !== undefined) {
      const gap = Number(c.gap);
      assert.ok(b.acceleration[0] < gap && gap < b.acceleration[1]);
      assert.ok(b.pieces.every(([lo, hi]) => gap < lo || gap > hi), 'the gap is in no piece');
    }
  }
});

test("today's calls keep today's answer; the new keys at their defaults give today's doubles", () => {
  const byName = Object.fromEntries(seed.cases.map((c) => [c.name, c]));
  for (const c of fixture.cases.filter((x) => x.sameAs)) {
    const today = core.bounds(byName[c.sameAs].params);
    assert.equal('pieces' in today, false);
    const b = core.bounds(c.params);
    assert.ok(same(b.acceleration, today.acceleration) && Object.is(b.torque, today.torque), c.name);
    assert.ok(Object.is(b.worstError, today.worstError) && same(b.pieces, [today.acceleration]), c.name);
    const cb = core.bounds({ ...c.params, certified: true });
    const ct = core.bounds({ ...byName[c.sameAs].params, certified: true });
    assert.ok(same(cb.acceleration, ct.acceleration) && same(cb.torque, ct.torque), c.name);
  }
  for (const c of seed.cases.filter((x) => x.expect)) {
    const today = core.bounds(c.params);
    const b = core.bounds({ ...c.params, fcMin: 0, fcMax: 0, fcHat: 0, vErr: 0 });
    assert.ok(same(b.acceleration, today.acceleration) && Object.is(b.worstError, today.worstError), c.name);
  }
});

test('every bad input: the core message, in both notations, with its keys', () => {
  for (const c of fixture.errors) {
    for (const certified of [false, true]) {
      assert.throws(() => core.bounds({ ...c.params, certified }), (error) => {
        assert.ok(error instanceof AccelInputError);
        assert.equal(error.message, c.message);
        assert.equal(error.lessonMessage, c.lessonMessage);
        assert.deepEqual(error.keys, c.keys);
        return true;
      });
    }
  }
  assert.throws(() => core.bounds({ ...fixture.cases[0].params, fcMin: 'x' }), { message: 'fcMin must be a number, got string', keys: ['fcMin'] });
  assert.throws(() => core.bounds({ ...fixture.cases[0].params, fcMin: NaN }), { message: 'F_min must be a number, got nan', keys: ['fcMin'] });
  assert.throws(() => core.bounds({ ...fixture.cases[0].params, vErrr: 1 }), { message: 'unknown parameter vErrr' });
  const { aDes, ...box } = fixture.cases[0].params;
  assert.throws(() => core.sweep(box, { from: 0, to: 1, points: 3, over: 'v' }), { keys: ['over'] });
  assert.equal(aDes, 0.5);
});

test("the sweep: each point's pieces in the compact form, bit for bit those of bounds", () => {
  const { aDes, ...box } = fixture.cases[0].params;
  for (const certified of [false, true]) {
    const s = core.sweep({ ...box, certified }, { from: -1, to: 1.5, points: 26 });
    assert.equal(s.pieces.offsets.length, s.aDes.length + 1);
    assert.equal(s.pieces.ends.length, 2 * s.pieces.offsets[s.aDes.length]);
    let disconnected = 0;
    s.aDes.forEach((a, i) => {
      const b = core.bounds({ ...box, aDes: a, certified });
      const pieces = [];
      for (let k = s.pieces.offsets[i]; k < s.pieces.offsets[i + 1]; ++k) pieces.push([s.pieces.ends[2 * k], s.pieces.ends[2 * k + 1]]);
      assert.ok(same(pieces, b.pieces), `aDes ${a}`);
      assert.ok(Object.is(s.lo[i], b.acceleration[0]) && Object.is(s.hi[i], b.acceleration[1]));
      disconnected += pieces.length > 1;
    });
    assert.ok(disconnected > 20, `${disconnected} disconnected points`);
    assert.equal(aDes, 0.5);
  }
});

// Random beyond-box parameters over every sign case and form.
function randomBeyondBox(r) {
  const u = (lo, hi) => lo + (hi - lo) * r.uniform();
  const pick = (n) => Math.floor(r.uniform() * n);
  const p = { jHat: u(0.5, 2), bHat: u(0, 0.5) };
  [() => { p.rJ = u(0, 0.4); }, () => { p.pctJ = u(0, 40); }, () => { p.jMin = p.jHat * u(0.6, 1); p.jMax = p.jHat * u(1, 1.4); }][pick(3)]();
  [() => { p.rB = p.bHat * r.uniform(); }, () => { p.pctB = u(0, 100); }, () => { p.bMin = p.bHat * r.uniform(); p.bMax = p.bHat + u(0, 0.3); }][pick(3)]();
  if (pick(2)) p.dMax = u(0, 0.3); else { p.dMin = u(-0.3, 0.1); p.dMax = p.dMin + u(0, 0.4); }
  p.vErr = pick(4) ? u(0, 0.3) : 0;
  p[pick(2) ? 'v' : 'vMeasured'] = pick(5) ? u(-1.5, 1.5) * (pick(2) ? p.vErr : 1) : 0;
  if (pick(3)) { p.fcMin = u(0, 0.3); p.fcMax = p.fcMin + u(0, 0.3); }
  if (pick(2)) p.fcHat = u(0, 0.5);
  p[pick(4) ? 'aDes' : 'torque'] = u(-1, 1);
  if (pick(10) === 0) p.fcMin = -p.fcMin || -1; // a bad input now and then
  return p;
}

test('random beyond-box cases: the WebAssembly core agrees with the native CLI bit for bit', { skip }, () => {
  const r = generator(20261225);
  const cases = [...fixture.cases.map((c) => c.params), ...fixture.errors.map((c) => c.params),
    ...Array.from({ length: 1500 }, () => randomBeyondBox(r))];
  const lines = cases.flatMap((c) => [JSON.stringify(c), JSON.stringify({ ...c, certified: true })]);
  const out = execFileSync(cli, ['--batch'], { input: lines.join('\n') + '\n', encoding: 'utf8', maxBuffer: 1 << 26 }).trimEnd().split('\n');
  assert.equal(out.length, lines.length);
  const mismatches = [];
  let errors = 0;
  lines.forEach((line, i) => {
    const native = JSON.parse(out[i]);
    let wasm;
    try {
      wasm = core.bounds(JSON.parse(line));
    } catch (error) {
      if (!(error instanceof AccelInputError)) throw error;
      wasm = { error: error.message, keys: [...error.keys] };
      errors += 1;
    }
    const keys = Object.keys(native);
    if (keys.join() !== Object.keys(wasm).join() || !keys.every((k) => same(native[k], wasm[k]))) mismatches.push({ line, native: out[i], wasm });
  });
  assert.deepEqual(mismatches.slice(0, 3), []);
  assert.ok(errors > 100 && errors < lines.length / 3, `${errors} errors`);
});

test('the beyond-box binding leaks nothing: handles and malloc bytes stay as they were', () => {
  const { params } = fixture.cases[0];
  const { aDes, ...box } = params;
  const warm = () => {
    core.bounds(params);
    core.bounds({ ...params, certified: true });
    core.sweep(box, { from: -1, to: 1, points: 11 });
    assert.throws(() => core.bounds({ ...params, fcMin: -1 }), AccelInputError);
  };
  warm();
  const before = core.memoryUsage();
  for (let i = 0; i < 5000; ++i) warm();
  const after = core.memoryUsage();
  assert.equal(after.valHandles, before.valHandles);
  assert.equal(after.mallocBytes, before.mallocBytes);
  assert.equal(aDes, 0.5);
});
