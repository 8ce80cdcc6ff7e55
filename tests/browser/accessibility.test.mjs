// Accessibility. axe-core's WCAG 2 A/AA and best-practice rules over every
// view a student reaches: the default view at both sizes, each preset,
// certified mode, an input that breaks a rule, the data table and keyboard
// help open, embed mode, dark mode, 200 % zoom (saving screenshots of the
// last two). A walk with the
// keyboard alone reaches and operates every control in reading order; the
// sliders' keys, their spoken values, the live region and the chart's text
// alternative say what the lesson needs.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import {
  SCREENSHOTS, VIEWPORTS, axeViolations, certifiedBounds, core, exactBounds, fixtures, openLab, readouts, startLab,
} from './harness.mjs';

const defaults = fixtures.defaults;
const state = (page) => page.evaluate(() => window.accelLab.getState());
// A focusable element by its id or part, a radio by its value, anything else
// by its text; as source, to run in the page.
const NAME_OF = `(element) => element.id || element.dataset.part
  || (element.type === 'radio' ? 'radio ' + element.value : element.textContent.trim())`;
const focused = (page) => page.evaluate(`(() => {
  const element = document.activeElement;
  return { name: (${NAME_OF})(element), id: element.id, tag: element.tagName, type: element.type,
    text: element.textContent.trim(), dataset: { ...element.dataset }, inLab: Boolean(element.closest('.accel-lab')) };
})()`);

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

test('no axe violations: the default view, every preset, certified, a broken rule, the data and the help open', async () => {
  const page = await openLab(lab);
  assert.deepEqual(await axeViolations(page), [], 'default');
  for (const preset of fixtures.presets) {
    await page.getByRole('button', { name: preset.name, exact: true }).click();
    assert.deepEqual(await axeViolations(page), [], preset.name);
  }
  await page.getByRole('switch', { name: 'Certified' }).check();
  assert.deepEqual(await axeViolations(page), [], 'certified');
  await page.getByRole('button', { name: 'Show data' }).click();
  await page.getByText('Keyboard help').click();
  assert.deepEqual(await axeViolations(page), [], 'certified, data and help open');
  await page.fill('#lab-rJ-box', '1');
  assert.deepEqual(await axeViolations(page), [], 'certified, a broken rule');
  await page.getByRole('switch', { name: 'Certified' }).uncheck();
  assert.deepEqual(await axeViolations(page), [], 'a broken rule');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('no axe violations on a phone, in embed mode, in dark mode, certified, with samples, pins and the velocity sweep', async () => {
  const views = [
    ['phone', '', { viewport: VIEWPORTS.phone }],
    ['embed', '?embed=1', { viewport: VIEWPORTS.phone }],
    ['embed, nothing to click', '?embed=1&controls=none&presets=none', { viewport: VIEWPORTS.phone }],
    ['dark, broken rules', '?rJ=1&sJ=2&aFrom=3', { colorScheme: 'dark' }],
    ['certified, phone', '?certified=1', { viewport: VIEWPORTS.phone }],
    ['certified, dark, ends not the nearest doubles', '?certified=1&aDes=1e300&v=1e-300', { colorScheme: 'dark' }],
    ['certified embed with its switch', '?embed=1&certified=1&controls=aDes,certified', { viewport: VIEWPORTS.phone }],
    ['sampled models and two pins', '?samples=2000&sampleDist=normal&pin=default-example,negative-acceleration', {}],
    ['the band across velocity, sampled, dark phone', '?sweep=v&samples=300&pin=default-example',
      { viewport: VIEWPORTS.phone, colorScheme: 'dark' }],
  ];
  for (const [name, path, options] of views) {
    const page = await openLab(lab, path, options);
    assert.deepEqual(await axeViolations(page), [], name);
    assert.deepEqual(page.problems, [], name);
    await page.close();
  }
});

test('dark mode: no axe violations, and the chart takes the palette of the screen and changes with it', async () => {
  const page = await openLab(lab, '', { colorScheme: 'dark' });
  await page.screenshot({ path: `${SCREENSHOTS}desktop-dark.png` });
  await page.getByRole('button', { name: 'Show data' }).click();
  await page.getByText('Keyboard help').click();
  assert.deepEqual(await axeViolations(page), []);
  await page.screenshot({ path: `${SCREENSHOTS}desktop-dark-full.png`, fullPage: true });
  // The lab's custom properties and the colours each dataset is drawn in.
  const colours = () => page.evaluate(() => {
    const style = getComputedStyle(document.querySelector('.accel-lab'));
    const sets = Object.fromEntries(window.accelLab.chart.data.datasets.map((set) => [set.label, set.borderColor]));
    return {
      css: ['--band', '--nominal', '--selected', '--panel'].map((name) => style.getPropertyValue(name).trim()),
      chart: [sets.a_max, sets['nominal a'], sets['selected a'], sets['band end']],
    };
  });
  const dark = await colours();
  assert.deepEqual(dark.chart, dark.css);
  assert.equal(dark.css[3], '#18202a');
  await page.emulateMedia({ colorScheme: 'light' });
  // The media query's change event comes after emulateMedia returns.
  await page.waitForFunction(() => window.accelLab.chart.data.datasets[0].borderColor === '#ffffff');
  const light = await colours();
  assert.deepEqual(light.chart, light.css);
  assert.equal(light.css[3], '#ffffff');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('at 200 % zoom and with reduced motion: nothing scrolls sideways, the plot does not stick, nothing moves', async () => {
  // A 1280x800 window at 200 %: 640x400 CSS pixels.
  const page = await openLab(lab, '', { viewport: { width: 640, height: 400 }, deviceScaleFactor: 2, reducedMotion: 'reduce' });
  await page.screenshot({ path: `${SCREENSHOTS}zoom-200.png` });
  await page.screenshot({ path: `${SCREENSHOTS}zoom-200-full.png`, fullPage: true });
  assert.deepEqual(await axeViolations(page), []);
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth));
  assert.equal(await page.$eval('.figure', (figure) => getComputedStyle(figure).position), 'static');
  // Text sticks out of no panel.
  const outside = await page.$$eval('.panel *', (elements) => elements
    .filter((element) => !element.closest('.table-scroll, .visually-hidden') && element.getClientRects().length)
    .filter((element) => element.getBoundingClientRect().right > element.closest('.panel').getBoundingClientRect().right + 0.5)
    .map((element) => element.className || element.tagName));
  assert.deepEqual(outside, []);
  await page.focus('#lab-aDes-slider');
  await page.keyboard.press('ArrowRight');
  await page.getByRole('button', { name: 'Show data' }).click();
  assert.deepEqual(await page.evaluate(() => [document.getAnimations().length, window.accelLab.chart.options.animation]), [0, false]);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The point of a grid of stride after (direction 1) or before (-1) value.
function gridPoint(value, stride, direction) {
  const k = Math.round(value / stride * 1e6) / 1e6;
  const index = direction > 0 ? Math.floor(k) + 1 : Math.ceil(k) - 1;
  return Number((index * stride).toFixed(6));
}

// One slider from the keyboard: each key's value in the state and the box.
async function operateSlider(page, key) {
  const { min, max, step } = await page.$eval(`#lab-${key}-slider`, (slider) => ({
    min: Number(slider.min), max: Number(slider.max), step: Number(slider.step) * 10,
  }));
  const start = (await state(page))[key];
  const clamp = (x) => Math.min(max, Math.max(min, x));
  const moves = [
    ['ArrowRight', clamp(gridPoint(start, step, 1))], ['ArrowLeft', start],
    ['Shift+ArrowUp', clamp(gridPoint(start, step / 10, 1))], ['Shift+ArrowDown', start],
    ['PageUp', clamp(gridPoint(start, step * 10, 1))], ['End', max], ['PageDown', clamp(gridPoint(max, step * 10, -1))], ['Home', min],
  ];
  for (const [press, expected] of moves) {
    await page.keyboard.press(press);
    assert.equal((await state(page))[key], expected, `${key} ${press}`);
    assert.equal(Number(await page.inputValue(`#lab-${key}-box`)), expected, `${key} box after ${press}`);
  }
  return start;
}

// Tab, then operate whatever has focus, until focus leaves the lab. Returns
// the stops in order.
async function keyboardWalk(page) {
  const stops = [];
  for (let i = 0; i < 200; i++) {
    await page.keyboard.press('Tab');
    const stop = await focused(page);
    if (stop.tag === 'BODY' || stops.some((s) => s.name === stop.name)) break;
    // The page's own link around the lab (to the lesson) is no control of it.
    if (stop.tag === 'A' && !stop.inLab) continue;
    stops.push(stop);
    if (stop.type === 'range') {
      const key = stop.id.replace(/^lab-|-slider$/g, '');
      const start = await operateSlider(page, key);
      // The box is the next stop: type the start back.
      await page.keyboard.press('Tab');
      const box = await focused(page);
      assert.equal(box.id, `lab-${key}-box`);
      stops.push(box);
      await page.keyboard.press('ControlOrMeta+A');
      await page.keyboard.type(String(start));
      assert.equal((await state(page))[key], start, `${key} typed back`);
    } else if (stop.type === 'number' && (await state(page))[stop.id.replace(/^lab-|-box$/g, '')] === null) {
      // An explicit model value, empty: typed, then emptied again.
      const key = stop.id.replace(/^lab-|-box$/g, '');
      await page.keyboard.type('0.5');
      assert.equal((await state(page))[key], 0.5, `${key} typed`);
      for (let k = 0; k < 3; k++) await page.keyboard.press('Backspace');
      assert.equal((await state(page))[key], null, `${key} emptied`);
    } else if (stop.type === 'number') {
      const key = stop.id.replace(/^lab-|-box$/g, '');
      const start = (await state(page))[key];
      const step = Number(await page.$eval(`#${stop.id}`, (box) => box.step));
      await page.keyboard.press('ArrowUp');
      assert.equal((await state(page))[key], start + step, `${key} ArrowUp`);
      await page.keyboard.press('ArrowDown');
      assert.equal((await state(page))[key], start, `${key} ArrowDown`);
    } else if (stop.type === 'radio') {
      const before = await state(page);
      await page.keyboard.press('ArrowDown');
      const next = await focused(page);
      assert.notEqual(next.name, stop.name);
      assert.notDeepEqual((await state(page)).sJ, before.sJ);
      stops.push(next);
      await page.keyboard.press('ArrowUp');
      assert.deepEqual(await state(page), before);
    } else if (stop.id === 'lab-language') {
      // The language menu: its own tests switch it (share-dialog.test.mjs).
    } else if (stop.tag === 'SELECT') {
      // A menu: the arrows pick the next choice and back.
      const key = stop.id.replace(/^lab-|-menu$/g, '');
      const start = (await state(page))[key];
      // From the last choice (a preset may have picked it), up and back down.
      const last = await page.$eval(`#${stop.id}`, (menu) => menu.selectedIndex === menu.options.length - 1);
      const [there, back] = last ? ['ArrowUp', 'ArrowDown'] : ['ArrowDown', 'ArrowUp'];
      await page.keyboard.press(there);
      assert.notEqual((await state(page))[key], start, `${key} ${there}`);
      await page.keyboard.press(back);
      assert.equal((await state(page))[key], start, `${key} ${back}`);
    } else if (stop.id === 'lab-yLock-switch') {
      await page.keyboard.press('Space');
      assert.equal((await state(page)).yLock, false, 'Space switches yLock off');
      await page.keyboard.press('Space');
      assert.equal((await state(page)).yLock, true, 'Space switches yLock on');
    } else if (stop.text === 'Add 100 more') {
      const before = (await state(page)).samples;
      await page.keyboard.press('Enter');
      assert.equal((await state(page)).samples, before + 100);
      assert.match((await readouts(page))['sample-coverage'].text, /%$/);
    } else if (stop.text === 'Pin this band') {
      await page.keyboard.press('Enter');
      assert.equal((await state(page)).pin.length, 1);
      assert.equal((await readouts(page))['pinned-acceleration'].value, '0,0');
    } else if (stop.text === 'Clear pins') {
      await page.keyboard.press('Enter');
      assert.deepEqual((await state(page)).pin, []);
    } else if (stop.type === 'checkbox') {
      // The certified switch: Space turns it on, and off again.
      await page.keyboard.press('Space');
      const now = await state(page);
      assert.equal(now.certified, true, 'Space switches certified on');
      const params = Object.fromEntries(Object.keys(defaults).map((key) => [key, now[key]]));
      assert.equal((await readouts(page)).acceleration.value, certifiedBounds(params).acceleration.join(','));
      await page.keyboard.press('Space');
      assert.equal((await state(page)).certified, false, 'Space switches certified off');
    } else if (stop.dataset.preset) {
      await page.keyboard.press('Enter');
      assert.equal(await page.$eval(`[data-preset="${stop.dataset.preset}"]`, (b) => b.getAttribute('aria-pressed')), 'true');
    } else if (stop.tag === 'SUMMARY') {
      await page.keyboard.press('Enter');
      assert.equal(await page.$eval('.keyboard-help', (details) => details.open), true);
    } else if (stop.text === 'Reset everything') {
      await page.keyboard.press('Space');
      const { preset, ...reset } = await state(page);
      assert.deepEqual(reset, { ...defaults, sJ: 0.5, sB: 0.5, sD: -0.5, aFrom: -2, aTo: 2, vFrom: -2, vTo: 2, actualJ: null,
        actualB: null, actualD: null, certified: false, hide: [], samples: 0, sampleSeed: 1, sampleDist: 'uniform',
        sweep: 'aDes', pin: [], yLock: true, lock: [], lang: 'en',
        // Beyond the box, folded: the seed's box in every form (docs/lab.md#beyond-the-box).
        fcMin: 0, fcMax: 0, fcHat: 0, vErr: 0, pctJ: 20, jMin: 0.8, jMax: 1.2, pctB: 50, bMin: 0.1, bMax: 0.3, dMin: -0.2,
        jForm: 'pm', bForm: 'pm', dForm: 'pm', vFrame: 'v' });
    } else if (stop.text === 'Fullscreen') {
      await page.keyboard.press('Enter');
      await page.waitForFunction(() => document.fullscreenElement?.matches('.accel-lab'));
      await page.keyboard.press('Enter');
      await page.waitForFunction(() => document.fullscreenElement === null);
    } else if (stop.text === 'Share and embed…') {
      // The dialog takes focus, and gives it back when Esc closes it.
      await page.keyboard.press('Enter');
      await page.waitForFunction(() => document.activeElement.closest('dialog[open]'));
      await page.keyboard.press('Escape');
      await page.waitForFunction(() => document.activeElement.dataset.action === 'share' && !document.querySelector('dialog'));
    } else if (stop.text === 'Copy link') {
      await page.keyboard.press('Enter');
      await page.getByText('Link copied.').waitFor();
    } else if (stop.text.startsWith('Download')) {
      const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Enter')]);
      assert.match(download.suggestedFilename(), /^accel-band_.*\.(png|csv)$/);
    } else if (stop.text === 'Show data') {
      await page.keyboard.press('Enter');
      assert.equal(await page.textContent('[data-part="data-toggle"]'), 'Hide data');
    } else if (stop.id === 'lab-plot-data') {
      await page.keyboard.press('PageDown');
      // The browser may scroll smoothly.
      await page.waitForFunction(() => document.getElementById('lab-plot-data').scrollTop > 0);
    } else {
      assert.fail(`a Tab stop this walk does not know: ${JSON.stringify(stop)}`);
    }
  }
  return stops;
}

test('the keyboard alone reaches and operates every control, in reading order', async () => {
  const page = await openLab(lab);
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(lab.url).origin });
  const stops = await keyboardWalk(page);
  // Every focusable element of the lab, in document order; radios are one stop
  // (the walk moves to the next with the arrows), the link field shows only
  // when the clipboard is blocked and the Reveal button while a part is hidden.
  const expected = await page.evaluate(`[...document.querySelectorAll('.accel-lab :is(input, select, button, summary, [tabindex="0"])')]
    .filter((element) => !element.closest('[hidden]') && !(element.type === 'radio' && !['0', '1'].includes(element.value)))
    .map(${NAME_OF})`);
  assert.deepEqual(stops.map((stop) => stop.name), expected);
  assert.deepEqual((await readouts(page)).acceleration.value, exactBounds(defaults).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('on a phone a control taking focus is never hidden under the sticky plot', async () => {
  const page = await openLab(lab, '', { viewport: VIEWPORTS.phone, colorScheme: 'dark' });
  await page.screenshot({ path: `${SCREENSHOTS}phone-dark.png` });
  const hidden = [];
  for (const direction of ['Tab', 'Shift+Tab']) {
    for (let i = 0; i < 60; i++) {
      await page.keyboard.press(direction);
      const covered = await page.evaluate(() => {
        const element = document.activeElement;
        if (element === document.body) return null;
        const box = element.getBoundingClientRect();
        const hit = document.elementFromPoint(box.left + box.width / 2, box.top + Math.min(box.height / 2, 8));
        return hit && (element.contains(hit) || hit.contains(element)) ? '' : element.id || element.textContent.trim();
      });
      if (covered === null) break;
      if (covered) hidden.push(`${direction}: ${covered}`);
    }
  }
  assert.deepEqual(hidden, []);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// At 390x844 the readouts are a long scroll below the sticky plot: while a
// control changes, the strip under the plot shows the readouts it moves,
// the same text as the readouts, and goes when the controls lose focus.
test('on a phone, while a control changes, the strip under the sticky plot shows the readouts it moves', async () => {
  const page = await openLab(lab, '', { viewport: VIEWPORTS.phone });
  const strip = () => page.evaluate(() => {
    const element = document.querySelector('[data-part="readout-strip"]');
    const figure = document.querySelector('.figure').getBoundingClientRect();
    const box = element.getBoundingClientRect();
    return {
      shown: getComputedStyle(element).display !== 'none',
      items: Object.fromEntries([...element.querySelectorAll('[data-strip]')].map((item) => [item.dataset.strip, item.lastChild.data.trim()])),
      inView: box.top >= 0 && box.bottom <= innerHeight && box.top >= figure.top && box.bottom <= figure.bottom,
      figureTop: figure.top,
    };
  });
  assert.equal((await strip()).shown, false);
  await page.focus('#lab-rJ-slider');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => window.accelLab.getState().rJ === 0.21);
  const now = await readouts(page);
  const [lo, hi] = now.acceleration.text.replace(/^\[|\] rad\/s²$/g, '').split(', ');
  const changing = await strip();
  assert.deepEqual(changing, {
    shown: true, inView: true, figureTop: 0,
    items: { aMin: `${lo} rad/s²`, aMax: `${hi} rad/s²`, worst: now['worst-error'].text },
  });
  assert.deepEqual(now.acceleration.value, exactBounds({ ...defaults, rJ: 0.21 }).acceleration);
  // The slider stays in view under the plot and its strip.
  const slider = await page.$eval('#lab-rJ-slider', (element) => {
    const box = element.getBoundingClientRect();
    return { top: box.top, bottom: box.bottom, plotBottom: document.querySelector('.figure').getBoundingClientRect().bottom };
  });
  assert.ok(slider.top >= slider.plotBottom && slider.bottom <= 844, JSON.stringify(slider));
  await page.screenshot({ path: `${SCREENSHOTS}phone-strip.png` });
  assert.deepEqual(await axeViolations(page), []);
  // The request moves the torque too; the model's position its acceleration.
  await page.focus('#lab-aDes-slider');
  assert.deepEqual(Object.keys((await strip()).items), ['torque', 'aMin', 'aMax', 'worst']);
  await page.focus('#lab-sJ-slider');
  assert.deepEqual(Object.keys((await strip()).items), ['aMin', 'aMax', 'worst', 'selected']);
  // Certified, the strip prints the ends as the readouts do (the exact digits here).
  await page.evaluate(() => window.accelLab.setState({ certified: true }));
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => window.accelLab.getState().sJ === 0.45);
  const certified = await readouts(page);
  assert.deepEqual(Object.values((await strip()).items).slice(0, 2),
    certified.acceleration.text.replace(/^\[|\] rad\/s²$/g, '').split(', ').map((end) => `${end} rad/s²`));
  await page.evaluate(() => document.activeElement.blur());
  assert.equal((await strip()).shown, false);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a slider says its value in words and units, and reaches every value from the keyboard', async () => {
  const page = await openLab(lab);
  const spoken = (key) => page.getAttribute(`#lab-${key}-slider`, 'aria-valuetext');
  assert.equal(await spoken('aDes'), 'requested acceleration 1.00 radians per second squared');
  assert.equal(await spoken('jHat'), 'nominal inertia 1.00 kilogram square metres');
  assert.equal(await spoken('sD'), 'disturbance position minus 0.50');
  await page.fill('#lab-rJ-box', '0.123456');
  assert.equal(await spoken('rJ'), 'inertia half-width 0.123456 kilogram square metres');
  // From a typed value each key goes to the next point of its grid.
  await page.focus('#lab-rJ-slider');
  for (const [press, value] of [['Shift+ArrowRight', 0.124], ['ArrowRight', 0.13], ['Shift+ArrowLeft', 0.129], ['PageUp', 0.2]]) {
    await page.keyboard.press(press);
    assert.equal((await state(page)).rJ, value, press);
  }
  await page.focus('#lab-v-slider');
  await page.keyboard.press('Home');
  assert.equal(await spoken('v'), 'joint velocity minus 3.00 radians per second');
  assert.deepEqual((await readouts(page)).acceleration.value, exactBounds({ ...defaults, rJ: 0.2, v: -3 }).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the live region says what changed in the result once the input pauses', async () => {
  const page = await openLab(lab);
  const live = page.locator('[data-part="announcer"]');
  assert.equal(await live.getAttribute('role'), 'status');
  assert.equal(await live.textContent(), '');
  const say = (x) => (x < 0 ? `minus ${(-x).toFixed(3)}` : x.toFixed(3));
  const unit = 'radians per second squared';

  // Three quick steps: one announcement, for where they ended.
  await page.focus('#lab-aDes-slider');
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowLeft');
  assert.equal(await live.textContent(), '');
  const params = { ...defaults, aDes: 0.85 };
  const b = core.bounds(params);
  const a = core.actual(params, core.selectedModel(params, fixtures.positions.interior));
  await page.waitForFunction(() => document.querySelector('[data-part="announcer"]').textContent !== '');
  assert.equal(await live.textContent(), `Acceleration range now ${say(b.acceleration[0])} to ${say(b.acceleration[1])} ${unit}, `
    + `worst error ${say(b.worstError)}; selected model now ${say(a.acceleration)} ${unit}.`);

  // An input that breaks a rule, then only the selected model changing.
  const next = async (action) => {
    const before = await live.textContent();
    await action();
    await page.waitForFunction((text) => document.querySelector('[data-part="announcer"]').textContent !== text, before);
    return live.textContent();
  };
  assert.equal(await next(() => page.fill('#lab-rJ-box', '1')), 'Acceleration range now none, while an input breaks a rule.');
  await next(() => page.fill('#lab-rJ-box', '0.2'));
  const upper = core.actual(params, core.selectedModel(params, fixtures.positions.upper));
  assert.equal(await next(() => page.getByRole('radio', { name: 'Upper-parameter example' }).check()),
    `Selected model now ${say(upper.acceleration)} ${unit}.`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the chart is an image with a current description, and its data is a table, shown on request', async () => {
  const page = await openLab(lab, '?preset=negative-acceleration');
  const canvas = page.getByRole('img', { name: 'Plot of the acceleration band over the requested acceleration' });
  const description = await canvas.evaluate((element) => element.getAttribute('aria-describedby').split(' ')
    .map((id) => document.getElementById(id).textContent).join(' '));
  const params = { ...defaults, aDes: -1 };
  const sweep = core.sweep(params, { from: -2, to: 2, points: 201 });
  const last = sweep.aDes.length - 1;
  for (const part of ['At a_des = -1.000000 rad/s² the band is [-1.625000, -0.583333] rad/s²',
    `from [${sweep.lo[0].toFixed(6)}, ${sweep.hi[0].toFixed(6)}] rad/s² at a_des = -2.000000 rad/s²`,
    `to [${sweep.lo[last].toFixed(6)}, ${sweep.hi[last].toFixed(6)}] rad/s² at a_des = 2.000000 rad/s²`,
    'nominal line (dashed)', 'selected model (diamonds)']) {
    assert.ok(description.includes(part), `description has ${part}: ${description}`);
  }

  // The table is there for assistive technology before it is shown.
  const table = page.getByRole('table', { name: /The plotted values/ });
  const region = page.locator('#lab-plot-data');
  assert.equal(await canvas.getAttribute('aria-details'), 'lab-plot-data');
  const shown = async () => (await region.boundingBox()).width > 100;
  assert.equal(await shown(), false);
  const rows = await table.locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.cells].map((td) => td.textContent)));
  assert.equal(rows.length, sweep.aDes.length);
  assert.deepEqual(rows[0], [sweep.aDes[0], sweep.lo[0], sweep.hi[0]].map((x) => x.toFixed(6)).concat(rows[0][3]));
  assert.equal(await region.getAttribute('tabindex'), null);

  await page.getByRole('button', { name: 'Show data' }).click();
  assert.equal(await shown(), true);
  assert.equal(await region.getAttribute('tabindex'), '0');
  await page.getByRole('button', { name: 'Hide data' }).click();
  assert.equal(await shown(), false);
  assert.equal(await region.getAttribute('tabindex'), null);
  assert.deepEqual(page.problems, []);
  await page.close();
});
