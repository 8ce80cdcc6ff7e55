// Where a slider goes, decided here rather than by the browser, so every
// slider moves the same way everywhere and a fine step exists: arrows move one
// step, Shift+arrows a tenth of one, Page Up/Down ten, Home/End to the ends. A
// move lands on the next point of its grid, so a typed 0.123 steps to 0.13,
// then 0.14. A drag lands on the nearest step, so dragging gives round
// numbers while the keyboard reaches the fine ones.
import { decimalsOf } from './format.js';

const FINE_STEPS = 10;
const PAGE_STEPS = 10;
const ARROWS = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 };

// The slider's own grid, fine enough for Shift+arrows.
export const fineStep = (step) => step / FINE_STEPS;

const clamp = (x, min, max) => Math.min(max, Math.max(min, x));

// The point of the grid of stride next to value in direction (+1 up, -1
// down), or the nearest one (0). Written with the stride's decimals, so a
// step of 0.01 gives 0.3, not 0.30000000000000004.
function gridPoint(value, stride, direction) {
  const k = value / stride;
  const nearest = Math.round(k);
  // Past 2^53 strides (a typed 1e300) there is no grid to count on: plain
  // addition, which a double that large cannot even feel.
  if (!Number.isSafeInteger(nearest)) return value + direction * stride;
  const onGrid = Math.abs(k - nearest) < 1e-9;
  let index = nearest;
  if (direction > 0) index = (onGrid ? nearest : Math.floor(k)) + 1;
  if (direction < 0) index = (onGrid ? nearest : Math.ceil(k)) - 1;
  return Number((index * stride).toFixed(decimalsOf(stride)));
}

// The value a key moves the slider to, or undefined for a key that is not a
// slider's (Tab, letters, anything with Ctrl, Alt or Meta, left to the
// browser). range: { value, min, max, step }, value being the state's (it
// may lie off the slider; a move starts from the slider's end then).
export function keyTarget({ key, shiftKey, ctrlKey, altKey, metaKey }, { value, min, max, step }) {
  if (ctrlKey || altKey || metaKey) return undefined;
  const from = clamp(value, min, max);
  let to;
  if (key === 'Home') to = min;
  else if (key === 'End') to = max;
  else if (Object.hasOwn(ARROWS, key)) to = gridPoint(from, shiftKey ? fineStep(step) : step, ARROWS[key]);
  else if (key === 'PageUp' || key === 'PageDown') to = gridPoint(from, step * PAGE_STEPS, key === 'PageUp' ? 1 : -1);
  else return undefined;
  return clamp(to, min, max);
}

// The value an input event with the slider at raw gives: the nearest step.
// But a screen reader's increment moves the thumb by one point of its fine
// grid, which would snap back to where it started: a move that small, when
// no drag is on, is one step in its direction.
export function inputTarget(raw, { value, min, max, step }, dragging) {
  const from = clamp(value, min, max);
  const increment = !dragging && raw !== from && Math.abs(raw - from) <= fineStep(step) * 1.5;
  const to = increment ? gridPoint(from, step, Math.sign(raw - from)) : gridPoint(raw, step, 0);
  return clamp(to, min, max);
}
