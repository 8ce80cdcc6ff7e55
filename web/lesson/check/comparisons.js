// The guided comparisons: for each, the lab's setup (a preset of the lab and
// the selected model), the case the core is asked about, and how a
// prediction is graded. The right choice is worked out from the core's
// result when the student checks, never stored, and the feedback says why
// with the core's numbers, pointing at what the band shows.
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

const held = (correct) => (correct ? 'Your prediction held.' : 'Your prediction did not hold.');
const range = ([lo, hi]) => `[${s(lo)}, ${s(hi)}]`;

function chosenOnly(answers, key) {
  return answers[key] ? { value: answers[key] } : { error: 'Choose an answer first.' };
}

function negativeAcceleration(core, params, answers) {
  const bounds = core.bounds(params);
  const lowest = extremeQuotient(bounds, 'min');
  const ends = new Set(bounds.candidates.filter((candidate) => candidate.attainsMin).map((candidate) => candidate.inertia));
  const right = ends.size === 2 ? 'both' : `j-${[...ends][0]}`;
  const correct = answers.inertia === right;
  const sign = bounds.numerator[1] < 0 ? ` The numerator is negative throughout (N ∈ ${range(bounds.numerator)} N·m), so dividing by the smaller J gives the larger magnitude.` : '';
  return {
    correct,
    text: `${held(correct)} The most negative acceleration is a_min = ${quotientName(lowest)} = ${s(lowest.acceleration)} rad/s², `
      + `the lower edge of the band at a_des = ${s(params.aDes)}.${sign} At other requests N can take either sign: `
      + 'checking all four quotients needs no guess.',
  };
}

function signsOf([lo, hi]) {
  if (lo < 0 && hi > 0) return 'both';
  if (hi > 0) return 'positive';
  if (lo < 0) return 'negative';
  return 'zero-only';
}
const SIGN_WORDS = { both: 'both signs are possible', positive: 'never negative', negative: 'never positive', 'zero-only': 'only zero' };

function zeroCommand(core, params, answers) {
  const bounds = core.bounds(params);
  const right = signsOf(bounds.acceleration);
  const correct = answers.signs === right;
  const ends = ['min', 'max'].map((end) => `a_${end} = ${quotientName(extremeQuotient(bounds, end))}`).join(' and ');
  return {
    correct,
    text: `${held(correct)} At a_des = ${s(params.aDes)} the band runs from ${s(bounds.acceleration[0])} to `
      + `${s(bounds.acceleration[1])} rad/s²: ${SIGN_WORDS[right]}. The nominal model predicts ${s(params.aDes)}, but with B anywhere `
      + `in [B_min, B_max] and d in [−D, D], N = τ − B v + d ranges over ${range(bounds.numerator)} N·m, across zero. `
      + `The ends are ${ends}: the smaller inertia makes either sign larger.`,
  };
}

// The width of the interval at the step's request, against the default example's request.
function inertiaOnly(core, params, answers) {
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
    text: `${held(correct)} At a_des = ${s(params.aDes)} the interval is ${range(at.acceleration)} rad/s², `
      + `against ${range(reference.acceleration)} at a_des = ${s(referenceRequest)}. `
      + `With r_B = D = 0 the numerator is N = τ − B̂ v = Ĵ a_des, here ${range(at.numerator)} N·m, and N/J is then the same `
      + 'for every J. The inertia error enters as (Ĵ − J) a_des / J: it is multiplied by the request, so the band pinches '
      + 'to a point where a_des = 0.',
  };
}

function exactNominal(core, params, answers) {
  const bounds = core.bounds(params);
  const [lo, hi] = bounds.acceleration;
  let right = 'around-nominal';
  if (isClose(lo, hi)) right = isClose(lo, params.aDes) ? 'on-nominal' : 'off-nominal';
  const correct = answers.band === right;
  const selected = core.actual(params, core.selectedModel(params, INTERIOR)).acceleration;
  return {
    correct,
    text: `${held(correct)} With r_J = r_B = D = 0 the box holds a single joint, the nominal one: at a_des = ${s(params.aDes)}, `
      + `a ∈ ${range(bounds.acceleration)} rad/s². The band has collapsed onto the dashed nominal line, and the selected `
      + `model lies on it too (${s(selected)} rad/s²): every position in the box is now the nominal joint.`,
  };
}

function outsideBox(core, params, answers) {
  const number = parseAnswer(answers.acceleration ?? '');
  if ('error' in number) return { errors: { acceleration: number.error } };
  const bounds = core.bounds(params);
  const actual = core.actual(params, OUTSIDE_MODEL);
  const [lo, hi] = bounds.acceleration;
  let right = 'assumptions';
  if (actual.insideBox) right = actual.acceleration >= lo && actual.acceleration <= hi ? 'inside' : 'contradicts';
  const accelerationRight = isClose(number.value, actual.acceleration);
  const correct = accelerationRight && answers.verdict === right;
  const outside = outsidePhrases(OUTSIDE_MODEL, actual, bounds.box);
  const yours = accelerationRight ? '' : ` (your ${s(number.value)} is off by ${s(Math.abs(number.value - actual.acceleration))})`;
  return {
    correct,
    text: `${held(correct)} Its acceleration is a = (τ − B v + d) / J = ${s(actual.acceleration)} rad/s²${yours}: in the lab its `
      + `orange line leaves the band ${range(bounds.acceleration)} at a_des = ${s(params.aDes)}. But ${outside.join(' and ')}: this joint is not `
      + 'in the box, so the bound makes no claim about it. There is no contradiction: the joint breaks the assumption that '
      + 'gives the bound its meaning.',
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
 * number (nothing is committed then), else { correct, text }.
 */
export function gradeComparison(core, name, answers) {
  const comparison = COMPARISONS[name];
  const choices = comparison.answers.filter((key) => key !== 'acceleration');
  const errors = Object.fromEntries(choices.map((key) => [key, chosenOnly(answers, key)])
    .filter(([, chosen]) => 'error' in chosen).map(([key, chosen]) => [key, chosen.error]));
  if (Object.keys(errors).length > 0) return { errors };
  return comparison.grade(core, comparison.params, answers);
}
