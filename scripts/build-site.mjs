// Builds the lab's site into build/site/: the page's bundle (lab.js), the
// mount API's bundle (accel-lab.js) and the lesson's (lesson.js), each
// holding the page modules, the parts of Chart.js they register, the JS API
// and its WebAssembly glue; the core's .wasm beside them; the static files
// of public/ (the lab's, the lesson's, the embed's and the demo's pages,
// styles). Then the single file, build/dist/accel-lab.html. Chart.js comes
// from node_modules, so no page loads anything from another origin.
import { build } from 'esbuild';
import { cp, mkdir, rename, rm } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { BUNDLE_OPTIONS, buildSingleFile } from './single-file.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const site = `${root}build/site`;
// Built beside and swapped in at the end, so a server running during a
// rebuild never serves half a site.
const out = `${site}.next`;

await rm(out, { recursive: true, force: true });
await mkdir(out, { recursive: true });
for (const [entry, outfile] of [['lab/entry/main.js', 'lab.js'], ['lab/entry/mount-lab.js', 'accel-lab.js'], ['lesson/entry/main.js', 'lesson.js']]) {
  await build({ ...BUNDLE_OPTIONS, entryPoints: [`${root}web/${entry}`], outfile: `${out}/${outfile}`, sourcemap: true });
}
await cp(`${root}public`, out, { recursive: true });
await cp(`${root}build/wasm/accel_core.wasm`, `${out}/accel_core.wasm`);
await rm(site, { recursive: true, force: true });
await rename(out, site);
console.log(`build-site: wrote ${site}`);

const single = `${root}build/dist/accel-lab.html`;
await buildSingleFile(root, single);
console.log(`build-site: wrote ${single}`);
