// The lesson's words: every element of lesson.html (and every control the
// views add) marked data-text="key" shows that catalogue message, its
// numbers, links and buttons kept in their slots (rich-text.js); the meta
// description takes its message as its content, and the document its title
// (lessonText.document.1; the single file's lesson has the lab's <head>). Written when the lesson
// starts and again when its language changes; with the document's lang and
// dir, so a screen reader speaks the lesson in its language.
import { LANGUAGES } from '../../lab/state/i18n.js';
import { setRichText } from '../../lab/views/rich-text.js';

export function translateLesson(document, lang, t) {
  document.documentElement.lang = lang;
  document.documentElement.dir = LANGUAGES[lang].dir;
  document.title = t('lessonText.document.1');
  for (const element of document.querySelectorAll('[data-text]')) {
    if (element.tagName === 'META') element.content = t(element.dataset.text);
    else setRichText(element, t(element.dataset.text), { hats: false });
  }
}
