// The Fullscreen button (data-action="fullscreen"): the lab alone on the
// screen, for projecting in class, through the Fullscreen API, and out again
// by the same button or Esc. Where the API is missing or refused (an iframe
// without allow="fullscreen"), the button is not shown at all rather than
// doing nothing.
export function createFullscreen(button, target, { words }) {
  const supported = Boolean(document.fullscreenEnabled && target.requestFullscreen);
  button.hidden = !supported;
  const isOn = () => document.fullscreenElement === target;
  const label = () => {
    button.textContent = words(isOn() ? 'tools.exitFullscreen' : 'tools.fullscreen');
  };
  button.addEventListener('click', () => (isOn() ? document.exitFullscreen() : target.requestFullscreen()).catch(() => {}));
  document.addEventListener('fullscreenchange', label);
  label();
  return {
    relabel: label,
    destroy: () => document.removeEventListener('fullscreenchange', label),
  };
}
