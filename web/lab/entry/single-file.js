// The single file's entry (build/dist/accel-lab.html): the core's bytes are
// bundled in (esbuild's binary loader), so the page fetches nothing and works
// opened straight from disk.
import wasmBinary from '../../../build/wasm/accel_core.wasm';
import { useWasmBinary } from '../state/core.js';
import { startPage } from './page.js';

useWasmBinary(wasmBinary);
startPage();
