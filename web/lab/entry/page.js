// The lab as a page (index.html, served or as the single file): the address
// holds the lab's options, read once and rewritten as the lab changes; with
// embed=1 it is a compact figure for an iframe that tells its host its height.
import { reportHeight } from './embed-height.js';
import { mountLab } from './mount-lab.js';
import { showNote } from '../views/note.js';
import { createUrlWriter, ignoredNote, readQuery } from '../state/url.js';

// The page's address without its query, which the lab's links replace.
function pageAddress() {
  const url = new URL(location.href);
  url.search = '';
  url.hash = '';
  return url;
}

export async function startPage() {
  const { options, notes } = readQuery(location.search);
  showNote(document.getElementById('url-note'), ignoredNote(notes));
  document.documentElement.classList.toggle('is-embed', Boolean(options.embed));
  if (options.embed) reportHeight();

  const lab = await mountLab(document.getElementById('lab'), { ...options, id: 'lab', linkBase: pageAddress() });
  const writeUrl = createUrlWriter();
  lab.on('change', () => writeUrl(lab.link()));
  // The page's lab, for tests and the console: the mount API's handle.
  window.accelLab = lab;
  document.body.dataset.ready = 'true';
}
