// The lab's options as a link. readQuery turns a query string into mountLab
// options and never fails: what it cannot use is left out with a note, so a
// bad link still opens a working lab. Link text is data: it is checked
// against fixed names and a number's grammar, and only ever shown as text.
// A key given twice takes its last value (so a parameter appended to a copied
// link overrides it), with a note. queryFor writes the options back, naming
// only what differs from the default example.
import { DEFAULT_VIEW, LINK_KEYS, LISTS, TYPED_TEXTS } from './options.js';
import { describeCase, findPreset, presetSlug } from './presets.js';
import { FLAG_KEYS, NUMBER_KEYS } from './quantities.js';
import { DECIMAL } from './typed-numbers.js';

const SWITCHES = [...FLAG_KEYS, 'embed'];
const BOOLEANS = new Map([['1', true], ['true', true], ['0', false], ['false', false]]);

// Link text is shown back in the notes; a pasted essay should not be, nor
// invisible characters that could reorder the note's text.
function quoted(text) {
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
function readList(name, text, notes) {
  const items = text.split(',').map((item) => item.trim()).filter(Boolean);
  if (items.length === 1 && (items[0] === 'all' || items[0] === 'none')) return items[0];
  const known = [];
  for (const item of items) {
    const preset = name === 'presets' && findPreset(item);
    const canonical = preset ? presetSlug(preset) : item;
    if (LISTS[name].includes(canonical)) known.push(canonical);
    else notes.push(`unknown ${name} name ${quoted(item)}`);
  }
  return known.length || items.length === 0 ? known : undefined;
}

function readValue(key, text, notes) {
  if (NUMBER_KEYS.includes(key)) return readNumber(key, text, notes);
  if (SWITCHES.includes(key)) {
    if (!BOOLEANS.has(text)) notes.push(`${key}=${quoted(text)} is not 0 or 1`);
    return BOOLEANS.get(text);
  }
  if (key === 'preset') {
    const preset = findPreset(text);
    if (!preset) notes.push(`unknown preset ${quoted(text)}`);
    return preset && presetSlug(preset);
  }
  return readList(key, text, notes);
}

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
    if (!LINK_KEYS.includes(key)) {
      notes.push(`unknown parameter ${quoted(key)}`);
      continue;
    }
    if (count.get(key) > 1) notes.push(`${key} is given ${count.get(key)} times; the last is used`);
    const value = readValue(key, text, notes);
    if (value === undefined) continue;
    options[key] = value;
    if (NUMBER_KEYS.includes(key)) texts[key] = text.trim();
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

const sameList = (a, b) => a.length === b.length && a.every((item, i) => item === b[i]);

// Each value encoded on its own, so a list keeps its commas readable
// ("controls=aDes,rJ"); URLSearchParams would write %2C.
export function queryFor(state, view) {
  const { preset, changes } = describeCase(state);
  const pairs = [];
  if (preset) pairs.push(['preset', [presetSlug(preset)]]);
  for (const [key, value] of changes) pairs.push([key, [state.typed[key] ?? String(value)]]);
  for (const key of FLAG_KEYS) if (state[key]) pairs.push([key, ['1']]);
  if (view.embed) pairs.push(['embed', ['1']]);
  for (const name of Object.keys(LISTS)) {
    if (!sameList(view[name], DEFAULT_VIEW[name])) pairs.push([name, view[name].length ? view[name] : ['none']]);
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
