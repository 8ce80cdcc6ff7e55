// The lab's one state: a flat object keyed like the URL. Every input goes
// through set(), and every view redraws from the whole state, so no view can
// hold a stale copy.

export const sameList = (a, b) => a.length === b.length && a.every((item, i) => item === b[i]);

// Object.is, so that a box left empty (NaN) does not redraw on every key; a
// list of names (hide) by its names.
const same = (a, b) => Object.is(a, b) || (Array.isArray(a) && Array.isArray(b) && sameList(a, b));

export function createState(initial) {
  let state = Object.freeze({ ...initial });
  const listeners = new Set();
  return {
    get: () => state,
    set(patch) {
      if (Object.keys(patch).every((key) => same(state[key], patch[key]))) return;
      state = Object.freeze({ ...state, ...patch });
      for (const listener of listeners) listener(state);
    },
    // Returns the function that unsubscribes.
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
