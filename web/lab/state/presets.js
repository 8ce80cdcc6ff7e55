// The named setups: the lesson's presets (parameter changes from the default
// example) and the named positions of the selected actual model in the box.
import { hasExplicit } from './actual-model.js';
import { ACTUAL_KEYS, INITIAL_STATE, NUMBER_KEYS, PARAMETER_KEYS, POSITION_KEYS, pick } from './quantities.js';

export const PRESETS = [
  { name: 'Default example', set: {} },
  { name: 'Negative acceleration', set: { aDes: -1 } },
  { name: 'Zero acceleration command', set: { aDes: 0 } },
  { name: 'Inertia uncertainty only', set: { rB: 0, dMax: 0 } },
  { name: 'Exact nominal model', set: { rJ: 0, rB: 0, dMax: 0 } },
  // A named view: only damping is uncertain, and the plot sweeps v, where
  // the band closes at v = 0.
  { name: 'Damping error vanishes at rest', set: { rJ: 0, dMax: 0, sweep: 'v' } },
];

// -1 is the lower end of a range, +1 the upper; the seed's interior example
// J = 1.1, B = 0.25, d = -0.1 sits at (0.5, 0.5, -0.5) of the default box.
export const POSITIONS = [
  { name: 'Interior example', at: { sJ: 0.5, sB: 0.5, sD: -0.5 } },
  { name: 'Upper-parameter example', at: { sJ: 1, sB: 1, sD: -1 } },
  { name: 'Lower-parameter example', at: { sJ: -1, sB: -1, sD: 1 } },
  { name: 'Nominal model', at: { sJ: 0, sB: 0, sD: 0 } },
];

// A preset fixes the model and the command; the selected position and the
// sweep's ranges stay as the student left them (a named view also sets the axis).
export function presetParameters(preset) {
  return { ...pick(INITIAL_STATE, PARAMETER_KEYS), ...preset.set };
}

// A number typed as a text that says more than it (state.typed) is not the preset's.
const sameValues = (state, values) => Object.entries(values)
  .every(([key, value]) => state[key] === value && state.typed?.[key] === undefined);

export function matchingPreset(state) {
  return PRESETS.find((preset) => sameValues(state, presetParameters(preset)));
}

// None while a component is given explicitly: the model is then not the one at a position.
export function matchingPosition(state) {
  if (hasExplicit(state)) return undefined;
  return POSITIONS.find((position) => sameValues(pick(state, POSITION_KEYS), position.at));
}

// URLs name presets loosely: "Negative acceleration", "negative-acceleration".
const slug = (text) => text.trim().toLowerCase().replace(/[^a-z0-9]+/g, '-');
export const presetSlug = (preset) => slug(preset.name);

export function findPreset(text) {
  return PRESETS.find((preset) => presetSlug(preset) === slug(text));
}

// The shortest description of a state: the preset its parameters match (none
// for the default example, which is where every state starts) and the values
// that differ from what that preset gives. Links and file names are written
// from it, so a link says "negative-acceleration" rather than "aDes=-1".
export function describeCase(state) {
  const matching = matchingPreset(state);
  const preset = matching === PRESETS[0] ? undefined : matching;
  const start = preset ? { ...INITIAL_STATE, ...presetParameters(preset) } : INITIAL_STATE;
  const changes = [...NUMBER_KEYS, ...ACTUAL_KEYS]
    .filter((key) => Number.isFinite(state[key]) && (state[key] !== start[key] || state.typed?.[key] !== undefined))
    .map((key) => [key, state[key]]);
  return { preset, changes };
}
