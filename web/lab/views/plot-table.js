// The plot's text alternative: its data as a table, linked from the canvas
// (aria-details). It is always in the page for assistive technology; "Show
// data" shows it on screen too, as a scrolling region that takes focus so it
// can be scrolled from the keyboard. Out of sight, it is refreshed once the
// input pauses: a few hundred cells laid out again at every slider step
// would cost more than the plot, for rows no one reads mid-drag. On screen it
// follows every step. Either way only cells whose text changed are written.
// A certified band's ends are printed outward: the table is where a reader
// finds each point's enclosure, and the caption says so.
import { sixDecimals } from './format.js';

const COLUMNS = 4;
const SETTLE_MS = 600;
const bandWordsFor = (certified) => (certified ? 'the certified band (each end rounded outward)' : 'the band');

// Each row's cells as text: a_des, a_min, a_max, the selected model.
function rowsFor({ sweep, round }) {
  if (!sweep) return [];
  const selected = (i) => (sweep.selected ? sixDecimals(sweep.selected[i]) : '—');
  return Array.from(sweep.aDes, (x, i) => [sixDecimals(x), ...round.band(sweep.lo[i], sweep.hi[i], 6), selected(i)]);
}

function newRow() {
  const tr = document.createElement('tr');
  for (let i = 0; i < COLUMNS; i++) tr.append(document.createElement('td'));
  return tr;
}

export function createPlotTable({ toggle, region, bandWords }) {
  const body = region.querySelector('tbody');
  const rows = [];
  let latest = {};
  let timer = null;
  let filled = false;

  function fill() {
    clearTimeout(timer);
    filled = true;
    const texts = rowsFor(latest);
    while (rows.length > texts.length) rows.pop().remove();
    while (rows.length < texts.length) rows.push(body.appendChild(newRow()));
    texts.forEach((row, i) => row.forEach((text, j) => {
      const cell = rows[i].cells[j];
      if (cell.textContent !== text) cell.textContent = text;
    }));
  }

  const shown = () => !region.classList.contains('visually-hidden');
  function show(visible) {
    region.classList.toggle('visually-hidden', !visible);
    // Out of sight it must not be a Tab stop.
    if (visible) region.tabIndex = 0;
    else region.removeAttribute('tabindex');
    toggle.textContent = visible ? 'Hide data' : 'Show data';
    if (visible) fill();
  }
  toggle.addEventListener('click', () => show(!shown()));
  show(false);

  return {
    // The lab as it opens is filled at once.
    render(result) {
      latest = result;
      bandWords.textContent = bandWordsFor(result.certified);
      clearTimeout(timer);
      if (!filled || shown()) fill();
      else timer = setTimeout(fill, SETTLE_MS);
    },
    destroy() {
      clearTimeout(timer);
    },
  };
}
