// Builds the page into build/site/: one bundle (the page modules, the parts of
// Chart.js they register, the JS API and its WebAssembly glue), the core's
// .wasm beside it, and the static files of public/. Chart.js comes from
// node_modules, so the page loads nothing from another origin.
import { build } from 'esbuild';
import { cp, mkdir, rename, rm } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const site = `${root}build/site`;
// Built beside and swapped in at the end, so a server running during a
// rebuild never serves half a site.
const out = `${site}.next`;

await rm(out, { recursive: true, force: true });
await mkdir(out, { recursive: true });
await build({
  entryPoints: [`${root}web/lab/main.js`],
  outfile: `${out}/lab.js`,
  bundle: true,
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
  minify: true,
  sourcemap: true,
  logLevel: 'warning',
});
await cp(`${root}public`, out, { recursive: true });
await cp(`${root}build/wasm/accel_core.wasm`, `${out}/accel_core.wasm`);
await rm(site, { recursive: true, force: true });
await rename(out, site);
console.log(`build-site: wrote ${site}`);
