// Numbers as typed. A number box or a link gives a decimal text, which the lab
// reads as the nearest double; certified mode instead reads the model's
// numbers as the exact decimals typed (evaluate.js). For most entries the two
// agree: the shortest text of the double ("0.2") is the typed number. For
// some they do not: 1.23456789e-320 reads as the double whose shortest text
// is 1.2347e-320, a different real, and 1e-400 reads as 0. The state keeps
// such a text beside its number (state.typed), and only such a text, so that
// certified mode, the box and the link still say what was typed.

// A decimal number as people write one, which is also the grammar the core's
// certified mode reads (core/include/accel/decimal_text.hpp). Number() would
// also take '', '0x10', 'Infinity' and '0b1'. No nested quantifiers, so a
// 10 kB string costs linear time.
export const DECIMAL = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;

// The real a decimal text denotes, as sign, significant digits and the power
// of ten of the last one ("-1.20e3" and "-1200" give "-12e2"), or "0". The
// exponent is a BigInt, so that 1e-99999999999 is exact too.
function realOf(text) {
  const [, sign, whole, fraction = '', exponent = '0'] = /^([+-]?)(\d*)(?:\.(\d*))?(?:e([+-]?\d+))?$/i.exec(text);
  const digits = `${whole}${fraction}`.replace(/^0+/, '');
  if (digits === '') return '0';
  const significant = digits.replace(/0+$/, '');
  const power = BigInt(exponent) - BigInt(fraction.length) + BigInt(digits.length - significant.length);
  return `${sign === '-' ? '-' : ''}${significant}e${power}`;
}

// The typed text when it denotes another real than value's shortest text, else undefined.
export function textBeyondDouble(text, value) {
  return DECIMAL.test(text) && realOf(text) !== realOf(String(value)) ? text : undefined;
}

// The state patch that sets key to value as typed in text (none for a slider's value).
export function typedPatch(key, value, text) {
  const beyond = text === undefined ? undefined : textBeyondDouble(text, value);
  return beyond === undefined ? { [key]: value } : { [key]: value, typed: { [key]: beyond } };
}

// Whether text names a nonzero number that reads as the double 0.
export const roundsToZero = (text, value) => value === 0 && realOf(text) !== '0';
