// The plot's text alternative: its data as a table, filled only while its
// <details> is open, since a few hundred rows per slider step would cost more
// than the plot itself.
import { sixDecimals } from './format.js';

export function createPlotTable(details) {
  const body = details.querySelector('tbody');
  let latest = null;

  function fill() {
    if (!details.open) return;
    const sweep = latest;
    const rows = sweep
      ? Array.from(sweep.aDes, (x, i) => [x, sweep.lo[i], sweep.hi[i], sweep.selected?.[i]])
      : [];
    body.replaceChildren(...rows.map((row) => {
      const tr = document.createElement('tr');
      for (const value of row) {
        const td = document.createElement('td');
        td.textContent = value === undefined ? '—' : sixDecimals(value);
        tr.append(td);
      }
      return tr;
    }));
  }

  details.addEventListener('toggle', fill);
  return {
    render({ sweep }) {
      latest = sweep ?? null;
      fill();
    },
  };
}
