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

export const sameList = (a, b) => a.length === b.length && a.every((item, i) => item === b[i]);

// Object.is, so that a box left empty (NaN) does not redraw on every key; a
// list of names (hide) by its names.
const same = (a, b) => Object.is(a, b) || (Array.isArray(a) && Array.isArray(b) && sameList(a, b));

const sameTexts = (a, b) => Object.keys(a).length === Object.keys(b).length
  && Object.entries(a).every(([key, text]) => b[key] === text);

export function createState(initial) {
  let state = mergeState(initial, {});
  const listeners = new Set();
  return {
    get: () => state,
    set(patch) {
      const next = mergeState(state, patch);
      if (Object.keys(next).every((key) => (key === 'typed'
        ? sameTexts(state.typed, next.typed) : same(state[key], next[key])))) return;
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
