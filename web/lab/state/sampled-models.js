// The sampled models under the band: one core call draws them (its seeded
// generator, so a link shows the same models everywhere) and evaluates each
// at the sweep's two ends and at the current request. Under the nominal
// command a model's acceleration is linear in the swept quantity,
// a = (Ĵ a_des + (B̂ − B) v + d)/J, so the segment between its two end values
// is its whole line: 10,000 lines cost 30,000 numbers, not 2 million. The
// models are values, not bounds: they can only show the band from inside.
import { pick } from './quantities.js';

export const MAX_SAMPLES = 10_000;
// "Add 100 more": the sample grows by this many; the core's stream keeps the first ones.
export const MORE_SAMPLES = 100;

// { count, distribution, seed, from, to, atFrom, atTo, atRequest, range, band, coverage }:
// each model's acceleration at the sweep's start and end and at the request
// (Float64Arrays), the range the models reach there, the band there and the
// share of its width they cover (the core's). undefined without samples.
export function sampledModels(core, params, state) {
  const count = state.samples;
  if (count === 0) return undefined;
  const spec = pick(state, ['samples', 'sampleSeed', 'sampleDist']);
  const { v, aDes, aFrom, aTo } = state;
  const result = core.sampleModels(params, spec, { v: [v, v, v], aDes: [aFrom, aTo, aDes] });
  const at = (state) => result.acceleration.subarray(state * count, (state + 1) * count);
  return {
    count,
    distribution: state.sampleDist,
    seed: state.sampleSeed,
    from: aFrom,
    to: aTo,
    atFrom: at(0),
    atTo: at(1),
    atRequest: at(2),
    range: [result.sampledLo[2], result.sampledHi[2]],
    band: [result.bandLo[2], result.bandHi[2]],
    coverage: result.coverage[2],
  };
}
