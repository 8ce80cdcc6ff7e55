// The lab's options, one set for mountLab and for the URL: the state to open
// on (the numbers, the switches, a preset to start from) and the view (compact
// embed mode, which controls and which presets show). A wrong option is a
// TypeError here, as a wrong parameter is in the JS API; url.js turns a link's
// text into these values and notes what it cannot use instead.
import { FLAG_KEYS, INITIAL_STATE, NUMBER_KEYS } from './quantities.js';
import { PRESETS, findPreset, matchingPreset, presetParameters, presetSlug } from './presets.js';
import { mergeState } from './state.js';
import { textBeyondDouble } from './typed-numbers.js';

// controls= names each quantity's control, each switch (certified), the
// named positions of the selected model, the reset button and the actions
// (copy link, downloads).
const CONTROL_NAMES = [...NUMBER_KEYS, ...FLAG_KEYS, 'positions', 'reset', 'actions'];
// The view's lists: each a subset of these names, 'all' or 'none'.
export const LISTS = { controls: CONTROL_NAMES, presets: PRESETS.map(presetSlug) };
export const DEFAULT_VIEW = Object.freeze({ embed: false, ...LISTS });

const STATE_OPTIONS = [...NUMBER_KEYS, ...FLAG_KEYS, 'preset'];
const VIEW_OPTIONS = ['embed', ...Object.keys(LISTS)];
// A link holds the state and the view; id and linkBase belong to the page.
export const LINK_KEYS = [...STATE_OPTIONS, ...VIEW_OPTIONS];
// id prefixes every id inside the lab, so it must be a valid start of one.
const MOUNT_OPTIONS = ['id', 'linkBase'];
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
function listOption(name, value) {
  const names = LISTS[name];
  if (value === 'all') return names;
  if (value === 'none') return [];
  if (!Array.isArray(value)) fail(`${name} must be 'all', 'none' or an array of names, got ${describe(value)}`);
  const unknown = value.find((item) => !names.includes(item));
  if (unknown !== undefined) fail(`unknown ${name} name ${String(unknown)}`);
  return names.filter((item) => value.includes(item));
}

function checkStateValue(key, value) {
  if (NUMBER_KEYS.includes(key) && typeof value !== 'number') fail(`${key} must be a number, got ${describe(value)}`);
  if (FLAG_KEYS.includes(key) && typeof value !== 'boolean') fail(`${key} must be a boolean, got ${describe(value)}`);
  // null is what getState() reports when no preset matches.
  if (key === 'preset' && value !== null && !(typeof value === 'string' && findPreset(value))) {
    fail(`unknown preset ${String(value)}`);
  }
}

// The state patch makes of current: a preset's parameters first, then the
// single values on top, as a link reads. Numbers need not be finite: the lab
// shows "Enter a number" for NaN, as for an emptied box.
export function applyState(current, patch) {
  checkObject(patch, 'the state');
  const entries = defined(patch);
  const unknown = entries.find(([key]) => !STATE_OPTIONS.includes(key));
  if (unknown) fail(`unknown state key ${unknown[0]}`);
  entries.forEach(([key, value]) => checkStateValue(key, value));
  const { preset, ...values } = Object.fromEntries(entries);
  return mergeState(current, { ...(preset ? presetParameters(findPreset(preset)) : {}), ...values });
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
  const unknown = Object.keys(given).find((key) => ![...STATE_OPTIONS, ...VIEW_OPTIONS, ...MOUNT_OPTIONS].includes(key));
  if (unknown !== undefined) fail(`unknown lab option ${unknown}`);

  const statePatch = Object.fromEntries(Object.entries(given).filter(([key]) => STATE_OPTIONS.includes(key)));
  const view = { ...DEFAULT_VIEW };
  if ('embed' in given) {
    if (typeof given.embed !== 'boolean') fail(`embed must be a boolean, got ${describe(given.embed)}`);
    view.embed = given.embed;
  }
  for (const name of Object.keys(LISTS)) if (name in given) view[name] = listOption(name, given[name]);

  const { id, linkBase } = given;
  if (id !== undefined && !(typeof id === 'string' && ID_PATTERN.test(id))) {
    fail(`id must be a letter followed by up to 39 letters, digits, _ or -, got ${String(id)}`);
  }
  if (linkBase !== undefined && !(typeof linkBase === 'string' || linkBase instanceof URL)) {
    fail(`linkBase must be a string or a URL, got ${describe(linkBase)}`);
  }
  const state = applyState(INITIAL_STATE, statePatch);
  return { state: mergeState(state, { typed: typedTexts(state, options[TYPED_TEXTS]) }), view: Object.freeze(view), id, linkBase };
}

// What getState() gives: the state and the preset it matches, or null; the
// typed texts stay the lab's own.
export function publicState(state) {
  const preset = matchingPreset(state);
  const { typed, ...values } = state;
  return { ...values, preset: preset ? presetSlug(preset) : null };
}
