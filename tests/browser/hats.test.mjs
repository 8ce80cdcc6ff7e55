// The hats of Ĵ and B̂ (web/lab/views/hats.js). In every engine: no text on
// the page leaves a hat to the engine's combining of U+0302, which WebKit
// does not draw over a B; each hatted letter carries its own hat glyph, above
// the letter and centred over it, in the labels, the readout's formula, the
// lesson and the caption. A screen reader hears the quantity's name. (The
// exported figure's hats: screenshots.test.mjs, engine-export.png.)
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { EVERY_ENGINE, chromiumOnly, openLab, startLab } from './harness.mjs';

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

// Each drawn hat: its letter, where it is, and the boxes of the letter's and
// the hat's glyphs (a Range gives a glyph's box in every engine).
function hatsOnPage() {
  const glyphBox = (node) => {
    const range = document.createRange();
    range.selectNodeContents(node);
    const { left, right, top, bottom } = range.getBoundingClientRect();
    return { left, right, top, bottom };
  };
  const combining = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  while (walker.nextNode()) if (walker.currentNode.data.normalize('NFD').includes('\u0302')) combining.push(walker.currentNode.data);
  const hats = [...document.querySelectorAll('.hat')].map((hat) => ({
    letter: hat.firstChild.data,
    place: hat.closest('.control')?.dataset.key ?? hat.closest('[data-part]').dataset.part,
    spoken: hat.parentElement.querySelector('.visually-hidden')?.textContent ?? null,
    hidden: hat.getAttribute('aria-hidden'),
    letterBox: glyphBox(hat.firstChild),
    hatBox: glyphBox(hat.querySelector('.hat-mark')),
  }));
  return { combining, hats };
}

test('every Ĵ and B̂ is a plain letter with a hat of its own, drawn over it', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  // The folded Beyond the box group opened, so that its F̂ is drawn too.
  await page.click('[data-part="beyond"] > summary');
  const { combining, hats } = await page.evaluate(hatsOnPage);
  assert.deepEqual(combining, []);
  const places = hats.map(({ letter, place, spoken, hidden }) => [place, letter, spoken, hidden]);
  assert.deepEqual(places, [
    ['jHat', 'J', null, 'true'], ['bHat', 'B', null, 'true'],
    ['beyond-hint', 'F', 'compensated friction', 'true'], ['fcHat', 'F', null, 'true'],
    ['plot-caption', 'J', 'nominal inertia', 'true'], ['plot-caption', 'B', 'nominal damping', 'true'],
    ['readouts', 'J', 'nominal inertia', 'true'], ['readouts', 'B', 'nominal damping', 'true'],
    ...['J', 'B', 'J', 'J', 'B', 'B'].map((letter) => ['lesson', letter, letter === 'J' ? 'nominal inertia' : 'nominal damping', 'true']),
  ]);
  for (const { letter, place, letterBox, hatBox } of hats) {
    const name = `${letter} in ${place}`;
    const width = letterBox.right - letterBox.left;
    // Raised: the hat's box starts well above the letter's, and it is over
    // the letter, its centre within the letter's width.
    assert.ok(hatBox.top < letterBox.top - 0.15 * width, `${name}: hat at ${hatBox.top}, letter at ${letterBox.top}`);
    const centre = (hatBox.left + hatBox.right) / 2;
    assert.ok(centre > letterBox.left && centre < letterBox.right + 0.25 * width, `${name}: hat centre ${centre} over ${JSON.stringify(letterBox)}`);
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a control is named by its quantity: the hatted symbol is seen, not heard', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  for (const name of ['nominal damping', 'nominal inertia']) {
    assert.equal(await page.getByRole('slider', { name, exact: true }).count(), 1, name);
    assert.equal(await page.getByRole('spinbutton', { name, exact: true }).count(), 1, name);
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the accessibility tree says "nominal damping" where the page shows B̂', chromiumOnly('reads Chromium\'s accessibility tree through Playwright'), async () => {
  const page = await openLab(lab);
  const caption = await page.locator('[data-part="plot-caption"]').ariaSnapshot();
  assert.ok(caption.includes('nominal inertia = 1 ± 0.2 kg·m², nominal damping = 0.2 ± 0.1 N·m·s/rad'), caption);
  const torque = await page.locator('.readout', { has: page.locator('[data-readout="torque"]') }).ariaSnapshot();
  for (const part of ['text: Command torque τ = nominal inertia a', 'subscript: des', 'text: + nominal damping v']) {
    assert.ok(torque.includes(part), torque);
  }
  for (const text of [caption, torque]) assert.doesNotMatch(text, /[\u0302\u02C6\u0134]/);
  assert.deepEqual(page.problems, []);
  await page.close();
});
