// A catalogue message as nodes: _{x} a subscript, [[x]] a key, **x** strong,
// __x__ emphasis, `x` code, ^^x^^ a cited title, {{slot}} the element's own
// child marked data-part (a number the lab fills, kept as it is) and
// {{name}} its descendant marked data-slot="name" (the lesson's numbers,
// links and buttons, each moved, never rebuilt), and Ĵ, B̂ with hats every
// engine draws. Messages are the lab's own constant text, yet are only ever
// written as text nodes: no HTML is parsed.
import { drawHats } from './hats.js';

const MARK = /_\{([^}]*)\}|\[\[(.*?)\]\]|\{\{(\w+)\}\}|\*\*(.+?)\*\*|__(.+?)__|`([^`]*)`|\^\^(.+?)\^\^/g;
// The element each mark's group makes (group 3, a slot, makes none).
const TAGS = [null, 'sub', 'kbd', null, 'strong', 'em', 'code', 'cite'];
// Marks whose contents may hold marks of their own.
const NESTING = new Set(['strong', 'em', 'cite']);

function append(parent, text, slotOf) {
  let at = 0;
  for (const match of text.matchAll(MARK)) {
    parent.append(text.slice(at, match.index));
    const group = match.findIndex((part, i) => i > 0 && part !== undefined);
    if (group === 3) {
      const slot = slotOf(match[3]);
      if (slot) parent.append(slot);
    } else {
      const element = document.createElement(TAGS[group]);
      if (NESTING.has(TAGS[group])) append(element, match[group], slotOf);
      else element.textContent = match[group];
      parent.append(element);
    }
    at = match.index + match[0].length;
  }
  parent.append(text.slice(at));
}

// text into element, replacing what it held but its slots. hats: false
// leaves Ĵ and B̂ as they are typed (the lesson's text).
export function setRichText(element, text, { hats = true } = {}) {
  const part = element.querySelector(':scope > [data-part]');
  const named = new Map([...element.querySelectorAll('[data-slot]')]
    .filter((slot) => slot.parentElement.closest('[data-slot], [data-text]') === element.closest('[data-text]') || slot.parentElement === element)
    .map((slot) => [slot.dataset.slot, slot]));
  const fragment = document.createDocumentFragment();
  append(fragment, text, (name) => (name === 'slot' ? part : named.get(name)));
  if (hats) drawHats(fragment);
  element.replaceChildren(fragment);
}

// The message without its marks, for an attribute or a plain label.
export const plainText = (text) => text.replace(/_\{([^}]*)\}/g, '_$1').replace(/\[\[(.*?)\]\]/g, '$1')
  .replace(/\*\*(.+?)\*\*|__(.+?)__|\^\^(.+?)\^\^/g, '$1$2$3').replace(/`([^`]*)`/g, '$1');
