// The four candidates N/J in the lesson's words: a candidate's name
// ("N_min/J_max", subscripts as the lesson writes them) and the one that
// gives an extreme. Where several give it (N_min = N_max, a collapsed box),
// the one whose numerator end matches the extreme is named: a_max from
// N_max/J_..., as the derivation reads.
import { translator } from '../../lab/state/i18n.js';

export const quotientName = (candidate) => `N_${candidate.numerator}/J_${candidate.inertia}`;

const FLAGS = { min: 'attainsMin', max: 'attainsMax' };

export function extremeQuotient(bounds, end) {
  const attaining = bounds.candidates.filter((candidate) => candidate[FLAGS[end]]);
  return attaining.find((candidate) => candidate.numerator === end) ?? attaining[0];
}

// Every candidate giving the extreme: "N_min/J_min and N_max/J_min", or "all four", in t's words.
export function extremeQuotients(bounds, end, t = translator('en')) {
  const names = bounds.candidates.filter((candidate) => candidate[FLAGS[end]]).map(quotientName);
  return names.length === bounds.candidates.length ? t('readouts.allFour') : names.join(` ${t('list.and')} `);
}
