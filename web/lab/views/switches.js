// The lab's switches, one per flag and yLock (SWITCH_KEYS): a checkbox with role
// "switch", so a screen reader says "on" or "off", operated by click or Space.
// Each sets its flag in the state and is read back from it, so a link, the
// reset or setState moves the switch too. A view without a switch leaves its
// flag as the state has it.
import { SWITCH_KEYS } from '../state/quantities.js';

// partOf(name): the part named after the flag (its label), or null.
export function createSwitches(partOf, state) {
  const inputs = SWITCH_KEYS.map((key) => [key, partOf(key)?.querySelector('input')]).filter(([, input]) => input);
  for (const [key, input] of inputs) input.addEventListener('change', () => state.set({ [key]: input.checked }));
  return {
    sync(current) {
      for (const [key, input] of inputs) input.checked = current[key];
    },
  };
}
