// The selected actual model: a relative position in the box (sJ, sB, sD),
// with any of its J, B and d given explicitly instead (actualJ, actualB,
// actualD), anywhere, even outside the box. Per component the explicit value
// takes precedence, and setting a position releases its component's explicit
// value unless the same change gives that too: moving the sJ slider or
// picking a named position (which sets all three) gives back the model at
// that position, while a link or setState naming both keeps the explicit
// value. A preset changes the box and the command, not the joint, so an
// explicit value stays, as a position does; the reset clears it.
import { ACTUAL_KEYS } from './quantities.js';

export const POSITION_OF = Object.freeze({ actualJ: 'sJ', actualB: 'sB', actualD: 'sD' });

// patch, with each explicit value its positions release set to null.
export function releasingExplicit(patch) {
  const released = ACTUAL_KEYS.filter((key) => POSITION_OF[key] in patch && !(key in patch));
  return { ...patch, ...Object.fromEntries(released.map((key) => [key, null])) };
}

export const hasExplicit = (state) => ACTUAL_KEYS.some((key) => state[key] !== null);

// The model the core is asked about: the core's model at the position, with
// the explicit components in its place. Nothing is computed here.
export function modelOf(atPosition, state) {
  return { j: state.actualJ ?? atPosition.j, b: state.actualB ?? atPosition.b, d: state.actualD ?? atPosition.d };
}
