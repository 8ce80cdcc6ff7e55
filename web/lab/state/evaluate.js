// Asks the core everything the page shows for one state, and turns each
// rejected input into a message addressed to the controls it names. In
// certified mode the band and the bounds are the core's certified ones and
// are printed outward; the selected model stays plain, since one model's
// acceleration is a value, not a bound.
import { AccelInputError } from '../../api/index.mjs';
import { NEAREST, outward } from '../views/format.js';
import { modelOf } from './actual-model.js';
import { shownParts } from './hidden-parts.js';
import { ACTUAL_KEYS, NUMBER_KEYS, PARAMETER_KEYS, POSITION_KEYS, SWEEP_POINTS, pick } from './quantities.js';

// The core's messages use the lesson's symbols ("J_min = Jhat - rJ must be
// > 0, got 0"); these are the symbols that name a control.
const SYMBOL_KEYS = {
  Jhat: 'jHat', Bhat: 'bHat', rJ: 'rJ', rB: 'rB', D: 'dMax', v: 'v', a_des: 'aDes',
  sJ: 'sJ', sB: 'sB', sD: 'sD', 'sweep from': 'aFrom', 'sweep to': 'aTo',
  'actual J': 'actualJ', 'actual B': 'actualB', 'actual d': 'actualD',
};
const SYMBOL_PATTERN = /sweep from|sweep to|actual [JBd]\b|[A-Za-z_]+/g;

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

// The page's certified mode answers for the numbers as typed, so each
// parameter goes to the core as decimal text, which it reads as that exact
// real (the text "0.2" is the real 0.2, which no double equals). String(x) is
// the shortest decimal that rounds to x, and a decimal of up to 15
// significant digits (in the normal range of doubles) survives the trip
// through a double, so for any such entry it is the typed number itself
// (written "0.2" for a typed "0.20"). A longer entry was already rounded to a
// double when the number box or the link was read; its shortest text is what
// the lab holds, and what its link says.
function certifiedParameters(params) {
  const texts = Object.fromEntries(Object.entries(params).map(([key, value]) => [key, String(value)]));
  return { ...texts, certified: true };
}

// Each stage needs the previous one: no selected model without a valid box,
// and the band is drawn without the model's line if the core rejects the
// model (a position out of [-1, 1], an explicit J <= 0) or its acceleration.
// The model's components given explicitly replace the position's
// (actual-model.js); the core says whether the model lies inside the box.
// round is how the result's ends are printed (format.js); shown says which
// parts the views may render (hidden-parts.js). This is the one call per
// redraw: every view, export and announcement reads its result, so the
// certified sweep (milliseconds, the costliest call) is made once.
export function evaluate(core, state) {
  const { certified } = state;
  const mode = { certified, round: certified ? outward(core) : NEAREST, shown: shownParts(state.hide) };
  // An explicit value may be absent (null), but not half typed.
  const empty = [
    ...NUMBER_KEYS.filter((key) => !Number.isFinite(state[key])),
    ...ACTUAL_KEYS.filter((key) => Number.isNaN(state[key])),
  ];
  const errors = empty.map((key) => ({ message: 'Enter a number.', keys: [key] }));
  if (errors.length > 0) return { ...mode, errors };

  const params = pick(state, PARAMETER_KEYS);
  const asked = certified ? certifiedParameters(params) : params;
  const bounds = attempt(errors, () => core.bounds(asked));
  if (!bounds) return { ...mode, errors };
  const atPosition = attempt(errors, () => core.selectedModel(params, pick(state, POSITION_KEYS)));
  const model = atPosition && modelOf(atPosition, state);
  const actual = model && attempt(errors, () => core.actual(params, model));
  const range = { from: state.aFrom, to: state.aTo, points: SWEEP_POINTS };
  const sweep = attempt(errors, () => core.sweep(asked, actual ? { ...range, model } : range));
  return { ...mode, bounds, model, actual, sweep, errors };
}
