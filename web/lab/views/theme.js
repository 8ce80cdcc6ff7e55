// The lab's light or dark palette (lab.css, data-scheme on its root): light
// or dark as the link says, or with auto the reader's system, followed live.
// The default is auto on a page of the lab's own and light embedded, so an
// embed on a student's dark-mode laptop paints no dark box into a light
// course page unless its link asks for it.
export const themeOf = (view) => view.theme ?? (view.embed ? 'light' : 'auto');

// Sets element's data-scheme to the theme's palette now, and with auto again
// whenever the system switches, calling onChange then; returns the function
// that stops following the system.
export function followTheme(element, theme, onChange = () => {}) {
  const system = matchMedia('(prefers-color-scheme: dark)');
  const scheme = () => (theme === 'auto' ? (system.matches ? 'dark' : 'light') : theme);
  element.dataset.scheme = scheme();
  if (theme !== 'auto') return () => {};
  const apply = () => {
    element.dataset.scheme = scheme();
    onChange();
  };
  system.addEventListener('change', apply);
  return () => system.removeEventListener('change', apply);
}
