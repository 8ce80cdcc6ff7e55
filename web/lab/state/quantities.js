// The lab's state: one definition per quantity, read by the controls, the
// options (URL and mountLab), the reset and the exports, so a range, a unit or
// a default lives in one place. Keys are the JS API's parameter names (and
// the URL's).

// The core's parameters, passed to it as they are.
export const PARAMETER_KEYS = ['jHat', 'bHat', 'rJ', 'rB', 'dMax', 'v', 'aDes'];
// The selected model's relative position in the box, each in [-1, 1].
export const POSITION_KEYS = ['sJ', 'sB', 'sD'];
// The requested-acceleration range of the plot.
// The range of v when the plot sweeps v (sweep-axis.js).
export const SWEEP_KEYS = ['aFrom', 'aTo', 'vFrom', 'vTo'];
// The sampled models drawn under the band (sampled-models.js): how many, and
// the seed of the core's generator.
export const SAMPLE_KEYS = ['samples', 'sampleSeed'];
// Beyond the box (beyond-box.js, docs/beyond-box.md): friction, its
// compensation, the measurement error, and each range's other forms.
export const BEYOND_KEYS = ['fcMin', 'fcMax', 'fcHat', 'vErr', 'pctJ', 'jMin', 'jMax', 'pctB', 'bMin', 'bMax', 'dMin'];
export const NUMBER_KEYS = [...PARAMETER_KEYS, ...POSITION_KEYS, ...SWEEP_KEYS, ...SAMPLE_KEYS, ...BEYOND_KEYS];
// The selected model's J, B and d given explicitly, anywhere (even outside
// the box), each in place of what its position gives; null when it follows
// the position (actual-model.js).
export const ACTUAL_KEYS = ['actualJ', 'actualB', 'actualD'];
// Switches, booleans in the state (0/1 in the URL), each with its switch in
// the controls. certified: the band and the bounds are the core's certified
// ones, for the numbers as typed, printed outward (evaluate.js, format.js).
export const FLAG_KEYS = ['certified'];
// Every switch: the flags, and yLock, which holds the y-axis to the pinned
// bands while a pin exists (pins.js), on unless switched off. Not a flag: it
// changes the view, not the case, and names no file.
export const SWITCH_KEYS = [...FLAG_KEYS, 'yLock'];
// Where the sampled models come from in the box (the core's names).
export const SAMPLE_DISTRIBUTIONS = Object.freeze(['uniform', 'corners', 'normal']);

// Enough points for smooth lines; the core adds the kinks exactly.
export const SWEEP_POINTS = 201;

// ascii is for files other programs read (CSV), where a spreadsheet may not
// decode UTF-8.
const UNITS = {
  inertia: { text: 'kg·m²', spoken: 'kilogram square metres', ascii: 'kg*m^2' },
  damping: { text: 'N·m·s/rad', spoken: 'newton metre seconds per radian', ascii: 'N*m*s/rad' },
  torque: { text: 'N·m', spoken: 'newton metres', ascii: 'N*m' },
  velocity: { text: 'rad/s', spoken: 'radians per second', ascii: 'rad/s' },
  acceleration: { text: 'rad/s²', spoken: 'radians per second squared', ascii: 'rad/s^2' },
  percent: { text: '%', spoken: 'percent', ascii: '%' },
  none: { text: '', spoken: '', ascii: '' },
};

// symbol: [base, subscript], the lesson's notation (e.g. r_J), or null.
// slider: false marks a control typed only, with no natural range. An
// initial null marks a value that may be absent; emptyText says what an
// empty box means.
const EXPLICIT = { step: 0.01, initial: null, slider: false, emptyText: 'position' };
export const QUANTITIES = {
  jHat: { symbol: ['Ĵ', ''], name: 'nominal inertia', unit: UNITS.inertia, min: 0.1, max: 3, step: 0.01, initial: 1 },
  rJ: { symbol: ['r', 'J'], name: 'inertia half-width', unit: UNITS.inertia, min: 0, max: 1.5, step: 0.01, initial: 0.2 },
  bHat: { symbol: ['B̂', ''], name: 'nominal damping', unit: UNITS.damping, min: 0, max: 1, step: 0.01, initial: 0.2 },
  rB: { symbol: ['r', 'B'], name: 'damping half-width', unit: UNITS.damping, min: 0, max: 0.5, step: 0.01, initial: 0.1 },
  dMax: { symbol: ['D', ''], name: 'disturbance bound', unit: UNITS.torque, min: 0, max: 1, step: 0.01, initial: 0.2 },
  v: { symbol: ['v', ''], name: 'joint velocity', unit: UNITS.velocity, min: -3, max: 3, step: 0.05, initial: 1 },
  // Its slider spans the plotted sweep (rangeKeys), so the marker stays on the plot.
  aDes: { symbol: ['a', 'des'], name: 'requested acceleration', unit: UNITS.acceleration, rangeKeys: ['aFrom', 'aTo'], step: 0.05, initial: 1 },
  sJ: { symbol: ['s', 'J'], name: 'inertia position', unit: UNITS.none, min: -1, max: 1, step: 0.05, initial: 0.5 },
  sB: { symbol: ['s', 'B'], name: 'damping position', unit: UNITS.none, min: -1, max: 1, step: 0.05, initial: 0.5 },
  sD: { symbol: ['s', 'D'], name: 'disturbance position', unit: UNITS.none, min: -1, max: 1, step: 0.05, initial: -0.5 },
  aFrom: { symbol: null, name: 'sweep from', unit: UNITS.acceleration, step: 0.5, initial: -2, slider: false },
  aTo: { symbol: null, name: 'sweep to', unit: UNITS.acceleration, step: 0.5, initial: 2, slider: false },
  vFrom: { symbol: null, name: 'v from', unit: UNITS.velocity, step: 0.5, initial: -2, slider: false },
  vTo: { symbol: null, name: 'v to', unit: UNITS.velocity, step: 0.5, initial: 2, slider: false },
  samples: { symbol: ['N', ''], name: 'sampled models', unit: UNITS.none, min: 0, max: 10_000, step: 100, initial: 0 },
  sampleSeed: { symbol: null, name: 'seed', unit: UNITS.none, step: 1, initial: 1, slider: false },
  fcMin: { symbol: ['F', 'min'], name: 'least friction level', unit: UNITS.torque, min: 0, max: 1, step: 0.01, initial: 0 },
  fcMax: { symbol: ['F', 'max'], name: 'greatest friction level', unit: UNITS.torque, min: 0, max: 1, step: 0.01, initial: 0 },
  fcHat: { symbol: ['F̂', ''], name: 'compensated friction', unit: UNITS.torque, min: 0, max: 1, step: 0.01, initial: 0 },
  vErr: { symbol: ['E', ''], name: 'speed measurement error', unit: UNITS.velocity, min: 0, max: 1, step: 0.01, initial: 0 },
  pctJ: { symbol: ['p', 'J'], name: 'inertia percentage', unit: UNITS.percent, min: 0, max: 90, step: 1, initial: 20 },
  jMin: { symbol: ['J', 'min'], name: 'least inertia', unit: UNITS.inertia, min: 0.1, max: 3, step: 0.01, initial: 0.8 },
  jMax: { symbol: ['J', 'max'], name: 'greatest inertia', unit: UNITS.inertia, min: 0.1, max: 4.5, step: 0.01, initial: 1.2 },
  pctB: { symbol: ['p', 'B'], name: 'damping percentage', unit: UNITS.percent, min: 0, max: 100, step: 1, initial: 50 },
  bMin: { symbol: ['B', 'min'], name: 'least damping', unit: UNITS.damping, min: 0, max: 1, step: 0.01, initial: 0.1 },
  bMax: { symbol: ['B', 'max'], name: 'greatest damping', unit: UNITS.damping, min: 0, max: 1.5, step: 0.01, initial: 0.3 },
  dMin: { symbol: ['d', 'min'], name: 'least disturbance', unit: UNITS.torque, min: -1, max: 1, step: 0.01, initial: -0.2 },
  actualJ: { symbol: ['J', ''], name: 'actual inertia', unit: UNITS.inertia, ...EXPLICIT },
  actualB: { symbol: ['B', ''], name: 'actual damping', unit: UNITS.damping, ...EXPLICIT },
  actualD: { symbol: ['d', ''], name: 'actual disturbance', unit: UNITS.torque, ...EXPLICIT },
};

export const UNIT_TEXT = Object.fromEntries(Object.entries(UNITS).map(([k, u]) => [k, u.text]));
export const UNIT_ASCII = Object.fromEntries(Object.entries(UNITS).map(([k, u]) => [k, u.ascii]));
export const UNIT_SPOKEN = Object.fromEntries(Object.entries(UNITS).map(([k, u]) => [k, u.spoken]));

// typed: the texts numbers were typed as, where they say more (state.js).
// hide: the parts not shown until the student reveals them (hidden-parts.js);
// lock: the quantities shown read-only (locks.js); lang: the language (i18n.js).
export const INITIAL_STATE = Object.freeze({
  ...Object.fromEntries([...NUMBER_KEYS, ...ACTUAL_KEYS].map((key) => [key, QUANTITIES[key].initial])),
  certified: false,
  sampleDist: 'uniform',
  // Beyond the box: how each range is entered, and what v is (beyond-box.js).
  jForm: 'pm',
  bForm: 'pm',
  dForm: 'pm',
  vFrame: 'v',
  sweep: 'aDes',
  pin: Object.freeze([]),
  yLock: true,
  typed: Object.freeze({}),
  hide: Object.freeze([]),
  lock: Object.freeze([]),
  lang: 'en',
});

export function pick(state, keys) {
  return Object.fromEntries(keys.map((key) => [key, state[key]]));
}
