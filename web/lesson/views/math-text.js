// The lesson's sentences are plain strings with subscripts written as in
// the text of the lesson (a_min, J_max, r_B, a_des); this turns them into
// text and <sub> nodes, the numbers in the lesson's language's writing
// (decimal-comma.js). Text only: a sentence is never parsed as markup.
import { localNumbers } from '../../lab/state/decimal-comma.js';
import { lessonLanguage } from '../state/language.js';

const SUBSCRIPTED = /(Ĵ|B̂|[A-Za-z])_(min|max|des|J|B|D)\b/g;

export function mathNodes(text) {
  const written = localNumbers(text, lessonLanguage());
  const nodes = [];
  let last = 0;
  for (const match of written.matchAll(SUBSCRIPTED)) {
    nodes.push(written.slice(last, match.index), match[1]);
    const sub = document.createElement('sub');
    sub.textContent = match[2];
    nodes.push(sub);
    last = match.index + match[0].length;
  }
  nodes.push(written.slice(last));
  return nodes.filter((node) => node !== '');
}

export function showMath(element, text) {
  element.replaceChildren(...mathNodes(text));
}
