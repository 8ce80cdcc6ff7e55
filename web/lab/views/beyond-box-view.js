// The "Beyond the box" group and what it adds to the readouts: the group
// opens by itself when a link or a host starts beyond the box; each range
// shows the controls of its form only; the pieces readout shows the set as
// its pieces (data-value their ends, lo,hi,lo,hi,...), and a sentence names
// the gaps when the set is disconnected. The seed's lab shows none of it.
import { beyondActive, shownInForm } from '../state/beyond-box.js';
import { localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';
import { UNIT_TEXT } from '../state/quantities.js';
import { bandText } from './format.js';
import { showNote } from './note.js';

export function createBeyondView(root) {
  const part = (name) => root.querySelector(`[data-part="${name}"]`);
  const group = part('beyond');
  const row = part('pieces-readout');
  const readout = root.querySelector('[data-readout="pieces"]');
  const note = part('disconnected-note');
  const gapLegend = part('gap-legend');
  return {
    render(state, result) {
      if (group && beyondActive(state)) group.open = true;
      for (const control of root.querySelectorAll('.control[data-key]')) control.hidden = !shownInForm(control.dataset.key, state);
      const t = translator(result.lang);
      const pieces = result.beyond && result.shown.readouts ? result.bounds?.pieces : undefined;
      row.hidden = !pieces;
      // One piece a line: "[lo, hi]", " ∪ [lo, hi]", ..., the unit after the last.
      readout.replaceChildren(...(pieces ?? []).map(([lo, hi], k) => Object.assign(document.createElement('span'), {
        textContent: localNumbers(`${k ? ' ∪ ' : ''}${bandText(lo, hi, '', result.round)}${k === pieces.length - 1 ? ` ${UNIT_TEXT.acceleration}` : ''}`, result.lang),
      })));
      readout.dataset.value = pieces ? pieces.flat().map(String).join(',') : '';
      // A gap is open: its ends belong to the pieces. Localised first, so a
      // comma language's interval keeps its semicolon between the ends.
      const gaps = pieces ? pieces.slice(1).map(([lo], k) => localNumbers(bandText(pieces[k][1], lo, '', result.round), result.lang).replace(/^\[(.*)\]$/, '($1)')) : [];
      const sentence = gaps.length ? t('beyond.disconnected', { gaps: gaps.join(` ${t('list.and')} `), unit: UNIT_TEXT.acceleration }) : '';
      showNote(note, localNumbers(sentence, result.lang));
      const sweep = result.shown.band ? result.sweep?.pieces : undefined;
      gapLegend.hidden = !sweep || !Array.from(sweep.offsets).some((offset, i) => i > 0 && offset - sweep.offsets[i - 1] > 1);
    },
  };
}
