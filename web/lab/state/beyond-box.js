// Beyond the box in the lab's state (docs/beyond-box.md): friction, its
// compensation and the speed's measurement error, what v means (the true or
// the measured speed), and how each range is entered (MATLAB's ureal views:
// ± half-width, range, percentage). While all of it is at its default the
// lab asks the core exactly what it asked before (evaluate.js).
import { INITIAL_STATE } from './quantities.js';

export const RANGE_FORMS = Object.freeze(['pm', 'range', 'pct']);
export const DISTURBANCE_FORMS = Object.freeze(['pm', 'range']);
export const SPEED_FRAMES = Object.freeze(['v', 'measured']);
// The choices, each with its values (option-schema.js).
export const BEYOND_CHOICES = Object.freeze({ jForm: RANGE_FORMS, bForm: RANGE_FORMS, dForm: DISTURBANCE_FORMS, vFrame: SPEED_FRAMES });

// Each range's nominal, and its keys in each form.
const RANGES = {
  jForm: { hat: 'jHat', pm: ['rJ'], pct: ['pctJ'], range: ['jMin', 'jMax'] },
  bForm: { hat: 'bHat', pm: ['rB'], pct: ['pctB'], range: ['bMin', 'bMax'] },
  dForm: { hat: null, pm: ['dMax'], range: ['dMin', 'dMax'] },
};
const LEVELS = ['fcMin', 'fcMax', 'fcHat', 'vErr'];

// Whether the state leaves the seed's box.
export const beyondActive = (state) => LEVELS.some((key) => state[key] !== 0)
  || Object.keys(BEYOND_CHOICES).some((key) => state[key] !== INITIAL_STATE[key]);

// The core's parameters for the state: each range in its form, v as the true
// or the measured speed, and the levels (given always, so the core answers
// the beyond-box bound).
export function beyondParameters(state) {
  const params = { jHat: state.jHat, bHat: state.bHat };
  for (const [form, keys] of Object.entries(RANGES)) for (const key of keys[state[form]]) params[key] = state[key];
  params[state.vFrame === 'measured' ? 'vMeasured' : 'v'] = state.v;
  for (const key of [...LEVELS, 'aDes']) params[key] = state[key];
  return params;
}

// The core names v's value vMeasured when it is the measured speed; the lab's control is v.
export const BEYOND_KEY_NAMES = Object.freeze({ vMeasured: 'v' });

// Which controls a form shows: a range's keys of the other forms are hidden
// (dMax stays: it is D, or the upper end d_max with dMin).
export function shownInForm(key, state) {
  for (const [form, keys] of Object.entries(RANGES)) {
    const forms = Object.keys(keys).filter((name) => name !== 'hat');
    const owner = forms.find((name) => keys[name].includes(key));
    if (owner) return keys[state[form]].includes(key);
  }
  return true;
}

// Twelve significant digits: a converted value reads as typed (0.8, not 0.7999999999999999).
const readable = (x) => Number(x.toPrecision(12));

// The range [lo, hi] a form's values give.
function rangeIn(state, form) {
  const { hat, pm, pct, range } = RANGES[form];
  const centre = hat ? state[hat] : 0;
  if (state[form] === 'range') return range.map((key) => state[key]);
  const half = state[form] === 'pct' ? state[hat] * state[pct[0]] / 100 : state[pm[0]];
  return [centre - half, centre + half];
}

// A switch of form keeps the range: the new form's values are set from the
// old form's, so the three views stay in sync. A ± or % view of an
// off-centre range is the smallest symmetric one that holds it.
export function withRangeForms(state, patch) {
  const out = { ...patch };
  for (const form of Object.keys(RANGES)) {
    const to = patch[form];
    if (to === undefined || to === state[form]) continue;
    const [lo, hi] = rangeIn(state, form);
    const { hat, pm, pct, range } = RANGES[form];
    if (!Number.isFinite(lo) || !Number.isFinite(hi)) continue;
    const centre = hat ? state[hat] : 0;
    const half = Math.max(centre - lo, hi - centre);
    if (to === 'range') [out[range[0]], out[range[1]]] = [readable(lo), readable(hi)];
    if (to === 'pm') out[pm[0]] = readable(half);
    if (to === 'pct') out[pct[0]] = readable(100 * half / state[hat]);
  }
  return out;
}
