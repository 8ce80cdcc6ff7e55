// Reads the JS API's arguments into plain values before anything crosses into
// the WebAssembly. A caller's object may run code when read: a getter, a
// Proxy trap, a subclass's length. Read here, whatever it throws unwinds
// through JS only; read by the binding, it would unwind through wasm frames,
// skip their destructors and leave a val handle behind at every call, until
// the module broke. So the binding gets only what this file builds: numbers,
// Float64Arrays of its own and strings.
//
// The rules here are JS's: each argument an object, no unknown key, each value
// a number (or, in certified mode, a decimal string), and sizes the core's
// memory holds. Every rule about the model is the core's. Each error carries
// the keys it concerns, as the caller wrote them in that argument.
import { AccelInputError } from './input-error.mjs';

// The largest inputs the core takes, refused before they are copied into its
// memory. A trajectory takes 48 bytes a sample (two inputs, four outputs), so
// 10^7 samples take 0.5 GB, the most of any call (a sweep of the core's
// largest 10^7 points takes 0.4 GB, plain or certified): it fits the 2 GB
// maximum of web/bindings/CMakeLists.txt with room to spare. A decimal of 10^4
// characters is longer than the exact expansion of any double (at most 1,100
// characters in fixed notation), and each is copied into that memory to be read.
export const LIMITS = Object.freeze({ samples: 10_000_000, decimalCharacters: 10_000 });

const typeName = (value) => (value === null ? 'null' : typeof value);

const fail = (message, keys = []) => {
  throw new AccelInputError(message, keys);
};

// A typed array's own length, which a subclass's length getter cannot change.
const lengthOfTypedArray = Object.getOwnPropertyDescriptor(Object.getPrototypeOf(Float64Array.prototype), 'length').get;

function checkObject(value, name) {
  if (typeName(value) !== 'object') fail(`${name} must be an object, got ${typeName(value)}`);
}

// A misspelt key would otherwise be ignored, its value silently missing.
function checkKeys(object, unknown, isKnown) {
  for (const key of Object.keys(object)) if (!isKnown(key)) fail(`${unknown} ${key}`, [key]);
}

// The numbers under keys, in their order, every key required; also are the
// keys allowed besides them.
function numbersOf(object, name, keys, also = []) {
  checkObject(object, name);
  checkKeys(object, `unknown ${name} key`, (key) => also.includes(key) || keys.includes(key));
  return Float64Array.from(keys, (key) => {
    const value = object[key];
    if (value === undefined) fail(`missing ${name} key ${key}`, [key]);
    if (typeof value !== 'number') fail(`${name} ${key} must be a number, got ${typeName(value)}`, [key]);
    return value;
  });
}

// One trajectory input as a Float64Array of its own.
function samplesOf(samples, name, key) {
  const isTyped = samples instanceof Float64Array;
  if (!isTyped && !Array.isArray(samples)) {
    fail(`${name} must be a Float64Array or an array of numbers, got ${typeName(samples)}`, [key]);
  }
  const count = isTyped ? lengthOfTypedArray.call(samples) : samples.length;
  if (!(Number.isSafeInteger(count) && count >= 0)) fail(`${name} has no valid length`, [key]);
  if (count > LIMITS.samples) fail(`${name} must have at most ${LIMITS.samples} samples, got ${count}`, [key]);
  if (isTyped) return new Float64Array(samples);
  const values = new Float64Array(count);
  for (let i = 0; i < count; ++i) {
    const value = samples[i];
    if (typeof value !== 'number') fail(`${name}[${i}] must be a number, got ${typeName(value)}`, [key]);
    values[i] = value;
  }
  return values;
}

function checkDecimals(decimals) {
  if (typeof decimals !== 'number') fail(`decimals must be an integer from 0 to 30, got ${typeName(decimals)}`, ['decimals']);
}

// options.into of a call: the arrays under names, each a Float64Array of at
// least room values (room spelt as roomName in the message), in an object of
// their own; undefined without into.
function intoArrays(options, call, names, room, roomName) {
  if (options === undefined) return undefined;
  checkObject(options, `${call} options`);
  checkKeys(options, `unknown ${call} option`, (key) => key === 'into');
  const { into } = options;
  if (into === undefined) return undefined;
  checkObject(into, 'into');
  checkKeys(into, 'unknown into key', (key) => names.includes(key));
  const arrays = {};
  for (const name of names) {
    const array = into[name];
    const length = array instanceof Float64Array ? lengthOfTypedArray.call(array) : -1;
    if (length < room) {
      const got = length < 0 ? typeName(array) : `${length} values`;
      fail(`into ${name} must be a Float64Array of at least ${roomName} = ${room} values, got ${got}`, ['into']);
    }
    arrays[name] = array;
  }
  return arrays;
}

/**
 * The reader for a core whose parameters have these keys (the core's
 * parameter_names(), in their order).
 */
export function createReader(parameterKeys) {
  const indexOf = new Map(parameterKeys.map((key, i) => [key, i]));
  const isParameter = (key) => indexOf.has(key);

  // { given, texts, certified }, the values written to numbers: bit i of
  // given marks parameter i as given, its value numbers[i], or texts[i] for
  // a decimal string (texts is null when there is none).
  // withCertified: bounds and sweep also take the switch certified.
  function parameters(object, numbers, { withCertified = false } = {}) {
    checkObject(object, 'parameters');
    checkKeys(object, 'unknown parameter', (key) => isParameter(key) || (withCertified && key === 'certified'));
    const flag = withCertified ? object.certified : undefined;
    if (flag !== undefined && typeof flag !== 'boolean') {
      fail(`certified must be true or false, got ${typeName(flag)}`, ['certified']);
    }
    const certified = flag === true;
    let texts = null;
    let given = 0;
    for (let i = 0; i < parameterKeys.length; ++i) {
      const key = parameterKeys[i];
      const value = object[key];
      if (value === undefined) continue;
      given |= 1 << i;
      if (typeof value === 'number') {
        numbers[i] = value;
      } else if (certified && typeof value === 'string') {
        if (value.length > LIMITS.decimalCharacters) {
          fail(`${key} must be a decimal of at most ${LIMITS.decimalCharacters} characters, got ${value.length}`, [key]);
        }
        texts ??= [];
        texts[i] = value;
      } else {
        fail(`${key} must be a number${certified ? ' or a decimal string' : ''}, got ${typeName(value)}`, [key]);
      }
    }
    return { given, texts, certified };
  }

  // boundsMany's cases: { given, columns, count } with the values written to
  // numbers and the columns (Float64Arrays of their own) listed by index:
  // bit i of columns marks parameter i as a column. From an object of
  // numbers and Float64Arrays of one length, or an array of parameter objects.
  function cases(input, numbers) {
    if (Array.isArray(input)) return casesOfObjects(input, numbers);
    checkObject(input, 'cases');
    checkKeys(input, 'unknown parameter', isParameter);
    let given = 0;
    let columns = 0;
    let count;
    let countKey;
    const arrays = [];
    for (let i = 0; i < parameterKeys.length; ++i) {
      const key = parameterKeys[i];
      const value = input[key];
      if (value === undefined) continue;
      given |= 1 << i;
      if (typeof value === 'number') {
        numbers[i] = value;
        continue;
      }
      if (!(value instanceof Float64Array)) fail(`${key} must be a number or a Float64Array, got ${typeName(value)}`, [key]);
      const length = lengthOfTypedArray.call(value);
      if (count === undefined) {
        [count, countKey] = [length, key];
      } else if (length !== count) {
        fail(`${key} must have as many cases as ${countKey}, ${count}, got ${length}`, [key]);
      }
      columns |= 1 << i;
      arrays[i] = value;
    }
    if (count === undefined) fail('cases must have at least one Float64Array column', []);
    if (count > LIMITS.samples) fail(`cases must be at most ${LIMITS.samples}, got ${count}`, [countKey]);
    return { given, columns, count, arrays };
  }

  // An array of parameter objects as columns, every key of the first case in every case.
  function casesOfObjects(list, numbers) {
    const count = list.length;
    if (count > LIMITS.samples) fail(`cases must be at most ${LIMITS.samples}, got ${count}`, []);
    if (count === 0) fail('cases must have at least one case', []);
    const first = list[0];
    checkObject(first, 'case 0');
    checkKeys(first, 'case 0: unknown parameter', isParameter);
    const present = parameterKeys.filter((key) => first[key] !== undefined);
    const arrays = [];
    let given = 0;
    for (const key of present) {
      const i = indexOf.get(key);
      given |= 1 << i;
      arrays[i] = new Float64Array(count);
    }
    for (let row = 0; row < count; ++row) {
      const object = list[row];
      checkObject(object, `case ${row}`);
      checkKeys(object, `case ${row}: unknown parameter`, (key) => present.includes(key));
      for (const key of present) {
        const value = object[key];
        if (typeof value !== 'number') fail(`case ${row}: ${key} must be a number, got ${typeName(value)}`, [key]);
        arrays[indexOf.get(key)][row] = value;
      }
    }
    numbers.fill(0);
    return { given, columns: given, count, arrays };
  }

  return {
    parameters,
    cases,
    // { range: [from, to, points], model: [j, b, d] or undefined, over: 'aDes' or 'v' }
    sweep(range) {
      const numbers = numbersOf(range, 'sweep', ['from', 'to', 'points'], ['model', 'over']);
      const { model, over = 'aDes' } = range;
      if (over !== 'aDes' && over !== 'v') fail(`sweep over must be 'aDes' or 'v', got ${typeName(over) === 'string' ? `'${over.slice(0, 40)}'` : typeName(over)}`, ['over']);
      return { range: numbers, model: model === undefined ? undefined : numbersOf(model, 'model', ['j', 'b', 'd']), over };
    },
    // boundsMany's options: { into: { torque, lo, hi, worstError } },
    // Float64Arrays of at least count values each; read into an object of
    // their own. Undefined without into.
    manyInto(options, count) {
      return intoArrays(options, 'boundsMany', ['torque', 'lo', 'hi', 'worstError'], count, 'count');
    },
    // sweep's options: { into: { aDes, lo, hi, selected } }, Float64Arrays the
    // band over aDes is written to, each of at least points + 2 values (the
    // kinks add up to two), selected exactly when the range has a model.
    into(options, sweep) {
      if (options?.into !== undefined && sweep.over === 'v') {
        fail("sweep option into is for sweeps over aDes, got over 'v'", ['into']);
      }
      const names = sweep.model === undefined ? ['aDes', 'lo', 'hi'] : ['aDes', 'lo', 'hi', 'selected'];
      // A count the core refuses is named by the core, before into.
      const points = sweep.range[2];
      const room = Number.isInteger(points) && points >= 2 && points <= LIMITS.samples ? points + 2 : 0;
      return intoArrays(options, 'sweep', names, room, 'points + 2');
    },
    model: (model) => numbersOf(model, 'model', ['j', 'b', 'd']),
    position: (position) => numbersOf(position, 'position', ['sJ', 'sB', 'sD']),
    // A trajectory's samples, or the states sampleModels evaluates at (name 'states').
    samples(samples, name = 'samples') {
      checkObject(samples, name);
      checkKeys(samples, `unknown ${name} key`, (key) => key === 'v' || key === 'aDes');
      const { v, aDes } = samples;
      if (v === undefined) fail(`missing ${name} key v`, ['v']);
      if (aDes === undefined) fail(`missing ${name} key aDes`, ['aDes']);
      return { v: samplesOf(v, `${name} v`, 'v'), aDes: samplesOf(aDes, `${name} aDes`, 'aDes') };
    },
    // sampleModels' { samples, sampleSeed, sampleDist } (the lab's keys) as
    // [count, seed] and the distribution's name; the core checks their values.
    sampleSpec(spec) {
      const keys = ['samples', 'sampleSeed', 'sampleDist'];
      checkObject(spec, 'sample spec');
      checkKeys(spec, 'unknown sample spec key', (key) => keys.includes(key));
      const { samples, sampleSeed = 0, sampleDist = 'uniform' } = spec;
      if (typeof samples !== 'number') fail(`samples must be a number, got ${typeName(samples)}`, ['samples']);
      if (typeof sampleSeed !== 'number') fail(`sampleSeed must be a number, got ${typeName(sampleSeed)}`, ['sampleSeed']);
      if (typeof sampleDist !== 'string' || sampleDist.length > 40) {
        fail(`sampleDist must be uniform, corners or normal, got ${typeName(sampleDist)}`, ['sampleDist']);
      }
      return { numbers: Float64Array.of(samples, sampleSeed), distribution: sampleDist };
    },
    // The arguments of formatDown and formatUp; the binding checks that decimals is a small integer.
    formatting(value, decimals) {
      if (typeof value !== 'number') fail(`value must be a number, got ${typeName(value)}`, ['value']);
      checkDecimals(decimals);
    },
    // formatEnclosure's [lo, hi], as [lo, hi] of its own.
    enclosure(enclosure, decimals) {
      const ends = Array.isArray(enclosure) && enclosure.length === 2 ? [enclosure[0], enclosure[1]] : [];
      if (!ends.every((end) => typeof end === 'number') || ends.length !== 2) {
        fail('enclosure must be [lo, hi], two numbers', ['enclosure']);
      }
      checkDecimals(decimals);
      return ends;
    },
  };
}
