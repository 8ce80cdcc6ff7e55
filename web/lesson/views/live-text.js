// The numbers in the lesson's text, for one case (the lab's box and
// command): each [data-live] element is filled from the core's results, the
// inputs as entered and everything else as the core computed it. Nothing is
// computed here. A case the core refuses blanks the numbers and says why.
import { AccelInputError } from '../../api/index.mjs';
import { INTERIOR } from '../check/comparisons.js';
import { shortText as s, sixText } from '../check/number-text.js';
import { extremeQuotients } from '../check/quotients.js';
import { lessonWords as t } from '../state/language.js';
import { showMath } from './math-text.js';

// Every data-live name and its text for params.
function liveValues(core, params) {
  const bounds = core.bounds(params);
  const nominal = core.actual(params, { j: params.jHat, b: params.bHat, d: 0 });
  const example = core.selectedModel(params, INTERIOR);
  const exampleResponse = core.actual(params, example);
  const values = {
    jHat: s(params.jHat),
    bHat: s(params.bHat),
    rJ: s(params.rJ),
    rB: s(params.rB),
    v: s(params.v),
    aDes: s(params.aDes),
    jMin: s(bounds.box.inertia[0]),
    jMax: s(bounds.box.inertia[1]),
    bMin: s(bounds.box.damping[0]),
    bMax: s(bounds.box.damping[1]),
    dMin: s(bounds.box.disturbance[0]),
    dMax: s(bounds.box.disturbance[1]),
    torque: s(bounds.torque),
    nMin: s(bounds.numerator[0]),
    nMax: s(bounds.numerator[1]),
    aMin: sixText(bounds.acceleration[0]),
    aMax: sixText(bounds.acceleration[1]),
    'attains-min': t('lessonMsg.from', { quotients: extremeQuotients(bounds, 'min', t) }),
    'attains-max': t('lessonMsg.from', { quotients: extremeQuotients(bounds, 'max', t) }),
    'nominal-acceleration': s(nominal.acceleration),
    'example-j': s(example.j),
    'example-b': s(example.b),
    'example-d': s(example.d),
    'example-acceleration': sixText(exampleResponse.acceleration),
    'example-error': sixText(exampleResponse.error),
  };
  for (const c of bounds.candidates) values[`quotient-${c.numerator}-${c.inertia}`] = sixText(c.acceleration);
  return { values, bounds };
}

export function createLiveText(root, core) {
  const elements = [...root.querySelectorAll('[data-live]')];
  const cells = elements.filter((element) => element.dataset.live.startsWith('quotient-'));
  const caseWords = root.querySelector('[data-part="case-words"]');

  function blank(message) {
    for (const element of elements) element.textContent = '—';
    cells.forEach((cell) => delete cell.dataset.attains);
    if (caseWords) showMath(caseWords, t('lessonMsg.caseBroken', { message }));
  }

  return {
    render(params) {
      let live;
      try {
        live = liveValues(core, params);
      } catch (error) {
        if (!(error instanceof AccelInputError)) throw error;
        blank(error.message);
        return;
      }
      for (const element of elements) showMath(element, live.values[element.dataset.live]);
      for (const cell of cells) {
        const [, numerator, inertia] = cell.dataset.live.split('-');
        const candidate = live.bounds.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
        const attains = [candidate.attainsMin && 'min', candidate.attainsMax && 'max'].filter(Boolean);
        cell.dataset.attains = attains.join(' ');
        for (const end of attains) {
          const mark = document.createElement('span');
          mark.className = 'attains';
          showMath(mark, ` = a_${end}`);
          cell.append(mark);
        }
      }
      if (caseWords) {
        showMath(caseWords, t('lessonMsg.worked', { jHat: s(params.jHat), rJ: s(params.rJ), bHat: s(params.bHat), rB: s(params.rB),
          dMax: s(params.dMax), v: s(params.v), aDes: s(params.aDes) }));
      }
    },
  };
}
