// The pinned bands beside the current one: "Pin this band" and "Clear pins",
// and for each pin its case, its interval at the current state (the core's)
// and how far the current band's ends lie from it.
import { MAX_PINS, pinLabel, pinOf } from '../state/pins.js';
import { presetSlug } from '../state/presets.js';
import { localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';
import { UNIT_TEXT } from '../state/quantities.js';
import { NEAREST, bandText, fixedText } from './format.js';

const signed = (x) => `${x >= 0 ? '+' : '−'}${fixedText(Math.abs(x), 6)}`;
const PATTERNS = ['pin.dotted', 'pin.dashDot', 'pin.dashed'];

export function createPinControls({ pin, clear }, state, hasBand) {
  pin?.addEventListener('click', () => {
    const current = state.get();
    if (current.pin.length < MAX_PINS) state.set({ pin: Object.freeze([...current.pin, pinOf(current)]) });
  });
  clear?.addEventListener('click', () => state.set({ pin: Object.freeze([]) }));
  return {
    sync(current) {
      // Clear pins stays a Tab stop: with no pins it does nothing.
      if (pin) pin.disabled = !hasBand() || current.pin.length >= MAX_PINS;
    },
  };
}

// One pin's line: "1 (dotted) Negative acceleration: [−1.625000, −0.583333] rad/s²; now − pinned: a_min +…, a_max +…"
function pinItem(pinned, index, bounds, t, lang) {
  const item = document.createElement('li');
  const name = document.createElement('span');
  name.className = 'pin-name';
  name.textContent = t('pin.name', { number: index + 1, pattern: t(PATTERNS[index]),
    label: pinLabel(pinned.pin, (preset) => t(`preset.${presetSlug(preset)}`)) });
  const value = document.createElement('span');
  value.dataset.readout = 'pinned-acceleration';
  value.dataset.pin = String(index + 1);
  if (pinned.error) {
    value.textContent = localNumbers(t('pin.noBand', { error: pinned.error }), lang);
    value.dataset.value = '';
  } else {
    const [lo, hi] = pinned.now;
    const [dLo, dHi] = [bounds.acceleration[0] - lo, bounds.acceleration[1] - hi];
    value.textContent = localNumbers(t('pin.now', { band: bandText(lo, hi, UNIT_TEXT.acceleration, NEAREST), lo: signed(dLo), hi: signed(dHi) }), lang);
    value.dataset.value = `${dLo},${dHi}`;
    value.dataset.pinned = `${lo},${hi}`;
  }
  item.append(name, ' ', value);
  return item;
}

export function createPinReadouts({ group, list }) {
  return {
    render({ pins = [], bounds, lang }) {
      const t = translator(lang);
      group.hidden = pins.length === 0 || !bounds;
      list.replaceChildren(...(bounds ? pins.map((pinned, i) => pinItem(pinned, i, bounds, t, lang)) : []));
    },
  };
}
