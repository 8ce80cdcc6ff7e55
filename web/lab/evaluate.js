// Asks the core everything the page shows for one state, and turns each
// rejected input into a message addressed to the controls it names.
import { AccelInputError } from '../api/index.mjs';
import { NUMBER_KEYS, PARAMETER_KEYS, POSITION_KEYS, SWEEP_POINTS, pick } from './quantities.js';

// The core's messages use the lesson's symbols ("J_min = Jhat - rJ must be
// > 0, got 0"); these are the symbols that name a control.
const SYMBOL_KEYS = {
  Jhat: 'jHat', Bhat: 'bHat', rJ: 'rJ', rB: 'rB', D: 'dMax', v: 'v', a_des: 'aDes',
  sJ: 'sJ', sB: 'sB', sD: 'sD', 'sweep from': 'aFrom', 'sweep to': 'aTo',
};
const SYMBOL_PATTERN = /sweep from|sweep to|[A-Za-z_]+/g;

function keysNamedIn(message) {
  const keys = (message.match(SYMBOL_PATTERN) ?? []).map((word) => SYMBOL_KEYS[word]).filter(Boolean);
  return [...new Set(keys)];
}

// Runs one core call; a rejected input becomes an entry in errors, anything
// else is a bug and propagates.
function attempt(errors, call) {
  try {
    return call();
  } catch (error) {
    if (!(error instanceof AccelInputError)) throw error;
    errors.push({ message: error.message, keys: keysNamedIn(error.message) });
    return undefined;
  }
}

// Each stage needs the previous one: no selected model without a valid box,
// and the band is drawn without the model if only the position is invalid.
export function evaluate(core, state) {
  const errors = NUMBER_KEYS.filter((key) => !Number.isFinite(state[key])).map((key) => ({
    message: 'Enter a number.',
    keys: [key],
  }));
  if (errors.length > 0) return { errors };

  const params = pick(state, PARAMETER_KEYS);
  const bounds = attempt(errors, () => core.bounds(params));
  if (!bounds) return { errors };
  const model = attempt(errors, () => core.selectedModel(params, pick(state, POSITION_KEYS)));
  const actual = model && attempt(errors, () => core.actual(params, model));
  const range = { from: state.aFrom, to: state.aTo, points: SWEEP_POINTS };
  const sweep = attempt(errors, () => core.sweep(params, model ? { ...range, model } : range));
  return { bounds, model, actual, sweep, errors };
}
