// An embedded lab tells its host page how tall it is, so the host can size
// the iframe to fit and nothing scrolls inside it. The message, posted to the
// parent whenever the height changes:
//   { type: 'accel-lab:height', version: 1, height }   (CSS pixels, an integer)
// targetOrigin is '*': the host's origin is unknown and a height is no secret.
// The lab acts on no message it receives.
const HEIGHT_MESSAGE = { type: 'accel-lab:height', version: 1 };

export function reportHeight() {
  const host = window.parent;
  if (host === window) return;
  let last = null;
  // The document's own height, never the frame's: the host sets the frame's,
  // and measuring that would feed the host's answer back to it.
  new ResizeObserver(() => {
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    host.postMessage({ ...HEIGHT_MESSAGE, height }, '*');
  }).observe(document.documentElement);
}
