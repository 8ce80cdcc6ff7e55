// The browser tests in one engine: npm run test:browser [-- --engine
// chromium|firefox|webkit] [--all] [test files]. The engine is also taken
// from ENGINE (the flag wins); Chromium is the default. Chromium runs every
// browser test; Firefox and WebKit run the engine subset: the tests marked
// EVERY_ENGINE, and with --all those marked PORTABLE (in the files that have
// EVERY_ENGINE tests; their other tests say why they are Chromium-only).
// Firefox and WebKit are started once for the run, and each file attaches to
// them, one file at a time. Chromium's files each start their own browser and
// mostly wait on it (about half a core each), so three run at once, the
// longest first. Build first (scripts/build.sh); the browsers come from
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
// --all: the PORTABLE tests too, which npm test leaves to Chromium.
const all = args.includes('--all') ? { ENGINE_ALL: '1' } : {};
const named = args.filter((arg, i) => arg !== '--all' && (flag < 0 || (i !== flag && i !== flag + 1)));

const every = readdirSync(join(ROOT, TESTS)).filter((name) => name.endsWith('.test.mjs')).sort().map((name) => join(TESTS, name));
const inSubset = (file) => readFileSync(join(ROOT, file), 'utf8').includes('EVERY_ENGINE');
const files = named.length ? named : every.filter((file) => engine === 'chromium' || inSubset(file));

// The longest files first, so that running three at once ends together.
const LONGEST = ['fuzz', 'accessibility', 'certified', 'lesson', 'errors', 'hide-reveal'].map((name) => join(TESTS, `${name}.test.mjs`));
const ordered = [...LONGEST.filter((file) => files.includes(file)), ...files.filter((file) => !LONGEST.includes(file))];
const concurrency = engine === 'chromium' ? 3 : 1;

const started = Date.now();
const { share } = await import(`../tests/browser/engines/${engine}.mjs`);
const shared = share ? await share() : { env: {}, close() {} };
let run;
try {
  run = spawnSync(process.execPath, ['--test', `--test-concurrency=${concurrency}`, ...ordered],
    { cwd: ROOT, stdio: 'inherit', env: { ...process.env, ...shared.env, ...all, ENGINE: engine } });
} finally {
  await shared.close();
}
console.log(`test-browser: ${engine}, ${files.length} files, ${((Date.now() - started) / 1000).toFixed(0)} s`);
process.exit(run.status ?? 1);
