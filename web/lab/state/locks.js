// Values a task fixes (lock=rJ,dMax): shown read-only, and no input of the
// student's (a slider, a box, a switch, a preset, the reset) changes them.
// Only the host unlocks them, through the mount API (unlock, setState with
// lock); a handle's setState that would change a locked value is refused
// with a TypeError naming it, so a host's bug is not silently ignored.
import { BEYOND_CHOICES } from './beyond-box.js';
import { ACTUAL_KEYS, NUMBER_KEYS, SWITCH_KEYS } from './quantities.js';

// The numbers, the switches, the menus and the pins (Pin this band, Clear pins).
export const LOCKABLE = Object.freeze([...NUMBER_KEYS, ...ACTUAL_KEYS, ...SWITCH_KEYS, 'sampleDist', 'sweep',
  ...Object.keys(BEYOND_CHOICES), 'pin']);

// What the student's own inputs may not change besides the locked values:
// the language and the locks themselves (a reset keeps both).
const KEPT = ['lang', 'lock'];

// patch without what it may not change in current; typed texts of locked
// numbers go with them.
export function studentPatch(current, patch) {
  const { typed = {}, ...values } = patch;
  const fixed = new Set([...current.lock, ...KEPT]);
  const allowed = Object.fromEntries(Object.entries(values).filter(([key]) => !fixed.has(key)));
  const allowedTyped = Object.fromEntries(Object.entries(typed).filter(([key]) => !fixed.has(key)));
  return { ...allowed, typed: allowedTyped };
}

// The keys of values that would change a value locked in current, after the
// patch's own lock (if any) has been applied.
export function lockedChanges(current, values) {
  const lock = values.lock ?? current.lock;
  return lock.filter((key) => key in values && !Object.is(values[key], current[key]));
}

// Whether applying a preset's parameters would change a locked value.
export const conflictsWithLocks = (current, parameters) => current.lock.some((key) => key in parameters
  && !Object.is(parameters[key], current[key]));
