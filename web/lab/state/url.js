// The lab's options as a link. readQuery turns a query string into mountLab
// options and never fails: what it cannot use is left out with a note, so a
// bad link still opens a working lab. Link text is data: it is checked
// against fixed names and a number's grammar, and only ever shown as text.
// A key given twice takes its last value (so a parameter appended to a copied
// link overrides it), with a note. queryFor writes the options back, naming
// only what differs from the default example.
import { optionIn, optionsIn } from './option-schema.js';
import { TYPED_TEXTS } from './options.js';
import { MAX_PINS, pinText, readPin } from './pins.js';
import { describeCase, findPreset, presetSlug } from './presets.js';
import { sameList } from './state.js';
import { DECIMAL } from './typed-numbers.js';

const BOOLEANS = new Map([['1', true], ['true', true], ['0', false], ['false', false]]);

// Link text is shown back in the notes; a pasted essay should not be, nor
// invisible characters that could reorder the note's text.
export function quoted(text) {
  const short = text.length > 40 ? `${text.slice(0, 40)}…` : text;
  return `"${short.replace(/[\p{Cc}\p{Cf}]/gu, '\uFFFD')}"`;
}

function readNumber(key, text, notes) {
  const written = text.trim();
  const value = DECIMAL.test(written) ? Number(written) : NaN;
  if (Number.isNaN(value)) notes.push(`${key}=${quoted(text)} is not a number`);
  else if (!Number.isFinite(value)) notes.push(`${key}=${quoted(text)} is too large`);
  return Number.isFinite(value) ? value : undefined;
}

// A comma list: unknown names are dropped with a note; if none is left of a
// non-empty list, the whole parameter is ignored rather than hiding everything.
function readList({ name, type, values }, text, notes) {
  const items = text.split(',').map((item) => item.trim()).filter(Boolean);
  if (items.length === 1 && (items[0] === 'all' || items[0] === 'none')) return items[0];
  const known = [];
  for (const item of items) {
    const preset = type === 'preset list' && findPreset(item);
    const canonical = preset ? presetSlug(preset) : item;
    if (values.includes(canonical)) known.push(canonical);
    else notes.push(`unknown ${name} name ${quoted(item)}`);
  }
  return known.length || items.length === 0 ? known : undefined;
}

// Each type's reader: the value a link's text gives, or undefined with a
// note. A link cannot say null: an explicit model value it leaves out
// follows the position.
const READERS = {
  number: ({ name }, text, notes) => readNumber(name, text, notes),
  'number or null': ({ name }, text, notes) => readNumber(name, text, notes),
  boolean({ name }, text, notes) {
    if (!BOOLEANS.has(text)) notes.push(`${name}=${quoted(text)} is not 0 or 1`);
    return BOOLEANS.get(text);
  },
  preset(_option, text, notes) {
    const preset = findPreset(text);
    if (!preset) notes.push(`unknown preset ${quoted(text)}`);
    return preset && presetSlug(preset);
  },
  list: readList,
  'preset list': readList,
  pins(_option, text, notes) {
    const read = text.split(',').filter(Boolean).map(readPin);
    notes.push(...read.filter(({ reason }) => reason).map(({ reason, piece }) => `${reason} ${quoted(piece)}`));
    const pins = read.filter(({ pin }) => pin).map(({ pin }) => pin);
    if (pins.length > MAX_PINS) notes.push(`pin holds at most ${MAX_PINS} cases; the first ${MAX_PINS} are used`);
    return Object.freeze(pins.slice(0, MAX_PINS));
  },
  choice({ name, values }, text, notes) {
    if (!values.includes(text)) notes.push(`${name}=${quoted(text)} is not one of ${values.join(', ')}`);
    return values.includes(text) ? text : undefined;
  },
};

export function readQuery(search) {
  const last = new Map();
  const count = new Map();
  for (const [key, text] of new URLSearchParams(search)) {
    last.set(key, text);
    count.set(key, (count.get(key) ?? 0) + 1);
  }
  const options = {};
  // Each number's text too: certified mode reads it as typed.
  const texts = {};
  const notes = [];
  for (const [key, text] of last) {
    const option = optionIn('url', key);
    if (!option) {
      notes.push(`unknown parameter ${quoted(key)}`);
      continue;
    }
    if (count.get(key) > 1) notes.push(`${key} is given ${count.get(key)} times; the last is used`);
    const value = READERS[option.type](option, text, notes);
    if (value === undefined) continue;
    options[key] = value;
    if (option.type === 'number') texts[key] = text.trim();
  }
  return { options: { ...options, [TYPED_TEXTS]: texts }, notes };
}

// The notes as one sentence; a link with hundreds of bad parts gets the first few.
const SHOWN_NOTES = 5;
export function ignoredNote(notes) {
  if (notes.length === 0) return '';
  const more = notes.length - SHOWN_NOTES;
  const shown = more > 0 ? [...notes.slice(0, SHOWN_NOTES), `${more} more`] : notes;
  return `The link was partly ignored: ${shown.join('; ')}.`;
}

// The switches and lists of the link that differ from their defaults, in
// the schema's order (the numbers and the preset come from describeCase).
const WRITTEN = optionsIn('url').filter(({ type }) => ['boolean', 'choice', 'pins'].includes(type) || type.endsWith('list'));

// Each value encoded on its own, so a list keeps its commas readable
// ("controls=aDes,rJ"); URLSearchParams would write %2C.
export function queryFor(state, view) {
  const { preset, changes } = describeCase(state);
  const pairs = [];
  if (preset) pairs.push(['preset', [presetSlug(preset)]]);
  for (const [key, value] of changes) pairs.push([key, [state.typed[key] ?? String(value)]]);
  const given = { ...state, ...view };
  for (const { name, type, default: initial } of WRITTEN) {
    const value = given[name];
    // A boolean is written when it differs from its default: 1 for on (certified=1), 0 for off (yLock=0).
    if (type === 'boolean' && value !== undefined && Boolean(value) !== initial) pairs.push([name, [value ? '1' : '0']]);
    if (type === 'pins' && value.length) pairs.push([name, value.map(pinText)]);
    if (type === 'choice' && value !== initial) pairs.push([name, [value]]);
    if (type.endsWith('list') && !sameList(value, initial)) pairs.push([name, value.length ? value : ['none']]);
  }
  const text = pairs.map(([key, values]) => `${key}=${values.map(encodeURIComponent).join(',')}`).join('&');
  return text ? `?${text}` : '';
}

// Slider drags fire many inputs a second and browsers throttle history
// updates, so the address is written once the input pauses; replaceState, so
// the back button leaves the lab instead of stepping through every drag.
export function createUrlWriter(delay = 200) {
  let timer = null;
  return (link) => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      const url = new URL(link);
      url.hash = location.hash;
      history.replaceState(history.state, '', url);
    }, delay);
  };
}
