// One exercise with typed answers (exercise 1, 2 or practice): its numbers
// (data-param, data-value), an input per answer, the check and its
// feedback, and the Certified view. Grading is grade.js's; this module only
// reads the inputs and shows the result. A check whose text is not an answer
// marks that input and grades nothing.
import { QUANTITIES, UNIT_TEXT } from '../../lab/state/quantities.js';
import { PROBABILITY_QUESTION } from '../check/exercises.js';
import { gradeAnswers } from '../check/grade.js';
import { answerSymbol } from '../check/mistakes.js';
import { lessonLanguage, lessonWords as t } from '../state/language.js';
import { shortText as s } from '../check/number-text.js';
import { extremeQuotient, quotientName } from '../check/quotients.js';
import { renderCertified } from './certified-view.js';
import { showMath } from './math-text.js';

const PARAM_ORDER = ['jHat', 'rJ', 'bHat', 'rB', 'dMax', 'v', 'aDes'];
const answerLabel = (key) => ({
  torque: `τ (${UNIT_TEXT.torque})`,
  aMin: `a_min (${UNIT_TEXT.acceleration})`,
  aMax: `a_max (${UNIT_TEXT.acceleration})`,
  worstError: t('lessonMsg.worstErrorLabel', { unit: UNIT_TEXT.acceleration }),
})[key];

function paramItem(key, value) {
  const { symbol: [base, sub], unit } = QUANTITIES[key];
  const item = document.createElement('li');
  const number = document.createElement('span');
  showMath(number, s(value));
  number.dataset.param = key;
  number.dataset.value = String(value);
  showMath(item, `${base}${sub ? `_${sub}` : ''} = `);
  item.append(number, unit.text ? ` ${unit.text}` : '');
  return item;
}

// The box as ranges, from the core: part of the statement, not of the answer.
function boxItem(core, params) {
  const { box } = core.bounds(params);
  const item = document.createElement('li');
  item.className = 'box-line';
  const range = ([lo, hi]) => `[${s(lo)}, ${s(hi)}]`;
  showMath(item, t('lessonMsg.boxLine', { j: `${range(box.inertia)} ${UNIT_TEXT.inertia}`, b: `${range(box.damping)} ${UNIT_TEXT.damping}`,
    d: `${range(box.disturbance)} ${UNIT_TEXT.torque}` }));
  return item;
}

function answerField(idFor, key) {
  const field = document.createElement('div');
  field.className = 'answer';
  const label = document.createElement('label');
  label.htmlFor = idFor(key);
  showMath(label, answerLabel(key));
  const input = Object.assign(document.createElement('input'), {
    type: 'text', id: idFor(key), autocomplete: 'off', spellcheck: false,
  });
  input.dataset.answer = key;
  input.setAttribute('aria-describedby', idFor(`${key}-error`));
  const error = Object.assign(document.createElement('p'), { className: 'answer-error', id: idFor(`${key}-error`) });
  error.dataset.answerError = key;
  field.append(label, input, error);
  return field;
}

/**
 * element: the [data-exercise] section. exercise: { answers, choice? }.
 * onCheck(result, answers) after every graded check.
 */
export function createExercise(element, core, exercise, { onInput, onCheck }) {
  const name = element.dataset.exercise;
  const idFor = (key) => `exercise-${name}-${key}`;
  const answersPart = element.querySelector('[data-part="answers"]');
  answersPart.replaceChildren(...exercise.answers.map((key) => answerField(idFor, key)));
  const inputs = Object.fromEntries(exercise.answers.map((key) => [key, answersPart.querySelector(`[data-answer="${key}"]`)]));
  const choices = [...element.querySelectorAll('input[type="radio"][data-answer]')];
  const errorOf = (key) => element.querySelector(`[data-answer-error="${key}"]`);
  const feedback = element.querySelector('[data-feedback]');
  const certified = element.querySelector('[data-part="certified"]');
  const paramsList = element.querySelector('[data-part="params"]');
  let params = null;

  function answers() {
    const typed = Object.fromEntries(Object.entries(inputs).map(([key, input]) => [key, input.value]));
    if (exercise.choice) typed[exercise.choice] = choices.find((radio) => radio.checked)?.value ?? '';
    return typed;
  }

  function clearResult() {
    for (const key of [...exercise.answers, exercise.choice].filter(Boolean)) {
      errorOf(key).textContent = '';
      inputs[key]?.removeAttribute('aria-invalid');
      inputs[key]?.closest('.answer').removeAttribute('data-right');
    }
    feedback.replaceChildren();
    delete feedback.dataset.correct;
    certified.replaceChildren();
  }

  function showErrors(errors) {
    for (const [key, message] of Object.entries(errors)) {
      errorOf(key).textContent = message;
      inputs[key]?.setAttribute('aria-invalid', 'true');
    }
    const first = Object.keys(errors)[0];
    feedback.textContent = t(Object.keys(errors).length === 1 ? 'lessonMsg.fixOne' : 'lessonMsg.fixSome');
    (inputs[first] ?? choices[0])?.focus();
  }

  function choiceResult(chosen) {
    const right = chosen === PROBABILITY_QUESTION.right;
    const paragraph = document.createElement('p');
    paragraph.textContent = `${t(right ? 'lessonMsg.probability.right' : PROBABILITY_QUESTION.wrong[chosen])} ${t(PROBABILITY_QUESTION.explanation)}`;
    return { right, paragraph };
  }

  // Which quotient gives each end, from the core: the why of a right range.
  const endsSentence = (bounds) => t('lessonMsg.endsFrom', { min: quotientName(extremeQuotient(bounds, 'min')),
    max: quotientName(extremeQuotient(bounds, 'max')) });

  function showResult(result, typed) {
    for (const key of exercise.answers) inputs[key].closest('.answer').dataset.right = String(result.right[key]);
    const rightKeys = exercise.answers.filter((key) => result.right[key]);
    const verdict = document.createElement('p');
    verdict.className = 'verdict';
    if (result.correct) showMath(verdict, t('lessonMsg.allRight', { ends: endsSentence(result.truth.bounds) }));
    else if (rightKeys.length > 0) showMath(verdict, t('lessonMsg.rightSoFar', { keys: rightKeys.map((key) => answerSymbol(key, t)).join(', ') }));
    else verdict.textContent = t('lessonMsg.noneRight');
    const list = document.createElement('ul');
    for (const finding of result.findings) {
      const item = document.createElement('li');
      showMath(item, finding.text);
      list.append(item);
    }
    feedback.replaceChildren(verdict, ...(result.findings.length ? [list] : []));
    let correct = result.correct;
    if (exercise.choice) {
      const { right, paragraph } = choiceResult(typed[exercise.choice]);
      correct &&= right;
      feedback.append(paragraph);
    }
    feedback.dataset.correct = String(correct);
    // Only once the numbers are right: the enclosure would give them away.
    if (result.correct) renderCertified(certified, core, params, result.values);
    return correct;
  }

  // Grades and shows; returns { correct } or null when nothing was graded.
  function grade(typed) {
    clearResult();
    const result = gradeAnswers(core, params, exercise.answers, typed, t, lessonLanguage());
    const errors = { ...result.errors };
    if (exercise.choice && !typed[exercise.choice]) errors[exercise.choice] = t('lessonMsg.chooseFirst');
    if (Object.keys(errors).length > 0) {
      showErrors(errors);
      return null;
    }
    return { correct: showResult(result, typed) };
  }

  element.querySelector('[data-check]').addEventListener('click', () => {
    const typed = answers();
    const graded = grade(typed);
    if (graded) onCheck(graded, typed);
  });
  for (const input of [...Object.values(inputs), ...choices]) input.addEventListener('input', () => onInput(answers()));
  // Enter in an answer box checks, as in a form.
  for (const input of Object.values(inputs)) {
    input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') element.querySelector('[data-check]').click();
    });
  }

  return {
    // After a language switch: the labels, the case, and what the check said, said again.
    translate() {
      for (const key of exercise.answers) showMath(answersPart.querySelector(`label[for="${idFor(key)}"]`), answerLabel(key));
      if (params) paramsList.replaceChildren(...PARAM_ORDER.map((key) => paramItem(key, params[key])), boxItem(core, params));
      if (feedback.textContent) grade(answers());
    },
    // A new case: its numbers shown, answers and feedback cleared.
    setCase(next) {
      params = next;
      paramsList.replaceChildren(...PARAM_ORDER.map((key) => paramItem(key, params[key])), boxItem(core, params));
      this.restore({ answers: {}, checked: false });
    },
    // A saved record: its answers back in the inputs, its check shown again.
    restore(record) {
      for (const [key, input] of Object.entries(inputs)) input.value = record.answers[key] ?? '';
      for (const radio of choices) radio.checked = radio.value === record.answers[exercise.choice];
      clearResult();
      if (record.checked) grade(answers());
    },
  };
}
