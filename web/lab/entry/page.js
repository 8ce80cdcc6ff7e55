// The lab as a page (index.html, served or as the single file): the address
// holds the lab's options, read once and rewritten as the lab changes; with
// embed=1 it is a compact figure for an iframe that tells its host its height.
import { reportHeight } from './embed-height.js';
import { postLabEvents } from './host-events.js';
import { mountLab } from './mount-lab.js';
import { translator } from '../state/i18n.js';
import { showNote } from '../views/note.js';
import { followTheme, themeOf } from '../views/theme.js';
import { createUrlWriter, ignoredNote, readQuery } from '../state/url.js';

// The page's own words around the lab, and the document's language, in the lab's language.
function showLanguage(lang) {
  const t = translator(lang);
  document.documentElement.lang = lang;
  document.documentElement.dir = 'ltr';
  document.title = t('page.documentTitle');
  document.querySelector('.page-header h1').textContent = t('page.title');
  const [lede, lesson] = document.querySelectorAll('.page-header .lede');
  lede.textContent = t('page.lede');
  lesson.firstElementChild.textContent = t('page.lessonLink');
  lesson.lastChild.data = t('page.lessonLede');
}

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
  followTheme(document.documentElement, themeOf({ embed: Boolean(options.embed), theme: options.theme ?? null }));
  showLanguage(options.lang ?? 'en');
  if (options.embed) reportHeight();

  const lab = await mountLab(document.getElementById('lab'), { ...options, id: 'lab', linkBase: pageAddress() });
  if (options.events) postLabEvents(lab);
  const writeUrl = createUrlWriter();
  lab.on('change', (state) => {
    writeUrl(lab.link());
    if (state.lang !== document.documentElement.lang) showLanguage(state.lang);
  });
  // The page's lab, for tests and the console: the mount API's handle.
  window.accelLab = lab;
  document.body.dataset.ready = 'true';
}
