// On a phone the readouts are far below the sticky plot, so while a control
// is being changed (focus, or a finger, on one of the controls) a compact
// strip under the plot shows the readouts that depend on it: a_min, a_max
// and the worst error for every control, the torque for those it depends
// on (Ĵ, B̂, v, a_des), the selected model's acceleration for the model's
// positions and values. The stylesheet shows it only where the plot is
// sticky; it is a copy of numbers the readouts give screen readers (and
// the live region says the change), so it is hidden from them. A hidden
// part (hide=) leaves its numbers out here too.
import { localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';
import { ACTUAL_KEYS, UNIT_TEXT } from '../state/quantities.js';
import { quantityText, valueText, withUnit } from './format.js';
import { setRichText } from './rich-text.js';

const TORQUE_KEYS = ['jHat', 'bHat', 'v', 'aDes'];
const SELECTED_KEYS = ['sJ', 'sB', 'sD', ...ACTUAL_KEYS];

// [message key, text] pairs for the control key being changed.
function items({ bounds, actual, shown, round }, key, t) {
  if (!bounds || !shown.readouts) return [];
  // As the readouts print them (readouts.js): certified, each end's own digits or enclosure.
  const unit = UNIT_TEXT.acceleration;
  const range = round.range(bounds.acceleration, bounds.ends?.acceleration, 6);
  const list = [
    ['strip.aMin', withUnit(range.lo, unit)],
    ['strip.aMax', withUnit(range.hi, unit)],
    ['strip.worst', withUnit(round.bound(bounds.worstError, bounds.ends?.worstError, 6).text, unit)],
  ];
  if (TORQUE_KEYS.includes(key)) list.unshift(['strip.torque', valueText(bounds.torque, UNIT_TEXT.torque, round).text]);
  // The selected model's a is a plain number in both modes, as in the readouts.
  if (SELECTED_KEYS.includes(key) && actual && shown.selected) list.push(['strip.selected', quantityText(actual.acceleration, unit)]);
  return list.map(([name, text]) => [name, t(name), text]);
}

export function createReadoutStrip(strip, controlsArea) {
  let latest = null;
  let changing = null;
  function render() {
    strip.hidden = !changing || !latest;
    // The figure drops the caption's request line for the strip.
    strip.parentElement.classList.toggle('is-changing', !strip.hidden);
    if (strip.hidden) return;
    const t = translator(latest.lang);
    strip.replaceChildren(...items(latest, changing, t).map(([name, label, text]) => {
      const item = Object.assign(document.createElement('span'), { className: 'strip-item' });
      item.dataset.strip = name.slice('strip.'.length);
      const term = Object.assign(document.createElement('span'), { className: 'strip-label' });
      setRichText(term, label);
      item.append(term, ` ${localNumbers(text, latest.lang)}`);
      return item;
    }));
  }
  const controlKey = (target) => target.closest?.('.control[data-key]')?.dataset.key ?? null;
  const start = (event) => {
    const key = controlKey(event.target);
    if (!key || key === changing) return;
    changing = key;
    render();
  };
  controlsArea.addEventListener('focusin', start);
  controlsArea.addEventListener('pointerdown', start);
  controlsArea.addEventListener('focusout', (event) => {
    if (controlKey(event.relatedTarget ?? document.body)) return;
    changing = null;
    render();
  });
  return {
    render(result) {
      latest = result;
      render();
    },
  };
}
