// The plot's text alternative: its data as a table, linked from the canvas
// (aria-details). It is always in the page for assistive technology; "Show
// data" shows it on screen too, as a scrolling region that takes focus so it
// can be scrolled from the keyboard. Out of sight, it is refreshed once the
// input pauses: a few hundred cells laid out again at every slider step
// would cost more than the plot, for rows no one reads mid-drag. On screen it
// follows every step. Either way only cells whose text changed are written.
// A certified band's ends are printed outward: the table is where a reader
// finds each point's enclosure, and the caption says so. A hidden part
// (hidden-parts.js) has no column.
import { localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';
import { sixDecimals } from './format.js';

const SETTLE_MS = 600;

// Each group of columns: its headings ([base, subscript] each), the part it
// belongs to, and its cells' texts at row i (a band point's two ends
// together, as the core encloses them).
// The swept values come first: a_des, or v (sweep-axis.js).
const SWEPT = {
  aDes: { headings: [['a', 'des']], texts: ({ sweep }, i) => [sixDecimals(sweep.x[i])] },
  v: { headings: [['v', '']], texts: ({ sweep }, i) => [sixDecimals(sweep.x[i])] },
};
const COLUMNS = [
  { headings: [['a', 'min'], ['a', 'max']], part: 'band', texts: ({ sweep, round }, i) => round.band(sweep.lo[i], sweep.hi[i], 6) },
  { headings: [['data.selectedHeading', '']], part: 'selected', texts: ({ sweep }, i) => [sweep.selected ? sixDecimals(sweep.selected[i]) : '—'] },
];

const columnsFor = ({ shown, sweep }) => [SWEPT[sweep?.axis.key ?? 'aDes'], ...COLUMNS.filter(({ part }) => !part || shown[part])];

// What the caption says the table holds.
function contentsWords({ certified, shown }, t) {
  const words = [shown.band && t(certified ? 'data.certifiedBand' : 'data.band'), shown.selected && t('data.selected')].filter(Boolean);
  return words.length ? words.join(` ${t('list.and')} `) : t('data.requestsOnly');
}

// A heading's base is a symbol, or a message key (data.*).
function headingRow(columns, t) {
  const tr = document.createElement('tr');
  for (const [base, subscript] of columns.flatMap(({ headings }) => headings)) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.append(base.startsWith('data.') ? t(base) : base);
    if (subscript) th.append(Object.assign(document.createElement('sub'), { textContent: subscript }));
    tr.append(th);
  }
  return tr;
}

function newRow(count) {
  const tr = document.createElement('tr');
  for (let i = 0; i < count; i++) tr.append(document.createElement('td'));
  return tr;
}

export function createPlotTable({ toggle, region, bandWords }) {
  const head = region.querySelector('thead');
  const body = region.querySelector('tbody');
  const rows = [];
  let latest = {};
  let t = translator('en');
  let headingsLang = null;
  let columns = [];
  let timer = null;
  let filled = false;

  const otherColumns = (wanted) => wanted.length !== columns.length || wanted.some((column, i) => column !== columns[i]);

  function fill() {
    clearTimeout(timer);
    filled = true;
    const wanted = columnsFor(latest);
    // Another set of columns: every row is built again.
    if (otherColumns(wanted) || headingsLang !== latest.lang) {
      columns = wanted;
      headingsLang = latest.lang;
      head.replaceChildren(headingRow(columns, t));
      rows.splice(0).forEach((row) => row.remove());
    }
    const count = latest.sweep ? latest.sweep.x.length : 0;
    while (rows.length > count) rows.pop().remove();
    const cells = columns.reduce((sum, { headings }) => sum + headings.length, 0);
    while (rows.length < count) rows.push(body.appendChild(newRow(cells)));
    rows.forEach((row, i) => columns.flatMap((column) => column.texts(latest, i)).forEach((invariant, j) => {
      const cell = row.cells[j];
      const text = localNumbers(invariant, latest.lang);
      if (cell.textContent !== text) cell.textContent = text;
    }));
  }

  const shown = () => !region.classList.contains('visually-hidden');
  function show(visible) {
    region.classList.toggle('visually-hidden', !visible);
    // Out of sight it must not be a Tab stop.
    if (visible) region.tabIndex = 0;
    else region.removeAttribute('tabindex');
    toggle.textContent = t(visible ? 'data.hide' : 'data.show');
    if (visible) fill();
  }
  toggle.addEventListener('click', () => show(!shown()));
  show(false);

  return {
    // The lab as it opens is filled at once.
    render(result) {
      latest = result;
      t = translator(result.lang);
      toggle.textContent = t(shown() ? 'data.hide' : 'data.show');
      bandWords.textContent = contentsWords(result, t);
      clearTimeout(timer);
      // A part hidden (or shown) changes the columns: filled at once, so no
      // hidden number waits in the table for the input to pause.
      if (!filled || shown() || otherColumns(columnsFor(result)) || headingsLang !== result.lang) fill();
      else timer = setTimeout(fill, SETTLE_MS);
    },
    destroy() {
      clearTimeout(timer);
    },
  };
}
