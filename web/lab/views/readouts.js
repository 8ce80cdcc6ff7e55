// The numbers at the current request, as the lesson prints them. Each
// [data-readout] element shows the six-decimal text and carries the full
// double in data-value ("lo,hi" for a range) for tests and embedding pages.
// In certified mode every bound comes from the core's certified result (the
// torque and the candidates too): where a value's enclosure fixes its six
// digits they show once, with a certified mark that gives the enclosure on
// hover and focus; otherwise the enclosure itself, rounded outward. A note
// says what that means, and in plain mode where rounding could show. A
// hidden group (data-shows names its part, hidden-parts.js) is emptied and
// hidden, not filled.
import { localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';
import { QUANTITIES, UNIT_TEXT } from '../state/quantities.js';
import { quantityText, rangeText, valueText, withUnit } from './format.js';
import { boxPhrases } from './model-text.js';
import { showNote } from './note.js';

// The notes' words are readouts.certifiedNote, and readouts.widerNote when
// the core could not make every end the nearest double (bounds.tightest).

// "a_des", "r_J", "Ĵ": a quantity's symbol in plain text.
const symbolText = (key) => QUANTITIES[key].symbol.filter(Boolean).join('_');

// The entries whose typed text is another number than the double the lab
// holds for it (typed-numbers.js), named so the student sees which numbers
// the certified values are for.
function asTypedNote(asTyped, t) {
  if (asTyped.length === 0) return '';
  const entries = asTyped.map(({ key, text, value }) => t('readouts.asTypedEntry', { symbol: symbolText(key), text, value }));
  return t('readouts.asTyped', { entries: entries.join(', ') });
}

// readouts.beyondNote: a certified end whose exact value is beyond the
// doubles is an infinity, drawn at the plot's edge (chart.js).
const reachesInfinity = (sweep) => Boolean(sweep) && [sweep.lo, sweep.hi].some((ends) => ends.some((x) => !Number.isFinite(x)));

// Plain, the core bounds each end's rounding error (bounds.errorBound); where
// that could change the sixth decimal shown, the terms cancel and it says so.
const SHOWN_DIGIT = 5e-7;
function roundingNote({ errorBound }, t) {
  // The beyond-box bound states no error bound (docs/beyond-box.md).
  if (!errorBound) return '';
  const largest = Math.max(...errorBound.acceleration, errorBound.worstError ?? 0);
  if (!(largest >= SHOWN_DIGIT)) return '';
  return t('readouts.roundingNote', { largest: largest.toPrecision(2) });
}

function readoutNote({ certified, bounds, sweep, asTyped = [] }, t) {
  if (!certified) return bounds ? roundingNote(bounds, t) : '';
  return [t('readouts.certifiedNote'), bounds && !bounds.tightest ? t('readouts.widerNote') : '',
    reachesInfinity(sweep) ? t('readouts.beyondNote') : '', asTypedNote(asTyped, t)].filter(Boolean).join(' ');
}

const UNAVAILABLE = '—';

// The certified mark after a value whose digits are certain: a focusable
// image named by its enclosure, which the stylesheet shows on hover and focus.
function certifiedMark(enclosure, t) {
  const mark = document.createElement('span');
  mark.className = 'certified-mark';
  mark.tabIndex = 0;
  mark.setAttribute('role', 'img');
  mark.setAttribute('aria-label', t('readouts.mark', { enclosure }));
  mark.dataset.enclosure = enclosure;
  return mark;
}

// shown: { text, enclosure } (format.js); values: a number, or its [lo, hi],
// kept invariant in data-value while the text is in lang's writing.
function show(element, { text, enclosure }, values, t, lang = 'en') {
  element.textContent = localNumbers(text, lang);
  if (enclosure) element.append(certifiedMark(localNumbers(enclosure, lang), t));
  element.dataset.value = [values].flat().map(String).join(',');
}

function clear(element) {
  show(element, { text: UNAVAILABLE, enclosure: null }, []);
}

const plainText = (x, unit) => ({ text: quantityText(x, unit), enclosure: null });

// Certified, the worst error is the exact one's digits where they are
// certain, else an upper bound on it.
function worstErrorText(bounds, unit, round) {
  const { text, enclosure } = round.bound(bounds.worstError, bounds.ends?.worstError, 6);
  return { text: withUnit(text, unit), enclosure: enclosure && withUnit(enclosure, unit) };
}

// "N_min/J_min" with real subscripts.
function quotientNode({ numerator, inertia }) {
  const node = document.createElement('span');
  node.className = 'quotient';
  for (const [base, end, separator] of [['N', numerator, '/'], ['J', inertia, '']]) {
    const sub = document.createElement('sub');
    sub.textContent = end;
    node.append(base, sub, separator);
  }
  return node;
}

function extremesSentence(candidates, t) {
  const parts = [];
  for (const [end, flag] of [['min', 'attainsMin'], ['max', 'attainsMax']]) {
    const sub = document.createElement('sub');
    sub.textContent = end;
    const attaining = candidates.filter((candidate) => candidate[flag]);
    parts.push(parts.length ? '; a' : 'a', sub, ` ${t('readouts.from')} `);
    // A collapsed box ties all four; naming each would bury the point.
    if (attaining.length === candidates.length) parts.push(t('readouts.allFour'));
    else attaining.forEach((candidate, index) => parts.push(index ? ` ${t('list.and')} ` : '', quotientNode(candidate)));
  }
  parts.push('.');
  return parts;
}

export function createReadouts(root) {
  // The words of the result being shown (its language).
  let t = translator('en');
  let lang = 'en';
  const put = (element, text, values) => show(element, text, values, t, lang);
  const readout = (name) => root.querySelector(`[data-readout="${name}"]`);
  const named = ['torque', 'numerator', 'acceleration', 'worst-error', 'selected-j', 'selected-b', 'selected-d',
    'selected-acceleration', 'selected-error', 'selected-inside'];
  const elements = Object.fromEntries(named.map((name) => [name, readout(name)]));
  const cells = [...root.querySelectorAll('[data-candidate]')];
  const boxEnds = [...root.querySelectorAll('[data-box-end]')];
  const extremes = readout('extremes');
  const note = root.querySelector('[data-part="certified-note"]');
  const outsideNote = root.querySelector('[data-part="outside-note"]');
  const groups = [...root.querySelectorAll('[data-shows]')];
  const allHidden = root.querySelector('[data-part="readouts-waiting"]');

  function renderBounds(bounds, { round }) {
    const { acceleration, torque } = UNIT_TEXT;
    put(elements.torque, valueText(bounds.torque, torque, round), bounds.torque);
    // The beyond-box bound has pieces instead (beyond-box-view.js).
    if (bounds.numerator) put(elements.numerator, rangeText(bounds.numerator, bounds.ends?.numerator, torque, round), bounds.numerator);
    put(elements.acceleration, rangeText(bounds.acceleration, bounds.ends?.acceleration, acceleration, round),
      bounds.acceleration);
    put(elements['worst-error'], worstErrorText(bounds, acceleration, round), bounds.worstError);
  }

  function renderCandidates(bounds, { round }) {
    for (const cell of cells) {
      const [numerator, inertia] = cell.dataset.candidate.split('-');
      const candidate = bounds.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
      const attains = [candidate.attainsMin && 'min', candidate.attainsMax && 'max'].filter(Boolean);
      put(cell, valueText(candidate.acceleration, '', round), candidate.acceleration);
      cell.dataset.attains = attains.join(' ');
    }
    // Plain, the box's ends; certified, each end's own enclosure.
    for (const element of boxEnds) {
      const [range, end] = element.dataset.boxEnd.split('-');
      const index = end === 'min' ? 0 : 1;
      const value = bounds.box[range][index];
      put(element, valueText(bounds.ends ? bounds.ends[range][index] : value, '', round), value);
    }
    extremes.replaceChildren(...extremesSentence(bounds.candidates, t));
  }

  // The selected model: its J, B and d as the core gave or was given them,
  // and, if the core accepted it, its acceleration and whether it is in the box.
  function renderSelected({ bounds, model, actual }) {
    put(elements['selected-j'], plainText(model.j, UNIT_TEXT.inertia), model.j);
    put(elements['selected-b'], plainText(model.b, UNIT_TEXT.damping), model.b);
    put(elements['selected-d'], plainText(model.d, UNIT_TEXT.torque), model.d);
    if (!actual) return;
    put(elements['selected-acceleration'], plainText(actual.acceleration, UNIT_TEXT.acceleration), actual.acceleration);
    put(elements['selected-error'], plainText(actual.error, UNIT_TEXT.acceleration), actual.error);
    // One line for each range the model leaves; the text reads "...; ...".
    const phrases = boxPhrases(model, actual, bounds.box, t);
    put(elements['selected-inside'], { text: '', enclosure: null }, actual.insideBox);
    elements['selected-inside'].append(...phrases.map((phrase, i) => Object.assign(document.createElement('span'), {
      textContent: localNumbers(i < phrases.length - 1 ? `${phrase}; ` : phrase, lang),
    })));
    outsideNote.hidden = actual.insideBox;
  }

  return {
    render(result) {
      const { bounds, model, shown } = result;
      t = translator(result.lang);
      lang = result.lang;
      [...Object.values(elements), ...cells, ...boxEnds].forEach(clear);
      cells.forEach((cell) => delete cell.dataset.attains);
      extremes.textContent = '';
      outsideNote.hidden = true;
      for (const group of groups) group.hidden = !shown[group.dataset.shows];
      allHidden.hidden = groups.some((group) => !group.hidden);
      root.classList.toggle('is-certified', result.certified);
      showNote(note, shown.readouts ? localNumbers(readoutNote(result, t), lang) : '');
      if (bounds && shown.readouts) renderBounds(bounds, result);
      if (bounds && shown.candidates) renderCandidates(bounds, result);
      if (model && shown.selected) renderSelected(result);
    },
  };
}
