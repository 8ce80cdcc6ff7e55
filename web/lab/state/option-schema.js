// Every option of the lab, once: its name, its type, its default, the names a
// list may hold, and where it may appear: in a link (url), in mountLab's
// options (mount), as a name in controls= (controls). role says what it
// sets: the state (getState, setState, the link), the view (fixed when the
// lab is mounted) or the page around the lab. url.js reads links by it,
// options.js checks mount options by it, and a test holds the docs' table of
// link parameters to it. A part (the named positions, the reset, ...) is no
// option but a name controls= takes.
import { BEYOND_CHOICES } from './beyond-box.js';
import { HIDEABLE_PARTS } from './hidden-parts.js';
import { SWEEP_AXES } from './sweep-axis.js';
import { LANGUAGE_CODES } from './i18n.js';
import { LOCKABLE } from './locks.js';
import { PRESETS, presetSlug } from './presets.js';
import { ACTUAL_KEYS, INITIAL_STATE, NUMBER_KEYS, SAMPLE_DISTRIBUTIONS, SWITCH_KEYS } from './quantities.js';

const EVERYWHERE = Object.freeze(['url', 'mount', 'controls']);
const LINK_AND_MOUNT = Object.freeze(['url', 'mount']);

const stateOption = (name, type, where = EVERYWHERE) => ({ name, type, default: INITIAL_STATE[name], in: where, role: 'state' });

// What controls= names, in the lab's order (so one view writes one link).
const CONTROLLED = [
  ...NUMBER_KEYS.map((name) => stateOption(name, 'number')),
  // null: the component follows the selected position (actual-model.js).
  ...ACTUAL_KEYS.map((name) => stateOption(name, 'number or null')),
  ...SWITCH_KEYS.map((name) => stateOption(name, 'boolean')),
  { ...stateOption('sampleDist', 'choice'), values: SAMPLE_DISTRIBUTIONS },
  { ...stateOption('sweep', 'choice'), values: SWEEP_AXES },
  // Beyond the box: each range's form and what v is (beyond-box.js).
  ...Object.entries(BEYOND_CHOICES).map(([name, values]) => ({ ...stateOption(name, 'choice'), values })),
  // The named positions of the selected model, the reset button, the actions
  // (copy link, downloads), the Reveal button, shown while a part is hidden,
  // "Add 100 more" sampled models, and Pin this band with Clear pins.
  ...['positions', 'reset', 'actions', 'reveal', 'more-samples', 'pins'].map((name) => ({ name, type: 'part', in: ['controls'] })),
];
export const CONTROL_NAMES = Object.freeze(CONTROLLED.map(({ name }) => name));
const PRESET_NAMES = Object.freeze(PRESETS.map(presetSlug));

export const OPTIONS = Object.freeze([
  ...CONTROLLED,
  // null is what getState() reports when no preset matches.
  { ...stateOption('preset', 'preset', LINK_AND_MOUNT), default: null, values: PRESET_NAMES },
  { ...stateOption('hide', 'list', LINK_AND_MOUNT), values: HIDEABLE_PARTS },
  // The pinned cases (pins.js), each the lesson's parameters.
  stateOption('pin', 'pins', LINK_AND_MOUNT),
  // Shown read-only, for a task that fixes part of the case (locks.js).
  { ...stateOption('lock', 'list', LINK_AND_MOUNT), values: LOCKABLE },
  // Switched at run time by the language menu or setState, keeping the rest.
  { ...stateOption('lang', 'choice', LINK_AND_MOUNT), values: LANGUAGE_CODES },
  { name: 'embed', type: 'boolean', default: false, in: LINK_AND_MOUNT, role: 'view' },
  { name: 'controls', type: 'list', default: CONTROL_NAMES, values: CONTROL_NAMES, in: LINK_AND_MOUNT, role: 'view' },
  // A link may name a preset loosely ("Exact nominal model").
  { name: 'presets', type: 'preset list', default: PRESET_NAMES, values: PRESET_NAMES, in: LINK_AND_MOUNT, role: 'view' },
  // null: auto on a page of its own, light embedded, so an embed paints no
  // dark box into a light course page (theme.js).
  { name: 'theme', type: 'choice', default: null, values: Object.freeze(['auto', 'light', 'dark']), in: LINK_AND_MOUNT, role: 'view' },
  // Post the lab's events to the parent window (host-events.js).
  { name: 'events', type: 'boolean', default: false, in: LINK_AND_MOUNT, role: 'view' },
  // The prefix of every id inside the lab, and where its links point.
  { name: 'id', type: 'id', in: ['mount'], role: 'page' },
  { name: 'linkBase', type: 'link base', in: ['mount'], role: 'page' },
].map(Object.freeze));

const BY_NAME = new Map(OPTIONS.map((option) => [option.name, option]));

// The option called name, if it may appear in place ('url', 'mount', 'controls').
export function optionIn(place, name) {
  const option = BY_NAME.get(name);
  return option?.in.includes(place) ? option : undefined;
}

export const optionsIn = (place) => OPTIONS.filter((option) => option.in.includes(place));
export const optionsOfRole = (role) => OPTIONS.filter((option) => option.role === role);

export const DEFAULT_VIEW = Object.freeze(Object.fromEntries(optionsOfRole('view').map((option) => [option.name, option.default])));
