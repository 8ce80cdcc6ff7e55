// One core for every lab on the page: its functions are pure, so labs can
// share it, and the WebAssembly is fetched and compiled once.
import { loadCore } from '../../api/index.mjs';

// Beside the bundle this module ends up in, so a site works from any folder.
let source = { wasmUrl: new URL('accel_core.wasm', import.meta.url).href };
let pending = null;

// For the single-file build, which carries the core's bytes inside it.
export function useWasmBinary(wasmBinary) {
  source = { wasmBinary };
}

export const sharedCore = () => {
  pending ??= loadCore(source);
  return pending;
};
