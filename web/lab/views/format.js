// Numbers as the lesson prints them (six decimals, then the unit) and as a
// screen reader says them. A result's numbers are printed by its rounding:
// a plain result's to the nearest; a certified one's by the core's own
// formatter (formatEnclosure), which gives an exact value's digits once where
// its enclosure fixes them (the exact 1.2 reads 1.200000, marked certified,
// not [1.199999, 1.200001]) and otherwise the enclosure rounded outward, so
// the printed interval still contains the exact value. Certified numbers
// switch to scientific notation beyond 1e6 and below 1e-4, so a readout's
// width stays bounded whatever the inputs.

// 0.05 has 2 decimals: the digits a value on that step's grid needs.
export const decimalsOf = (x) => (String(x).split('.')[1] ?? '').length;

// toFixed keeps the sign of a tiny negative number ("-0.000000"); a collapsed
// band should read as zero, not as a negative width.
export function fixedText(x, decimals) {
  const text = x.toFixed(decimals);
  return Number(text) === 0 ? text.replace('-', '') : text;
}

export const sixDecimals = (x) => fixedText(x, 6);

// Six decimals without the zeros that end them: 0.1, 10, -0.25.
export const trimmedDecimals = (x) => sixDecimals(x).replace(/\.?0+$/, '');

// Number text for a screen reader: some read "-" as "dash", so the sign is a word.
export const spoken = (text) => (text.startsWith('-') ? `minus ${text.slice(1)}` : text);

export const withUnit = (text, unit) => (unit ? `${text} ${unit}` : text);

export const quantityText = (x, unit) => withUnit(sixDecimals(x), unit);

// A shown number: its text, and when it is an exact value's certified digits,
// the enclosure behind them ("[1.199999, 1.200001]"), for the mark and on demand.
const shown = (text, enclosure = null) => ({ text, enclosure });
const bracketed = (lo, hi) => `[${lo}, ${hi}]`;
// A shown range also has its two ends' texts, for a sentence ("0.583 to 1.625").
const shownRange = (lo, hi, enclosure = null) => ({ ...shown(bracketed(lo, hi), enclosure), lo, hi });

// The two roundings, each with the same calls:
//   value(x, decimals)         one quantity: a number, or certified its [lo, hi]
//   range(hull, ends, decimals) a range [min, max]; certified, ends holds each end's enclosure
//   bound(x, ends, decimals)    an upper bound (the worst error); certified, ends its enclosure
//   band(lo, hi, decimals)      a band point's ends as two texts
export const NEAREST = Object.freeze({
  value: (x, decimals) => shown(fixedText(x, decimals)),
  range: ([lo, hi], _ends, decimals) => shownRange(fixedText(lo, decimals), fixedText(hi, decimals)),
  bound: (x, _ends, decimals) => shown(fixedText(x, decimals)),
  band: (lo, hi, decimals) => [fixedText(lo, decimals), fixedText(hi, decimals)],
});

// t words the upper bound ("at most 0.625001").
export function outward(core, t) {
  const enclosure = (interval, decimals) => core.formatEnclosure(interval, decimals);
  const value = (interval, decimals) => {
    const text = enclosure(interval, decimals);
    const outer = bracketed(text.lo, text.hi);
    return text.digits === null ? shown(outer) : shown(text.digits, outer);
  };
  return Object.freeze({
    value,
    range(hull, [min, max], decimals) {
      const outer = enclosure(hull, decimals);
      const [low, high] = [enclosure(min, decimals), enclosure(max, decimals)];
      if (low.digits === null || high.digits === null) return shownRange(outer.lo, outer.hi);
      return shownRange(low.digits, high.digits, bracketed(outer.lo, outer.hi));
    },
    bound(x, ends, decimals) {
      const text = value(ends, decimals);
      return text.enclosure ? text : shown(t('readouts.atMost', { value: enclosure([x, x], decimals).hi }));
    },
    band(lo, hi, decimals) {
      const text = enclosure([lo, hi], decimals);
      return [text.lo, text.hi];
    },
  });
}

export const valueText = (value, unit, round) => {
  const { text, enclosure } = round.value(value, 6);
  return shown(withUnit(text, unit), enclosure && withUnit(enclosure, unit));
};

export const rangeText = (hull, ends, unit, round) => {
  const { text, enclosure } = round.range(hull, ends, 6);
  return shown(withUnit(text, unit), enclosure && withUnit(enclosure, unit));
};

export const bandText = (lo, hi, unit, round) => withUnit(bracketed(...round.band(lo, hi, 6)), unit);
