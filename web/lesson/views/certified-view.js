// The Certified view of a checked answer: the core's certified enclosure for
// the exercise's numbers as written (decimal text, so 0.2 is the real 0.2),
// printed outward, and whether each of the student's numbers lies in it. It
// is built only after a check, so it never shows an answer before one.
import { UNIT_TEXT } from '../../lab/state/quantities.js';
import { shortText as s } from '../check/number-text.js';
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
  if (value < lo) return `outside: below by ${s(lo - value)}`;
  if (value > hi) return `outside: above by ${s(value - hi)}`;
  return 'inside';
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
  summary.textContent = 'Certified view of your answer';
  const intro = document.createElement('p');
  intro.textContent = 'The core’s certified enclosure for these numbers as written, each end rounded outward, so it '
    + 'contains the exact value whatever the rounding. A number inside it is a value the box can give, to the last digit '
    + 'shown; a rounded answer can land just outside and still count as right.';
  const table = document.createElement('table');
  const head = document.createElement('thead');
  const headings = document.createElement('tr');
  headings.append(document.createElement('td'), ...['yours', 'certified interval', 'yours lies']
    .map((text) => Object.assign(document.createElement('th'), { scope: 'col', textContent: text })));
  head.append(headings);
  const body = document.createElement('tbody');
  body.append(...rows);
  table.append(head, body);
  details.append(summary, intro, table);
  if ('worstError' in values) {
    const worst = document.createElement('p');
    const within = values.worstError <= certified.worstError ? 'yours is within it' : `yours is above it by ${s(values.worstError - certified.worstError)}`;
    showMath(worst, `Worst error: at most ${core.formatUp(certified.worstError, DECIMALS)} rad/s² (certified); ${within}.`);
    details.append(worst);
  }
  container.replaceChildren(details);
}
