// The lab's one state: a flat object of numbers keyed like the URL. Every
// input goes through set(), and every view redraws from the whole state, so
// no view can hold a stale copy.
export function createState(initial) {
  let state = Object.freeze({ ...initial });
  const listeners = [];
  return {
    get: () => state,
    set(patch) {
      // Object.is, so that a box left empty (NaN) does not redraw on every key.
      if (Object.keys(patch).every((key) => Object.is(state[key], patch[key]))) return;
      state = Object.freeze({ ...state, ...patch });
      for (const listener of listeners) listener(state);
    },
    subscribe: (listener) => listeners.push(listener),
  };
}
