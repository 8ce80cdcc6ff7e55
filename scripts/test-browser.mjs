// The browser tests in one engine: npm run test:browser [-- --engine
// chromium|firefox|webkit] [test files]. The engine is also taken from ENGINE
// (the flag wins); Chromium is the default. Chromium runs every browser test;
// Firefox and WebKit run the engine subset, the files with tests marked
// EVERY_ENGINE (their other tests say why they are Chromium-only and skip).
// Firefox and WebKit are started once for the run, and each file attaches to
// them. Build first (scripts/build.sh); the browsers come from
// scripts/ensure-deps.sh.
import { spawnSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const TESTS = 'tests/browser';
const ENGINES = ['chromium', 'firefox', 'webkit'];

const args = process.argv.slice(2);
const flag = args.indexOf('--engine');
const engine = flag >= 0 ? args[flag + 1] : process.env.ENGINE || 'chromium';
if (!ENGINES.includes(engine)) {
  console.error(`test-browser: the engine is one of ${ENGINES.join(', ')}, got ${engine ?? 'nothing after --engine'}`);
  process.exit(2);
}
const named = args.filter((_, i) => flag < 0 || (i !== flag && i !== flag + 1));

const all = readdirSync(join(ROOT, TESTS)).filter((name) => name.endsWith('.test.mjs')).sort().map((name) => join(TESTS, name));
const inSubset = (file) => readFileSync(join(ROOT, file), 'utf8').includes('EVERY_ENGINE');
const files = named.length ? named : all.filter((file) => engine === 'chromium' || inSubset(file));

const started = Date.now();
const { share } = await import(`../tests/browser/engines/${engine}.mjs`);
const shared = share ? await share() : { env: {}, close() {} };
let run;
try {
  run = spawnSync(process.execPath, ['--test', '--test-concurrency=1', ...files],
    { cwd: ROOT, stdio: 'inherit', env: { ...process.env, ...shared.env, ENGINE: engine } });
} finally {
  await shared.close();
}
console.log(`test-browser: ${engine}, ${files.length} files, ${((Date.now() - started) / 1000).toFixed(0)} s`);
process.exit(run.status ?? 1);
