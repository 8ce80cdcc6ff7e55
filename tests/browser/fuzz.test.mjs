// Fuzzing the page: a seeded random stream of 10,000 steps through the lab's
// real controls (fuzz-driver.js, run in the page in batches; the certified
// switch among them), each followed by a check of every readout, message,
// plotted line and input against a second core loaded in the page through the
// JS API on its own, plain or certified as the page is. No console error, no
// uncaught exception, and neither the JS heap nor the WebAssembly memory grows
// over the run. The seed is in the test's name; replay a failure with
//   FUZZ_SEED=<seed> node --test tests/browser/fuzz.test.mjs
// (FUZZ_STEPS sets the length, for a longer soak).
import assert from 'node:assert/strict';
import { randomInt } from 'node:crypto';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { build } from 'esbuild';
import { openLab, startLab } from './harness.mjs';

const SEED = process.env.FUZZ_SEED === undefined ? randomInt(2 ** 31) : Number(process.env.FUZZ_SEED);
const STEPS = Number(process.env.FUZZ_STEPS ?? 10_000);
const BATCH = 250;
// Memory is compared from after a warm-up (the first table, the first of
// each error) to the end; an allowance for the collector's slack.
const WARM_UP = 1_000;
const JS_HEAP_SLACK = 3 * 2 ** 20;

// Keeps every WebAssembly memory the page instantiates, to read its size.
function captureWasmMemory() {
  window.wasmMemories = [];
  const keep = (result) => {
    const instance = result.instance ?? result;
    window.wasmMemories.push(...Object.values(instance.exports).filter((value) => value instanceof WebAssembly.Memory));
    return result;
  };
  for (const name of ['instantiate', 'instantiateStreaming']) {
    const original = WebAssembly[name];
    WebAssembly[name] = (...args) => original.apply(WebAssembly, args).then(keep);
  }
}

// The JS API bundled on its own, and the driver, served at /__fuzz__/ on the
// lab's origin (its CSP allows only its own scripts).
async function serveFuzzFiles(page, origin) {
  const api = (await build({
    entryPoints: [new URL('../../web/api/index.mjs', import.meta.url).pathname],
    bundle: true, format: 'esm', platform: 'browser', write: false, logLevel: 'warning',
  })).outputFiles[0].text;
  const files = {
    'api.js': api,
    'fuzz-driver.js': await readFile(new URL('fuzz-driver.js', import.meta.url), 'utf8'),
    // Which typed texts certified mode passes as typed: the page's rule, a module without imports.
    'typed-numbers.js': await readFile(new URL('../../web/lab/state/typed-numbers.js', import.meta.url), 'utf8'),
  };
  await page.route(`${origin}__fuzz__/*`, (route) => route.fulfill({
    contentType: 'text/javascript', body: files[new URL(route.request().url()).pathname.split('/').pop()],
  }));
}

let lab;
before(async () => { lab = await startLab({ args: ['--enable-precise-memory-info', '--js-flags=--expose-gc'] }); });
after(async () => { await lab?.close(); });

// About 3.5 minutes on two cores, a third of it the certified steps (each
// certified sweep costs milliseconds, in the page and in the driver's core).
test(`fuzz: ${STEPS} random steps, readouts always the JS API's (FUZZ_SEED=${SEED})`, { timeout: 480_000 }, async () => {
  const page = await openLab(lab, '', { initScript: captureWasmMemory });
  await serveFuzzFiles(page, lab.url);
  await page.evaluate(async ({ seed, wasmUrl }) => {
    const { createFuzzer } = await import('/__fuzz__/fuzz-driver.js');
    window.fuzzer = await createFuzzer(seed, wasmUrl);
  }, { seed: SEED, wasmUrl: `${lab.url}accel_core.wasm` });

  let warm = null;
  let outcome;
  for (let done = 0; done < STEPS; done += BATCH) {
    outcome = await page.evaluate((n) => window.fuzzer.run(n), Math.min(BATCH, STEPS - done));
    assert.ok(!outcome.failed, `FUZZ_SEED=${SEED}, step ${outcome.failed?.step}: ${outcome.failed?.did}\n`
      + `${outcome.failed?.found.join('\n')}\nstate: ${JSON.stringify(outcome.failed?.state)}`);
    assert.deepEqual(page.problems, [], `FUZZ_SEED=${SEED}, steps ${done + 1} to ${done + BATCH}`);
    if (done + BATCH >= WARM_UP && !warm) warm = await page.evaluate(() => window.fuzzer.memory());
  }
  const end = await page.evaluate(() => window.fuzzer.memory());
  console.log(`fuzz: seed ${SEED}, ${STEPS} steps (${JSON.stringify(outcome.seen)}); JS heap ${warm.jsHeap} → ${end.jsHeap} bytes, `
    + `WebAssembly ${warm.labWasm} → ${end.labWasm} bytes, core ${JSON.stringify(end.core)}`);
  assert.ok(end.jsHeap - warm.jsHeap < JS_HEAP_SLACK, `the JS heap grew from ${warm.jsHeap} to ${end.jsHeap} bytes`);
  assert.deepEqual(end.labWasm, warm.labWasm, 'the WebAssembly memories grew');
  assert.deepEqual(end.core, warm.core, 'the core holds more memory or handles');
  await page.close();
});
