// The acceleration-bound core for Node and browsers: loads the WebAssembly
// module and gives its functions their JS form. Every rule and message about
// the model is the core's; read-arguments.mjs reads each call's arguments into
// plain values first, heap-calls.mjs passes the parameters through the wasm
// heap, and this file turns the binding's failures into AccelInputError.
import createAccelCore from '../../build/wasm/accel_core.mjs';
import { createBeyondBox } from './beyond-box.mjs';
import { createHeapCalls } from './heap-calls.mjs';
import { AccelInputError } from './input-error.mjs';
import { LIMITS, createReader } from './read-arguments.mjs';

export { AccelInputError, LIMITS };

const wasmFile = 'accel_core.wasm';
const optionNames = ['wasmBinary', 'wasmUrl'];

// The binding's { inputError, keys, lessonMessage } for a broken rule.
function fail(failure) {
  throw new AccelInputError(failure.inputError, failure.keys, failure.lessonMessage);
}

// The binding returns its result, or a failure.
function unwrap(result) {
  if (result.inputError !== undefined) fail(result);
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
  const heap = createHeapCalls(module, fail);
  const read = createReader(heap.keys);
  const withCertified = { withCertified: true };
  const beyondBox = createBeyondBox(module, unwrap, heap.keys);
  // Reads params into the parameter block, after the call's other arguments
  // (rest(), returned), which a broken parameter keeps from being read: the
  // first broken argument is the one named. The block is written once all
  // are read, so that a getter calling the core again cannot overwrite it.
  function withParameters(params, rest, options) {
    let others;
    heap.write((numbers) => {
      const parameters = read.parameters(params, numbers, options);
      others = rest();
      return parameters;
    });
    return others;
  }
  return Object.freeze({
    bounds(params) {
      if (beyondBox.applies(params)) return beyondBox.bounds(params);
      const certified = heap.write((numbers) => read.parameters(params, numbers, withCertified));
      return heap.bounds(certified);
    },
    // The band over a_des at the parameters' v, or with range.over = 'v' over
    // v at their aDes (then { v, lo, hi, nominal, selected }). options.into:
    // arrays the caller reuses, which a band over a_des is written to
    // (read-arguments.mjs, into).
    sweep(params, range, options) {
      if (beyondBox.applies(params)) return beyondBox.sweep(params, range, options);
      const [sweep, into] = withParameters(params, () => {
        const swept = read.sweep(range);
        return [swept, read.into(options, swept)];
      }, withCertified);
      if (sweep.over === 'v') return unwrap(module.velocitySweep(sweep.range, sweep.model));
      return heap.sweep(sweep.range, sweep.model, into);
    },
    // The plain bounds of many cases in one call: { torque, lo, hi,
    // worstError }, Float64Arrays of one value a case (worstError NaN for a
    // case given by its torque), case i bit for bit bounds() of its values.
    // cases: an object of numbers (every case) and Float64Arrays (one value a
    // case), or an array of parameter objects. options.into: arrays the
    // caller reuses, written instead.
    boundsMany(cases, options) {
      return heap.boundsMany((numbers) => {
        const given = read.cases(cases, numbers);
        return { ...given, into: read.manyInto(options, given.count) };
      });
    },
    actual(params, model) {
      return unwrap(module.actual(withParameters(params, () => read.model(model))));
    },
    selectedModel(params, position) {
      return unwrap(module.selectedModel(withParameters(params, () => read.position(position))));
    },
    trajectory(params, samples) {
      const { v, aDes } = withParameters(params, () => read.samples(samples));
      return unwrap(module.trajectory(v, aDes));
    },
    // Random models of the box (SplitMix64 from seed; uniform, corners or
    // normal) and, at each state (v[i], aDes[i]) under the nominal command,
    // their accelerations (acceleration[i * count + m]), the range they reach
    // (sampledLo, sampledHi), the band (bandLo, bandHi) and the share of its
    // width they cover (coverage). The same models in Node and every browser.
    sampleModels(params, spec, states) {
      const [{ numbers: countAndSeed, distribution }, { v, aDes }] = withParameters(params, () => [
        read.sampleSpec(spec),
        read.samples(states, 'states'),
      ]);
      return unwrap(module.samples(countAndSeed, distribution, v, aDes));
    },
    // A certified end printed with `decimals` digits, rounded down or up.
    formatDown(value, decimals) {
      read.formatting(value, decimals);
      return unwrap(module.formatDown(value, decimals));
    },
    formatUp(value, decimals) {
      read.formatting(value, decimals);
      return unwrap(module.formatUp(value, decimals));
    },
    // A certified value [lo, hi] as a readout: { digits, lo, hi }, digits the
    // exact value's when both ends round to them (else null), lo and hi the
    // ends rounded outward; scientific notation beyond 1e6 and below 1e-4.
    formatEnclosure(enclosure, decimals) {
      const [lo, hi] = read.enclosure(enclosure, decimals);
      return unwrap(module.formatEnclosure(lo, hi, decimals));
    },
    // For leak checks: the heap, the bytes malloc holds, and the JS values the binding holds.
    memoryUsage: () => ({
      heapBytes: module.HEAPU8.length,
      mallocBytes: module.mallocInUse(),
      valHandles: module.count_emval_handles(),
    }),
  });
}
