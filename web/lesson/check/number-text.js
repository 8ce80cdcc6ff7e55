// Numbers in the lesson's sentences: at most six decimals, trailing zeros
// dropped (-1.25, 0.833333, 10), and the minus sign the text uses (−).
// Readouts keep the lab's fixed six decimals; prose reads better short.
export function shortText(x) {
  const text = x.toFixed(6).replace(/\.?0+$/, '');
  if (text === '-0') return '0';
  return text.replace('-', '−');
}
