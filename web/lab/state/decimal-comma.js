// How each language writes a decimal number. English writes 0.583333; German
// and Spanish write 0,583333, and an interval, whose ends a comma would run
// together, as [0,583333; 1,625000], as their textbooks do. The lab shows
// numbers so and reads them so when typed; links, the CSV, data-value and
// the core keep the invariant form (a point), so a certified decimal reaches
// the core as the very digits typed. No thousands separator is written or
// read: the lab's numbers are six-decimal values, and "1.000" would mean 1
// in one language and 1000 in another. Counts (10 000 models) are grouped
// by a narrow space, which neither reading can mistake for a decimal mark.
import { LANGUAGES } from './i18n.js';

export const usesDecimalComma = (lang) => LANGUAGES[lang]?.decimalComma === true;

// Every invariant decimal in text, and every interval's separator, written
// for lang: "[0.583333, 1.625000] rad/s²" reads "[0,583333; 1,625000] rad/s²".
// Only a point between two digits is a decimal point; "…" and "e.g." stay.
export function localNumbers(text, lang) {
  if (!usesDecimalComma(lang)) return text;
  return text.replace(/\[([^[\],;]*), ([^[\],;]*)\]/g, '[$1; $2]').replace(/(\d)\.(?=\d)/g, '$1,');
}

// One number's text in lang's writing (a box's value).
export const localNumber = (text, lang) => (usesDecimalComma(lang) ? text.replace('.', ',') : text);

// The invariant text of a number typed in lang: the decimal comma becomes a
// point ("0,2" is "0.2"); a point is read too, as links and the CSV write it.
// A text with both marks, or either twice, is a thousands grouping or a
// slip: it is given back as typed, which no number grammar accepts, so the
// box says "Enter a number." rather than guess 1.000,5 or 1,000.
export function invariantNumber(text, lang) {
  const trimmed = text.trim();
  if (!usesDecimalComma(lang)) return trimmed;
  const marks = trimmed.match(/[.,]/g) ?? [];
  return marks.length === 1 ? trimmed.replace(',', '.') : trimmed;
}

// "10 000": a count grouped as lang groups one, by a narrow no-break space
// where the decimal mark is a comma.
export function countText(count, lang) {
  if (!usesDecimalComma(lang)) return count.toLocaleString('en-US');
  return count.toLocaleString('en-US').replaceAll(',', '\u202f');
}
