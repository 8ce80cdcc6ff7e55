// Beyond the box (docs/beyond-box.md) in the JS API: bounds and sweep take
// these calls when the caller gives one of the new keys (pctJ, pctB, fcMin,
// fcMax, fcHat, vErr, vMeasured), and only then, so today's calls keep their
// own path. The keys are the core's (beyond_box_names()); the arguments are
// read as today's are (read-arguments.mjs), and every rule is the core's.
import { AccelInputError } from './input-error.mjs';
import { createReader } from './read-arguments.mjs';

// todays: the core's key table, as the heap block lays it out.
export function createBeyondBox(module, unwrap, todays) {
  const keys = module.beyondBoxKeys();
  const added = keys.filter((key) => !todays.includes(key));
  const read = createReader(keys);
  const withCertified = { withCertified: true };
  // These calls pass their values as Embind arguments, not through the heap's
  // parameter block (heap-calls.mjs), whose slots are today's keys.
  function parameters(params) {
    const numbers = new Float64Array(keys.length);
    const { given, texts, certified } = read.parameters(params, numbers, withCertified);
    return { numbers, given, texts: texts ?? [], certified };
  }
  return Object.freeze({
    // The new keys, in the core's order.
    keys: Object.freeze(added),
    // Whether a call's parameters give a new key (own keys only, no getter read).
    applies: (params) => typeof params === 'object' && params !== null && Object.keys(params).some((key) => added.includes(key)),
    // { torque, torqueRange?, acceleration, worstError?, pieces: [[lo, hi], ...] }, certified: each a [lo, hi] and tightest.
    bounds(params) {
      const { numbers, given, texts, certified } = parameters(params);
      return unwrap(module.beyondBoxBounds(numbers, given, texts, certified));
    },
    // { aDes, lo, hi, pieces: { offsets, ends } }: point i's pieces are
    // [ends[2k], ends[2k + 1]] for k from offsets[i] up to offsets[i + 1].
    sweep(params, range, options) {
      const { numbers, given, texts, certified } = parameters(params);
      const sweep = read.sweep(range);
      if (options !== undefined) throw new AccelInputError('the beyond-box sweep takes no options (into is for today\'s band)', ['into']);
      if (sweep.over !== 'aDes') throw new AccelInputError("the beyond-box sweep is over aDes only, got over 'v'", ['over']);
      if (sweep.model !== undefined) throw new AccelInputError('the beyond-box sweep draws no selected model', ['model']);
      return unwrap(module.beyondBoxSweep(numbers, given, texts, certified, sweep.range));
    },
  });
}
