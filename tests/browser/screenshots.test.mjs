// Screenshots of the default view, of each preset and of certified mode, at
// a laptop's and a phone's size, into build/screenshots/ (not committed) for
// a person to look at: the band shaded, the lines distinguishable, the text
// legible. In every engine: the default view, an error, certified mode and
// the exported figure, to compare the engines (the hats of Ĵ and B̂ among
// them). (Dark mode and 200 % zoom: accessibility.test.mjs.)
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import {
  EVERY_ENGINE, SCREENSHOTS as outDir, VIEWPORTS, chromiumOnly, fixtures, openLab, startLab,
} from './harness.mjs';

const slug = (name) => name.toLowerCase().replace(/[^a-z0-9]+/g, '-');

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('each engine: the default view, an error, certified mode and the exported figure', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  await page.screenshot({ path: `${outDir}engine-default.png` });
  await page.fill('#lab-rJ-box', '1');
  await page.screenshot({ path: `${outDir}engine-error.png` });
  await page.fill('#lab-rJ-box', '0.2');
  await page.getByRole('switch', { name: 'Certified' }).check();
  await page.screenshot({ path: `${outDir}engine-certified.png`, fullPage: true });
  // The PNG the button downloads, drawn over the page: its Blob is caught on
  // its way to the download link.
  await page.evaluate(() => {
    const createObjectURL = URL.createObjectURL.bind(URL);
    URL.createObjectURL = (blob) => {
      window.exportedFigure = blob;
      return createObjectURL(blob);
    };
  });
  await page.click('[data-part="download-png"]');
  await page.waitForFunction(() => Boolean(window.exportedFigure));
  const size = await page.evaluate(async () => {
    const image = await createImageBitmap(window.exportedFigure);
    const canvas = Object.assign(document.createElement('canvas'), { width: image.width, height: image.height });
    canvas.getContext('2d').drawImage(image, 0, 0);
    Object.assign(canvas.style, { position: 'fixed', left: '0', top: '0', width: `${image.width / 2}px`, zIndex: '10' });
    document.body.append(canvas);
    return [image.width, image.height];
  });
  assert.deepEqual(size, [1920, 1200]);
  await page.screenshot({ path: `${outDir}engine-export.png` });
  assert.deepEqual(page.problems, []);
  await page.close();
});

const EVERY_PRESET = chromiumOnly('every preset at two sizes, for a person to look at; every engine takes the four above');
for (const [size, viewport] of Object.entries(VIEWPORTS)) {
  test(`screenshots at ${size} ${viewport.width}x${viewport.height}`, EVERY_PRESET, async () => {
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

