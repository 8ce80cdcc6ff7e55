// The teacher's tools: the Share and embed dialog (its link reproduces its
// preview, its iframe snippet fits its content with no host script), the
// Fullscreen button, locks, the language switch, the theme, and the events
// an embed posts with events=1, each against the lab as a student and a host
// page of another origin meet it.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname } from 'node:path';
import { after, before, test } from 'node:test';
import {
  EVERY_ENGINE, PORTABLE, SCREENSHOTS, axeViolations, chromiumOnly, contentFrame, exactBounds, fixtures, openEmbed, openLab, readouts,
  startLabWithHost, watchedPage,
} from './harness.mjs';
import { LANGUAGES } from '../../web/lab/state/i18n.js';
import { plainText } from '../../web/lab/views/rich-text.js';

let both;
let bare;
const SITE = new URL('../../build/site/', import.meta.url);
const TYPES = { '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml' };
// A course page of another origin that holds one snippet: with no script at
// all, or with scripts allowed (a host's own, or the mount snippet's, which
// loads the lab's bundle from a copy of the site the course page serves at
// accel-lab/, as a host without CORS from the lab's server would).
function startBareHost(labOrigin) {
  let body = '';
  let scripts = false;
  const server = createServer(async (request, response) => {
    if (request.url.startsWith('/accel-lab/')) {
      const name = request.url.slice('/accel-lab/'.length).split('?')[0];
      const bytes = /^[\w.-]+$/.test(name) ? await readFile(new URL(name, SITE)).catch(() => null) : null;
      response.writeHead(bytes ? 200 : 404, { 'Content-Type': TYPES[extname(name)] ?? 'application/octet-stream' });
      response.end(bytes);
      return;
    }
    const policy = scripts
      ? `default-src 'none'; style-src 'self' 'unsafe-inline'; script-src 'self' 'unsafe-inline' 'wasm-unsafe-eval'; connect-src 'self'; img-src data: blob:; frame-src ${labOrigin}`
      : `default-src 'none'; style-src 'unsafe-inline'; img-src data:; frame-src ${labOrigin}`;
    response.writeHead(200, { 'Content-Type': 'text/html', 'Content-Security-Policy': policy });
    response.end(`<!doctype html><html lang="en"><head><title>Course page</title><link rel="icon" href="data:,"></head><body style="margin: 0">${body}</body></html>`);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({
    url: `http://127.0.0.1:${server.address().port}/`,
    holding(snippet, { withScripts = false } = {}) {
      body = snippet;
      scripts = withScripts;
      return this.url;
    },
    close: () => new Promise((done) => server.close(done)),
  })));
}
before(async () => {
  both = await startLabWithHost();
  bare = await startBareHost(new URL(both.lab.url).origin);
});
after(async () => {
  await both?.close();
  await bare?.close();
});

const { defaults } = fixtures;
const state = (page) => page.evaluate(() => window.accelLab.getState());

// Opens the dialog and waits until the preview has measured its height.
async function openDialog(page) {
  await page.locator('[data-action="share"]').click();
  await page.waitForSelector('dialog[open][data-measuring="false"]', { timeout: 15_000 });
}
const output = (page, name) => page.$eval(`dialog textarea[data-output="${name}"]`, (text) => text.value);
// Sets a choice as a teacher does; each is a change the dialog hears.
async function choose(page, name, value) {
  await page.evaluate(([field, to]) => {
    const menu = document.querySelector(`dialog select[name="${field}"]`);
    menu.value = to;
    menu.dispatchEvent(new Event('change', { bubbles: true }));
  }, [name, value]);
  await page.waitForFunction(() => document.querySelector('dialog').dataset.measuring === 'true', undefined, { timeout: 2000 }).catch(() => {});
  await page.waitForSelector('dialog[open][data-measuring="false"]', { timeout: 15_000 });
}
async function tick(page, group, value, on) {
  await page.evaluate(([name, item, checked]) => {
    const box = document.querySelector(`dialog fieldset[data-name="${name}"] input[value="${item}"]`);
    box.checked = checked;
    box.dispatchEvent(new Event('change', { bubbles: true }));
  }, [group, value, on]);
  await page.waitForSelector('dialog[open][data-measuring="false"]', { timeout: 15_000 });
}

// What an embed shows: its controls, presets, readouts, locks, language and theme.
const shown = (frame) => frame.evaluate(() => ({
  controls: [...document.querySelectorAll('.control')].map((c) => c.dataset.key),
  presets: [...document.querySelectorAll('[data-preset]')].map((b) => b.dataset.preset),
  locked: [...document.querySelectorAll('.is-locked')].map((c) => c.dataset.key ?? 'certified'),
  readouts: Object.fromEntries([...document.querySelectorAll('[data-readout]')].map((r) => [r.dataset.readout, r.textContent])),
  lang: document.documentElement.lang,
  scheme: document.querySelector('.accel-lab').dataset.scheme,
  state: window.accelLab.getState(),
  waiting: document.querySelector('[data-part="waiting-text"]').textContent,
}));

// The preview frame is navigated on every choice. In Firefox a navigation that
// cuts the frame's core download short surfaces as that frame's exception, and
// WebKit's driver loses its handle on the replaced frame.
test('the dialog is a modal dialog that takes focus and gives it back; its link opens what its preview shows',
  chromiumOnly('in Firefox the first preview of this file\'s first dialog outlasts the 15 s wait, not yet understood'), async () => {
  const page = await openLab(both.lab, '?preset=negative-acceleration&sJ=-1');
  await openDialog(page);
  assert.equal(await page.evaluate(() => document.activeElement.closest('dialog')?.matches(':modal')), true);
  await tick(page, 'controls', 'jHat', false);
  await tick(page, 'presets', 'exact-nominal-model', false);
  await tick(page, 'hide', 'band', true);
  await tick(page, 'lock', 'aDes', true);
  await choose(page, 'theme', 'dark');
  await choose(page, 'lang', 'de');
  const link = await output(page, 'link');
  assert.match(link, /[?&]embed=1/);
  for (const part of ['preset=negative-acceleration', 'sJ=-1', 'hide=band', 'lock=aDes', 'theme=dark', 'lang=de']) assert.ok(link.includes(part), part);
  const preview = await contentFrame(page, 'dialog iframe');
  await preview.waitForSelector('body[data-ready="true"]');
  const previewed = await shown(preview);
  assert.equal(previewed.controls.includes('jHat'), false);
  assert.equal(previewed.presets.includes('exact-nominal-model'), false);
  assert.deepEqual([previewed.locked, previewed.lang, previewed.scheme, previewed.state.hide, previewed.state.aDes],
    [['aDes'], 'de', 'dark', ['band'], -1]);
  if (SCREENSHOTS) await page.screenshot({ path: `${SCREENSHOTS}share-dialog.png` });

  // The link, opened on its own, is the preview.
  const opened = await openLab(both.lab, link.slice(both.lab.url.length));
  assert.deepEqual(await shown(opened), previewed);
  await opened.close();
  // The mount snippet's options are the link's, as values.
  const mount = await output(page, 'mount');
  const options = JSON.parse(mount.match(/mountLab\(document\.getElementById\('accel-lab'\), (\{[\s\S]*\})\);/)[1]);
  const { controls, ...rest } = options;
  assert.deepEqual(rest, { preset: 'negative-acceleration', sJ: -1, hide: ['band'], lock: ['aDes'], lang: 'de', embed: true,
    presets: ['default-example', 'negative-acceleration', 'zero-acceleration-command', 'inertia-uncertainty-only',
      'damping-error-vanishes-at-rest'], theme: 'dark' });
  const quantities = (names) => names.filter((name) => name in fixtures.defaults || ['sJ', 'sB', 'sD'].includes(name)).sort();
  assert.deepEqual(quantities(controls), quantities(previewed.controls));
  assert.equal(controls.includes('jHat'), false);

  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('dialog') && document.activeElement.dataset.action === 'share');
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The host's script of the docs (embedding.md): the frame takes the height its lab reports.
const HOST_SCRIPT = `<script>addEventListener('message', (event) => {
  const frame = document.querySelector('iframe');
  const m = event.data;
  if (event.source === frame.contentWindow && m?.type === 'accel-lab:height' && m.version === 1 && Number.isInteger(m.height)) frame.style.height = m.height + 'px';
});</script>`;
const frameFit = (frame) => frame.evaluate(() => ({
  width: innerWidth,
  overflowX: document.documentElement.scrollWidth - document.documentElement.clientWidth,
  overflowY: document.documentElement.scrollHeight - document.documentElement.clientHeight,
}));

test('each snippet fits at 360, 720 and 1200 px on a host of another origin: the iframe with and without a host script, the mount snippet', EVERY_ENGINE, async () => {
  const page = await openLab(both.lab, '?controls=aDes,rJ,certified,actions&presets=negative-acceleration');
  await openDialog(page);
  const own = (url) => url === 'data:,' || url.startsWith(both.lab.url) || url.startsWith(bare.url);
  for (const width of [360, 720, 1200]) {
    await choose(page, 'width', String(width));
    const snippet = await output(page, 'iframe');
    const height = Number(snippet.match(/height="(\d+)"/)[1]);
    assert.match(snippet, new RegExp(`width="${width}"`));
    assert.match(snippet, /allow="fullscreen; clipboard-write"/);
    const host = await watchedPage(both.lab.browser, own, { viewport: { width: width + 40, height: 1000 } });
    // No script on the host: the snippet's own height fits.
    await host.goto(bare.holding(snippet));
    let frame = await contentFrame(host, 'iframe');
    await frame.waitForSelector('body[data-ready="true"]');
    assert.deepEqual({ ...(await frameFit(frame)), height: await frame.evaluate(() => innerHeight) },
      { width, height, overflowX: 0, overflowY: 0 }, `${width} px`);
    if (width === 720 && SCREENSHOTS) await host.screenshot({ path: `${SCREENSHOTS}snippet-host-720.png`, fullPage: true });
    // With the host's script: sized by the height message, still nothing scrolls inside.
    await host.goto(bare.holding(`${snippet}\n${HOST_SCRIPT}`, { withScripts: true }));
    frame = await contentFrame(host, 'iframe');
    await frame.waitForSelector('body[data-ready="true"]');
    // The messages come as the lab lays out; the frame fits once the last has been applied.
    await host.waitForFunction(() => document.querySelector('iframe').style.height !== '');
    await frame.waitForFunction(() => document.documentElement.scrollHeight <= document.documentElement.clientHeight, undefined, { timeout: 5000 })
      .catch(() => {});
    assert.deepEqual(await frameFit(frame), { width, overflowX: 0, overflowY: 0 }, `${width} px, host script`);
    // The mount snippet, its bundle from the course page's copy of the site, at the chosen width.
    const mount = (await output(page, 'mount')).replaceAll(new URL('./', both.lab.url).href, `${bare.url}accel-lab/`);
    assert.deepEqual(host.problems, []);
    await host.close();
    const mountHost = await watchedPage(both.lab.browser, own, { viewport: { width, height: 1000 } });
    await mountHost.goto(bare.holding(mount, { withScripts: true }));
    await mountHost.waitForFunction(() => document.querySelector('#accel-lab [data-readout="acceleration"]')?.dataset.value);
    const mounted = await mountHost.evaluate(() => {
      const lab = document.querySelector('#accel-lab .accel-lab');
      return { overflowX: document.documentElement.scrollWidth - document.documentElement.clientWidth,
        overflowY: lab.scrollHeight - lab.clientHeight, controls: lab.querySelectorAll('.control').length };
    });
    assert.deepEqual(mounted, { overflowX: 0, overflowY: 0, controls: 2 }, `${width} px, mounted`);
    assert.deepEqual(mountHost.problems, []);
    await mountHost.close();
  }
  await page.close();
});

test('Fullscreen: the button enters and leaves through the Fullscreen API; an embed offers it only where its frame allows', chromiumOnly('the Fullscreen API in headless Firefox and WebKit is not reliable'), async () => {
  const page = await openLab(both.lab);
  const button = page.locator('[data-action="fullscreen"]');
  await button.click();
  await page.waitForFunction(() => document.fullscreenElement?.matches('.accel-lab'));
  assert.equal(await button.textContent(), 'Exit fullscreen');
  await button.click();
  await page.waitForFunction(() => document.fullscreenElement === null);
  assert.equal(await button.textContent(), 'Fullscreen');
  await page.close();
  // The harness's host frames the lab without allow="fullscreen".
  const { page: host, frame } = await openEmbed(both.lab, both.host, '?embed=1', { width: 720, height: 700 });
  assert.equal(await frame.$eval('[data-action="fullscreen"]', (b) => b.hidden), true);
  const fullLab = await frame.$eval('[data-action="full-lab"]', (a) => ({ href: a.href, target: a.target, text: a.textContent }));
  assert.deepEqual(fullLab, { href: `${both.lab.url}`, target: '_blank', text: 'Open the full lab (opens in a new tab)' });
  await host.close();
});

test('locked values change by no key, typing, preset, reset, link field or handle until the host unlocks them', EVERY_ENGINE, async () => {
  const page = await openLab(both.lab, '?lock=rJ,aDes,certified&rJ=0.3');
  const locked = await page.$$eval('.is-locked', (controls) => controls.map((c) => ({
    key: c.dataset.key ?? 'certified', disabled: [...c.querySelectorAll('input')].map((i) => i.getAttribute('aria-disabled')),
  })));
  assert.deepEqual(locked.map(({ key }) => key).sort(), ['aDes', 'certified', 'rJ']);
  assert.ok(locked.every(({ disabled }) => disabled.every((value) => value === 'true')));
  assert.equal(await page.$eval('#lab-rJ-box', (box) => box.getAttribute('aria-describedby').split(' ')[0]), 'lab-rJ-lock');
  assert.equal(await page.textContent('#lab-rJ-lock'), 'Locked for this task.');
  for (const key of ['ArrowRight', 'End', 'PageDown']) {
    await page.locator('#lab-rJ-slider').focus();
    await page.keyboard.press(key);
  }
  await page.locator('#lab-aDes-box').focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.type('5');
  await page.locator('#lab-certified-switch').focus();
  await page.keyboard.press('Space');
  // A preset that would change a locked value is unavailable; the reset keeps them.
  assert.equal(await page.getAttribute('[data-preset="negative-acceleration"]', 'aria-disabled'), 'true');
  await page.evaluate(() => document.querySelector('[data-preset="negative-acceleration"]').click());
  await page.locator('[data-part="reset"]').click();
  const after = await state(page);
  assert.deepEqual([after.rJ, after.aDes, after.certified, after.lock], [0.3, 1, false, ['rJ', 'aDes', 'certified']]);
  assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, rJ: 0.3 }).acceleration);
  // The handle refuses, naming the value, until the host unlocks it.
  const refused = await page.evaluate(() => {
    try {
      window.accelLab.setState({ rJ: 0.1 });
      return 'no error';
    } catch (error) {
      return `${error.name}: ${error.message}`;
    }
  });
  assert.equal(refused, 'TypeError: rJ locked; unlock first (unlock(), or setState with lock)');
  await page.evaluate(() => {
    window.accelLab.unlock(['rJ']);
    window.accelLab.setState({ rJ: 0.1 });
  });
  assert.deepEqual([(await state(page)).rJ, (await state(page)).lock], [0.1, ['aDes', 'certified']]);
  assert.equal(await page.locator('#lab-rJ-lock').count(), 0);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// Every visible word of the page and every word it gives a screen reader.
const pageWords = (page) => page.evaluate(() => {
  const labels = [...document.querySelectorAll('[aria-label], [placeholder], [aria-valuetext], [title]')]
    .flatMap((element) => ['aria-label', 'placeholder', 'aria-valuetext', 'title'].map((name) => element.getAttribute(name)));
  return [document.body.innerText, document.title, ...labels.filter(Boolean)].join('\n');
});

// The English messages' fixed words, each run of at least two words between
// the values put in, that another language words differently and never
// writes itself ("nominal a" is Spanish too).
function englishRuns(other) {
  const own = Object.values(other).map(plainText).join('\n');
  return Object.entries(LANGUAGES.en.messages).filter(([key, text]) => other[key] !== text)
    .flatMap(([, text]) => plainText(text).split(/\{\{\w+\}\}|[[\]():;,.?]/))
    .map((run) => run.trim()).filter((run) => /^\S+ \S+/.test(run) && !run.includes('=')
      && run.split(/\s+/).some((word) => /^[A-Za-z]{4,}$/.test(word)) && !own.includes(run));
}

test('the language menu switches every word at run time and keeps the state; no English is left', EVERY_ENGINE, async () => {
  // With sampled models and a pin, so their words are checked too.
  const page = await openLab(both.lab, '?preset=negative-acceleration&hide=candidates&lock=rJ&samples=50&pin=default-example');
  const before = await state(page);
  for (const lang of Object.keys(LANGUAGES).filter((code) => code !== 'en')) {
    const t = (key) => LANGUAGES[lang].messages[key];
    await page.evaluate((code) => {
      const menu = document.getElementById('lab-language');
      menu.value = code;
      menu.dispatchEvent(new Event('change', { bubbles: true }));
    }, lang);
    await page.waitForFunction((code) => document.documentElement.lang === code, lang);
    assert.deepEqual(await state(page), { ...before, lang });
    assert.equal(await page.textContent('[data-preset="negative-acceleration"]'), t('preset.negative-acceleration'));
    // Both write a decimal comma, and an interval's ends apart by a semicolon.
    assert.equal(await page.getAttribute('#lab-aDes-slider', 'aria-valuetext'), `${t('quantity.aDes')} minus 1,00 ${t('unit.acceleration')}`);
    assert.equal(await page.textContent('[data-readout="acceleration"]'), '[-1,625000; -0,583333] rad/s²');
    assert.equal(await page.inputValue('#lab-aDes-box'), '-1');
    assert.equal(await page.inputValue('#lab-rB-box'), '0,1');
    const words = await pageWords(page);
    assert.deepEqual(words.match(/\d\.\d+/g), null, `${lang}: a decimal point shown`);
    const left = englishRuns(LANGUAGES[lang].messages).filter((run) => words.includes(run));
    assert.deepEqual([...new Set(left)], [], lang);
    // The address keeps the language, once the input has paused.
    await page.waitForFunction((code) => location.search.includes(`lang=${code}`), lang);
    if (SCREENSHOTS) await page.screenshot({ path: `${SCREENSHOTS}lab-${lang}.png`, fullPage: true });
  }
  // German typing: "1,5" is 1.5, ↓ ↑ step it, the link keeps a point.
  await page.fill('#lab-jHat-box', '1,5');
  await page.waitForFunction(() => window.accelLab.getState().jHat === 1.5);
  await page.focus('#lab-jHat-box');
  await page.keyboard.press('ArrowUp');
  await page.waitForFunction(() => window.accelLab.getState().jHat === 1.51);
  assert.equal(await page.inputValue('#lab-jHat-box'), '1,51');
  assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, jHat: 1.51, aDes: -1 }).acceleration);
  await page.waitForFunction(() => location.search.includes('jHat=1.51'));
  // Two marks are no number: the message, not a guess.
  await page.fill('#lab-jHat-box', '1.000,5');
  await page.waitForFunction(() => Number.isNaN(window.accelLab.getState().jHat));
  assert.equal(await page.textContent('#lab-jHat-message'), LANGUAGES.de.messages['error.enterNumber']);
  await page.fill('#lab-jHat-box', '1');
  // And back, the numbers as they were.
  await page.evaluate(() => window.accelLab.setState({ lang: 'en' }));
  await page.waitForFunction(() => document.documentElement.lang === 'en');
  assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, aDes: -1 }).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The lesson, as a German class opens it and switches to Spanish: with a
// checked comparison, a wrong exercise and an unsorted sorting task, so its
// messages are read too; the answers and the progress stay across the switch.
test('the lesson in German, then Spanish by its menu: every word and message, lang and dir, decimal commas', PORTABLE, async () => {
  const page = await openLab(both.lab, 'lesson.html?lang=de', { viewport: { width: 1280, height: 900 } });
  await page.waitForSelector('body[data-ready="true"]');
  await page.evaluate(() => {
    document.querySelector('[data-step="negative-acceleration"] input[value="j-max"]').click();
    document.querySelector('[data-step="negative-acceleration"] [data-check]').click();
    for (const [key, text] of [['torque', '-1,2'], ['aMin', '-1,5'], ['aMax', '-0,8'], ['worstError', '0,5']]) {
      const input = document.getElementById(`exercise-1-${key}`);
      input.value = text;
      input.dispatchEvent(new Event('input', { bubbles: true }));
    }
    document.querySelector('[data-exercise="1"] [data-check]').click();
    document.querySelector('[data-exercise="sources"] [data-check]').click();
  });
  const feedback = () => page.evaluate(() => [...document.querySelectorAll('[data-feedback]')].map((f) => f.textContent).filter(Boolean));
  for (const lang of ['de', 'es']) {
    const messages = LANGUAGES[lang].messages;
    if (lang !== 'de') {
      await page.evaluate((code) => {
        const menu = document.getElementById('lesson-language');
        menu.value = code;
        menu.dispatchEvent(new Event('change', { bubbles: true }));
      }, lang);
    }
    await page.waitForFunction((code) => document.documentElement.lang === code && window.accelLab.getState().lang === code, lang);
    assert.deepEqual(await page.evaluate(() => [document.documentElement.dir, document.title]), ['ltr', messages['lessonText.document.1']]);
    const shownFeedback = await feedback();
    assert.equal(shownFeedback.length, 3, lang);
    assert.ok(shownFeedback[0].startsWith(messages['lessonMsg.notHeld']), shownFeedback[0]);
    assert.ok(shownFeedback.includes(messages['lessonMsg.sortUnchecked']), lang);
    // The answers typed in German are still there, read with their commas.
    assert.equal(await page.inputValue('#exercise-1-aMin'), '-1,5');
    const words = await pageWords(page);
    const left = englishRuns(messages).filter((run) => words.includes(run));
    assert.deepEqual([...new Set(left)], [], lang);
    assert.deepEqual(words.match(/\d\.\d+/g), null, `${lang}: a decimal point shown`);
    assert.ok(words.includes('[0,8; 1,2] kg·m²'), `${lang}: the box with a decimal comma`);
    await page.waitForFunction((code) => location.search.includes(`lang=${code}`), lang);
    if (SCREENSHOTS) await page.screenshot({ path: `${SCREENSHOTS}lesson-${lang}.png`, fullPage: true });
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('an embed is light in a dark-mode browser unless its link says dark, and the full page follows the system', chromiumOnly('colour-scheme emulation'), async () => {
  const panel = (page) => page.$eval('.accel-lab .panel', (p) => getComputedStyle(p).backgroundColor);
  for (const [query, scheme, colour] of [['?embed=1', 'light', 'rgb(255, 255, 255)'], ['?embed=1&theme=dark', 'dark', 'rgb(24, 32, 42)'],
    ['', 'dark', 'rgb(24, 32, 42)'], ['?theme=light', 'light', 'rgb(255, 255, 255)']]) {
    const page = await openLab(both.lab, query, { colorScheme: 'dark' });
    assert.deepEqual([await page.$eval('.accel-lab', (root) => root.dataset.scheme), await panel(page)], [scheme, colour], query);
    await page.close();
  }
  // A dark embed framed by a light course page.
  const { page, frame } = await openEmbed(both.lab, both.host, '?embed=1&theme=dark&lang=de', { width: 720, height: 760 });
  assert.equal(await frame.$eval('.accel-lab .panel', (p) => getComputedStyle(p).backgroundColor), 'rgb(24, 32, 42)');
  if (SCREENSHOTS) await page.screenshot({ path: `${SCREENSHOTS}embed-dark-in-light-host.png` });
  await page.close();
});

test('no axe violations: the lab and its dialog in each language and each theme', chromiumOnly('axe runs in the Chromium suite'), async () => {
  // Each language once and each theme in two of them.
  const cases = [['en', 'light'], ['en', 'dark'], ...Object.keys(LANGUAGES).filter((code) => code !== 'en')
    .map((code, i) => [code, i % 2 ? 'light' : 'dark'])];
  for (const [lang, theme] of cases) {
    const page = await openLab(both.lab, `?lang=${lang}&theme=${theme}&lock=rJ`);
    assert.deepEqual(await axeViolations(page), [], `${lang} ${theme}`);
    await openDialog(page);
    assert.deepEqual(await axeViolations(page), [], `${lang} ${theme}, the dialog`);
    if (SCREENSHOTS) await page.screenshot({ path: `${SCREENSHOTS}share-dialog-${lang}-${theme}.png` });
    await page.close();
  }
});

test('events=1: an embed posts the documented messages to a host of another origin', EVERY_ENGINE, async () => {
  const { page, frame } = await openEmbed(both.lab, both.host, '?embed=1&events=1&hide=band', { width: 720, height: 900 });
  await frame.locator('[data-preset="zero-acceleration-command"]').click();
  await frame.locator('#lab-certified-switch').click();
  await frame.locator('[data-action="reveal"]').click();
  // The reveal's change posted first: a driver may be slower than the pause,
  // so each action above may post its own change.
  await page.waitForFunction(() => window.otherMessages.some((m) => m.name === 'change' && m.state.hide.length === 0));
  const changesBefore = await page.evaluate(() => window.otherMessages.filter((m) => m.name === 'change').length);
  // Two changes in one task, faster than any pause.
  await frame.evaluate(() => {
    window.accelLab.setState({ rJ: 0.21 });
    window.accelLab.setState({ rJ: 0.22 });
  });
  await page.waitForFunction(() => window.otherMessages.filter((m) => m.name === 'change').length >= 1
    && window.otherMessages.at(-1).state.rJ === 0.22);
  const messages = await page.evaluate(() => window.otherMessages);
  for (const message of messages) {
    assert.deepEqual(Object.keys(message).sort(), ['detail', 'name', 'state', 'type', 'version']);
    assert.deepEqual([message.type, message.version], ['accel-lab:event', 1]);
  }
  const named = (name) => messages.filter((m) => m.name === name);
  assert.deepEqual(named('preset').map((m) => [m.detail, m.state.aDes]), [[{ preset: 'zero-acceleration-command', by: 'button' }, 0]]);
  assert.deepEqual(named('certified').map((m) => m.detail), [{ certified: true }]);
  assert.deepEqual(named('reveal').map((m) => [m.detail, m.state.hide]), [[{ revealed: ['band'], by: 'button' }, []]]);
  // Changes are posted once the input pauses: the two moves are one message.
  assert.deepEqual(named('change').at(-1).state.rJ, 0.22);
  assert.equal(named('change').length, changesBefore + 1);
  await page.close();
});
