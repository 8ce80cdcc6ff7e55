// Ĵ and B̂, the nominal inertia and damping, as every browser draws them.
// WebKit (Safari's engine) draws no combining circumflex (U+0302) over a B,
// neither in the page nor on a canvas, and a precomposed Ĵ is only as good as
// the font. So a hatted letter is the plain letter with a hat glyph of its
// own (U+02C6, a spacing letter every common font has) placed over it, and a
// screen reader hears the quantity's name, "nominal damping", not a
// combining character.
import { QUANTITIES } from '../state/quantities.js';

const HAT = '\u02C6';
// A letter and its combining circumflex, once the text is decomposed (Ĵ is J
// and U+0302).
const HATTED = /(\p{L})\u0302/gu;

const baseOf = (symbol) => symbol.normalize('NFD').replace(HATTED, '$1');
// The letters the lab hats, each with its quantity's name: J nominal inertia.
const SPOKEN = new Map(Object.values(QUANTITIES)
  .filter(({ symbol }) => symbol?.[0].normalize('NFD').includes('\u0302'))
  .map(({ symbol, name }) => [baseOf(symbol[0]), name]));

// text as [{ text }] and [{ letter, spoken }] in order.
export function hatParts(text) {
  const decomposed = text.normalize('NFD');
  const parts = [];
  let at = 0;
  for (const match of decomposed.matchAll(HATTED)) {
    if (match.index > at) parts.push({ text: decomposed.slice(at, match.index).normalize('NFC') });
    parts.push({ letter: match[1], spoken: SPOKEN.get(match[1]) ?? `${match[1]} hat` });
    at = match.index + match[0].length;
  }
  if (at < decomposed.length) parts.push({ text: decomposed.slice(at).normalize('NFC') });
  return parts;
}

// text as nodes for the page: each hatted letter seen with its hat and, if
// spoken, heard as its name (a label that names the quantity after its
// symbol leaves it unspoken).
export function hatNodes(text, { spoken = true } = {}) {
  return hatParts(text).map((part) => {
    if (part.text !== undefined) return document.createTextNode(part.text);
    const hatted = document.createElement('span');
    hatted.className = 'hatted';
    const seen = document.createElement('span');
    seen.className = 'hat';
    seen.setAttribute('aria-hidden', 'true');
    const mark = document.createElement('span');
    mark.className = 'hat-mark';
    mark.textContent = HAT;
    seen.append(part.letter, mark);
    hatted.append(seen);
    if (spoken) {
      const heard = document.createElement('span');
      heard.className = 'visually-hidden';
      heard.textContent = part.spoken;
      hatted.append(heard);
    }
    return hatted;
  });
}

// Gives every text node under root that has a hatted letter its hats.
export function drawHats(root) {
  const walker = root.ownerDocument.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  const found = [];
  while (walker.nextNode()) if (walker.currentNode.data.normalize('NFD').includes('\u0302')) found.push(walker.currentNode);
  for (const node of found) node.replaceWith(...hatNodes(node.data));
}

// The width of text as fillHatted draws it, in ctx's font.
export function measureHatted(ctx, text) {
  return hatParts(text).reduce((width, part) => width + ctx.measureText(part.text ?? part.letter).width, 0);
}

// text on a canvas from x (ctx.textAlign 'left') at baseline y, each hatted
// letter with its hat drawn just above the letter's top, whatever the font.
export function fillHatted(ctx, text, x, y) {
  let left = x;
  for (const part of hatParts(text)) {
    const shown = part.text ?? part.letter;
    ctx.fillText(shown, left, y);
    const letter = ctx.measureText(shown);
    if (part.letter) {
      const hat = ctx.measureText(HAT);
      const gap = letter.actualBoundingBoxAscent * 0.08;
      // The hat's lowest ink (its descent, negative above the baseline) just over the letter's top.
      const hatBaseline = y - letter.actualBoundingBoxAscent - gap - hat.actualBoundingBoxDescent;
      // Ink centre over ink centre (ink spans x - actualBoundingBoxLeft to x + actualBoundingBoxRight).
      const inkCentre = (metrics) => (metrics.actualBoundingBoxRight - metrics.actualBoundingBoxLeft) / 2;
      ctx.fillText(HAT, left + inkCentre(letter) - inkCentre(hat), hatBaseline);
    }
    left += letter.width;
  }
}
