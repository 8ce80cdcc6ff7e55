// Beyond the box on the page (docs/lab.md#beyond-the-box), on one lab page:
// folded by default with the seed's band; the disconnected worked example
// from a link drawn as its pieces with the gap unshaded and the hull dashed,
// its readouts the core's; the range-form menus keeping the range; the link
// round trip; axe over the disconnected state. Screenshots of each state.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { after, before, test } from 'node:test';
import { SCREENSHOTS, axeViolations, chromiumOnly, core, datasets, openLab, readouts, startLab } from './harness.mjs';

const fixture = JSON.parse(readFileSync(new URL('../fixtures/beyond_box_cases.json', import.meta.url), 'utf8'));
const worked = fixture.cases[0];
// The worked example as the lab's link: v is the measured speed.
const link = '?dMax=0.05&v=0.02&vFrame=measured&vErr=0.1&fcMin=0.3&fcMax=0.4&aDes=0.5';

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

// The plot's pixel at (a_des, a), and whether the band's fill is there.
const shadedAt = (page, x, y) => page.evaluate(([ax, ay]) => {
  const { chart } = window.accelLab;
  const ratio = chart.currentDevicePixelRatio;
  const [px, py] = [chart.scales.x.getPixelForValue(ax), chart.scales.y.getPixelForValue(ay)];
  const [r, , b, alpha] = chart.ctx.getImageData(Math.round(px * ratio), Math.round(py * ratio), 1, 1).data;
  return alpha > 0 && b > r + 25;
}, [x, y]);

test('beyond the box: folded by default, the disconnected set as its pieces, the form menus, the link', chromiumOnly('one lean page for the group'), async () => {
  const page = await openLab(lab);
  await page.setViewportSize({ width: 1280, height: 1100 });
  // Folded, and the seed's lab as it was: one filled band, no pieces.
  assert.equal(await page.$eval('[data-part="beyond"]', (group) => group.open), false);
  assert.equal(await page.isVisible('[data-part="pieces-readout"]'), false);
  assert.equal(await page.evaluate(() => window.accelLab.chart.data.datasets.find((set) => set.label === 'a_max').fill), '+1');
  assert.equal(await page.evaluate(() => window.accelLab.link()).then((href) => new URL(href).search), '');
  await page.screenshot({ path: `${SCREENSHOTS}beyond-box-folded.png` });

  // The range-form menus keep the range and show only their form's controls.
  await page.click('[data-part="beyond"] > summary');
  await page.selectOption('[data-part="jForm"] select', 'range');
  let state = await page.evaluate(() => window.accelLab.getState());
  assert.deepEqual([state.jForm, state.jMin, state.jMax], ['range', 0.8, 1.2]);
  assert.deepEqual(await Promise.all(['rJ', 'jMin', 'jMax', 'pctJ'].map((key) => page.isVisible(`.control[data-key="${key}"]`))),
    [false, true, true, false]);
  await page.evaluate(() => window.accelLab.setState({ jMin: 0.7 }));
  await page.selectOption('[data-part="jForm"] select', 'pct');
  state = await page.evaluate(() => window.accelLab.getState());
  assert.deepEqual([state.jForm, state.pctJ], ['pct', 30], 'the smallest symmetric range holding [0.7, 1.2]');
  const pct = { jHat: 1, pctJ: 30, bHat: 0.2, rB: 0.1, dMax: 0.2, v: 1, aDes: 1, fcMin: 0, fcMax: 0, fcHat: 0, vErr: 0 };
  assert.equal((await readouts(page)).acceleration.value, core.bounds(pct).acceleration.join(','));
  await page.locator('[data-part="beyond"]').screenshot({ path: `${SCREENSHOTS}beyond-box-open.png` });
  // The link holds the forms and reads back to the same state.
  const again = await openLab(lab, new URL(await page.evaluate(() => window.accelLab.link())).search);
  assert.deepEqual(await again.evaluate(() => window.accelLab.getState()), await page.evaluate(() => window.accelLab.getState()));
  await again.close();

  // The disconnected worked example from a link: the group opens by itself.
  await page.goto(`${lab.url}${link}`);
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.$eval('[data-part="beyond"]', (group) => group.open), true);
  const bounds = core.bounds(worked.params);
  const shown = await readouts(page);
  assert.equal(shown.pieces.value, bounds.pieces.flat().join(','));
  assert.equal(shown.pieces.text, '[0.015000, 0.317500] ∪ [0.628333, 1.222500] rad/s²');
  assert.equal(shown.acceleration.value, bounds.acceleration.join(','));
  assert.equal(shown['worst-error'].value, String(bounds.worstError));
  assert.match(await page.textContent('[data-part="disconnected-note"]'), /no model in the box gives an acceleration in \(0\.317500, 0\.628333\) rad\/s²/);
  assert.equal(await page.isVisible('[data-part="gap-legend"]'), true);
  // The plotted hull is the core's sweep; the gap at the request stays unshaded, the pieces are shaded.
  const { aDes, ...box } = worked.params;
  const sweep = core.sweep(box, { from: -2, to: 2, points: 201 });
  const sets = await datasets(page);
  assert.deepEqual(sets.a_min.map(([, y]) => y), [...sweep.lo]);
  assert.deepEqual(sets.a_max.map(([, y]) => y), [...sweep.hi]);
  assert.equal(aDes, 0.5);
  assert.deepEqual(await Promise.all([[0.5, 0.47], [0.5, 0.2], [0.5, 0.9]].map(([x, y]) => shadedAt(page, x, y))), [false, true, true]);
  assert.equal(await page.isVisible('.candidates-group'), false);
  await page.screenshot({ path: `${SCREENSHOTS}beyond-box-disconnected.png` });
  assert.deepEqual(await axeViolations(page), []);
  // Certified: the core's certified pieces for the numbers as typed, printed outward.
  await page.evaluate(() => window.accelLab.setState({ certified: true }));
  const texts = Object.fromEntries(Object.entries({ ...worked.params, fcHat: 0 }).map(([key, value]) => [key, String(value)]));
  const certified = core.bounds({ ...texts, certified: true });
  const outward = await readouts(page);
  assert.equal(outward.pieces.value, certified.pieces.flat().join(','));
  assert.equal(outward.pieces.text, '[0.014999, 0.317501] ∪ [0.628333, 1.222501] rad/s²');
  assert.match(outward['worst-error'].text, /^at most 0\.722501/);
  // In German, a decimal comma, and a semicolon between an interval's ends, open gaps included.
  await page.evaluate(() => window.accelLab.setState({ certified: false, lang: 'de' }));
  await page.waitForFunction(() => document.documentElement.lang === 'de');
  assert.equal((await readouts(page)).pieces.text, '[0,015000; 0,317500] ∪ [0,628333; 1,222500] rad/s²');
  assert.match(await page.textContent('[data-part="disconnected-note"]'), /\(0,317500; 0,628333\) rad\/s²/);
  await page.close();
});
