// Gecko: Debian's Firefox ESR through puppeteer-core over WebDriver BiDi
// (puppeteer-core downloads no browser). Pages are the portable page API's;
// console errors, uncaught exceptions and requests come as BiDi events, and
// an init script is a preload script, run in every frame before its own.
import puppeteer from 'puppeteer-core';
import { portablePage } from './portable-page.mjs';

export { contentFrame } from './portable-page.mjs';

const EXECUTABLE = '/usr/bin/firefox-esr';

// Starting Firefox costs more than most test files take, so a run of many
// files (scripts/test-browser.mjs) starts one and names it in FIREFOX_BIDI;
// each file connects to it in turn (Firefox takes one BiDi session at a time).
const start = () => puppeteer.launch({ browser: 'firefox', executablePath: EXECUTABLE, headless: true });

export function launch() {
  const endpoint = process.env.FIREFOX_BIDI;
  return endpoint ? puppeteer.connect({ browserWSEndpoint: endpoint, protocol: 'webDriverBiDi' }) : start();
}

// A connected browser is left running for the next file.
export const close = (browser) => (process.env.FIREFOX_BIDI ? browser.disconnect() : browser.close());

// The browser a run's files share: its environment for them, and its end.
export async function share() {
  const browser = await start();
  const endpoint = browser.wsEndpoint();
  await browser.disconnect();
  return {
    env: { FIREFOX_BIDI: endpoint },
    close: async () => (await puppeteer.connect({ browserWSEndpoint: endpoint, protocol: 'webDriverBiDi' })).close(),
  };
}

// Firefox fetches its own list-bullet font (-moz-bullet-font, in its user-agent
// stylesheet) as a data: URL. A page's own font would break the lab's CSP
// (no font-src: default-src 'none') and show as a console error.
const BROWSER_FONT = /^data:font\//;

// Puppeteer's key names are Playwright's, but for the space bar; letters go as typed.
const keyName = (key) => (key === 'Space' ? ' ' : key.length === 1 ? key.toLowerCase() : key);

export async function watchedPage(browser, isOwn, { viewport, initScript, ...rest } = {}) {
  const unknown = Object.keys(rest);
  if (unknown.length) throw new TypeError(`Firefox pages take viewport and initScript, not ${unknown.join(', ')}`);
  const page = await browser.newPage();
  await page.setViewport(viewport);
  const problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`exception: ${error.message}`));
  page.on('request', (request) => {
    if (!isOwn(request.url()) && !BROWSER_FONT.test(request.url())) problems.push(`foreign request: ${request.url()}`);
  });
  if (initScript) await page.evaluateOnNewDocument(initScript);
  return portablePage({
    main: page.mainFrame(),
    problems,
    url: () => page.url(),
    run: (frame, expression) => frame.evaluate(expression),
    element: async (frame, expression) => (await frame.evaluateHandle(expression)).asElement(),
    click: (frame, handle) => handle.click(),
    async press(frame, keys) {
      const modifiers = keys.slice(0, -1);
      for (const modifier of modifiers) await page.keyboard.down(modifier);
      await page.keyboard.press(keyName(keys.at(-1)));
      for (const modifier of modifiers.reverse()) await page.keyboard.up(modifier);
    },
    type: (frame, text) => page.keyboard.type(text),
    frame: async (frame, selector) => (await frame.$(selector)).contentFrame(),
    goto: (url) => page.goto(url),
    reload: () => page.reload(),
    screenshot: (fullPage) => page.screenshot({ fullPage }),
    close: () => page.close(),
    sync: () => {},
  }, 'Firefox');
}
