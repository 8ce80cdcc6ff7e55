// Numbers as the lesson prints them (six decimals, then the unit) and as a
// screen reader says them. A result's ends are printed by its rounding: a
// plain result's to the nearest, a certified one's outward (lower ends down,
// upper ends up) by the core's own formatter, so the printed interval still
// contains the exact value.

// 0.05 has 2 decimals: the digits a value on that step's grid needs.
export const decimalsOf = (x) => (String(x).split('.')[1] ?? '').length;

// toFixed keeps the sign of a tiny negative number ("-0.000000"); a collapsed
// band should read as zero, not as a negative width.
export function fixedText(x, decimals) {
  const text = x.toFixed(decimals);
  return Number(text) === 0 ? text.replace('-', '') : text;
}

export const sixDecimals = (x) => fixedText(x, 6);

// The two roundings: down(x, decimals) for a lower end, up(x, decimals) for
// an upper end (an upper bound too, such as the worst error).
export const NEAREST = Object.freeze({ down: fixedText, up: fixedText });
export const outward = (core) => Object.freeze({
  down: (x, decimals) => core.formatDown(x, decimals),
  up: (x, decimals) => core.formatUp(x, decimals),
});

// Number text for a screen reader: some read "-" as "dash", so the sign is a word.
export const spoken = (text) => (text.startsWith('-') ? `minus ${text.slice(1)}` : text);

export const withUnit = (text, unit) => (unit ? `${text} ${unit}` : text);

export const quantityText = (x, unit) => withUnit(sixDecimals(x), unit);

export const intervalText = ([lo, hi], unit, round) => withUnit(`[${round.down(lo, 6)}, ${round.up(hi, 6)}]`, unit);

// A value the core gives as a number when plain and as [lo, hi] when
// certified (the torque, a candidate).
export const boundText = (value, unit, round) => (Array.isArray(value)
  ? intervalText(value, unit, round) : quantityText(value, unit));
