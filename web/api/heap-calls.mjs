// The calls into the WebAssembly without per-call marshalling: a call's
// parameters go into the parameter block in the wasm heap (one slot per key
// of the core's key table, then the flags; web/bindings/heap_blocks.hpp), one
// exported function with primitive arguments computes, and its results are
// read from the result block into the JS API's objects and fresh arrays. No
// view into the heap leaves this file.
const textEncoder = new TextEncoder();
const { set: typedArraySet, subarray: typedArraySubarray } = Object.getPrototypeOf(Float64Array.prototype);

// The result block, read in the order web/bindings/core_bindings.cpp writes it.
class ResultReader {
  constructor(heap, at) {
    this.heap = heap;
    this.at = at;
  }
  number() {
    return this.heap[this.at++];
  }
  pair() {
    const lo = this.heap[this.at];
    const hi = this.heap[this.at + 1];
    this.at += 2;
    return [lo, hi];
  }
  flag() {
    return this.heap[this.at++] !== 0;
  }
  end() {
    return this.heap[this.at++] === 0 ? 'min' : 'max';
  }
  ends() {
    return [this.pair(), this.pair()];
  }
}

// The worst error's (has, value) slots; fn reads the value.
function optional(reader, read) {
  const has = reader.flag();
  const value = read();
  return has ? value : undefined;
}

function candidatesOf(reader, value) {
  const candidates = [];
  for (let i = 0; i < 4; ++i) {
    candidates.push({
      numerator: reader.end(),
      inertia: reader.end(),
      acceleration: value(),
      attainsMin: reader.flag(),
      attainsMax: reader.flag(),
    });
  }
  return candidates;
}

const boxOf = (reader) => ({ inertia: reader.pair(), damping: reader.pair(), disturbance: reader.pair() });

function plainBounds(reader) {
  const out = { torque: reader.number(), numerator: reader.pair(), acceleration: reader.pair() };
  const worstError = optional(reader, () => reader.number());
  if (worstError !== undefined) out.worstError = worstError;
  out.candidates = candidatesOf(reader, () => reader.number());
  out.box = boxOf(reader);
  const errorBound = { numerator: reader.pair(), acceleration: reader.pair() };
  const worstErrorBound = optional(reader, () => reader.number());
  if (worstErrorBound !== undefined) errorBound.worstError = worstErrorBound;
  out.errorBound = errorBound;
  return out;
}

function certifiedBounds(reader) {
  const out = { torque: reader.pair(), numerator: reader.pair(), acceleration: reader.pair() };
  const worstError = optional(reader, () => reader.number());
  if (worstError !== undefined) out.worstError = worstError;
  out.candidates = candidatesOf(reader, () => reader.pair());
  out.tightest = reader.flag();
  out.box = boxOf(reader);
  const ends = {
    numerator: reader.ends(),
    acceleration: reader.ends(),
    inertia: reader.ends(),
    damping: reader.ends(),
    disturbance: reader.ends(),
  };
  const worstEnclosure = optional(reader, () => reader.pair());
  if (worstEnclosure !== undefined) ends.worstError = worstEnclosure;
  out.ends = ends;
  return out;
}

/**
 * The heap calls of a loaded module. read(numbers) reads a call's parameters
 * into numbers (a Float64Array of one slot per key) and returns
 * { given, texts, certified } (read-arguments.mjs); fail(failure) throws the
 * binding's failure object as an AccelInputError.
 */
export function createHeapCalls(module, fail) {
  const layout = module.heapLayout();
  const keyCount = layout.keys.length;
  const parameterSlot = layout.parameters / 8;
  const resultSlot = layout.results / 8;
  // Reading a caller's object may run a getter that calls the core again; a
  // nested read gets numbers of its own, so that it cannot overwrite the outer one's.
  const shared = new Float64Array(keyCount);
  let reading = 0;

  // Each text's UTF-8 bytes, one after the other in key order, in the text block.
  function writeTexts(numbers, texts) {
    let mask = 0;
    const bytes = [];
    let total = 0;
    texts.forEach((text, i) => {
      const encoded = textEncoder.encode(text);
      mask |= 1 << i;
      numbers[i] = encoded.length;
      bytes.push(encoded);
      total += encoded.length;
    });
    let at = module._accel_text_block(total);
    for (const encoded of bytes) {
      module.HEAPU8.set(encoded, at);
      at += encoded.length;
    }
    return mask;
  }

  // read(numbers), with numbers of its own when nested in another read.
  function readInto(read) {
    const numbers = reading++ === 0 ? shared : new Float64Array(keyCount);
    try {
      return [numbers, read(numbers)];
    } finally {
      --reading;
    }
  }

  // Reads the parameters and writes the parameter block; returns whether certified.
  function write(read) {
    const [numbers, parameters] = readInto(read);
    const { given, texts, certified } = parameters;
    const textMask = texts === null ? 0 : writeTexts(numbers, texts);
    writeBlock(numbers, given, textMask, certified, 0);
    return certified;
  }

  // Taken after the text and input blocks, which may have grown the memory.
  function writeBlock(numbers, given, textMask, certified, columns) {
    const heap = module.HEAPF64;
    heap.set(numbers, parameterSlot);
    heap[parameterSlot + layout.givenSlot] = given;
    heap[parameterSlot + layout.textsSlot] = textMask;
    heap[parameterSlot + layout.certifiedSlot] = certified ? 1 : 0;
    heap[parameterSlot + layout.columnsSlot] = columns;
  }

  // A failing call may have left its blocks allocated.
  const check = (ok) => {
    if (ok !== 0) return;
    module._accel_release_blocks();
    fail(module.lastFailure());
  };

  return {
    keys: layout.keys,
    write,
    // The bounds of the case write() wrote, certified as it said.
    bounds(certified) {
      check(module._accel_bounds());
      const reader = new ResultReader(module.HEAPF64, resultSlot);
      return certified ? certifiedBounds(reader) : plainBounds(reader);
    },
    // The plain bounds of many cases; read(numbers) as write()'s, returning
    // read-arguments.mjs's cases() and into: fresh arrays sharing one buffer,
    // or the caller's into ({ torque, lo, hi, worstError }, count values written).
    boundsMany(read) {
      const [numbers, { given, columns, count, arrays, into }] = readInto(read);
      let at = module._accel_input_block(arrays.filter(Boolean).length * count);
      arrays.forEach((column, i) => {
        numbers[i] = at;
        module.HEAPF64.set(column, at / 8);
        at += 8 * count;
      });
      writeBlock(numbers, given, 0, false, columns);
      check(module._accel_bounds_many(count));
      const results = new Float64Array(module.HEAPF64.buffer, module._accel_output_offset(), 4 * count);
      const names = ['torque', 'lo', 'hi', 'worstError'];
      const out = {};
      if (into === undefined) {
        const all = results.slice();
        names.forEach((name, k) => {
          out[name] = all.subarray(k * count, (k + 1) * count);
        });
      } else {
        names.forEach((name, k) => {
          typedArraySet.call(into[name], results.subarray(k * count, (k + 1) * count));
          out[name] = typedArraySubarray.call(into[name], 0, count);
        });
      }
      module._accel_release_blocks();
      return out;
    },
    // The band over a_des of the case write() wrote; range: [from, to,
    // points]; model: [j, b, d] or undefined. Fresh arrays, sharing one
    // buffer, or with into ({ aDes, lo, hi, selected }, read-arguments.mjs's
    // into()) the first n values of the caller's arrays, n the band's length.
    sweep(range, model, into) {
      const withModel = model !== undefined;
      check(
        module._accel_sweep(range[0], range[1], range[2], withModel ? 1 : 0,
          withModel ? model[0] : 0, withModel ? model[1] : 0, withModel ? model[2] : 0),
      );
      const heap = module.HEAPF64;
      const n = heap[resultSlot];
      const lines = withModel ? 4 : 3;
      const band = new Float64Array(heap.buffer, heap[resultSlot + 1], lines * n);
      let out;
      if (into === undefined) {
        // One allocation for every line: the nominal line, a_des itself, is copied within it.
        const all = new Float64Array((lines + 1) * n);
        all.set(band);
        all.copyWithin(lines * n, 0, n);
        out = { aDes: all.subarray(0, n), lo: all.subarray(n, 2 * n), hi: all.subarray(2 * n, 3 * n), nominal: all.subarray(lines * n) };
        if (withModel) out.selected = all.subarray(3 * n, 4 * n);
      } else {
        // The intrinsics, which a subclass of the caller's cannot replace with code of its own.
        const line = (target, k) => {
          typedArraySet.call(target, band.subarray(k * n, (k + 1) * n));
          return typedArraySubarray.call(target, 0, n);
        };
        out = { aDes: line(into.aDes, 0), lo: line(into.lo, 1), hi: line(into.hi, 2) };
        if (withModel) out.selected = line(into.selected, 3);
      }
      module._accel_release_blocks();
      return out;
    },
  };
}
