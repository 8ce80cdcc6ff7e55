// With events=1 an embedded lab tells its host what the student does, for a
// study's log or an LMS wrapper that records completion. Posted to the
// parent window, versioned like the height message (embed-height.js):
//   { type: 'accel-lab:event', version: 1, name, state, detail }
// name is one of lab-events.js's ('change' once the input pauses, 'reveal',
// 'preset', 'certified'); state is getState()'s; detail the event's own
// ({} for change). targetOrigin is '*': the host's origin is unknown, and
// the lab sends nothing the link did not already say or the student did not
// do on screen. The lab still acts on no message it receives.
// The lesson posts its attempts in the same envelope (web/lesson/state/attempts.js).
export const EVENT_MESSAGE = Object.freeze({ type: 'accel-lab:event', version: 1 });
// A drag fires many changes a second; the host hears where it stopped.
const CHANGE_PAUSE_MS = 400;

export function postLabEvents(handle, host = window.parent) {
  if (host === window) return () => {};
  const post = (name, detail) => host.postMessage({ ...EVENT_MESSAGE, name, state: handle.getState(), detail }, '*');
  let timer = null;
  const stops = [
    handle.on('change', () => {
      clearTimeout(timer);
      timer = setTimeout(() => post('change', {}), CHANGE_PAUSE_MS);
    }),
    ...['reveal', 'preset', 'certified'].map((name) => handle.on(name, (detail) => post(name, detail))),
  ];
  return () => {
    clearTimeout(timer);
    stops.forEach((stop) => stop());
  };
}
