// The lab's one state: a flat object keyed like the URL, and in typed the
// texts some of its numbers were typed as, where they say more than the
// number (typed-numbers.js). Every input goes through set(), and every view
// redraws from the whole state, so no view can hold a stale copy.

// state with patch applied. A number set without its text loses the text it
// had: that text no longer says what the number is.
export function mergeState(state, { typed = {}, ...values }) {
  const kept = Object.entries(state.typed).filter(([key]) => !(key in values));
  return Object.freeze({ ...state, ...values, typed: Object.freeze({ ...Object.fromEntries(kept), ...typed }) });
}

const sameTexts = (a, b) => Object.keys(a).length === Object.keys(b).length
  && Object.entries(a).every(([key, text]) => b[key] === text);

export function createState(initial) {
  let state = mergeState(initial, {});
  const listeners = new Set();
  return {
    get: () => state,
    set(patch) {
      const next = mergeState(state, patch);
      // Object.is, so that a box left empty (NaN) does not redraw on every key.
      const same = Object.keys(next).every((key) => (key === 'typed'
        ? sameTexts(state.typed, next.typed) : Object.is(state[key], next[key])));
      if (same) return;
      state = next;
      for (const listener of listeners) listener(state);
    },
    // Returns the function that unsubscribes.
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
