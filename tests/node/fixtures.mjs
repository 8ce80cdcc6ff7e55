// The shared seed fixture, read once, and the six-decimal form its 'expect'
// values are written in.
import { readFileSync } from 'node:fs';

export const fixtures = JSON.parse(
  readFileSync(new URL('../fixtures/seed_cases.json', import.meta.url), 'utf8'),
);

// The seed prints six decimals; a value that rounds to zero prints without a sign.
export function sixDecimals(x) {
  const text = x.toFixed(6);
  return text === '-0.000000' ? '0.000000' : text;
}
