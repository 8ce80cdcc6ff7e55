// The three-requests table: the case's box and speed at the requests of the
// lab's first three presets (the lesson's +1, −1 and 0). The rows of the
// negative and the zero request are the answers of two comparisons, so they
// are only written once the student has made that prediction: before, the
// row says where to predict, and its numbers are nowhere on the page.
import { AccelInputError } from '../../api/index.mjs';
import { findPreset, presetParameters } from '../../lab/state/presets.js';
import { shortText as s, sixText } from '../check/number-text.js';
import { lessonWords as t } from '../state/language.js';
import { showMath } from './math-text.js';

const ROWS = [
  { preset: 'default-example' },
  { preset: 'negative-acceleration', step: 'negative-acceleration', number: 1 },
  { preset: 'zero-acceleration-command', step: 'zero-acceleration-command', number: 2 },
].map((row) => ({ ...row, aDes: presetParameters(findPreset(row.preset)).aDes }));

const interval = ([lo, hi], text) => `[${text(lo)}, ${text(hi)}]`;

function cells(row, texts) {
  const head = document.createElement('th');
  head.scope = 'row';
  showMath(head, texts[0]);
  row.append(head, ...texts.slice(1).map((text) => {
    const cell = document.createElement('td');
    showMath(cell, text);
    return cell;
  }));
}

export function createRequestsTable(table, core) {
  const body = table.querySelector('tbody');
  return {
    render(params, predicted) {
      const rows = ROWS.map((spec) => {
        const row = document.createElement('tr');
        const request = `${spec.aDes > 0 ? '+' : ''}${s(spec.aDes)}`;
        if (spec.step && !predicted(spec.step)) {
          row.className = 'waiting';
          cells(row, [request]);
          const cell = document.createElement('td');
          cell.colSpan = 4;
          const link = Object.assign(document.createElement('a'), { href: `#${spec.step}`, textContent: t('lessonMsg.comparison', { number: spec.number }) });
          const [before, after] = t('lessonMsg.predictFirst').split('{{comparison}}');
          cell.append(before, link, after);
          row.append(cell);
          return row;
        }
        try {
          const b = core.bounds({ ...params, aDes: spec.aDes });
          cells(row, [request, s(b.torque), interval(b.numerator, s), interval(b.acceleration, sixText), sixText(b.worstError)]);
        } catch (error) {
          if (!(error instanceof AccelInputError)) throw error;
          cells(row, [request, '—', '—', '—', '—']);
        }
        return row;
      });
      body.replaceChildren(...rows);
    },
  };
}
