// The small bar above the plot: the language menu, Fullscreen, and in an
// embed "Open the full lab", a link to the same case in the lab's own page
// (new tab, so the course page stays). Its words follow the language.
import { LANGUAGES } from '../state/i18n.js';
import { createFullscreen } from './fullscreen.js';

const element = (tag, properties = {}, children = []) => {
  const node = Object.assign(document.createElement(tag), properties);
  node.append(...children);
  return node;
};

// bar: the empty tools part; lab: { idFor, root, embed, setLanguage(lang) }.
export function createLabTools(bar, { idFor, root, embed, setLanguage }) {
  let t = null;
  let shownLang = null;
  const words = (key) => t(key);
  const select = element('select', { id: idFor('language') });
  for (const [code, { name }] of Object.entries(LANGUAGES)) select.append(element('option', { value: code, lang: code, textContent: name }));
  select.addEventListener('change', () => setLanguage(select.value));
  const label = element('label', { htmlFor: select.id, className: 'tool-label' });
  const fullscreenButton = element('button', { type: 'button', className: 'tool' });
  fullscreenButton.dataset.action = 'fullscreen';
  const fullLab = embed ? element('a', { className: 'tool full-lab', target: '_blank', rel: 'noopener' }) : null;
  const newTab = element('span', { className: 'visually-hidden' });
  if (fullLab) fullLab.dataset.action = 'full-lab';
  bar.append(element('span', { className: 'tool-language' }, [label, select]), fullscreenButton, ...(fullLab ? [fullLab] : []));
  let fullscreen = null;

  return {
    // t: the lab's words now; fullLink: the full lab's address for this case.
    render(lang, translate, fullLink) {
      t = translate;
      if (fullLab) fullLab.href = fullLink;
      if (lang === shownLang) return;
      shownLang = lang;
      select.value = lang;
      bar.setAttribute('aria-label', t('tools.label'));
      label.textContent = t('tools.language');
      newTab.textContent = ` ${t('tools.newTab')}`;
      if (fullLab) fullLab.replaceChildren(t('tools.fullLab'), newTab);
      fullscreen ??= createFullscreen(fullscreenButton, root, { words });
      fullscreen.relabel();
    },
    destroy: () => fullscreen?.destroy(),
  };
}
