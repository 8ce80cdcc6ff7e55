// The sampled models under the band: one core call draws them (its seeded
// generator, so a link shows the same models everywhere) and evaluates each
// at the sweep's two ends and at the current state. Under the nominal
// command a model's acceleration is linear in a_des and in v,
// a = (Ĵ a_des + (B̂ − B) v + d)/J, so the segment between its two end values
// is its whole line, whichever the plot sweeps: 10,000 lines cost 30,000
// numbers, not 2 million. The models are values, not bounds: they can only
// show the band from inside.
import { pick } from './quantities.js';
import { sweepRange } from './sweep-axis.js';

export const MAX_SAMPLES = 10_000;
// "Add 100 more": the sample grows by this many; the core's stream keeps the first ones.
export const MORE_SAMPLES = 100;

// { count, distribution, seed, from, to, at, atFrom, atTo, atRequest, range, band, coverage }:
// each model's acceleration at the sweep's start and end and at the current
// state (Float64Arrays; at is that state on the swept axis), the range the
// models reach there, the band there and the share of its width they cover
// (the core's). undefined without samples.
export function sampledModels(core, params, state) {
  const count = state.samples;
  if (count === 0) return undefined;
  const spec = pick(state, ['samples', 'sampleSeed', 'sampleDist']);
  const { v, aDes } = state;
  const { range: { from, to, over } } = sweepRange(state, 0);
  const states = over === 'v' ? { v: [from, to, v], aDes: [aDes, aDes, aDes] } : { v: [v, v, v], aDes: [from, to, aDes] };
  const result = core.sampleModels(params, spec, states);
  const at = (state) => result.acceleration.subarray(state * count, (state + 1) * count);
  return {
    count,
    distribution: state.sampleDist,
    seed: state.sampleSeed,
    from,
    to,
    at: over === 'v' ? v : aDes,
    atFrom: at(0),
    atTo: at(1),
    atRequest: at(2),
    range: [result.sampledLo[2], result.sampledHi[2]],
    band: [result.bandLo[2], result.bandHi[2]],
    coverage: result.coverage[2],
  };
}
