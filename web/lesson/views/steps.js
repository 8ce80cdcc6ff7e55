// The guided comparisons ([data-step]): each sets up the one lab on the page
// and asks for a prediction. Setting up hides the lab's band, readouts,
// candidates and selected model first, then sets its state, so the answer
// is never drawn; the lab moves under the step, so the band appears beside
// the question. The check grades the prediction (comparisons.js), reveals
// the lab and says why, pointing at the band.
import { COMPARISONS, gradeComparison } from '../check/comparisons.js';
import { shortText as s } from '../check/number-text.js';
import { lessonWords as t } from '../state/language.js';
import { showMath } from './math-text.js';

export const HIDDEN_PARTS = ['band', 'readouts', 'candidates', 'selected'];

function readAnswers(element) {
  const answers = {};
  for (const input of element.querySelectorAll('[data-answer]')) {
    if (input.type === 'radio') answers[input.dataset.answer] ??= '';
    if (input.type !== 'radio' || input.checked) answers[input.dataset.answer] = input.value;
  }
  return answers;
}

const create = (tag, properties, data = {}) => {
  const element = Object.assign(document.createElement(tag), properties);
  Object.assign(element.dataset, data);
  return element;
};

// The parts every comparison has, around its own question: Set up the lab
// (and what it did) before the question, the check, its feedback and the
// slot the lab moves into after it. The buttons' words are the lesson's
// text (data-text), written again with the rest of it.
function addControls(element) {
  const setup = create('button', { type: 'button', className: 'setup', textContent: t('lessonMsg.setUp') }, { action: 'setup', text: 'lessonMsg.setUp' });
  const status = create('p', { className: 'step-status' });
  status.setAttribute('role', 'status');
  element.querySelector('.question').before(setup, status);
  const check = create('button', { type: 'button', className: 'check', textContent: t('lessonMsg.checkPrediction') },
    { check: '', text: 'lessonMsg.checkPrediction' });
  const feedback = create('p', { className: 'feedback' }, { feedback: '' });
  feedback.setAttribute('role', 'status');
  const slot = create('div', { className: 'lab-slot' }, { labSlot: '' });
  element.append(check, feedback, slot);
  return { setup, status, check, feedback, slot };
}

/**
 * root: where the steps are. lab: the mounted lab's handle and labElement
 * the element it is mounted in (moved from slot to slot). onPending(name)
 * when the step waiting for a prediction changes (null: none); onInput and
 * onCheck(name, result, answers) for progress and messages.
 */
export function createSteps(root, { core, lab, labElement, onPending, onInput, onCheck }) {
  let pending = null;
  const setPending = (name) => {
    pending = name;
    for (const step of steps) step.status.textContent = step.name === name ? t('lessonMsg.waiting') : '';
    onPending(name);
  };

  // Hidden first, then the state: the lab never draws the step's answer.
  function setUpLab(step) {
    lab.hide(HIDDEN_PARTS);
    lab.setState(step.comparison.setup);
    step.slot.append(labElement);
  }

  function build(element) {
    const name = element.dataset.step;
    const comparison = COMPARISONS[name];
    const values = { ...comparison.params, ...comparison.setup };
    for (const span of element.querySelectorAll('[data-setup]')) showMath(span, s(values[span.dataset.setup]));
    const { setup, status, check, feedback, slot } = addControls(element);
    const step = { name, element, comparison, status, feedback, slot };
    // Waiting first, so the text holds its case while the lab changes.
    setup.addEventListener('click', () => {
      setPending(name);
      setUpLab(step);
    });
    check.addEventListener('click', () => checkStep(step));
    for (const input of element.querySelectorAll('[data-answer]')) input.addEventListener('input', () => onInput(name, readAnswers(element)));
    element.querySelector('input[type="text"][data-answer]')?.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') checkStep(step);
    });
    return step;
  }

  function showErrors(step, errors) {
    for (const [key, message] of Object.entries(errors)) {
      const error = step.element.querySelector(`[data-answer-error="${key}"]`);
      if (error) error.textContent = message;
    }
    step.feedback.textContent = t('lessonMsg.notChecked', { error: Object.values(errors)[0] });
  }

  function clearResult(step) {
    for (const error of step.element.querySelectorAll('[data-answer-error]')) error.textContent = '';
    step.feedback.replaceChildren();
    delete step.feedback.dataset.correct;
    step.element.removeAttribute('data-state');
  }

  function showResult(step, result) {
    showMath(step.feedback, result.text);
    step.feedback.dataset.correct = String(result.correct);
    step.element.dataset.state = 'checked';
  }

  function checkStep(step) {
    clearResult(step);
    const answers = readAnswers(step.element);
    const result = gradeComparison(core, step.name, answers, t);
    if (result.errors) {
      showErrors(step, result.errors);
      return;
    }
    if (pending !== step.name) setUpLab(step);
    lab.reveal();
    setPending(null);
    showResult(step, result);
    onCheck(step.name, result, answers);
  }

  const steps = [...root.querySelectorAll('[data-step]')].map(build);
  // Any reveal ends the wait: the check's, the lab's Reveal button, its reset.
  lab.on('reveal', () => {
    if (pending) setPending(null);
  });

  return {
    pending: () => pending,
    // After a language switch: the case's numbers, the waiting note, and
    // what a check said, said again (graded anew, nothing committed).
    translate() {
      for (const step of steps) {
        const values = { ...step.comparison.params, ...step.comparison.setup };
        for (const span of step.element.querySelectorAll('[data-setup]')) showMath(span, s(values[span.dataset.setup]));
        if (!step.feedback.textContent) continue;
        const checked = step.element.dataset.state === 'checked';
        clearResult(step);
        const result = gradeComparison(core, step.name, readAnswers(step.element), t);
        if (result.errors) showErrors(step, result.errors);
        else if (checked) showResult(step, result);
      }
      setPending(pending);
    },
    setUp(name) {
      setPending(name);
      setUpLab(steps.find((candidate) => candidate.name === name));
    },
    // A saved record: answers back; a checked step shows its feedback again
    // (graded anew by the core; the lab is left as it is).
    restore(name, record) {
      const step = steps.find((candidate) => candidate.name === name);
      if (!step) return;
      for (const input of step.element.querySelectorAll('[data-answer]')) {
        const saved = record.answers[input.dataset.answer] ?? '';
        if (input.type === 'radio') input.checked = input.value === saved;
        else input.value = saved;
      }
      clearResult(step);
      if (!record.checked) return;
      const result = gradeComparison(core, name, record.answers, t);
      if (!result.errors) showResult(step, result);
    },
    // Start over: every step unanswered, the lab back home, hidden, at the lesson's case.
    reset(home, initialState) {
      for (const step of steps) this.restore(step.name, { answers: {}, checked: false });
      lab.hide(HIDDEN_PARTS);
      lab.setState(initialState);
      home.append(labElement);
      setPending(null);
    },
  };
}
