// The lab's one state: a flat object keyed like the URL. Every input goes
// through set(), and every view redraws from the whole state, so no view can
// hold a stale copy.
export function createState(initial) {
  let state = Object.freeze({ ...initial });
  const listeners = new Set();
  return {
    get: () => state,
    set(patch) {
      // Object.is, so that a box left empty (NaN) does not redraw on every key.
      if (Object.keys(patch).every((key) => Object.is(state[key], patch[key]))) return;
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
