// The case in words, for whatever leaves the page without its controls: the
// plot's caption (also read when printing or embedded with no controls), the
// PNG's subtitle and the names of downloaded files. Values are the state's,
// as entered: the page computes nothing of the bound itself.
import { describeCase, presetSlug } from '../state/presets.js';
import { FLAG_KEYS, UNIT_TEXT } from '../state/quantities.js';

// "Ĵ = 1 ± 0.2 kg·m², B̂ = 0.2 ± 0.1 N·m·s/rad, |d| ≤ 0.2 N·m, v = 1 rad/s"
export function caseSentence(state) {
  return [
    `Ĵ = ${state.jHat} ± ${state.rJ} ${UNIT_TEXT.inertia}`,
    `B̂ = ${state.bHat} ± ${state.rB} ${UNIT_TEXT.damping}`,
    `|d| ≤ ${state.dMax} ${UNIT_TEXT.torque}`,
    `v = ${state.v} ${UNIT_TEXT.velocity}`,
  ].join(', ');
}

// "accel-band_negative-acceleration_sJ=-1_certified": the preset, then what
// differs from it, then the switches that are on, so two downloads of
// different cases, or of one case plain and certified, never share a name.
export function caseFileStem(state) {
  const { preset, changes } = describeCase(state);
  const start = preset ? presetSlug(preset) : changes.length === 0 && 'default-example';
  return ['accel-band', start, ...changes.map(([key, value]) => `${key}=${value}`), ...FLAG_KEYS.filter((key) => state[key])]
    .filter(Boolean).join('_');
}
