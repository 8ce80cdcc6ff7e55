// The acceleration-bound core for Node and browsers: loads the WebAssembly
// module and gives its functions their JS form. Every rule and message is the
// core's (see web/bindings/core_bindings.cpp); this file only finds the wasm
// and turns the binding's failures into AccelInputError.
import createAccelCore from '../../build/wasm/accel_core.mjs';

const wasmFile = 'accel_core.wasm';
const optionNames = ['wasmBinary', 'wasmUrl'];

/** Invalid input; the message names the broken rule, as the core words it. */
export class AccelInputError extends Error {
  constructor(message) {
    super(message);
    this.name = 'AccelInputError';
  }
}

// The binding returns its result, or the message of the first broken rule.
function unwrap(result) {
  if (typeof result === 'string') throw new AccelInputError(result);
  return result;
}

const inNode = typeof process === 'object' && typeof process.versions?.node === 'string';
// Held in a variable so that browser bundlers leave it alone.
const nodeFs = 'node:fs/promises';

// Emscripten's web loader would fetch() the file, which Node's fetch cannot,
// so in Node the bytes are read here; wasmUrl is then a path or a file: URL.
async function readWasmInNode(wasmUrl) {
  const { readFile } = await import(nodeFs);
  if (wasmUrl === undefined) {
    return readFile(new URL(`../../build/wasm/${wasmFile}`, import.meta.url));
  }
  return readFile(String(wasmUrl).startsWith('file:') ? new URL(wasmUrl) : wasmUrl);
}

/**
 * Loads the core. In a browser accel_core.wasm is fetched from beside the glue
 * module (or the bundle that contains it) unless wasmUrl says where; in Node it
 * is read from build/wasm/. wasmBinary (bytes) skips the loading altogether.
 */
export async function loadCore(options = {}) {
  const unknown = Object.keys(options).find((key) => !optionNames.includes(key));
  if (unknown !== undefined) throw new TypeError(`unknown loadCore option ${unknown}`);
  const { wasmUrl } = options;
  const wasmBinary = options.wasmBinary ?? (inNode ? await readWasmInNode(wasmUrl) : undefined);
  const module = await createAccelCore({
    wasmBinary,
    locateFile: (path, prefix) =>
      path === wasmFile && wasmUrl !== undefined ? String(wasmUrl) : prefix + path,
  });
  return Object.freeze({
    bounds: (params) => unwrap(module.bounds(params)),
    sweep: (params, range) => unwrap(module.sweep(params, range)),
    actual: (params, model) => unwrap(module.actual(params, model)),
    selectedModel: (params, position) => unwrap(module.selectedModel(params, position)),
    trajectory: (params, samples) => unwrap(module.trajectory(params, samples)),
    // A certified end printed with `decimals` digits, rounded down or up.
    formatDown: (value, decimals) => unwrap(module.formatDown(value, decimals)).text,
    formatUp: (value, decimals) => unwrap(module.formatUp(value, decimals)).text,
    // A certified value [lo, hi] as a readout: { digits, lo, hi }, digits the
    // exact value's when both ends round to them (else null), lo and hi the
    // ends rounded outward; scientific notation beyond 1e6 and below 1e-4.
    formatEnclosure: (enclosure, decimals) => unwrap(module.formatEnclosure(enclosure, decimals)),
    // For leak checks: the heap, the bytes malloc holds, and the JS values the binding holds.
    memoryUsage: () => ({
      heapBytes: module.HEAPU8.length,
      mallocBytes: module.mallocInUse(),
      valHandles: module.count_emval_handles(),
    }),
  });
}
