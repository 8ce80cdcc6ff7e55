// The page API every engine gives the browser tests: a subset of Playwright's
// Page, Frame and Locator, with the same names, arguments and meaning. In
// Chromium a test's page is Playwright's own; in Firefox and WebKit it is
// built here over a driver's few primitives (firefox.mjs, webkit.mjs), so a
// test written against this subset runs unchanged in all three. Asking a
// Firefox or WebKit page for anything else throws, naming what was asked:
// such a test is Chromium-only (harness.mjs: chromiumOnly).
//
// A page or a frame: evaluate, $eval, $$eval, waitForSelector,
//   waitForFunction, locator, getByRole, and by selector fill, click, focus,
//   check, uncheck, textContent, inputValue, getAttribute, isVisible,
//   isChecked.
// A page besides: goto, reload, url, waitForURL, keyboard.press,
//   keyboard.type, screenshot({ path, fullPage }), close, and problems.
// A locator: the same actions and reads, and count, isDisabled, waitFor.
//
// Typing is real key presses; a click is a real click on the element's
// centre, after it is scrolled into view.
//
// The driver: main (the page's top scope), url() (the address as of the last
// command) and, each taking a scope, run(scope,
// expression) (its value, awaited), element(scope, expression) (a handle for
// click), click(scope, handle), press(scope, keys), type(scope, text) and
// frame(scope, selector) (the iframe's scope); goto, reload, screenshot(full),
// close; problems, which run keeps up to date, and sync(), which brings it up
// to date after any other command; and if keys need it, focus(scope).
import { writeFile } from 'node:fs/promises';

const DEFAULT_TIMEOUT = 10_000;
const POLL_MS = 50;

// Runs in the page: every element the query names, in document order. A query
// is { css } or Playwright's getByRole: { role, name, exact }, name a string
// or { source, flags } of a RegExp. A role query follows the accessibility
// tree: it leaves out what is hidden from it (display: none, aria-hidden),
// keeps what is only visually hidden, and matches the accessible name as
// Playwright does (a string: case-insensitive part of it; exact: all of it).
// Names are computed for this lab's kinds of element: aria-labelledby,
// aria-label, a label, a caption, then the content of a button or a switch.
function findAll(query) {
  if (query.css) return [...document.querySelectorAll(query.css)];
  const ROLES = {
    button: 'button, input[type="button"], input[type="submit"], input[type="reset"], [role="button"]',
    checkbox: 'input[type="checkbox"], [role="checkbox"]',
    img: 'img[alt]:not([alt=""]), [role="img"]',
    link: 'a[href], [role="link"]',
    radio: 'input[type="radio"], [role="radio"]',
    slider: 'input[type="range"], [role="slider"]',
    spinbutton: 'input[type="number"], [role="spinbutton"]',
    switch: '[role="switch"]',
    table: 'table, [role="table"]',
    textbox: 'input:not([type]), input[type="text"], input[type="search"], textarea, [role="textbox"]',
  };
  if (!ROLES[query.role]) throw new Error(`getByRole: the role ${query.role} is not in the portable page API`);
  const hidden = (element) => element.closest('[aria-hidden="true"]')
    || !element.checkVisibility({ visibilityProperty: true });
  const spokenText = (node) => {
    if (node.nodeType === Node.TEXT_NODE) return node.textContent;
    if (node.nodeType !== Node.ELEMENT_NODE || node.getAttribute('aria-hidden') === 'true'
      || getComputedStyle(node).display === 'none') return '';
    return node.getAttribute('aria-label') ?? [...node.childNodes].map(spokenText).join('');
  };
  const nameOf = (element) => {
    const labelledBy = element.getAttribute('aria-labelledby');
    if (labelledBy) return labelledBy.split(/\s+/).map((id) => spokenText(document.getElementById(id) ?? document)).join(' ');
    if (element.hasAttribute('aria-label')) return element.getAttribute('aria-label');
    if (element.labels?.length) return [...element.labels].map(spokenText).join(' ');
    if (element.tagName === 'TABLE' && element.caption) return spokenText(element.caption);
    if (element.matches('button, a, [role="button"], [role="link"], [role="switch"]')) return spokenText(element);
    return element.getAttribute('alt') ?? element.getAttribute('title') ?? '';
  };
  const normal = (text) => text.replace(/\s+/g, ' ').trim();
  const { name, exact } = query;
  const matches = (element) => {
    if (name === undefined) return true;
    const text = normal(nameOf(element));
    if (typeof name === 'object') return new RegExp(name.source, name.flags).test(text);
    return exact ? text === name : text.toLowerCase().includes(normal(name).toLowerCase());
  };
  return [...document.querySelectorAll(ROLES[query.role])]
    .filter((element) => (element.getAttribute('role') ?? query.role) === query.role)
    .filter((element) => !hidden(element) && matches(element));
}

// Runs in the page: as Playwright's isVisible, a box of some size that is not
// visibility: hidden.
function isShown(element) {
  const box = element.getBoundingClientRect();
  return box.width > 0 && box.height > 0 && getComputedStyle(element).visibility !== 'hidden';
}

// Runs in the page: Playwright's fill. A control set by value (a slider)
// gets the value and its input and change events; a text box gets its text
// selected and replaced by one insertText edit, as Playwright does, so a
// 10,000-character decimal is one input event in every engine, not 10,000
// keystrokes over WebDriver.
function fillElement(element, value) {
  if (['range', 'color', 'date', 'time'].includes(element.type)) {
    Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value').set.call(element, value);
    element.dispatchEvent(new Event('input', { bubbles: true }));
    element.dispatchEvent(new Event('change', { bubbles: true }));
    return;
  }
  element.focus();
  element.select();
  if (value === '') document.execCommand('delete');
  else document.execCommand('insertText', false, value);
}

const json = (arg) => (arg === undefined ? 'undefined' : JSON.stringify(arg));
const call = (fn, ...args) => `(${fn})(${args.map(json).join(', ')})`;

// Playwright's key names, "Shift+ArrowUp", as [modifiers..., key].
const ALIASES = { ControlOrMeta: process.platform === 'darwin' ? 'Meta' : 'Control' };
const keysOf = (combo) => combo.split(/\+(?!$)/).map((key) => ALIASES[key] ?? key);

async function poll(what, timeout, probe) {
  const end = Date.now() + timeout;
  for (;;) {
    const outcome = await probe();
    if (outcome.done) return outcome.value;
    if (Date.now() > end) throw new Error(`timed out after ${timeout} ms waiting for ${what}${outcome.why ? `: ${outcome.why}` : ''}`);
    await new Promise((resolve) => setTimeout(resolve, POLL_MS));
  }
}

// Property names a promise library, a test runner or util.inspect may ask
// any object for; they are simply absent.
const PROBED = new Set(['then', 'toJSON', 'constructor', 'inspect', 'asymmetricMatch', 'nodeType', '$$typeof']);

function strict(object, what, engine) {
  return new Proxy(object, {
    get(target, property) {
      if (typeof property === 'symbol' || property in target) {
        const value = Reflect.get(target, property, target);
        return typeof value === 'function' ? value.bind(target) : value;
      }
      if (PROBED.has(property)) return undefined;
      throw new TypeError(`${what}.${property} is not in the portable page API (docs/testing.md), so it has no `
        + `${engine} version: use what the API has, or mark the test chromiumOnly(reason)`);
    },
  });
}

class Locator {
  constructor(scope, query) {
    this.scope = scope;
    this.query = query;
  }

  all() {
    return call(findAll, this.query);
  }

  describe() {
    const { css, role, name } = this.query;
    return css ? `"${css}"` : `role ${role}${name === undefined ? '' : ` named ${JSON.stringify(name)}`}`;
  }

  // fn(element, arg) in the page on the one element the query names, once
  // there is one (more than one is an error, as in Playwright's strict mode).
  async evaluateOne(fn, arg, { timeout = DEFAULT_TIMEOUT, visible = false } = {}) {
    const probe = `((elements) => {
      if (elements.length !== 1) return { count: elements.length };
      if (${visible} && !(${isShown})(elements[0])) return { count: 1, hidden: true };
      return { count: 1, value: (${fn})(elements[0], ${json(arg)}) };
    })(${this.all()})`;
    return poll(this.describe(), timeout, async () => {
      const outcome = await this.scope.run(probe);
      if (outcome.count > 1) throw new Error(`${outcome.count} elements match ${this.describe()}; a locator must name one`);
      return { done: outcome.count === 1 && !outcome.hidden, value: outcome.value, why: outcome.hidden ? 'it is not visible' : 'none matches' };
    });
  }

  async handle(options) {
    await this.evaluateOne(() => true, undefined, { ...options, visible: true });
    return this.scope.element(`${this.all()}[0]`);
  }

  async click(options) {
    await this.scope.clickHandle(await this.handle(options));
  }

  async fill(value, options) {
    await this.evaluateOne(() => true, undefined, { ...options, visible: true });
    // The window takes the focus first, as an edit in an unfocused window
    // may not fire its events.
    await this.scope.takeFocus();
    await this.evaluateOne(fillElement, value);
  }

  focus(options) {
    return this.evaluateOne((element) => element.focus(), undefined, options);
  }

  async setChecked(checked, options) {
    if (await this.isChecked(options) !== checked) await this.click(options);
    if (await this.isChecked(options) !== checked) throw new Error(`clicking ${this.describe()} did not ${checked ? 'check' : 'uncheck'} it`);
  }

  check(options) {
    return this.setChecked(true, options);
  }

  uncheck(options) {
    return this.setChecked(false, options);
  }

  isChecked(options) {
    return this.evaluateOne((element) => element.checked ?? element.getAttribute('aria-checked') === 'true', undefined, options);
  }

  isDisabled(options) {
    return this.evaluateOne((element) => element.disabled === true, undefined, options);
  }

  // At once, without waiting, as Playwright's.
  async isVisible() {
    return this.scope.run(`((elements) => elements.length > 0 && (${isShown})(elements[0]))(${this.all()})`);
  }

  textContent(options) {
    return this.evaluateOne((element) => element.textContent, undefined, options);
  }

  inputValue(options) {
    return this.evaluateOne((element) => element.value, undefined, options);
  }

  getAttribute(name, options) {
    return this.evaluateOne((element, attribute) => element.getAttribute(attribute), name, options);
  }

  count() {
    return this.scope.run(`${this.all()}.length`);
  }

  waitFor({ state = 'visible', timeout = DEFAULT_TIMEOUT } = {}) {
    const test = {
      attached: '(elements) => elements.length > 0',
      detached: '(elements) => elements.length === 0',
      visible: `(elements) => elements.length > 0 && (${isShown})(elements[0])`,
      hidden: `(elements) => elements.length === 0 || !(${isShown})(elements[0])`,
    }[state];
    return poll(`${this.describe()} to be ${state}`, timeout, async () => ({ done: await this.scope.run(`(${test})(${this.all()})`) }));
  }
}

// What a page and a frame share: reads, waits and actions within one document.
class Scope {
  constructor(driver, scope, engine) {
    Object.assign(this, { driver, scope, engine });
  }

  // The driver's run brings problems up to date itself.
  run(expression) {
    return this.driver.run(this.scope, expression);
  }

  element(expression) {
    return this.driver.element(this.scope, expression);
  }

  async clickHandle(handle) {
    await this.driver.click(this.scope, handle);
    await this.driver.sync();
  }

  // Gives the system focus to this document's focused element, where a
  // driver needs that for keys to reach it.
  takeFocus() {
    return this.driver.focus?.(this.scope);
  }

  // Keys to whatever has focus in this document.
  async press(combo) {
    await this.driver.press(this.scope, keysOf(combo));
    await this.driver.sync();
  }

  async type(text) {
    await this.driver.type(this.scope, text);
    await this.driver.sync();
  }

  locator(css) {
    return strict(new Locator(this, { css }), 'locator', this.engine);
  }

  getByRole(role, { name, exact = false } = {}) {
    const pattern = name instanceof RegExp ? { source: name.source, flags: name.flags } : name;
    return strict(new Locator(this, { role, name: pattern, exact }), 'locator', this.engine);
  }

  // fn may be source text, an expression, as in Playwright.
  evaluate(fn, arg) {
    return this.run(typeof fn === 'string' ? fn : call(fn, arg));
  }

  $eval(selector, fn, arg) {
    return this.run(`((element) => {
      if (!element) throw new Error(${JSON.stringify(`no element matches ${selector}`)});
      return (${fn})(element, ${json(arg)});
    })(document.querySelector(${JSON.stringify(selector)}))`);
  }

  $$eval(selector, fn, arg) {
    return this.run(`(${fn})([...document.querySelectorAll(${JSON.stringify(selector)})], ${json(arg)})`);
  }

  // The first element selector names, once it is visible.
  async waitForSelector(selector, { timeout = DEFAULT_TIMEOUT, state = 'visible' } = {}) {
    await poll(`"${selector}" to be ${state}`, timeout, async () => ({
      done: await this.run(`((element) => ${state === 'visible' ? `Boolean(element) && (${isShown})(element)` : 'Boolean(element)'})`
        + `(document.querySelector(${JSON.stringify(selector)}))`),
    }));
  }

  waitForFunction(fn, arg, { timeout = DEFAULT_TIMEOUT } = {}) {
    const expression = typeof fn === 'string' ? fn : call(fn, arg);
    return poll(`${String(fn).slice(0, 80)} to be true`, timeout, async () => {
      const value = await this.run(expression);
      return { done: Boolean(value), value };
    });
  }

  click(selector, options) { return this.locator(selector).click(options); }

  fill(selector, value, options) { return this.locator(selector).fill(value, options); }

  focus(selector, options) { return this.locator(selector).focus(options); }

  check(selector, options) { return this.locator(selector).check(options); }

  uncheck(selector, options) { return this.locator(selector).uncheck(options); }

  textContent(selector, options) { return this.locator(selector).textContent(options); }

  inputValue(selector, options) { return this.locator(selector).inputValue(options); }

  getAttribute(selector, name, options) { return this.locator(selector).getAttribute(name, options); }

  isVisible(selector) { return this.locator(selector).isVisible(); }

  isChecked(selector, options) { return this.locator(selector).isChecked(options); }
}

class Page extends Scope {
  constructor(driver, engine) {
    super(driver, driver.main, engine);
    this.problems = driver.problems;
    this.keyboard = strict({ press: (combo) => this.press(combo), type: (text) => this.type(text) }, 'keyboard', engine);
  }

  async goto(url) {
    await this.driver.goto(url);
    await this.driver.sync();
  }

  async reload() {
    await this.driver.reload();
    await this.driver.sync();
  }

  // As Playwright's, at once: the address as of the last command.
  url() {
    return this.driver.url();
  }

  // url: the address, a RegExp, or a predicate of a URL.
  waitForURL(url, { timeout = DEFAULT_TIMEOUT } = {}) {
    const matches = (href) => (typeof url === 'function' ? url(new URL(href)) : url instanceof RegExp ? url.test(href) : href === url);
    return poll(`the address ${typeof url === 'function' ? 'to pass the test' : `to be ${url}`}`, timeout, async () => {
      const href = await this.run('location.href');
      return { done: matches(href), why: `it is ${href}` };
    });
  }

  async screenshot({ path, fullPage = false } = {}) {
    const png = await this.driver.screenshot(fullPage);
    if (path) await writeFile(path, png);
    return png;
  }

  // The iframe selector names, as a frame of this API.
  async frame(selector) {
    await this.waitForSelector(selector);
    return strict(new Scope(this.driver, await this.driver.frame(this.driver.main, selector), this.engine), 'frame', this.engine);
  }

  close() {
    return this.driver.close();
  }
}

// A page of the API over driver; engine names the browser in error messages.
export const portablePage = (driver, engine) => strict(new Page(driver, engine), 'page', engine);

// The frame of the iframe selector names in page.
export const contentFrame = (page, selector) => page.frame(selector);

