// The Certified view of a checked answer: the core's certified enclosure for
// the exercise's numbers as written (decimal text, so 0.2 is the real 0.2),
// printed outward, and whether each of the student's numbers lies in it. It
// is built only after a check, so it never shows an answer before one.
import { UNIT_TEXT } from '../../lab/state/quantities.js';
import { shortText as s } from '../check/number-text.js';
import { lessonWords as t } from '../state/language.js';
import { showMath } from './math-text.js';

const DECIMALS = 12;

function row(cells) {
  const tr = document.createElement('tr');
  cells.forEach((text, i) => {
    const cell = document.createElement(i === 0 ? 'th' : 'td');
    if (i === 0) cell.scope = 'row';
    showMath(cell, text);
    tr.append(cell);
  });
  return tr;
}

function where(value, [lo, hi]) {
  if (value < lo) return t('lessonMsg.certified.below', { by: s(lo - value) });
  if (value > hi) return t('lessonMsg.certified.above', { by: s(value - hi) });
  return t('lessonMsg.certified.inside');
}

export function renderCertified(container, core, params, values) {
  const texts = Object.fromEntries(Object.entries(params).map(([key, value]) => [key, String(value)]));
  const certified = core.bounds({ ...texts, certified: true });
  const interval = ([lo, hi], unit) => `[${core.formatDown(lo, DECIMALS)}, ${core.formatUp(hi, DECIMALS)}] ${unit}`;
  const rows = [
    ['torque', 'τ', certified.torque, UNIT_TEXT.torque],
    ['aMin', 'a_min', certified.acceleration, UNIT_TEXT.acceleration],
    ['aMax', 'a_max', certified.acceleration, UNIT_TEXT.acceleration],
  ].filter(([key]) => key in values)
    .map(([key, label, range, unit]) => row([label, s(values[key]), interval(range, unit), where(values[key], range)]));

  const details = document.createElement('details');
  const summary = document.createElement('summary');
  summary.textContent = t('lessonMsg.certified.summary');
  const intro = document.createElement('p');
  intro.textContent = t('lessonMsg.certified.intro');
  const table = document.createElement('table');
  const head = document.createElement('thead');
  const headings = document.createElement('tr');
  headings.append(document.createElement('td'), ...['yours', 'interval', 'lies']
    .map((name) => Object.assign(document.createElement('th'), { scope: 'col', textContent: t(`lessonMsg.certified.${name}`) })));
  head.append(headings);
  const body = document.createElement('tbody');
  body.append(...rows);
  table.append(head, body);
  details.append(summary, intro, table);
  if ('worstError' in values) {
    const worst = document.createElement('p');
    const within = values.worstError <= certified.worstError ? t('lessonMsg.certified.within')
      : t('lessonMsg.certified.aboveIt', { by: s(values.worstError - certified.worstError) });
    showMath(worst, t('lessonMsg.certified.worst', { most: core.formatUp(certified.worstError, DECIMALS), within }));
    details.append(worst);
  }
  container.replaceChildren(details);
}
