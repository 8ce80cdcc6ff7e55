// The Share and embed dialog (the button data-action="share"): a teacher
// picks which controls and presets an embed shows, what it hides until the
// student reveals it, what it locks, its theme, language and width, sees the
// embed live in a preview frame, and copies its link, an iframe snippet or a
// mount-API snippet. Everything it writes comes from one link: the preview
// is that link, the iframe snippet frames it, and the mount snippet's
// options are that link read back by url.js, so each reproduces the
// preview. The snippet's height is the preview's own, measured at the
// chosen width from the embed's height message, so the frame fits with no
// script on the host page. A real <dialog>, opened modal: focus moves into
// it, Tab stays in it, Esc or Close shut it and focus returns to the button.
import { LANGUAGES } from '../state/i18n.js';
import { LOCKABLE } from '../state/locks.js';
import { CONTROL_NAMES, DEFAULT_VIEW } from '../state/option-schema.js';
import { HIDEABLE_PARTS } from '../state/hidden-parts.js';
import { PRESETS, presetSlug } from '../state/presets.js';
import { QUANTITIES } from '../state/quantities.js';
import { mergeState } from '../state/state.js';
import { queryFor, readQuery } from '../state/url.js';

export const EMBED_WIDTHS = Object.freeze([320, 360, 480, 640, 720, 960, 1200]);
const THEMES = ['light', 'dark', 'auto'];
// The embed has settled once its height has not changed for this long.
const SETTLE_MS = 400;
const PREVIEW_PAUSE_MS = 300;

const element = (tag, properties = {}, children = []) => {
  const node = Object.assign(document.createElement(tag), properties);
  node.append(...children);
  return node;
};

// A name's words in the dialog: a quantity's name (with its symbol), or a part's.
function nameWords(t, name) {
  if (name === 'certified') return t('quantity.certified');
  if (!(name in QUANTITIES)) return t(`part.${name}`);
  const symbol = QUANTITIES[name].symbol?.filter(Boolean).join('_');
  return symbol ? `${symbol}: ${t(`quantity.${name}`)}` : t(`quantity.${name}`);
}

// The iframe snippet for link at width x height. The size is in the width
// and height attributes, which an LMS's sanitizer keeps and a host's CSP
// does not block (an inline style may be either); the style only drops the
// border.
export function iframeSnippet(link, { width, height, title }) {
  const escaped = link.replaceAll('&', '&amp;').replaceAll('"', '&quot;');
  return `<iframe${attribute('src', escaped)}\n        title="${title}" width="${width}" height="${height}"\n`
    + '        allow="fullscreen; clipboard-write" allowfullscreen style="border: 0"></iframe>';
}

// An element's markup and an attribute's, by calls: the single file inlines
// the bundle in a script tag and holds no address of a file beside it, so
// the bundle may hold no literal script tag, src= or href=.
const markup = (tag, attributes, body) => `<${tag}${attributes}>${body}</${tag}>`;
const attribute = (name, value) => ` ${name}="${value}"`;

// The mount-API snippet: the same options as the link, as values.
export function mountSnippet(link, bundleBase) {
  const { options } = readQuery(new URL(link).search);
  const json = JSON.stringify(options, null, 2).replaceAll('\n', '\n  ');
  const code = `\n  import { mountLab } from '${new URL('accel-lab.js', bundleBase).href}';\n`
    + `  const lab = await mountLab(document.getElementById('accel-lab'), ${json});\n`;
  return `<link rel="stylesheet"${attribute('href', new URL('lab.css', bundleBase).href)}>\n${markup('div', ' id="accel-lab"', '')}\n`
    + markup('script', ' type="module"', code);
}

// lab: { idFor, root, base (the full lab's address), state() (the lab's
// state now), view, words() (the lab's t now) }.
export function createShareDialog(opener, lab) {
  const { idFor, root, base } = lab;
  let dialog = null;
  let stopListening = () => {};

  function build() {
    const t = lab.words();
    const current = lab.state();
    const choice = { width: 720 };
    const ids = (name) => idFor(`share-${name}`);
    const checkboxes = (legend, name, names, checked, words) => {
      const boxes = names.map((value) => {
        const box = element('input', { type: 'checkbox', value, checked: checked.includes(value), id: ids(`${name}-${value}`) });
        return element('label', { className: 'share-option', htmlFor: box.id }, [box, ' ', words(value)]);
      });
      const set = (on) => () => {
        for (const label of boxes) label.firstChild.checked = on;
        update();
      };
      const all = element('button', { type: 'button', className: 'share-small', textContent: t('share.all') });
      const none = element('button', { type: 'button', className: 'share-small', textContent: t('share.none') });
      all.addEventListener('click', set(true));
      none.addEventListener('click', set(false));
      const fieldset = element('fieldset', { className: 'share-group' }, [element('legend', { textContent: legend }),
        element('div', { className: 'share-buttons' }, [all, none]), element('div', { className: 'share-options' }, boxes)]);
      fieldset.dataset.name = name;
      return fieldset;
    };
    const chosen = (name) => [...dialog.querySelectorAll(`fieldset[data-name="${name}"] input:checked`)].map((box) => box.value);
    const select = (name, label, options, value) => {
      const menu = element('select', { id: ids(name), name });
      for (const [code, words, lang] of options) menu.append(element('option', { value: code, textContent: words, ...(lang ? { lang } : {}) }));
      menu.value = String(value);
      return element('div', { className: 'share-field' }, [element('label', { htmlFor: menu.id, textContent: label }), menu]);
    };

    const title = element('h2', { id: ids('title'), textContent: t('share.title') });
    const close = element('button', { type: 'button', className: 'share-close', textContent: t('share.close') });
    const look = element('fieldset', { className: 'share-group share-look' }, [
      element('legend', { textContent: t('share.look') }),
      select('theme', t('share.theme'), THEMES.map((theme) => [theme, t(`share.theme.${theme}`)]), 'light'),
      select('lang', t('tools.language'), Object.entries(LANGUAGES).map(([code, { name }]) => [code, name, code]), current.lang),
      select('width', t('share.width'), EMBED_WIDTHS.map((width) => [String(width), String(width)]), choice.width),
    ]);
    const events = element('input', { type: 'checkbox', id: ids('events'), name: 'events' });
    look.append(element('label', { className: 'share-option', htmlFor: events.id }, [events, ' ', t('share.events')]));

    const frame = element('iframe', { title: t('share.previewTitle'), className: 'share-frame' });
    frame.setAttribute('allow', 'fullscreen');
    const holder = element('div', { className: 'share-preview' }, [frame]);
    const measured = element('p', { className: 'share-measured', role: 'status' });
    const status = element('p', { className: 'share-status', role: 'status' });
    const output = (name, label) => {
      const text = element('textarea', { id: ids(name), readOnly: true, rows: name === 'link' ? 2 : 5, spellcheck: false });
      text.dataset.output = name;
      const copy = element('button', { type: 'button', textContent: t('share.copy') });
      copy.dataset.copy = name;
      copy.setAttribute('aria-describedby', text.id);
      copy.addEventListener('click', async () => {
        try {
          await navigator.clipboard.writeText(text.value);
          status.textContent = t('share.copied');
        } catch {
          text.focus();
          text.select();
          status.textContent = t('share.copyByHand');
        }
      });
      return { text, copy, block: element('div', { className: 'share-output' }, [element('label', { htmlFor: text.id, textContent: label }), text, copy]) };
    };
    const outputs = { link: output('link', t('share.link')), iframe: output('iframe', t('share.iframe')), mount: output('mount', t('share.mount')) };

    dialog = element('dialog', { className: 'share-dialog' }, [
      element('div', { className: 'share-head' }, [title, close]),
      element('p', { className: 'share-intro', textContent: t('share.intro') }),
      element('div', { className: 'share-body' }, [
        element('div', { className: 'share-choices' }, [
          checkboxes(t('share.controls'), 'controls', CONTROL_NAMES, lab.view.controls, (name) => nameWords(t, name)),
          checkboxes(t('share.presets'), 'presets', PRESETS.map(presetSlug), lab.view.presets, (slug) => t(`preset.${slug}`)),
          checkboxes(t('share.hidden'), 'hide', HIDEABLE_PARTS, current.hide, (part) => t(`part.${part}`)),
          checkboxes(t('share.locked'), 'lock', LOCKABLE, current.lock, (name) => nameWords(t, name)),
          look,
        ]),
        element('div', { className: 'share-results' }, [
          element('h3', { textContent: t('share.preview') }), holder, measured,
          ...Object.values(outputs).map(({ block }) => block), status,
        ]),
      ]),
    ]);
    dialog.setAttribute('aria-labelledby', title.id);
    close.addEventListener('click', () => dialog.close());
    dialog.addEventListener('close', () => {
      stopListening();
      dialog.remove();
      dialog = null;
      opener.focus();
    });

    // The link of the embed as chosen, from the lab's state and the choices.
    function embedLink() {
      const value = (name) => dialog.querySelector(`[name="${name}"]`).value;
      const state = mergeState(current, { hide: chosen('hide'), lock: chosen('lock'), lang: value('lang') });
      const view = { ...DEFAULT_VIEW, embed: true, controls: chosen('controls'), presets: chosen('presets'),
        theme: value('theme'), events: events.checked };
      return new URL(queryFor(state, view), base).href;
    }

    let height = null;
    let settle = null;
    // A burst of choices (ticking several boxes) loads the preview once, when
    // they pause; till then its height messages are the old embed's.
    let reload = null;
    // What the preview last measured: { link, width, height }.
    let measuredFor = null;
    const scale = () => {
      const factor = Math.min(1, holder.clientWidth / choice.width);
      frame.style.transform = `scale(${factor})`;
      holder.style.height = `${Math.ceil((height ?? 300) * factor)}px`;
    };
    function showMeasured() {
      measuredFor = { link: frame.getAttribute('src'), width: choice.width, height };
      dialog.dataset.measuring = 'false';
      outputs.iframe.text.value = iframeSnippet(outputs.link.text.value, { width: choice.width, height, title: t('share.embedTitle') });
      outputs.iframe.copy.disabled = false;
      measured.textContent = t('share.measured', { width: choice.width, height });
    }
    // The embed's height message, from the preview frame only; it sizes the
    // preview and the snippet, and nothing else.
    const onMessage = (event) => {
      const message = event.data;
      if (event.source !== frame.contentWindow || message?.type !== 'accel-lab:height' || message.version !== 1
        || !Number.isInteger(message.height) || reload !== null) return;
      height = message.height;
      frame.style.height = `${height}px`;
      scale();
      clearTimeout(settle);
      settle = setTimeout(showMeasured, SETTLE_MS);
    };
    addEventListener('message', onMessage);
    stopListening = () => {
      clearTimeout(settle);
      clearTimeout(reload);
      removeEventListener('message', onMessage);
    };

    function update() {
      choice.width = Number(dialog.querySelector('[name="width"]').value);
      const link = embedLink();
      outputs.link.text.value = link;
      outputs.mount.text.value = mountSnippet(link, new URL('./', base));
      // The same embed at the same width is measured already (also when a
      // burst of choices came back to it before the preview reloaded).
      if (measuredFor?.link === link && measuredFor.width === choice.width && frame.getAttribute('src') === link
        && frame.style.width === `${choice.width}px`) {
        clearTimeout(reload);
        reload = null;
        height = measuredFor.height;
        showMeasured();
        return;
      }
      dialog.dataset.measuring = 'true';
      outputs.iframe.copy.disabled = true;
      measured.textContent = t('share.measuring');
      height = null;
      clearTimeout(settle);
      clearTimeout(reload);
      reload = setTimeout(() => {
        reload = null;
        frame.style.width = `${choice.width}px`;
        frame.style.height = '300px';
        // A new width alone lays the same embed out again, and it reports its new height.
        if (frame.getAttribute('src') !== link) frame.src = link;
        scale();
      }, PREVIEW_PAUSE_MS);
    }
    dialog.addEventListener('change', update);
    root.append(dialog);
    dialog.showModal();
    update();
  }

  opener.addEventListener('click', () => {
    if (!dialog) build();
  });
  return {
    close: () => dialog?.close(),
  };
}
