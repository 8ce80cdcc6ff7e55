// Numbers as the lesson prints them (six decimals, then the unit) and as a
// screen reader says them.

// 0.05 has 2 decimals: the digits a value on that step's grid needs.
export const decimalsOf = (x) => (String(x).split('.')[1] ?? '').length;

// toFixed keeps the sign of a tiny negative number ("-0.000000"); a collapsed
// band should read as zero, not as a negative width.
export function fixedText(x, decimals) {
  const text = x.toFixed(decimals);
  return Number(text) === 0 ? text.replace('-', '') : text;
}

export const sixDecimals = (x) => fixedText(x, 6);

// Number text for a screen reader: some read "-" as "dash", so the sign is a word.
export const spoken = (text) => (text.startsWith('-') ? `minus ${text.slice(1)}` : text);

export const withUnit = (text, unit) => (unit ? `${text} ${unit}` : text);

export const quantityText = (x, unit) => withUnit(sixDecimals(x), unit);

export const intervalText = ([lo, hi], unit) => withUnit(`[${sixDecimals(lo)}, ${sixDecimals(hi)}]`, unit);
