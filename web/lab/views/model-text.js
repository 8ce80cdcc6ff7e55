// The selected model against the box, in words: "inside the box", or each
// range it leaves ("J = 0.1 is below J_min = 0.8"). Whether it is inside is
// the core's answer (actual().inside, model_response's inside_box); the
// words only name the side it lies on.
import { translator } from '../state/i18n.js';
import { trimmedDecimals } from './format.js';

const RANGES = [
  { range: 'inertia', component: 'j', symbol: 'J', ends: ['J_min', 'J_max'] },
  { range: 'damping', component: 'b', symbol: 'B', ends: ['B_min', 'B_max'] },
  { range: 'disturbance', component: 'd', symbol: 'd', ends: ['-D', 'D'] },
];

// Short, unless the short forms of the two would read as equal (J = 0.8 is
// below J_min = 0.8): then each in full.
function pairTexts(value, end) {
  const texts = [trimmedDecimals(value), trimmedDecimals(end)];
  return texts[0] === texts[1] ? [String(value), String(end)] : texts;
}

// One phrase for each range the model lies outside; box is bounds().box.
// t words them (English, as in the CSV and the lesson, by default).
export function outsidePhrases(model, actual, box, t = translator('en')) {
  return RANGES.filter(({ range }) => !actual.inside[range]).map(({ range, component, symbol, ends }) => {
    const value = model[component];
    const [lo, hi] = box[range];
    const below = value < lo;
    const [valueText, endText] = pairTexts(value, below ? lo : hi);
    return t(below ? 'box.below' : 'box.above', { symbol, value: valueText, end: below ? ends[0] : ends[1], endValue: endText });
  });
}

export const boxPhrases = (model, actual, box, t) => (actual.insideBox ? [t('box.inside')] : outsidePhrases(model, actual, box, t));
