// The numbers at the current request, as the lesson prints them. Each
// [data-readout] element shows the six-decimal text and carries the full
// double in data-value ("lo,hi" for a range) for tests and embedding pages.
// In certified mode every bound is an interval printed outward (the torque
// and the candidates too) and the worst error an upper bound; a note says
// what that means.
import { UNIT_TEXT } from '../state/quantities.js';
import { boundText, intervalText, quantityText, withUnit } from './format.js';
import { showNote } from './note.js';

// The claim's numbers are the lesson's default case: plain, a_max is the
// double 1.6249999999999998, shown 1.625000; certified, [.., 1.625001].
const CERTIFIED_NOTE = 'Certified: each interval is rounded outward so that it contains the exact value for the numbers '
  + 'as typed, which is why an end can differ in the last digit from the plain readout (the lesson’s 1.625000 is a '
  + 'round-to-nearest display of 1.6249999999999998, just below the exact 1.625).';
// The core could not make every end the nearest double (bounds.tightest).
const WIDER_NOTE = 'Here some ends are wider than the nearest doubles, as an input or a result is extremely large or '
  + 'small; they still contain the exact value.';

function certifiedNote({ certified, bounds }) {
  if (!certified) return '';
  return bounds && !bounds.tightest ? `${CERTIFIED_NOTE} ${WIDER_NOTE}` : CERTIFIED_NOTE;
}

const UNAVAILABLE = '—';

// values: a number, or its [lo, hi].
function show(element, text, values) {
  element.textContent = text;
  element.dataset.value = [values].flat().map(String).join(',');
}

function clear(element) {
  show(element, UNAVAILABLE, []);
}

// Certified, the core's worst error is an upper bound on the exact one.
const worstErrorText = (x, unit, { certified, round }) => (certified
  ? `at most ${withUnit(round.up(x, 6), unit)}` : quantityText(x, unit));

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
    'selected-acceleration', 'selected-error'];
  const elements = Object.fromEntries(named.map((name) => [name, readout(name)]));
  const cells = [...root.querySelectorAll('[data-candidate]')];
  const boxEnds = [...root.querySelectorAll('[data-box-end]')];
  const extremes = readout('extremes');
  const note = root.querySelector('[data-part="certified-note"]');

  function renderBounds(bounds, mode) {
    const { round } = mode;
    const { acceleration, torque } = UNIT_TEXT;
    show(elements.torque, boundText(bounds.torque, torque, round), bounds.torque);
    show(elements.numerator, intervalText(bounds.numerator, torque, round), bounds.numerator);
    show(elements.acceleration, intervalText(bounds.acceleration, acceleration, round), bounds.acceleration);
    show(elements['worst-error'], worstErrorText(bounds.worstError, acceleration, mode), bounds.worstError);
    for (const cell of cells) {
      const [numerator, inertia] = cell.dataset.candidate.split('-');
      const candidate = bounds.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
      const attains = [candidate.attainsMin && 'min', candidate.attainsMax && 'max'].filter(Boolean);
      show(cell, boundText(candidate.acceleration, '', round), candidate.acceleration);
      cell.dataset.attains = attains.join(' ');
    }
    // A lower end of the box rounded down, an upper end up.
    for (const element of boxEnds) {
      const [range, end] = element.dataset.boxEnd.split('-');
      const value = bounds.box[range][end === 'min' ? 0 : 1];
      show(element, end === 'min' ? round.down(value, 6) : round.up(value, 6), value);
    }
    extremes.replaceChildren(...extremesSentence(bounds.candidates));
  }

  return {
    render(result) {
      const { bounds, model, actual } = result;
      [...Object.values(elements), ...cells, ...boxEnds].forEach(clear);
      cells.forEach((cell) => delete cell.dataset.attains);
      extremes.textContent = '';
      root.classList.toggle('is-certified', result.certified);
      showNote(note, certifiedNote(result));
      if (bounds) renderBounds(bounds, result);
      if (model) {
        show(elements['selected-j'], quantityText(model.j, UNIT_TEXT.inertia), model.j);
        show(elements['selected-b'], quantityText(model.b, UNIT_TEXT.damping), model.b);
        show(elements['selected-d'], quantityText(model.d, UNIT_TEXT.torque), model.d);
      }
      if (actual) {
        show(elements['selected-acceleration'], quantityText(actual.acceleration, UNIT_TEXT.acceleration),
          actual.acceleration);
        show(elements['selected-error'], quantityText(actual.error, UNIT_TEXT.acceleration), actual.error);
      }
    },
  };
}
