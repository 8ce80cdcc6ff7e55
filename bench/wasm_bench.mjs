// The JS API in Node, its WebAssembly built without and with SIMD, against a
// plain-JavaScript loop of the same formula over the same Float64Arrays:
// sweep() at the page's 201 points and at 10^4, trajectory() at 10^4 to 10^6
// samples. Before timing, it checks that every contender returns the same
// numbers. Prints a table and writes build/bench/wasm.json.
import { mkdir, readFile, writeFile } from 'node:fs/promises';

import ia from 'interval-arithmetic';

import { loadCore } from '../web/api/index.mjs';
import { table, ns, percent } from './table.mjs';
import { measure } from './timing.mjs';

const root = new URL('../', import.meta.url);
const output = new URL('build/bench/wasm.json', root);

// As in core_bench.cpp: the lesson's box at v = 1, swept over a range that
// holds no kink (they are at a_des = -0.3 and +0.3).
const box = { jHat: 1, bHat: 0.2, rJ: 0.2, rB: 0.1, dMax: 0.2 };
const velocity = 1;
const from = 0.5;
const to = 2.5;

// The deliberate copy of the formula: the baseline, written as one would from
// the lesson in plain JavaScript, with all four quotients and no validation,
// in the lesson's error form as core_bench.cpp's hand loop: N = Jhat a_des +
// (Bhat - B) v + d, with Bhat - B in [-rB, rB], at its least and greatest.
function resolvedBox({ jHat, bHat, rJ, rB, dMax }) {
  return { jHat, bHat, rJ, rB, jMin: jHat - rJ, jMax: jHat + rJ, dMax };
}

// Writes a_min and a_max at request a and velocity v to lo[i] and hi[i]
// (V8 inlines it; no array a sample); with torque (a trajectory), also the
// torque to torque[i], and returns the worst error.
function boundAt(b, v, a, lo, hi, i, torque) {
  const wLo = -b.rB * v;
  const wHi = b.rB * v;
  const rMin = Math.min(wLo, wHi) - b.dMax;
  const rMax = Math.max(wLo, wHi) + b.dMax;
  const nMin = b.jHat * a + rMin;
  const nMax = b.jHat * a + rMax;
  const q0 = nMin / b.jMin, q1 = nMin / b.jMax, q2 = nMax / b.jMin, q3 = nMax / b.jMax;
  lo[i] = Math.min(q0, q1, q2, q3);
  hi[i] = Math.max(q0, q1, q2, q3);
  if (torque === undefined) return 0;
  torque[i] = b.jHat * a + b.bHat * v;
  // (Jhat - J) a_des + (Bhat - B) v + d over the J each end takes, by the sign of its N.
  const below = ((nMin >= 0 ? -b.rJ : b.rJ) * a + rMin) / (nMin >= 0 ? b.jMax : b.jMin);
  const above = ((nMax >= 0 ? b.rJ : -b.rJ) * a + rMax) / (nMax >= 0 ? b.jMin : b.jMax);
  return Math.max(Math.abs(below), Math.abs(above));
}

function plainSweep(params, v, points) {
  const b = resolvedBox(params);
  const aDes = new Float64Array(points);
  const lo = new Float64Array(points);
  const hi = new Float64Array(points);
  // The core's requests (request_grid.hpp): for these ends the numerator is
  // exact, so one division rounds the request correctly.
  for (let i = 0; i < points; ++i) {
    aDes[i] = (from * (points - 1 - i) + to * i) / (points - 1);
    boundAt(b, v, aDes[i], lo, hi, i);
  }
  return { aDes, lo, hi };
}

function plainTrajectory(params, { v, aDes }) {
  const b = resolvedBox(params);
  const n = v.length;
  const torque = new Float64Array(n);
  const lo = new Float64Array(n);
  const hi = new Float64Array(n);
  const worstError = new Float64Array(n);
  for (let i = 0; i < n; ++i) worstError[i] = boundAt(b, v[i], aDes[i], lo, hi, i, torque);
  return { torque, lo, hi, worstError };
}

// As in core_bench.cpp: five periods of v = 2 sin(w t) with its acceleration.
function trajectorySamples(n) {
  const phase = (i) => (10 * Math.PI * i) / n;
  return {
    v: Float64Array.from({ length: n }, (_, i) => 2 * Math.sin(phase(i))),
    aDes: Float64Array.from({ length: n }, (_, i) => 2 * Math.cos(phase(i))),
  };
}

// === rather than Object.is: Math.min and std::min may pick different signed zeros.
function assertSame(name, got, expected) {
  for (const key of Object.keys(expected)) {
    const same = got[key].length === expected[key].length &&
      got[key].every((x, i) => x === expected[key][i]);
    if (!same) throw new Error(`wasm_bench: ${name} ${key} differs from the plain-JS loop`);
  }
}

const simdWasm = await readFile(new URL('build/wasm-simd/accel_core.wasm', root));
const cores = { wasm: await loadCore(), 'wasm-simd': await loadCore({ wasmBinary: simdWasm }) };
const sweepParams = { ...box, v: velocity };
const sweepOf = (core, points) => core.sweep(sweepParams, { from, to, points });

const check = trajectorySamples(10_000);
for (const [name, core] of Object.entries(cores)) {
  const { aDes, lo, hi } = sweepOf(core, 10_000);
  assertSame(`${name} sweep`, { aDes, lo, hi }, plainSweep(box, velocity, 10_000));
  assertSame(`${name} trajectory`, core.trajectory(box, check), plainTrajectory(box, check));
}

// The peer for certified bounds: the lesson's formula in the npm library
// interval-arithmetic (outward-rounded interval operations), whose enclosure
// is looser than ours (each operation rounded on its own, J twice).
function peerCertified({ jHat, bHat, rJ, rB, dMax, v, aDes }) {
  const J = ia.sub(new ia.Interval(jHat), new ia.Interval(-rJ, rJ));
  const B = ia.add(new ia.Interval(bHat), new ia.Interval(-rB, rB));
  const tau = ia.add(ia.mul(new ia.Interval(jHat), new ia.Interval(aDes)), ia.mul(new ia.Interval(bHat), new ia.Interval(v)));
  const N = ia.add(ia.sub(tau, ia.mul(B, new ia.Interval(v))), new ia.Interval(-dMax, dMax));
  return ia.div(N, J);
}

const figures = [];
const record = (group, variant, n, run) => figures.push({ group, variant, n, ...measure(run, n) });
const reused = (n) => ({ aDes: new Float64Array(n + 2), lo: new Float64Array(n + 2), hi: new Float64Array(n + 2) });
for (const points of [201, 10_000, 1_000_000]) {
  const into = reused(points);
  assertSame('into sweep', cores.wasm.sweep(sweepParams, { from, to, points }, { into }), plainSweep(box, velocity, points));
  record('sweep', 'js', points, () => plainSweep(box, velocity, points).hi[points - 1]);
  for (const [name, core] of Object.entries(cores)) {
    record('sweep', name, points, () => sweepOf(core, points).hi[points - 1]);
  }
  record('sweep', 'wasm-into', points, () => cores.wasm.sweep(sweepParams, { from, to, points }, { into }).hi[points - 1]);
}

// One call: plain, certified and the peer library on the lesson's case.
const lessonCase = { ...box, v: velocity, aDes: 1 };
const certifiedCase = { ...lessonCase, certified: true };
const [ours, peer] = [cores.wasm.bounds(certifiedCase).acceleration, peerCertified(lessonCase)];
if (!(peer.lo <= ours[0] && ours[1] <= peer.hi)) throw new Error('wasm_bench: the peer library encloses less');
record('bounds', 'wasm', 1, () => cores.wasm.bounds(lessonCase).acceleration[1]);
record('bounds', 'wasm-certified', 1, () => cores.wasm.bounds(certifiedCase).acceleration[1]);
record('bounds', 'interval-arithmetic', 1, () => peerCertified(lessonCase).hi);

// A million cases in one boundsMany call (v and aDes columns), as the CLI's --batch takes them.
const manySamples = trajectorySamples(1_000_000);
record('many', 'wasm', 1_000_000, () => cores.wasm.boundsMany({ ...box, ...manySamples }).hi[999_999]);
for (const n of [10_000, 100_000, 1_000_000]) {
  const samples = trajectorySamples(n);
  record('trajectory', 'js', n, () => plainTrajectory(box, samples).hi[n - 1]);
  for (const [name, core] of Object.entries(cores)) {
    record('trajectory', name, n, () => core.trajectory(box, samples).hi[n - 1]);
  }
}

// Where the WebAssembly time goes: the fixed cost of a call (at 2 points),
// and copying four arrays with slice() against allocating the three arrays
// of the plain-JS loop.
const heap = new Float64Array(10_000);
const costs = {
  sweepCallNs: measure(() => sweepOf(cores.wasm, 2).hi[1], 1).nsPerSample,
  copyOutNsPerSample: measure(() => heap.slice().length + heap.slice().length + heap.slice().length +
    heap.slice().length, heap.length).nsPerSample,
  jsAllocationNsPerSample: measure(() => new Float64Array(heap.length).length +
    new Float64Array(heap.length).length + new Float64Array(heap.length).length, heap.length).nsPerSample,
};

const jsFigure = (f) => figures.find((g) => g.group === f.group && g.n === f.n && g.variant === 'js');
console.log(`JS API in Node ${process.version}: CPU ns a sample, median of 7 (spread = (max - min) / median)\n`);
console.log(
  table(
    ['benchmark', 'n', 'variant', 'ns/sample', 'spread', 'speed vs plain JS'],
    figures.map((f) => [f.group, f.n, f.variant, ns(f.nsPerSample), percent(f.spread),
      jsFigure(f) ? `${(jsFigure(f).nsPerSample / f.nsPerSample).toFixed(2)}x` : '']),
  ),
);
console.log(`\nA sweep call at 2 points: ${ns(costs.sweepCallNs)} ns. At 10^4, copying four arrays out of ` +
  `the heap: ${ns(costs.copyOutNsPerSample)} ns a sample; allocating plain JS's three: ` +
  `${ns(costs.jsAllocationNsPerSample)} ns a sample.`);
await mkdir(new URL('.', output), { recursive: true });
await writeFile(output, `${JSON.stringify({ step: 'wasm', node: process.version, figures, costs }, null, 2)}\n`);
