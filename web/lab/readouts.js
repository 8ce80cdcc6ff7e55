// The numbers at the current request, as the lesson prints them. Each
// [data-readout] element shows the six-decimal text and carries the full
// double in data-value ("lo,hi" for a range) for tests and embedding pages.
import { UNIT_TEXT } from './quantities.js';
import { intervalText, quantityText, sixDecimals } from './format.js';

const UNAVAILABLE = '—';

function show(element, text, values) {
  element.textContent = text;
  element.dataset.value = values.map(String).join(',');
}

function clear(element) {
  show(element, UNAVAILABLE, []);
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
    'selected-acceleration', 'selected-error'];
  const elements = Object.fromEntries(named.map((name) => [name, readout(name)]));
  const cells = [...root.querySelectorAll('[data-candidate]')];
  const boxEnds = [...root.querySelectorAll('[data-box-end]')];
  const extremes = readout('extremes');

  function renderBounds(bounds) {
    const { acceleration, torque } = UNIT_TEXT;
    show(elements.torque, quantityText(bounds.torque, torque), [bounds.torque]);
    show(elements.numerator, intervalText(bounds.numerator, torque), bounds.numerator);
    show(elements.acceleration, intervalText(bounds.acceleration, acceleration), bounds.acceleration);
    show(elements['worst-error'], quantityText(bounds.worstError, acceleration), [bounds.worstError]);
    for (const cell of cells) {
      const [numerator, inertia] = cell.dataset.candidate.split('-');
      const candidate = bounds.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
      const attains = [candidate.attainsMin && 'min', candidate.attainsMax && 'max'].filter(Boolean);
      show(cell, sixDecimals(candidate.acceleration), [candidate.acceleration]);
      cell.dataset.attains = attains.join(' ');
    }
    for (const element of boxEnds) {
      const [range, end] = element.dataset.boxEnd.split('-');
      const value = bounds.box[range][end === 'min' ? 0 : 1];
      show(element, sixDecimals(value), [value]);
    }
    extremes.replaceChildren(...extremesSentence(bounds.candidates));
  }

  return {
    render({ bounds, model, actual }) {
      [...Object.values(elements), ...cells, ...boxEnds].forEach(clear);
      cells.forEach((cell) => delete cell.dataset.attains);
      extremes.textContent = '';
      if (bounds) renderBounds(bounds);
      if (model) {
        show(elements['selected-j'], quantityText(model.j, UNIT_TEXT.inertia), [model.j]);
        show(elements['selected-b'], quantityText(model.b, UNIT_TEXT.damping), [model.b]);
        show(elements['selected-d'], quantityText(model.d, UNIT_TEXT.torque), [model.d]);
      }
      if (actual) {
        show(elements['selected-acceleration'], quantityText(actual.acceleration, UNIT_TEXT.acceleration),
          [actual.acceleration]);
        show(elements['selected-error'], quantityText(actual.error, UNIT_TEXT.acceleration), [actual.error]);
      }
    },
  };
}
