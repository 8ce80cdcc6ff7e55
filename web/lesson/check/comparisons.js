// The guided comparisons: for each, the lab's setup (a preset of the lab and
// the selected model), the case the core is asked about, and how a
// prediction is graded. The right choice is worked out from the core's
// result when the student checks, never stored, and the feedback says why
// with the core's numbers, pointing at what the band shows. t words it in
// the lesson's language (English by default, as the Node tests read it).
import { translator } from '../../lab/state/i18n.js';
import { POSITIONS, findPreset, presetParameters } from '../../lab/state/presets.js';
import { outsidePhrases } from '../../lab/views/model-text.js';
import { parseAnswer } from './answer-parser.js';
import { shortText as s } from './number-text.js';
import { extremeQuotient, quotientName } from './quotients.js';
import { isClose } from './tolerance.js';

const caseOf = (slug, changes = {}) => ({ ...presetParameters(findPreset(slug)), ...changes });
// Every comparison but the last shows the lesson's interior example as the
// selected model, as the lesson's text does.
export const INTERIOR = POSITIONS.find((position) => position.name === 'Interior example').at;
// The Python example's joint outside the box.
const OUTSIDE_MODEL = { j: 0.1, b: 0.2, d: 0 };

const ENGLISH = translator('en');
const held = (correct, t) => t(correct ? 'lessonMsg.held' : 'lessonMsg.notHeld');
const range = ([lo, hi]) => `[${s(lo)}, ${s(hi)}]`;

function chosenOnly(answers, key, t) {
  return answers[key] ? { value: answers[key] } : { error: t('lessonMsg.chooseFirst') };
}

function negativeAcceleration(core, params, answers, t) {
  const bounds = core.bounds(params);
  const lowest = extremeQuotient(bounds, 'min');
  const ends = new Set(bounds.candidates.filter((candidate) => candidate.attainsMin).map((candidate) => candidate.inertia));
  const right = ends.size === 2 ? 'both' : `j-${[...ends][0]}`;
  const correct = answers.inertia === right;
  const sign = bounds.numerator[1] < 0 ? t('lessonMsg.negative.sign', { numerator: range(bounds.numerator) }) : '';
  return {
    correct,
    text: t('lessonMsg.negative', { held: held(correct, t), quotient: quotientName(lowest), value: s(lowest.acceleration),
      aDes: s(params.aDes), sign }),
  };
}

function signsOf([lo, hi]) {
  if (lo < 0 && hi > 0) return 'both';
  if (hi > 0) return 'positive';
  if (lo < 0) return 'negative';
  return 'zero-only';
}
const SIGN_WORDS = { both: 'lessonMsg.signs.both', positive: 'lessonMsg.signs.positive', negative: 'lessonMsg.signs.negative',
  'zero-only': 'lessonMsg.signs.zeroOnly' };

function zeroCommand(core, params, answers, t) {
  const bounds = core.bounds(params);
  const right = signsOf(bounds.acceleration);
  const correct = answers.signs === right;
  const [min, max] = ['min', 'max'].map((end) => quotientName(extremeQuotient(bounds, end)));
  return {
    correct,
    text: t('lessonMsg.zero', { held: held(correct, t), aDes: s(params.aDes), lo: s(bounds.acceleration[0]), hi: s(bounds.acceleration[1]),
      signs: t(SIGN_WORDS[right]), numerator: range(bounds.numerator), min, max }),
  };
}

// The width of the interval at the step's request, against the default example's request.
function inertiaOnly(core, params, answers, t) {
  const { aDes: referenceRequest } = presetParameters(findPreset('default-example'));
  const at = core.bounds(params);
  const reference = core.bounds({ ...params, aDes: referenceRequest });
  const width = (bounds) => bounds.acceleration[1] - bounds.acceleration[0];
  let right = 'as-wide';
  if (width(at) === 0) right = 'point';
  else if (width(at) < width(reference)) right = 'narrower';
  const correct = answers.width === right;
  return {
    correct,
    text: t('lessonMsg.inertiaOnly', { held: held(correct, t), aDes: s(params.aDes), range: range(at.acceleration),
      reference: range(reference.acceleration), referenceRequest: s(referenceRequest), numerator: range(at.numerator) }),
  };
}

function exactNominal(core, params, answers, t) {
  const bounds = core.bounds(params);
  const [lo, hi] = bounds.acceleration;
  let right = 'around-nominal';
  if (isClose(lo, hi)) right = isClose(lo, params.aDes) ? 'on-nominal' : 'off-nominal';
  const correct = answers.band === right;
  const selected = core.actual(params, core.selectedModel(params, INTERIOR)).acceleration;
  return {
    correct,
    text: t('lessonMsg.exactNominal', { held: held(correct, t), aDes: s(params.aDes), range: range(bounds.acceleration), selected: s(selected) }),
  };
}

function outsideBox(core, params, answers, t) {
  const number = parseAnswer(answers.acceleration ?? '', t);
  if ('error' in number) return { errors: { acceleration: number.error } };
  const bounds = core.bounds(params);
  const actual = core.actual(params, OUTSIDE_MODEL);
  const [lo, hi] = bounds.acceleration;
  let right = 'assumptions';
  if (actual.insideBox) right = actual.acceleration >= lo && actual.acceleration <= hi ? 'inside' : 'contradicts';
  const accelerationRight = isClose(number.value, actual.acceleration);
  const correct = accelerationRight && answers.verdict === right;
  const outside = outsidePhrases(OUTSIDE_MODEL, actual, bounds.box, t);
  const yours = accelerationRight ? '' : t('lessonMsg.outside.yours', { value: s(number.value), off: s(Math.abs(number.value - actual.acceleration)) });
  return {
    correct,
    text: t('lessonMsg.outside', { held: held(correct, t), value: s(actual.acceleration), yours, range: range(bounds.acceleration),
      aDes: s(params.aDes), outside: outside.join(` ${t('list.and')} `) }),
  };
}

// name: { setup (the lab's state), params (the core's case), answers (the
// inputs' data-answer keys), grade(core, params, answers) }.
export const COMPARISONS = {
  'negative-acceleration': {
    setup: { preset: 'negative-acceleration', ...INTERIOR },
    params: caseOf('negative-acceleration'),
    answers: ['inertia'],
    grade: negativeAcceleration,
  },
  'zero-acceleration-command': {
    setup: { preset: 'zero-acceleration-command', ...INTERIOR },
    params: caseOf('zero-acceleration-command'),
    answers: ['signs'],
    grade: zeroCommand,
  },
  'inertia-uncertainty-only': {
    setup: { preset: 'inertia-uncertainty-only', aDes: 0, ...INTERIOR },
    params: caseOf('inertia-uncertainty-only', { aDes: 0 }),
    answers: ['width'],
    grade: inertiaOnly,
  },
  'exact-nominal-model': {
    setup: { preset: 'exact-nominal-model', ...INTERIOR },
    params: caseOf('exact-nominal-model'),
    answers: ['band'],
    grade: exactNominal,
  },
  'outside-box': {
    setup: { preset: 'default-example', actualJ: OUTSIDE_MODEL.j, actualB: OUTSIDE_MODEL.b, actualD: OUTSIDE_MODEL.d },
    params: caseOf('default-example'),
    answers: ['acceleration', 'verdict'],
    grade: outsideBox,
  },
};

export const STEP_NAMES = Object.keys(COMPARISONS);

/**
 * Grades a prediction: { errors } when an answer is missing or not a
 * number (nothing is committed then), else { correct, text }, in t's words.
 */
export function gradeComparison(core, name, answers, t = ENGLISH) {
  const comparison = COMPARISONS[name];
  const choices = comparison.answers.filter((key) => key !== 'acceleration');
  const errors = Object.fromEntries(choices.map((key) => [key, chosenOnly(answers, key, t)])
    .filter(([, chosen]) => 'error' in chosen).map(([key, chosen]) => [key, chosen.error]));
  if (Object.keys(errors).length > 0) return { errors };
  return comparison.grade(core, comparison.params, answers, t);
}
