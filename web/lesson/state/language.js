// The lesson's language: its link's lang=, then the language menu's or the
// lab's choice. The lesson's words come from the lab's catalogues
// (lessonText.* for the page, lessonMsg.* for its messages); its views ask
// for them here, and hear when the language changes so that what they have
// written is written again.
import { LANGUAGE_CODES, translate } from '../../lab/state/i18n.js';

let current = 'en';
const listeners = new Set();

export const lessonLanguage = () => current;

// t(key, params) in the lesson's language now.
export const lessonWords = (key, params) => translate(current, key, params);

export function setLessonLanguage(lang) {
  if (!LANGUAGE_CODES.includes(lang) || lang === current) return;
  current = lang;
  for (const listener of listeners) listener(lang);
}

export const onLessonLanguage = (listener) => listeners.add(listener);
