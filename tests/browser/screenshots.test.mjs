// Screenshots of the default view, of each preset and of certified mode, at
// a laptop's and a phone's size, into build/screenshots/ (not committed) for
// a person to look at: the band shaded, the lines distinguishable, the text
// legible. (Dark mode and 200 % zoom: accessibility.test.mjs.)
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { SCREENSHOTS as outDir, VIEWPORTS, fixtures, openLab, startLab } from './harness.mjs';

const slug = (name) => name.toLowerCase().replace(/[^a-z0-9]+/g, '-');

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

for (const [size, viewport] of Object.entries(VIEWPORTS)) {
  test(`screenshots at ${size} ${viewport.width}x${viewport.height}`, async () => {
    const page = await openLab(lab, '', { viewport });
    await page.screenshot({ path: `${outDir}${size}-default.png` });
    await page.screenshot({ path: `${outDir}${size}-default-full.png`, fullPage: true });
    for (const preset of fixtures.presets) {
      await page.getByRole('button', { name: preset.name, exact: true }).click();
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.screenshot({ path: `${outDir}${size}-${slug(preset.name)}.png` });
    }
    await page.getByRole('switch', { name: 'Certified' }).check();
    await page.screenshot({ path: `${outDir}${size}-certified.png`, fullPage: true });
    await page.fill('#lab-rJ-box', '1');
    await page.screenshot({ path: `${outDir}${size}-invalid-box.png`, fullPage: size === 'desktop' });
    // Nothing may stick out sideways: a phone must not scroll horizontally.
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `page is ${overflow}px wider than the viewport`);
    assert.deepEqual(page.problems, []);
    await page.close();
  });
}

