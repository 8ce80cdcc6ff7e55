// The lesson's bound in exact rational arithmetic (BigInt), written apart
// from the core so that the certified results can be checked against the
// truth: every double and every decimal string is an exact rational.

// n / d with d > 0, not reduced: only signs and comparisons are needed.
const rational = (n, d = 1n) => (d < 0n ? { n: -n, d: -d } : { n, d });
const add = (a, b) => rational(a.n * b.d + b.n * a.d, a.d * b.d);
const neg = (a) => rational(-a.n, a.d);
const sub = (a, b) => add(a, neg(b));
const mul = (a, b) => rational(a.n * b.n, a.d * b.d);
const div = (a, b) => rational(a.n * b.d, a.d * b.n);
const compare = (a, b) => {
  const difference = a.n * b.d - b.n * a.d;
  return difference > 0n ? 1 : difference < 0n ? -1 : 0;
};
const min = (a, b) => (compare(a, b) <= 0 ? a : b);
const max = (a, b) => (compare(a, b) >= 0 ? a : b);

const view = new DataView(new ArrayBuffer(8));
const bitsOf = (x) => (view.setFloat64(0, x), view.getBigUint64(0));
const doubleOf = (bits) => (view.setBigUint64(0, bits), view.getFloat64(0));

/** A finite double as the rational it is exactly. */
export function exactDouble(x) {
  if (!Number.isFinite(x)) throw new RangeError(`not finite: ${x}`);
  const bits = bitsOf(Math.abs(x));
  const biased = Number(bits >> 52n);
  const fraction = bits & ((1n << 52n) - 1n);
  const mantissa = biased === 0 ? fraction : fraction | (1n << 52n);
  const exponent = (biased === 0 ? 1 : biased) - 1075;
  const magnitude = exponent >= 0 ? rational(mantissa << BigInt(exponent)) : rational(mantissa, 1n << BigInt(-exponent));
  return x < 0 ? neg(magnitude) : magnitude;
}

/** A decimal string such as "-1.5e-3" as the rational it spells. */
export function exactDecimal(text) {
  const match = /^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$/.exec(text);
  if (!match) throw new SyntaxError(`not a decimal: ${text}`);
  const [, sign, whole, fraction = '', exponent = '0'] = match;
  const digits = BigInt(`${whole}${fraction}` || '0') * (sign === '-' ? -1n : 1n);
  const power = Number(exponent) - fraction.length;
  return power >= 0 ? rational(digits * 10n ** BigInt(power)) : rational(digits, 10n ** BigInt(-power));
}

export const exactValue = (x) => (typeof x === 'string' ? exactDecimal(x) : exactDouble(x));

function nextUp(x) {
  if (x === Infinity) return x;
  if (x === 0) return Number.MIN_VALUE;
  return doubleOf(x > 0 ? bitsOf(x) + 1n : bitsOf(x) - 1n);
}
const nextDown = (x) => -nextUp(-x);

const bitLength = (n) => (n < 0n ? -n : n).toString(2).length;

// A double near q, within a few ulps; exact comparisons then settle it.
function approximate(q) {
  if (q.n === 0n) return 0;
  const shift = bitLength(q.n) - bitLength(q.d) - 64;
  const scaled = shift >= 0 ? q.n / (q.d << BigInt(shift)) : (q.n << BigInt(-shift)) / q.d;
  if (shift > 1100) return q.n > 0n ? Infinity : -Infinity;
  if (shift < -1300) return 0;
  const half = Math.trunc(shift / 2);
  return Number(scaled) * 2 ** half * 2 ** (shift - half);
}

// Above DBL_MAX only infinity is >= q, and only DBL_MAX is the largest <= q.
const above = (x, q) => x === Infinity || (x !== -Infinity && compare(exactDouble(x), q) > 0);
const below = (x, q) => x === -Infinity || (x !== Infinity && compare(exactDouble(x), q) < 0);

/** The largest double <= q. */
export function floorDouble(q) {
  let x = approximate(q);
  while (above(x, q)) x = nextDown(x);
  while (!above(nextUp(x), q)) x = nextUp(x);
  return x;
}

/** The smallest double >= q. */
export const ceilDouble = (q) => -floorDouble(neg(q));

/**
 * The exact bound for parameters as the API takes them (numbers, or decimal
 * strings), or undefined when aDes is absent for worstError. Assumes a valid
 * box: the validity rules are the core's and are compared separately.
 */
export function exactBounds(params) {
  const p = Object.fromEntries(Object.entries(params).filter(([key]) => key !== 'certified')
    .map(([key, value]) => [key, exactValue(value)]));
  const halfWidths = 'rJ' in p;
  const inertia = halfWidths ? [sub(p.jHat, p.rJ), add(p.jHat, p.rJ)] : [p.jMin, p.jMax];
  const damping = halfWidths ? [sub(p.bHat, p.rB), add(p.bHat, p.rB)] : [p.bMin, p.bMax];
  const disturbance = halfWidths ? [neg(p.dMax), p.dMax] : [p.dMin, p.dMax];
  const torque = 'aDes' in p ? add(mul(p.jHat, p.aDes), mul(p.bHat, p.v)) : p.torque;
  const withB = damping.map((b) => neg(mul(b, p.v)));
  const numerator = [add(add(torque, min(...withB)), disturbance[0]), add(add(torque, max(...withB)), disturbance[1])];
  const candidates = [];
  for (const n of numerator) for (const j of inertia) candidates.push(div(n, j));
  const acceleration = [candidates.reduce(min), candidates.reduce(max)];
  const worstError = 'aDes' in p
    ? max(sub(acceleration[1], p.aDes), sub(p.aDes, acceleration[0])) : undefined;
  return { torque, numerator, candidates, acceleration, worstError };
}

/** Whether the double interval [lo, hi] contains q. */
export const encloses = ([lo, hi], q) => !above(lo, q) && !below(hi, q);
