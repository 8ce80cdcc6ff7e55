// The lab's options as values, for mountLab and the handle: each is checked
// by its type in the option schema (option-schema.js). A wrong option is a
// TypeError here, as a wrong parameter is in the JS API; url.js turns a
// link's text into these values and notes what it cannot use instead.
import { releasingExplicit } from './actual-model.js';
import { DEFAULT_VIEW, optionIn, optionsOfRole } from './option-schema.js';
import { findPreset, matchingPreset, presetParameters, presetSlug } from './presets.js';
import { MAX_PINS } from './pins.js';
import { INITIAL_STATE, NUMBER_KEYS, PARAMETER_KEYS, pick } from './quantities.js';
import { mergeState } from './state.js';
import { textBeyondDouble } from './typed-numbers.js';

// id prefixes every id inside the lab, so it must be a valid start of one.
// The page's own option, which a host has no use for: the texts a link typed
// the numbers as ({ aDes: '1e-400' }), so that certified mode reads them so.
export const TYPED_TEXTS = Symbol('the texts the link typed its numbers as');
const ID_PATTERN = /^[A-Za-z][\w-]{0,39}$/;

const fail = (message) => { throw new TypeError(message); };
const describe = (value) => (value === null ? 'null' : Array.isArray(value) ? 'array' : typeof value);

// A key set to undefined counts as absent, as in the JS API, so callers can
// spread optional values.
const defined = (options) => Object.entries(options).filter(([, value]) => value !== undefined);

function checkObject(value, what) {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    fail(`${what} must be an object, got ${describe(value)}`);
  }
}

// In the lab's order, whatever order it was given in, so one view always
// writes one link.
function listValue({ name, values }, value) {
  if (value === 'all') return values;
  if (value === 'none') return Object.freeze([]);
  if (!Array.isArray(value)) fail(`${name} must be 'all', 'none' or an array of names, got ${describe(value)}`);
  const unknown = value.find((item) => !values.includes(item));
  if (unknown !== undefined) fail(`unknown ${name} name ${String(unknown)}`);
  return Object.freeze(values.filter((item) => value.includes(item)));
}

// Each type's check: the value as the lab holds it, or a TypeError.
const CHECKS = {
  number: ({ name }, value) => (typeof value === 'number' ? value : fail(`${name} must be a number, got ${describe(value)}`)),
  'number or null': ({ name }, value) => (typeof value === 'number' || value === null ? value
    : fail(`${name} must be a number or null, got ${describe(value)}`)),
  boolean: ({ name }, value) => (typeof value === 'boolean' ? value : fail(`${name} must be a boolean, got ${describe(value)}`)),
  preset: (_option, value) => (value === null || (typeof value === 'string' && findPreset(value)) ? value
    : fail(`unknown preset ${String(value)}`)),
  list: listValue,
  'preset list': listValue,
  pins({ name }, value) {
    if (!Array.isArray(value) || value.length > MAX_PINS) fail(`${name} must be an array of at most ${MAX_PINS} cases, got ${describe(value)}`);
    return Object.freeze(value.map((pin) => {
      checkObject(pin, `each ${name}`);
      const unknown = Object.keys(pin).find((key) => !PARAMETER_KEYS.includes(key));
      if (unknown !== undefined) fail(`unknown ${name} key ${unknown}`);
      const bad = Object.entries(pin).find(([, number]) => typeof number !== 'number');
      if (bad) fail(`${name} ${bad[0]} must be a number, got ${describe(bad[1])}`);
      return Object.freeze({ ...pick(INITIAL_STATE, PARAMETER_KEYS), ...pin });
    }));
  },
  // null only where it is the default (theme: the page's own choice).
  choice: ({ name, values, default: initial }, value) => ((value === null && initial === null) || values.includes(value) ? value
    : fail(`${name} must be one of ${values.join(', ')}, got ${String(value)}`)),
  id: ({ name }, value) => (typeof value === 'string' && ID_PATTERN.test(value) ? value
    : fail(`${name} must be a letter followed by up to 39 letters, digits, _ or -, got ${String(value)}`)),
  'link base': ({ name }, value) => (typeof value === 'string' || value instanceof URL ? value
    : fail(`${name} must be a string or a URL, got ${describe(value)}`)),
};

const checked = (option, value) => CHECKS[option.type](option, value);
const STATE_NAMES = optionsOfRole('state').map(({ name }) => name);

// The state patch makes of current: a preset's parameters first, then the
// single values on top, as a link reads; a position given without its
// explicit value releases that (actual-model.js). Numbers need not be
// finite: the lab shows "Enter a number" for NaN, as for an emptied box.
export function applyState(current, patch) {
  checkObject(patch, 'the state');
  const entries = defined(patch);
  const unknown = entries.find(([key]) => !STATE_NAMES.includes(key));
  if (unknown) fail(`unknown state key ${unknown[0]}`);
  const { preset, ...values } = Object.fromEntries(entries.map(([key, value]) => [key, checked(optionIn('mount', key), value)]));
  return mergeState(current, { ...(preset ? presetParameters(findPreset(preset)) : {}), ...releasingExplicit(values) });
}

// The given options of one role, checked.
function ofRole(given, role) {
  return Object.fromEntries(optionsOfRole(role).filter(({ name }) => name in given)
    .map((option) => [option.name, checked(option, given[option.name])]));
}

// The texts of state's numbers that say more than them (a key's text must still read as its number).
function typedTexts(state, texts = {}) {
  const beyond = Object.entries(texts).filter(([key, text]) => NUMBER_KEYS.includes(key) && typeof text === 'string'
    && Number(text) === state[key] && textBeyondDouble(text, state[key]) !== undefined);
  return Object.fromEntries(beyond);
}

// mountLab's options as { state, view, id, linkBase }; id and linkBase are
// undefined when not given.
export function readOptions(options) {
  checkObject(options, 'the options');
  const given = Object.fromEntries(defined(options));
  const unknown = Object.keys(given).find((key) => !optionIn('mount', key));
  if (unknown !== undefined) fail(`unknown lab option ${unknown}`);
  const view = Object.freeze({ ...DEFAULT_VIEW, ...ofRole(given, 'view') });
  const { id, linkBase } = ofRole(given, 'page');
  const statePatch = Object.fromEntries(optionsOfRole('state').filter(({ name }) => name in given)
    .map(({ name }) => [name, given[name]]));
  const state = applyState(INITIAL_STATE, statePatch);
  return { state: mergeState(state, { typed: typedTexts(state, options[TYPED_TEXTS]) }), view, id, linkBase };
}

// What getState() gives: the state and the preset it matches, or null; the
// typed texts stay the lab's own.
export function publicState(state) {
  const preset = matchingPreset(state);
  const { typed, ...values } = state;
  return { ...values, preset: preset ? presetSlug(preset) : null };
}
