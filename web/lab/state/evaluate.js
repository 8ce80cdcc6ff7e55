// Asks the core everything the page shows for one state, and turns each
// rejected input into a message addressed to the controls of the keys it
// carries. In certified mode the band and the bounds are the core's certified
// ones and are printed outward; the selected model stays plain, since one
// model's acceleration is a value, not a bound.
import { translator } from './i18n.js';
import { AccelInputError } from '../../api/index.mjs';
import { NEAREST, outward } from '../views/format.js';
import { modelOf } from './actual-model.js';
import { BEYOND_KEY_NAMES, beyondActive, beyondParameters } from './beyond-box.js';
import { shownParts } from './hidden-parts.js';
import { ACTUAL_KEYS, NUMBER_KEYS, PARAMETER_KEYS, POSITION_KEYS, SWEEP_POINTS, pick } from './quantities.js';
import { pinnedBands } from './pins.js';
import { sampledModels } from './sampled-models.js';
import { sweepRange, withAxis } from './sweep-axis.js';
import { roundsToZero } from './typed-numbers.js';

// An error's keys are those of the argument it concerns; the sweep's range
// keys are those of the swept axis (aFrom and aTo, or vFrom and vTo:
// sweep-axis.js), the model's those of the explicit actual model. Every
// other key is the state's own.
const MODEL_KEYS = { j: 'actualJ', b: 'actualB', d: 'actualD' };

// Runs one core call; a rejected input becomes an entry in errors, anything
// else is a bug and propagates. A rule about the model as a whole (its
// acceleration out of range) names no key; it concerns the components given
// explicitly (orKeys), the only ones that can break it.
function attempt(errors, call, keyNames = {}, orKeys = []) {
  try {
    return call();
  } catch (error) {
    if (!(error instanceof AccelInputError)) throw error;
    const keys = error.keys.length > 0 ? error.keys.map((key) => keyNames[key] ?? key) : orKeys;
    errors.push({ message: error.lessonMessage, keys });
    return undefined;
  }
}

// The page's certified mode answers for the numbers as typed, so each
// parameter goes to the core as decimal text, which it reads as that exact
// real (the text "0.2" is the real 0.2, which no double equals): the text it
// was typed as where that says more than its double (typed-numbers.js), and
// otherwise the shortest decimal that rounds to the double, which is the
// typed number itself (written "0.2" for a typed "0.20").
function certifiedParameters(params, typed) {
  const texts = Object.fromEntries(Object.entries(params).map(([key, value]) => [key, typed[key] ?? String(value)]));
  return { ...texts, certified: true };
}

// Numbers a box or a link gave that the state holds as their doubles: a
// nonzero one that reads as 0 would silently drop out. Certified mode reads
// the model's numbers as typed instead; the position and the sweep stay doubles.
function roundedToZero(state, t) {
  const asDoubles = NUMBER_KEYS.filter((key) => !(state.certified && PARAMETER_KEYS.includes(key)));
  return asDoubles.filter((key) => state.typed[key] !== undefined && roundsToZero(state.typed[key], state[key]))
    .map((key) => ({
      message: t(PARAMETER_KEYS.includes(key) ? 'error.roundsToZeroCertified' : 'error.roundsToZero', { text: state.typed[key] }),
      keys: [key],
    }));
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
  const t = translator(state.lang);
  const mode = { certified, round: certified ? outward(core, t) : NEAREST, shown: shownParts(state.hide), lang: state.lang };
  // An explicit value may be absent (null), but not half typed.
  const empty = [
    ...NUMBER_KEYS.filter((key) => !Number.isFinite(state[key])),
    ...ACTUAL_KEYS.filter((key) => Number.isNaN(state[key])),
  ];
  const errors = empty.map((key) => ({ message: t('error.enterNumber'), keys: [key] }));
  errors.push(...roundedToZero(state, t));
  if (errors.length > 0) return { ...mode, errors };

  if (beyondActive(state)) return evaluateBeyond(core, state, mode, t);
  const params = pick(state, PARAMETER_KEYS);
  const asked = certified ? certifiedParameters(params, state.typed) : params;
  const bounds = attempt(errors, () => core.bounds(asked));
  if (!bounds) return { ...mode, errors };
  const atPosition = attempt(errors, () => core.selectedModel(params, pick(state, POSITION_KEYS)));
  const model = atPosition && modelOf(atPosition, state);
  const explicit = ACTUAL_KEYS.filter((key) => state[key] !== null);
  const actual = model && attempt(errors, () => core.actual(params, model), MODEL_KEYS, explicit);
  const { range, keys: rangeKeys } = sweepRange(state, SWEEP_POINTS);
  const sweep = withAxis(attempt(errors, () => core.sweep(asked, actual ? { ...range, model } : range), rangeKeys), state);
  // The samples would show where a hidden band lies: they are drawn with it.
  const samples = sweep && mode.shown.band ? attempt(errors, () => sampledModels(core, params, state)) : undefined;
  // Pins are bands too: held back with the band.
  const pins = sweep && mode.shown.band ? pinnedBands(core, state, sweep, range) : [];
  // The parameters certified mode read as typed rather than as their doubles, for the note that says so.
  const asTyped = certified ? PARAMETER_KEYS.filter((key) => state.typed[key] !== undefined)
    .map((key) => ({ key, text: state.typed[key], value: state[key] })) : [];
  return { ...mode, bounds, model, actual, sweep, samples, pins, errors, asTyped };
}

// Beyond the box (beyond-box.js): the core's beyond-box bound and its sweep
// over a_des, each point's pieces with it. The selected, sampled and pinned
// models are of the seed's box, so they are not drawn here.
function evaluateBeyond(core, state, mode, t) {
  const errors = [];
  const params = beyondParameters(state);
  const typed = mode.certified ? pick(state.typed, Object.keys(params).filter((key) => state.typed[key] !== undefined)) : {};
  if (state.vFrame === 'measured' && typed.v !== undefined) typed.vMeasured = typed.v;
  const asked = mode.certified ? certifiedParameters(params, typed) : params;
  const shown = { ...mode.shown, candidates: false, selected: false };
  const beyond = { ...mode, shown, beyond: true, errors, pins: [], asTyped: [] };
  const answer = attempt(errors, () => core.bounds(asked), BEYOND_KEY_NAMES);
  if (!answer) return beyond;
  const bounds = mode.certified ? { ...answer, ends: certifiedEnds(answer) } : answer;
  if (state.sweep !== 'aDes') {
    errors.push({ message: t('beyond.sweepOverV'), keys: ['sweep'] });
    return { ...beyond, bounds };
  }
  const { range, keys } = sweepRange(state, SWEEP_POINTS);
  const box = { ...asked };
  delete box.aDes;
  const swept = attempt(errors, () => core.sweep(box, range), { ...BEYOND_KEY_NAMES, ...keys });
  const sweep = withAxis(swept && { ...swept, nominal: swept.aDes }, state);
  return { ...beyond, bounds, sweep };
}

// Each certified end's enclosure, as the readouts read it. The beyond-box
// bound encloses each end from outside only (for the typed decimals its ends
// are over their intervals), so an end is known to lie within the hull and no
// digits are claimed: the readouts show the outward interval, and the worst
// error as "at most".
function certifiedEnds({ acceleration, worstError }) {
  const ends = { acceleration: [acceleration, acceleration] };
  if (worstError !== undefined) ends.worstError = [0, worstError];
  return ends;
}
