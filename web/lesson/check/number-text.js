// Numbers in the lesson's sentences, with the minus sign the text uses (−):
// short, at most six decimals with trailing zeros dropped (−1.25, 0.833333,
// 10), or, for the results the lab reads out, its fixed six (−1.250000).
import { sixDecimals, trimmedDecimals } from '../../lab/views/format.js';

export const sixText = (x) => sixDecimals(x).replace('-', '−');
export const shortText = (x) => trimmedDecimals(x).replace('-', '−');
