// While a part is hidden (hidden-parts.js), the lab says it is waiting for a
// prediction and names what it holds back; the Reveal button, where the view
// shows it, reveals everything. A note of no numbers, so it can stay on
// screen and in print.
import { partsPhrase } from '../state/hidden-parts.js';

export function createWaiting({ box, text, button }, onReveal) {
  button?.addEventListener('click', onReveal);
  return {
    render(hide) {
      box.hidden = hide.length === 0;
      const [verb, pronoun] = hide.length > 1 ? ['are', 'them'] : ['is', 'it'];
      text.textContent = hide.length ? `Waiting for your prediction: ${partsPhrase(hide)} ${verb} hidden until you reveal ${pronoun}.` : '';
    },
  };
}
