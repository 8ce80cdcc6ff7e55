// Builds the lab's site into build/site/: the page's bundle (lab.js), the
// mount API's bundle (accel-lab.js) and the lesson's (lesson.js), each
// holding the page modules, the parts of Chart.js they register, the JS API
// and its WebAssembly glue; the core's .wasm beside them; the static files
// of public/ (the lab's, the lesson's, the embed's and the demo's pages,
// styles); beside each text file and the wasm its brotli (.br) and gzip
// (.gz) form, which scripts/serve.mjs sends where the client accepts it.
// Then the single file, build/dist/accel-lab.html. Chart.js comes
// from node_modules, so no page loads anything from another origin.
import { build } from 'esbuild';
import { cp, mkdir, readFile, readdir, rename, rm, writeFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { brotliCompress, constants, gzip } from 'node:zlib';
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

// Compressed once here, at the strongest settings (brotli 11, gzip 9), not per
// request. Source maps stay plain: only a developer's tools fetch them.
const COMPRESSIBLE = /\.(html|js|mjs|css|svg|json|md|txt|wasm)$/;
const brotli = promisify(brotliCompress);
const gzipped = promisify(gzip);
await Promise.all((await readdir(out, { recursive: true })).filter((name) => COMPRESSIBLE.test(name)).map(async (name) => {
  const bytes = await readFile(`${out}/${name}`);
  await writeFile(`${out}/${name}.br`, await brotli(bytes, {
    params: { [constants.BROTLI_PARAM_QUALITY]: 11, [constants.BROTLI_PARAM_SIZE_HINT]: bytes.length },
  }));
  await writeFile(`${out}/${name}.gz`, await gzipped(bytes, { level: 9 }));
}));
await rm(site, { recursive: true, force: true });
await rename(out, site);
console.log(`build-site: wrote ${site}`);

const single = `${root}build/dist/accel-lab.html`;
await buildSingleFile(root, single);
console.log(`build-site: wrote ${single}`);
