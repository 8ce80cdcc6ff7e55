// The numbers at the current request, as the lesson prints them. Each
// [data-readout] element shows the six-decimal text and carries the full
// double in data-value ("lo,hi" for a range) for tests and embedding pages.
// In certified mode every bound comes from the core's certified result (the
// torque and the candidates too): where a value's enclosure fixes its six
// digits they show once, with a certified mark that gives the enclosure on
// hover and focus; otherwise the enclosure itself, rounded outward. A note
// says what that means, and in plain mode where rounding could show. A hidden group (data-shows names its part,
// hidden-parts.js) is emptied and hidden, not filled.
import { QUANTITIES, UNIT_TEXT } from '../state/quantities.js';
import { quantityText, rangeText, valueText, withUnit } from './format.js';
import { boxPhrases } from './model-text.js';
import { showNote } from './note.js';

const CERTIFIED_NOTE = 'Certified: a value marked ✓ is the exact value for the numbers as typed, to the digits shown; '
  + 'hover over or focus a ✓ for the interval that encloses it. A value in brackets is an interval rounded outward, '
  + 'which contains the exact value. The data table and the CSV give the band’s enclosures.';
// The core could not make every end the nearest double (bounds.tightest).
const WIDER_NOTE = 'Here some ends are wider than the nearest doubles, as an input or a result is extremely large or '
  + 'small; they still contain the exact value.';

// "a_des", "r_J", "Ĵ": a quantity's symbol in plain text.
const symbolText = (key) => QUANTITIES[key].symbol.filter(Boolean).join('_');

// The entries whose typed text is another number than the double the lab
// holds for it (typed-numbers.js), named so the student sees which numbers
// the certified values are for.
function asTypedNote(asTyped) {
  if (asTyped.length === 0) return '';
  const entries = asTyped.map(({ key, text, value }) => `${symbolText(key)} = ${text} (as a double, ${value})`);
  return `Read exactly as typed: ${entries.join(', ')}.`;
}

// A certified end whose exact value is beyond the doubles is an infinity, drawn at the plot's edge (chart.js).
const BEYOND_NOTE = 'Where the band meets the top or bottom of the plot, its exact end is beyond the largest double '
  + '(about 1.8e308), so its certified end is infinite.';
const reachesInfinity = (sweep) => Boolean(sweep) && [sweep.lo, sweep.hi].some((ends) => ends.some((x) => !Number.isFinite(x)));

// Plain, the core bounds each end's rounding error (bounds.errorBound); where
// that could change the sixth decimal shown, the terms cancel and it says so.
const SHOWN_DIGIT = 5e-7;
function roundingNote({ errorBound }) {
  const largest = Math.max(...errorBound.acceleration, errorBound.worstError ?? 0);
  if (!(largest >= SHOWN_DIGIT)) return '';
  return `Rounding: here the plain a_min, a_max and worst error may be off by up to ${largest.toPrecision(2)} `
    + 'rad/s², as the terms of N cancel, which can change the digits shown; switch on Certified for intervals '
    + 'that contain the exact values.';
}

function readoutNote({ certified, bounds, sweep, asTyped = [] }) {
  if (!certified) return bounds ? roundingNote(bounds) : '';
  return [CERTIFIED_NOTE, bounds && !bounds.tightest ? WIDER_NOTE : '', reachesInfinity(sweep) ? BEYOND_NOTE : '',
    asTypedNote(asTyped)].filter(Boolean).join(' ');
}

const UNAVAILABLE = '—';

// The certified mark after a value whose digits are certain: a focusable
// image named by its enclosure, which the stylesheet shows on hover and focus.
function certifiedMark(enclosure) {
  const mark = document.createElement('span');
  mark.className = 'certified-mark';
  mark.tabIndex = 0;
  mark.setAttribute('role', 'img');
  mark.setAttribute('aria-label', `certified; the exact value lies in ${enclosure}`);
  mark.dataset.enclosure = enclosure;
  return mark;
}

// shown: { text, enclosure } (format.js); values: a number, or its [lo, hi].
function show(element, { text, enclosure }, values) {
  element.textContent = text;
  if (enclosure) element.append(certifiedMark(enclosure));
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

function extremesSentence(candidates) {
  const parts = [];
  for (const [end, flag] of [['min', 'attainsMin'], ['max', 'attainsMax']]) {
    const sub = document.createElement('sub');
    sub.textContent = end;
    const attaining = candidates.filter((candidate) => candidate[flag]);
    parts.push(parts.length ? '; a' : 'a', sub, ' from ');
    // A collapsed box ties all four; naming each would bury the point.
    if (attaining.length === candidates.length) parts.push('all four');
    else attaining.forEach((candidate, index) => parts.push(index ? ' and ' : '', quotientNode(candidate)));
  }
  parts.push('.');
  return parts;
}

export function createReadouts(root) {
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
    show(elements.torque, valueText(bounds.torque, torque, round), bounds.torque);
    show(elements.numerator, rangeText(bounds.numerator, bounds.ends?.numerator, torque, round), bounds.numerator);
    show(elements.acceleration, rangeText(bounds.acceleration, bounds.ends?.acceleration, acceleration, round),
      bounds.acceleration);
    show(elements['worst-error'], worstErrorText(bounds, acceleration, round), bounds.worstError);
  }

  function renderCandidates(bounds, { round }) {
    for (const cell of cells) {
      const [numerator, inertia] = cell.dataset.candidate.split('-');
      const candidate = bounds.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
      const attains = [candidate.attainsMin && 'min', candidate.attainsMax && 'max'].filter(Boolean);
      show(cell, valueText(candidate.acceleration, '', round), candidate.acceleration);
      cell.dataset.attains = attains.join(' ');
    }
    // Plain, the box's ends; certified, each end's own enclosure.
    for (const element of boxEnds) {
      const [range, end] = element.dataset.boxEnd.split('-');
      const index = end === 'min' ? 0 : 1;
      const value = bounds.box[range][index];
      show(element, valueText(bounds.ends ? bounds.ends[range][index] : value, '', round), value);
    }
    extremes.replaceChildren(...extremesSentence(bounds.candidates));
  }

  // The selected model: its J, B and d as the core gave or was given them,
  // and, if the core accepted it, its acceleration and whether it is in the box.
  function renderSelected({ bounds, model, actual }) {
    show(elements['selected-j'], plainText(model.j, UNIT_TEXT.inertia), model.j);
    show(elements['selected-b'], plainText(model.b, UNIT_TEXT.damping), model.b);
    show(elements['selected-d'], plainText(model.d, UNIT_TEXT.torque), model.d);
    if (!actual) return;
    show(elements['selected-acceleration'], plainText(actual.acceleration, UNIT_TEXT.acceleration), actual.acceleration);
    show(elements['selected-error'], plainText(actual.error, UNIT_TEXT.acceleration), actual.error);
    // One line for each range the model leaves; the text reads "...; ...".
    const phrases = boxPhrases(model, actual, bounds.box);
    show(elements['selected-inside'], { text: '', enclosure: null }, actual.insideBox);
    elements['selected-inside'].append(...phrases.map((phrase, i) => Object.assign(document.createElement('span'), {
      textContent: i < phrases.length - 1 ? `${phrase}; ` : phrase,
    })));
    outsideNote.hidden = actual.insideBox;
  }

  return {
    render(result) {
      const { bounds, model, shown } = result;
      [...Object.values(elements), ...cells, ...boxEnds].forEach(clear);
      cells.forEach((cell) => delete cell.dataset.attains);
      extremes.textContent = '';
      outsideNote.hidden = true;
      for (const group of groups) group.hidden = !shown[group.dataset.shows];
      allHidden.hidden = groups.some((group) => !group.hidden);
      root.classList.toggle('is-certified', result.certified);
      showNote(note, shown.readouts ? readoutNote(result) : '');
      if (bounds && shown.readouts) renderBounds(bounds, result);
      if (bounds && shown.candidates) renderCandidates(bounds, result);
      if (model && shown.selected) renderSelected(result);
    },
  };
}
