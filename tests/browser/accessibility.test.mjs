// axe-core's WCAG 2 A/AA and best-practice rules on the lab, as it opens, at
// both sizes, and with an input that breaks a rule. axe is run through the
// DevTools protocol, so the page's Content-Security-Policy stays as served.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { after, before, test } from 'node:test';
import { VIEWPORTS, openLab, startLab } from './harness.mjs';

const axeSource = await readFile(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

async function violations(page) {
  await page.evaluate(axeSource);
  const result = await page.evaluate(() =>
    window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'best-practice'] }));
  return result.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.map((n) => n.target.join(' ')).join(', ')})`);
}

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

for (const [size, viewport] of Object.entries(VIEWPORTS)) {
  test(`no axe violations at ${size} size`, async () => {
    const page = await openLab(lab, '', viewport);
    assert.deepEqual(await violations(page), []);
    await page.fill('#lab-rJ-box', '1');
    assert.deepEqual(await violations(page), []);
    assert.deepEqual(page.problems, []);
    await page.close();
  });
}

test('no axe violations in embed mode, with and without controls', async () => {
  for (const query of ['?embed=1', '?embed=1&controls=none&presets=none']) {
    const page = await openLab(lab, query, VIEWPORTS.phone);
    assert.deepEqual(await violations(page), [], query);
    assert.deepEqual(page.problems, []);
    await page.close();
  }
});

test('every control is reachable with Tab', async () => {
  const page = await openLab(lab);
  await page.evaluate(() => {
    window.focused = new Set();
    document.addEventListener('focusin', (event) => window.focused.add(event.target));
  });
  const stops = await page.$$eval('input, button, summary', (elements) => elements.length);
  for (let i = 0; i < stops + 2; i++) await page.keyboard.press('Tab');
  // Native radios are one Tab stop: the checked one. The link field shows
  // only when the clipboard is unavailable.
  const missed = await page.evaluate(() => [...document.querySelectorAll('input, button, summary')]
    .filter((element) => !window.focused.has(element) && !(element.type === 'radio' && !element.checked)
      && !element.hidden)
    .map((element) => element.id || element.textContent));
  assert.deepEqual(missed, []);
  assert.deepEqual(page.problems, []);
  await page.close();
});
