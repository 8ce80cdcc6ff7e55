// The calls into the WebAssembly without per-call marshalling: a call's
// parameters go into the parameter block in the wasm heap (one slot per key
// of the core's key table, then the flags; web/bindings/heap_blocks.hpp), one
// exported function with primitive arguments computes, and its results are
// read from the result block into the JS API's objects and fresh arrays. No
// view into the heap leaves this file.
const textEncoder = new TextEncoder();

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

  // Reads the parameters and writes the parameter block; returns whether certified.
  function write(read) {
    const numbers = reading++ === 0 ? shared : new Float64Array(keyCount);
    let parameters;
    try {
      parameters = read(numbers);
    } finally {
      --reading;
    }
    const { given, texts, certified } = parameters;
    const textMask = texts === null ? 0 : writeTexts(numbers, texts);
    // Taken after the text block, which may have grown the memory.
    const heap = module.HEAPF64;
    heap.set(numbers, parameterSlot);
    heap[parameterSlot + layout.givenSlot] = given;
    heap[parameterSlot + layout.textsSlot] = textMask;
    heap[parameterSlot + layout.certifiedSlot] = certified ? 1 : 0;
    return certified;
  }

  const check = (ok) => {
    if (ok === 0) fail(module.lastFailure());
  };
  // A short view sliced: slicing the whole heap's array measured several times slower.
  const copyOf = (heap, offset, count) => new Float64Array(heap.buffer, offset, count).slice();

  return {
    keys: layout.keys,
    write,
    // The bounds of the case write() wrote, certified as it said.
    bounds(certified) {
      check(module._accel_bounds());
      const reader = new ResultReader(module.HEAPF64, resultSlot);
      return certified ? certifiedBounds(reader) : plainBounds(reader);
    },
    // The band over a_des of the case write() wrote; range: [from, to,
    // points]; model: [j, b, d] or undefined.
    sweep(range, model) {
      const withModel = model !== undefined;
      check(
        module._accel_sweep(range[0], range[1], range[2], withModel ? 1 : 0,
          withModel ? model[0] : 0, withModel ? model[1] : 0, withModel ? model[2] : 0),
      );
      const heap = module.HEAPF64;
      const count = heap[resultSlot];
      const out = {
        aDes: copyOf(heap, heap[resultSlot + 1], count),
        lo: copyOf(heap, heap[resultSlot + 2], count),
        hi: copyOf(heap, heap[resultSlot + 3], count),
        nominal: copyOf(heap, heap[resultSlot + 4], count),
      };
      if (withModel) out.selected = copyOf(heap, heap[resultSlot + 5], count);
      module._accel_release_band();
      return out;
    },
  };
}
