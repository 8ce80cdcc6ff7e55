// The lab's languages and their message catalogues (web/lab/i18n/*.js):
// every word the lab shows or says comes from a catalogue; numbers do not,
// they are printed by format.js and the core, and written with the
// language's decimal mark where they are shown (decimal-comma.js), while
// links and the CSV keep one form. A catalogue holds every key English
// has (tests/node/i18n.test.mjs), so a missing one is a test failure, not an
// English word on a German page. Messages are plain text with three marks:
// {{name}} a value put in, _{x} a subscript, [[x]] a key (rich-text.js).
import de from '../i18n/de.js';
import en from '../i18n/en.js';
import es from '../i18n/es.js';

export const LANGUAGES = Object.freeze({
  en: Object.freeze({ name: 'English', messages: en, dir: 'ltr', decimalComma: false }),
  es: Object.freeze({ name: 'Español', messages: es, dir: 'ltr', decimalComma: true }),
  de: Object.freeze({ name: 'Deutsch', messages: de, dir: 'ltr', decimalComma: true }),
});
export const LANGUAGE_CODES = Object.freeze(Object.keys(LANGUAGES));

const PLACEHOLDER = /\{\{(\w+)\}\}/g;

// The message key in lang with params put in; an unknown key is a bug.
export function translate(lang, key, params = {}) {
  const text = LANGUAGES[lang]?.messages[key];
  if (text === undefined) throw new Error(`no message ${key} in ${lang}`);
  return text.replace(PLACEHOLDER, (whole, name) => (name in params ? String(params[name]) : whole));
}

// t(key, params) for one language.
export const translator = (lang) => (key, params) => translate(lang, key, params);

// "a, b and c" in lang.
export function listPhrase(lang, words) {
  if (words.length < 2) return words.join('');
  return `${words.slice(0, -1).join(', ')} ${translate(lang, 'list.and')} ${words.at(-1)}`;
}
