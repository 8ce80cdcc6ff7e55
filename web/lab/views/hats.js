// Ĵ and B̂, the nominal inertia and damping, as every browser draws them.
// WebKit (Safari's engine) draws no combining circumflex (U+0302) over a B,
// neither in the page nor on a canvas, and a precomposed Ĵ is only as good as
// the font. So a hatted letter is the plain letter with a hat of its own
// over it: in the page a hat glyph (U+02C6, a spacing letter every common
// font has) placed by CSS, on a canvas two strokes. A screen reader hears the
// quantity's name, "nominal damping", not a combining character.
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

// text on a canvas from x (ctx.textAlign 'left', the font in px) at y, each hatted
// letter with a hat drawn as two strokes just above the letter's ink: no
// glyph for it, as an engine's glyph metrics for a lone hat differ.
export function fillHatted(ctx, text, x, y) {
  let left = x;
  for (const part of hatParts(text)) {
    const shown = part.text ?? part.letter;
    ctx.fillText(shown, left, y);
    const letter = ctx.measureText(shown);
    if (part.letter) {
      const em = Number(/([\d.]+)px/.exec(ctx.font)[1]);
      const centre = left + (letter.actualBoundingBoxRight - letter.actualBoundingBoxLeft) / 2;
      const base = y - letter.actualBoundingBoxAscent - 0.1 * em;
      ctx.save();
      ctx.strokeStyle = ctx.fillStyle;
      ctx.lineWidth = 0.07 * em;
      ctx.lineJoin = 'miter';
      ctx.beginPath();
      ctx.moveTo(centre - 0.2 * em, base);
      ctx.lineTo(centre, base - 0.16 * em);
      ctx.lineTo(centre + 0.2 * em, base);
      ctx.stroke();
      ctx.restore();
    }
    left += letter.width;
  }
}
