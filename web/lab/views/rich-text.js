// A catalogue message as nodes: _{x} a subscript, [[x]] a key, {{slot}} the
// element's own child marked data-part (a number the lab fills, kept as it
// is), and Ĵ, B̂ with hats every engine draws. Messages are the lab's own
// constant text, yet are only ever written as text nodes: no HTML is parsed.
import { drawHats } from './hats.js';

const MARK = /_\{([^}]*)\}|\[\[(.*?)\]\]|\{\{slot\}\}/g;

// text into element, replacing what it held but its slot.
export function setRichText(element, text) {
  const slot = element.querySelector(':scope > [data-part]');
  const fragment = document.createDocumentFragment();
  let at = 0;
  for (const match of text.matchAll(MARK)) {
    fragment.append(text.slice(at, match.index));
    if (match[1] !== undefined) fragment.append(Object.assign(document.createElement('sub'), { textContent: match[1] }));
    else if (match[2] !== undefined) fragment.append(Object.assign(document.createElement('kbd'), { textContent: match[2] }));
    else if (slot) fragment.append(slot);
    at = match.index + match[0].length;
  }
  fragment.append(text.slice(at));
  drawHats(fragment);
  element.replaceChildren(fragment);
}

// The message without its marks, for an attribute or a plain label.
export const plainText = (text) => text.replace(/_\{([^}]*)\}/g, '_$1').replace(/\[\[(.*?)\]\]/g, '$1');
