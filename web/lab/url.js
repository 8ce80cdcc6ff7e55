// The state as a link: query parameters set the initial state (a preset
// first, then single values on top), and every change is written back so the
// address bar always holds a permalink.
import { INITIAL_STATE, STATE_KEYS } from './quantities.js';
import { findPreset, presetParameters } from './presets.js';

// Reads the state a query string describes. Anything it cannot use is
// ignored with a note, so a bad link still opens a working lab.
export function readQuery(search) {
  const query = new URLSearchParams(search);
  const state = { ...INITIAL_STATE };
  const notes = [];

  if (query.has('preset')) {
    const preset = findPreset(query.get('preset'));
    if (preset) Object.assign(state, presetParameters(preset));
    else notes.push(`unknown preset "${query.get('preset')}"`);
  }
  for (const [key, text] of query) {
    if (key === 'preset') continue;
    if (!STATE_KEYS.includes(key)) {
      notes.push(`unknown parameter "${key}"`);
      continue;
    }
    // Number('') is 0 and Number(' 1 ') is 1: insist on a written number.
    const value = /^\s*$/.test(text) ? NaN : Number(text);
    if (Number.isFinite(value)) state[key] = value;
    else notes.push(`${key}="${text}" is not a number`);
  }
  return { state, notes };
}

// Only the values that differ from the default example, so the default lab
// has a clean address and a link names just what it changes.
export function queryFor(state) {
  const query = new URLSearchParams();
  for (const key of STATE_KEYS) {
    if (Number.isFinite(state[key]) && state[key] !== INITIAL_STATE[key]) query.set(key, String(state[key]));
  }
  const text = query.toString();
  return text ? `?${text}` : '';
}

// Slider drags fire many inputs a second; browsers throttle history updates,
// so the address is written once the input pauses.
export function createUrlWriter(delay = 200) {
  let timer = null;
  return (state) => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      const url = `${location.pathname}${queryFor(state)}${location.hash}`;
      history.replaceState(null, '', url);
    }, delay);
  };
}
