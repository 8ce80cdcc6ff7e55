// What happens in a lab, as events a host can follow (the handle's on(),
// and with events=1 the messages of host-events.js):
//   change     after every change of the state, from an input or setState
//   reveal     hidden parts shown again: { revealed, by }, revealed in the
//              lab's order, by 'button' or 'handle'
//   preset     a preset applied: { preset, by }, by 'button' or 'handle'
//   certified  the Certified switch turned: { certified }
// Each listener hears the detail; a throwing listener is reported
// (reportError) and the lab goes on, so a bug in a host page cannot leave a
// lab half drawn.
export const LAB_EVENTS = Object.freeze(['change', 'reveal', 'preset', 'certified']);

export function createLabEvents(state) {
  const listeners = Object.fromEntries(LAB_EVENTS.map((name) => [name, new Set()]));
  const emit = (name, detail) => {
    for (const listener of [...listeners[name]]) {
      try {
        listener(detail);
      } catch (error) {
        reportError(error);
      }
    }
  };
  let previous = state.get();
  let revealBy = 'handle';
  state.subscribe((current) => {
    const before = previous;
    previous = current;
    const by = revealBy;
    revealBy = 'handle';
    emit('change', {});
    const revealed = before.hide.filter((part) => !current.hide.includes(part));
    if (revealed.length) emit('reveal', { revealed, by });
    if (before.certified !== current.certified) emit('certified', { certified: current.certified });
  });
  return {
    // Returns the function that unsubscribes.
    on(name, listener) {
      listeners[name].add(listener);
      return () => listeners[name].delete(listener);
    },
    // apply() reveals, and the 'reveal' event says who did.
    revealing(by, apply) {
      revealBy = by;
      apply();
      revealBy = 'handle';
    },
    // apply() applies the preset slug; 'preset' follows its 'change', and is
    // heard even when the lab already showed that preset.
    applyingPreset(preset, by, apply) {
      apply();
      emit('preset', { preset, by });
    },
    clear() {
      for (const set of Object.values(listeners)) set.clear();
    },
  };
}
