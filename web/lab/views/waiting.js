// While a part is hidden (hidden-parts.js), the lab says it is waiting for a
// prediction and names what it holds back; the Reveal button, where the view
// shows it, reveals everything. A note of no numbers, so it can stay on
// screen and in print.
import { HIDEABLE_PARTS } from '../state/hidden-parts.js';
import { listPhrase, translate } from '../state/i18n.js';

export function createWaiting({ box, text, button }, onReveal) {
  button?.addEventListener('click', onReveal);
  return {
    render(hide, lang) {
      box.hidden = hide.length === 0;
      const parts = listPhrase(lang, HIDEABLE_PARTS.filter((part) => hide.includes(part)).map((part) => translate(lang, `part.${part}`)));
      text.textContent = hide.length ? translate(lang, hide.length > 1 ? 'waiting.many' : 'waiting.one', { parts }) : '';
    },
  };
}
