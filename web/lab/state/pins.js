// Pinned bands: up to three cases kept on the plot as outlines while the
// student changes the lab, to compare by eye and by number. A pin is a case,
// the lesson's seven parameters; each redraw the core sweeps it over the
// current axis and range and bounds it at the current state, so a pin
// follows the axis and the sweep but not the other controls. In a link a pin
// is its case as presets.js describes it: the preset it starts from, then
// each parameter that differs, "negative-acceleration~rJ_0.4"; pins are
// separated by commas.
import { AccelInputError } from '../../api/index.mjs';
import { describeCase, findPreset, presetParameters, presetSlug, PRESETS } from './presets.js';
import { INITIAL_STATE, PARAMETER_KEYS, pick } from './quantities.js';
import { DECIMAL } from './typed-numbers.js';

export const MAX_PINS = 3;

export const pinOf = (state) => Object.freeze(pick(state, PARAMETER_KEYS));

// "negative-acceleration~rJ_0.4", or "default-example".
export function pinText(pin) {
  const { preset, changes } = describeCase({ ...INITIAL_STATE, ...pin });
  return [presetSlug(preset ?? PRESETS[0]), ...changes.map(([key, value]) => `${key}_${value}`)].join('~');
}

// The case in words, for the plot's label and the readouts: "Negative acceleration, rJ = 0.4";
// nameOf names the preset (in the lab's language).
export function pinLabel(pin, nameOf = (preset) => preset.name) {
  const { preset, changes } = describeCase({ ...INITIAL_STATE, ...pin });
  return [nameOf(preset ?? PRESETS[0]), ...changes.map(([key, value]) => `${key} = ${value}`)].join(', ');
}

// One pin from its link text, or what is wrong with it: the reason and the
// piece of text (which the link's note quotes).
export function readPin(text) {
  const [start, ...changes] = text.split('~');
  const preset = findPreset(start);
  if (!preset) return { reason: 'unknown preset in pin', piece: start };
  const pin = pick({ ...INITIAL_STATE, ...presetParameters(preset) }, PARAMETER_KEYS);
  for (const change of changes) {
    const [key, value, ...rest] = change.split('_');
    if (!PARAMETER_KEYS.includes(key) || rest.length || !DECIMAL.test(value ?? '') || !Number.isFinite(Number(value))) {
      return { reason: 'pin change is not parameter_number:', piece: change };
    }
    pin[key] = Number(value);
  }
  return { pin: Object.freeze(pin) };
}

// Each pin's band on the current axis and range (its own kinks included),
// its values at the sweep's points (for the CSV's columns) and its interval
// at the current state, all from the core: plain bands, outlines to compare
// by eye. undefined entries where the core refuses a pinned case (a pin is
// kept as given, even if it breaks a rule).
export function pinnedBands(core, state, sweep, range) {
  const key = sweep.axis.key;
  return state.pin.map((pin) => {
    const at = { ...pin, [key]: state[key] };
    try {
      const band = core.sweep(pin, range);
      const points = key === 'v' ? { v: sweep.x, aDes: sweep.x.map(() => pin.aDes) } : { v: sweep.x.map(() => pin.v), aDes: sweep.x };
      const columns = core.trajectory(pin, points);
      return { pin, label: pinLabel(pin), x: band[key], lo: band.lo, hi: band.hi, columns, now: core.bounds(at).acceleration };
    } catch (error) {
      if (!(error instanceof AccelInputError)) throw error;
      return { pin, label: pinLabel(pin), error: error.message };
    }
  });
}
