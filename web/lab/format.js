// Numbers as the lesson prints them: six decimals, then the unit.

// toFixed keeps the sign of a tiny negative number ("-0.000000"); a collapsed
// band should read as zero, not as a negative width.
export function sixDecimals(x) {
  const text = x.toFixed(6);
  return text === '-0.000000' ? '0.000000' : text;
}

export const withUnit = (text, unit) => (unit ? `${text} ${unit}` : text);

export const quantityText = (x, unit) => withUnit(sixDecimals(x), unit);

export const intervalText = ([lo, hi], unit) => withUnit(`[${sixDecimals(lo)}, ${sixDecimals(hi)}]`, unit);
