// WebKit: Debian's WebKitGTK MiniBrowser through its WebDriver
// (WebKitWebDriver, classic WebDriver only) and selenium-webdriver, on an
// Xvfb display (MiniBrowser has no headless mode). Pages are the portable page
// API's, each a window of one session.
//
// Classic WebDriver has no console, no network events and no init scripts, so
// a page records its own problems: once it has loaded (and each frame once
// the test reaches it) a recorder notes console.error calls, uncaught
// exceptions and rejections, CSP violations and every resource fetched, and
// each command collects them. What a page logs while it loads is not seen;
// a lab that fails to start still shows, as it never gets ready. An init
// script runs at the same point, after the page's own.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { Builder, By, Capabilities, Key, Origin, Session, WebDriver } from 'selenium-webdriver';
import { Executor, HttpClient } from 'selenium-webdriver/http/index.js';
import { portablePage } from './portable-page.mjs';

export { contentFrame } from './portable-page.mjs';

const MINI_BROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
// Room for a full-page screenshot, taken by growing the window to the page.
const SCREEN = '-screen 0 2560x4800x24';

function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer().on('error', reject).listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

async function untilAnswering(url, process, seconds = 20) {
  for (let i = 0; i < seconds * 10; i++) {
    if (process.exitCode !== null) throw new Error(`WebKitWebDriver exited with ${process.exitCode}`);
    try {
      if ((await fetch(`${url}/status`)).ok) return;
    } catch {
      // Not listening yet.
    }
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  throw new Error(`WebKitWebDriver did not answer at ${url} within ${seconds} s`);
}

// One command at a time: the session's current window and frame are shared.
function serial() {
  let tail = Promise.resolve();
  return (task) => {
    const result = tail.then(task);
    tail = result.catch(() => {});
    return result;
  };
}

// A WebKitWebDriver on its own display, and a session of it.
async function startSession() {
  const port = await freePort();
  const display = spawn('xvfb-run', ['-a', '-s', SCREEN, 'WebKitWebDriver', `--port=${port}`],
    { detached: true, stdio: 'ignore' });
  const url = `http://127.0.0.1:${port}`;
  const stop = () => {
    try {
      process.kill(-display.pid);
    } catch {
      // Already gone.
    }
  };
  try {
    await untilAnswering(url, display);
    const driver = await new Builder().usingServer(url).withCapabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINI_BROWSER, args: ['--automation'] },
    }).build();
    return { driver, url, id: (await driver.getSession()).getId(), stop };
  } catch (error) {
    stop();
    throw error;
  }
}

// The session a test file works in: the window and frame commands go to, and
// idle windows (of closed pages) for the next pages. Starting one costs
// more than most test files take, so a run of many files
// (scripts/test-browser.mjs) starts one and names it in WEBKIT_SESSION; each
// file attaches to it in turn, and finds the windows earlier files left.
export async function launch() {
  const shared = process.env.WEBKIT_SESSION;
  let own = null;
  let driver;
  if (shared) {
    const [url, id] = shared.split(' ');
    driver = new WebDriver(new Session(id, new Capabilities()), new Executor(new HttpClient(url)));
  } else {
    own = await startSession();
    driver = own.driver;
  }
  const windows = await driver.getAllWindowHandles();
  return {
    driver,
    at: { window: await driver.getWindowHandle(), frame: null },
    idle: windows.map((window) => ({ main: { window, frame: null }, viewport: null })),
    queue: serial(),
    async close() {
      if (!own) return;
      await driver.quit();
      own.stop();
    },
  };
}

export const close = (session) => session.close();

// The session a run's files share: its environment for them, and its end.
export async function share() {
  const { driver, url, id, stop } = await startSession();
  return {
    env: { WEBKIT_SESSION: `${url} ${id}` },
    async close() {
      await driver.quit();
      stop();
    },
  };
}

// Runs in the page (and in each frame reached): the recorder.
function recordProblems() {
  if (window.engineHarness) return;
  const problems = [];
  const urls = [];
  window.engineHarness = { problems, urls };
  const consoleError = console.error.bind(console);
  console.error = (...args) => {
    problems.push(`console: ${args.map(String).join(' ')}`);
    consoleError(...args);
  };
  addEventListener('error', (event) => problems.push(`exception: ${event.message}`));
  addEventListener('unhandledrejection', (event) => problems.push(`exception: ${event.reason?.message ?? event.reason}`));
  document.addEventListener('securitypolicyviolation', (event) => problems.push(
    `console: Content Security Policy: ${event.violatedDirective} blocked ${event.blockedURI || 'inline'}`));
  new PerformanceObserver((list) => urls.push(...list.getEntries().map((entry) => entry.name)))
    .observe({ type: 'resource', buffered: true });
}

// Taken in the page: what was recorded since last taken.
const TAKE = '(window.engineHarness ? { problems: window.engineHarness.problems.splice(0), urls: window.engineHarness.urls.splice(0) } : null)';

const KEYS = {
  ArrowLeft: Key.ARROW_LEFT, ArrowRight: Key.ARROW_RIGHT, ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN,
  Backspace: Key.BACK_SPACE, Delete: Key.DELETE, Enter: Key.ENTER, Escape: Key.ESCAPE, Tab: Key.TAB, Space: Key.SPACE,
  Home: Key.HOME, End: Key.END, PageUp: Key.PAGE_UP, PageDown: Key.PAGE_DOWN,
  Shift: Key.SHIFT, Control: Key.CONTROL, Alt: Key.ALT, Meta: Key.META,
};
function keyOf(name) {
  if (name.length === 1) return name.toLowerCase();
  if (!KEYS[name]) throw new Error(`the key ${name} has no WebDriver code here`);
  return KEYS[name];
}

export async function watchedPage(session, isOwn, { viewport, initScript, ...rest } = {}) {
  const unknown = Object.keys(rest);
  if (unknown.length) throw new TypeError(`WebKit pages take viewport and initScript, not ${unknown.join(', ')}`);
  const { driver, queue } = session;
  const problems = [];
  const frames = [];
  let chrome = { width: 0, height: 0 };

  // Commands go to scope: { window, frame }, frame an iframe's element or null.
  async function enter(scope) {
    const { at } = session;
    if (at.window !== scope.window) {
      await driver.switchTo().window(scope.window);
      Object.assign(at, { window: scope.window, frame: null });
    }
    if (at.frame !== scope.frame) {
      await driver.switchTo().defaultContent();
      if (scope.frame) await driver.switchTo().frame(scope.frame);
      at.frame = scope.frame;
    }
  }
  const script = async (scope, source, ...args) => {
    await enter(scope);
    return driver.executeScript(source, ...args);
  };
  const note = (taken) => {
    if (!taken) return;
    problems.push(...taken.problems);
    for (const url of taken.urls) if (!isOwn(url)) problems.push(`foreign request: ${url}`);
  };
  // The address of the top document, as of the last command there.
  let href = 'about:blank';
  // An expression's value, what was recorded by then and the address, in one command.
  const value = async (scope, expression) => {
    const [result, taken, at] = await script(scope, `return (async () => [await (${expression}), ${TAKE}, location.href])();`);
    note(taken);
    if (scope === main) href = at;
    return result;
  };
  const prepare = async (scope) => {
    await script(scope, `(${recordProblems})();`);
    if (initScript) await script(scope, `(${initScript})();`);
  };
  // A click inside an iframe at the element's centre, given as a point of the
  // top document: WebKitWebDriver's own element click and keys do not reach
  // a frame of another origin.
  const clickInFrame = async (scope, element) => {
    const inFrame = await script(scope, `const element = arguments[0];
      const box = element.getBoundingClientRect();
      if (box.top < 0 || box.bottom > innerHeight) element.scrollIntoView({ block: 'center' });
      const { left, top, width, height } = element.getBoundingClientRect();
      return { x: left + width / 2, y: top + height / 2 };`, element);
    const top = { window: scope.window, frame: null };
    const offset = async () => script(top, `const frame = arguments[0]; const box = frame.getBoundingClientRect();
      const style = getComputedStyle(frame);
      return { x: box.left + parseFloat(style.borderLeftWidth) + parseFloat(style.paddingLeft),
        y: box.top + parseFloat(style.borderTopWidth) + parseFloat(style.paddingTop), height: innerHeight };`, scope.frame);
    let at = await offset();
    if (at.y + inFrame.y < 0 || at.y + inFrame.y > at.height) {
      await script(top, `scrollBy(0, ${at.y + inFrame.y - at.height / 2});`);
      at = await offset();
    }
    await driver.actions().move({ x: Math.round(at.x + inFrame.x), y: Math.round(at.y + inFrame.y), origin: Origin.VIEWPORT })
      .click().perform();
  };
  // Keys for a frame go where the system focus is: into the frame, by a click
  // on what has focus in it, if the frame does not have it yet.
  const focusFrame = async (scope) => {
    if (!scope.frame) return;
    const focused = await script(scope, 'return document.hasFocus() ? null : document.activeElement;');
    if (focused) await clickInFrame(scope, focused);
  };
  const resize = async ({ width, height }) => {
    await driver.manage().window().setRect({ width: width + chrome.width, height: height + chrome.height });
  };

  // A closed page's window, blank, if there is one: opening a window costs
  // more than a page's whole test.
  const reused = session.idle.pop();
  if (!reused) await driver.switchTo().newWindow('window');
  const main = reused?.main ?? { window: await driver.getWindowHandle(), frame: null };
  await enter(main);
  if (reused?.viewport && reused.viewport.width === viewport.width && reused.viewport.height === viewport.height) {
    chrome = reused.chrome;
  } else {
    await driver.manage().window().setRect(viewport);
    const inner = await driver.executeScript('return { width: innerWidth, height: innerHeight };');
    chrome = { width: viewport.width - inner.width, height: viewport.height - inner.height };
    await resize(viewport);
  }

  const task = (fn) => (...args) => queue(() => fn(...args));
  return portablePage({
    main,
    problems,
    url: () => href,
    run: task(value),
    element: task((scope, expression) => script(scope, `return (${expression});`)),
    click: task(async (scope, element) => {
      if (scope.frame) return clickInFrame(scope, element);
      await enter(scope);
      return element.click();
    }),
    focus: task(focusFrame),
    press: task(async (scope, keys) => {
      await enter(scope);
      const codes = keys.map(keyOf);
      let actions = driver.actions();
      for (const code of codes) actions = actions.keyDown(code);
      for (const code of codes.reverse()) actions = actions.keyUp(code);
      await actions.perform();
    }),
    type: task(async (scope, text) => {
      await enter(scope);
      await driver.actions().sendKeys(text).perform();
    }),
    frame: task(async (scope, selector) => {
      await enter(scope);
      const frame = { window: scope.window, frame: await driver.findElement(By.css(selector)) };
      frames.push(frame);
      await prepare(frame);
      return frame;
    }),
    goto: task(async (url) => {
      await enter(main);
      frames.length = 0;
      await driver.get(url);
      await prepare(main);
    }),
    reload: task(async () => {
      await enter(main);
      frames.length = 0;
      await driver.navigate().refresh();
      await prepare(main);
    }),
    // A full page: the window grown to the document, then back.
    screenshot: task(async (fullPage) => {
      await enter(main);
      if (!fullPage) return Buffer.from(await driver.takeScreenshot(), 'base64');
      const size = await driver.executeScript('return { width: innerWidth, height: document.documentElement.scrollHeight };');
      await resize({ width: size.width, height: Math.max(size.height, viewport.height) });
      try {
        return Buffer.from(await driver.takeScreenshot(), 'base64');
      } finally {
        await resize(viewport);
      }
    }),
    close: task(async () => {
      await enter(main);
      await driver.get('about:blank');
      session.idle.push({ main, viewport, chrome });
    }),
    sync: task(async () => {
      await value(main, 'null');
      for (const scope of frames) note(await script(scope, `return ${TAKE};`));
    }),
  }, 'WebKit');
}
