// Security. The served page and the embed run under a strict
// Content-Security-Policy with no violation while a student uses everything;
// a violation would be caught (a control case proves the collector works).
// Hostile links run no script and open a working lab with a note; messages
// posted to an embed change nothing. The lab's code turns no string into HTML
// except its own fixed templates.
import assert from 'node:assert/strict';
import { readFile, readdir } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { CONTENT_SECURITY_POLICY } from '../../scripts/serve.mjs';
import {
  cspViolations as violations, exactBounds, fixtures, openEmbed, openLab, readouts, recordViolations, startHost, startLab,
} from './harness.mjs';

const defaults = fixtures.defaults;

let lab;
let host;
before(async () => {
  lab = await startLab();
  host = await startHost(new URL(lab.url).origin);
});
after(async () => {
  await lab?.close();
  await host?.close();
});

test('the policy: nothing unless named, no inline script, no eval, only wasm-unsafe-eval', () => {
  const directives = Object.fromEntries(CONTENT_SECURITY_POLICY.split('; ').map((d) => [d.split(' ')[0], d.split(' ').slice(1)]));
  assert.deepEqual(directives['default-src'], ["'none'"]);
  assert.deepEqual(directives['script-src'], ["'self'", "'wasm-unsafe-eval'"]);
  assert.deepEqual(directives['style-src'], ["'self'"]);
  assert.doesNotMatch(CONTENT_SECURITY_POLICY, /'unsafe-inline'|'unsafe-eval'|\*|https?:/);
});

test('no CSP violation while every part of the lab is used: page, embed, demo', async () => {
  const page = await openLab(lab, '', { initScript: recordViolations });
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(lab.url).origin });
  for (const preset of fixtures.presets) await page.getByRole('button', { name: preset.name, exact: true }).click();
  await page.focus('#lab-aDes-slider');
  await page.keyboard.press('PageDown');
  await page.fill('#lab-rJ-box', '1');
  await page.fill('#lab-rJ-box', '0.2');
  await page.getByRole('button', { name: 'Show data' }).click();
  await page.getByText('Keyboard help').click();
  await page.getByRole('button', { name: 'Copy link' }).click();
  await page.getByText('Link copied.').waitFor();
  for (const name of ['Download PNG', 'Download CSV']) {
    await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name }).click()]);
  }
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await page.evaluate(() => dispatchEvent(new Event('afterprint')));
  await page.emulateMedia({ colorScheme: 'dark' });
  assert.deepEqual(await violations(page), []);
  assert.deepEqual(page.problems, []);
  await page.close();

  const { page: hostPage, frame: embed } = await openEmbed(lab, host, '?embed=1', { width: 640, height: 480, initScript: recordViolations });
  await embed.fill('#lab-v-box', '-2');
  assert.deepEqual(await violations(embed), []);
  assert.deepEqual(await violations(hostPage.mainFrame()), []);
  assert.deepEqual(hostPage.problems, []);
  await hostPage.close();

  const demo = await openLab(lab, 'demo.html', { initScript: recordViolations });
  await demo.fill('#negative-rJ-box', '0.3');
  assert.deepEqual(await violations(demo), []);
  assert.deepEqual(demo.problems, []);
  await demo.close();
});

// (An eval cannot be tried from here: the DevTools protocol, which runs the
// test's code in the page, lifts the eval rule for it.)
test('the policy is in force: an injected inline script or style and a foreign fetch are blocked and reported', async () => {
  const page = await openLab(lab, '', { initScript: recordViolations });
  const outcome = await page.evaluate(async () => {
    const script = document.createElement('script');
    script.textContent = 'window.inlineRan = true';
    document.head.append(script);
    const style = document.createElement('style');
    style.textContent = 'body { color: red }';
    document.head.append(style);
    const fetched = await fetch('http://example.invalid/').then(() => true, () => false);
    await new Promise((resolve) => setTimeout(resolve, 100));
    return {
      inlineRan: window.inlineRan === true,
      styled: getComputedStyle(document.body).color === 'rgb(255, 0, 0)',
      fetched,
      violations: window.cspViolations.map((v) => v.split(' ')[0]),
    };
  });
  assert.deepEqual(outcome, {
    inlineRan: false, styled: false, fetched: false, violations: ['script-src-elem', 'style-src-elem', 'connect-src'],
  });
  assert.ok(page.problems.every((problem) => /Content Security Policy|example\.invalid|Failed to fetch/.test(problem)), page.problems.join('\n'));
  await page.close();
});

// Each link must open a working lab, show a note naming what it ignored (the
// first five things), run nothing and add no element from the link.
const TEN_KB = 'x'.repeat(10_240);
const q = encodeURIComponent;
const HOSTILE = [
  {
    query: `?jHat=${q('<script>window.pwned=1</script>')}&preset=javascript:window.pwned=1`
      + `&controls=${q('<img src=x onerror=window.pwned=1>')}&${q('"><svg onload=window.pwned=1>')}=1&__proto__=1`,
    notes: ['jHat="<script>window.pwned=1</script>" is not a number', 'unknown preset "javascript:window.pwned=1"',
      'unknown controls name "<img src=x onerror=window.pwned=1>"', 'unknown parameter ""><svg onload=window.pwned=1>"',
      'unknown parameter "__proto__"'],
  },
  {
    query: `?rJ=${q(`'"\`;--`)}&bHat=0x10&v=Infinity&aDes=-1e999&sJ=${TEN_KB}`,
    notes: ['rJ="\'"`;--" is not a number', 'bHat="0x10" is not a number', 'v="Infinity" is not a number',
      'aDes="-1e999" is too large', `sJ="${'x'.repeat(40)}…" is not a number`],
  },
  {
    query: `?${TEN_KB}=1&aDes=1&aDes=-1&embed=javascript:alert(1)`,
    notes: [`unknown parameter "${'x'.repeat(40)}…"`, 'aDes is given 2 times; the last is used',
      'embed="javascript:alert(1)" is not 0 or 1'],
    params: { aDes: -1 },
  },
  {
    query: `?aDes=-1&aDes=nope&${Array.from({ length: 300 }, (_, i) => `k${i}=${'x'.repeat(30)}`).join('&')}`,
    notes: ['aDes is given 2 times; the last is used; aDes="nope" is not a number', 'unknown parameter "k2"', '297 more'],
  },
];

test('hostile links run no script, add no element, and open a working lab with a note', async () => {
  const page = await openLab(lab);
  const dialogs = [];
  page.on('dialog', (dialog) => {
    dialogs.push(dialog.message());
    dialog.dismiss();
  });
  for (const { query, notes, params = {} } of HOSTILE) {
    const name = query.slice(0, 60);
    await page.goto(`${lab.url}${query}`);
    await page.waitForSelector('body[data-ready="true"]');
    const look = await page.evaluate(() => ({
      pwned: 'pwned' in window,
      note: document.getElementById('url-note').textContent,
      noteElements: document.getElementById('url-note').childElementCount,
      scripts: document.scripts.length,
      foreign: document.querySelectorAll('img, svg:not(.swatch), iframe, object, embed').length,
      handlers: [...document.querySelectorAll('*')].flatMap((e) => e.getAttributeNames()).filter((n) => n.startsWith('on')),
    }));
    assert.deepEqual(look, { pwned: false, note: look.note, noteElements: 0, scripts: 1, foreign: 0, handlers: [] }, name);
    assert.ok(await page.isVisible('#url-note'), name);
    assert.ok(look.note.startsWith('The link was partly ignored: '), look.note);
    for (const part of notes) assert.ok(look.note.includes(part), `${name}: the note has ${part}: ${look.note}`);
    assert.ok(look.note.length < 1000, `the note stays short: ${look.note.length}`);
    assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, ...params }).acceleration, name);
  }
  // Still a working lab.
  await page.fill('#lab-aDes-box', '0');
  assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, aDes: 0 }).acceleration);
  assert.deepEqual(dialogs, []);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('an embed acts on no message its host or anyone posts to it', async () => {
  const { page, frame } = await openEmbed(lab, host, '?embed=1', { width: 640, height: 480 });
  const before = await frame.evaluate(() => window.accelLab.getState());
  await page.evaluate(() => {
    const target = document.querySelector('iframe').contentWindow;
    for (const message of [
      { type: 'accel-lab:setState', version: 1, state: { aDes: 5 } },
      { type: 'accel-lab:height', version: 1, height: 1 },
      '<img src=x onerror="window.pwned=1">',
      { __proto__: { polluted: true }, aDes: 5 },
      JSON.stringify({ aDes: 5 }),
    ]) target.postMessage(message, '*');
  });
  await frame.evaluate(() => new Promise((resolve) => setTimeout(resolve, 200)));
  assert.deepEqual(await frame.evaluate(() => window.accelLab.getState()), before);
  assert.deepEqual(await frame.evaluate(() => ['pwned' in window, {}.polluted]), [false, undefined]);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the lab parses no HTML but its own templates', async () => {
  // Every page module, wherever it sits under web/, and the static pages.
  const folders = ['web/', 'public/'];
  const sinks = /innerHTML|outerHTML|insertAdjacentHTML|document\.write|createContextualFragment|DOMParser|srcdoc|new Function|\beval\(|setAttribute\(\s*['"]on/g;
  const found = [];
  for (const folder of folders) {
    const root = new URL(`../../${folder}`, import.meta.url);
    for (const name of (await readdir(root, { recursive: true })).filter((file) => /\.m?js$/.test(file))) {
      const text = await readFile(new URL(name, root), 'utf8');
      for (const match of text.matchAll(sinks)) found.push(`${folder}${name}: ${match[0]}`);
    }
  }
  // template.js parses its two constant templates, once.
  assert.deepEqual(found, ['web/lab/views/template.js: innerHTML']);
  const template = await readFile(new URL('../../web/lab/views/template.js', import.meta.url), 'utf8');
  assert.match(template, /Object\.entries\(\{ lab: LAB, control: CONTROL \}\)/);
});
