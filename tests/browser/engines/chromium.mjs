// Chromium: Debian's Chromium (or the one the CHROMIUM environment variable
// names) through playwright-core. Its pages are
// Playwright's own, with the whole of Playwright's API; the portable page API
// (portable-page.mjs) is the part of it the other engines have too.
import { chromium } from 'playwright-core';

const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--no-first-run'];

// args: more Chromium flags (the fuzz test's memory measurement).
export function launch({ args = [] } = {}) {
  return chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: [...FLAGS, ...args] });
}

export const close = (browser) => browser.close();

export async function watchedPage(browser, isOwn, { initScript, ...options } = {}) {
  const page = await browser.newPage(options);
  if (initScript) await page.addInitScript(initScript);
  page.problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') page.problems.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => page.problems.push(`exception: ${error.message}`));
  page.on('request', (request) => {
    if (!isOwn(request.url())) page.problems.push(`foreign request: ${request.url()}`);
  });
  return page;
}

export async function contentFrame(page, selector) {
  return (await page.waitForSelector(selector)).contentFrame();
}
