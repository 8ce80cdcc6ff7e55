// The sorting task (data-exercise="sources"): a kind chosen per example, then
// feedback on each saying what its kind changes in the equation.
import { KINDS, gradeSorting, kindName } from '../check/sources.js';
import { lessonWords as t } from '../state/language.js';

// Each select's options in the lesson's language, its choice kept.
function nameKinds(selects) {
  const named = (text) => text[0].toUpperCase() + text.slice(1);
  const options = [['', t('lessonMsg.chooseKindOption')], ...KINDS.map((kind) => [kind, named(kindName(kind, t))])];
  for (const select of selects) {
    const { value } = select;
    select.replaceChildren(...options.map(([option, text]) => Object.assign(document.createElement('option'), { value: option, textContent: text })));
    select.value = value;
  }
}

export function createSources(element, { onInput, onCheck }) {
  const selects = [...element.querySelectorAll('select[data-answer]')];
  nameKinds(selects);
  const itemFeedback = (name) => element.querySelector(`[data-item-feedback="${name}"]`);
  const feedback = element.querySelector('[data-feedback]');
  const answers = () => Object.fromEntries(selects.map((select) => [select.dataset.answer, select.value]));

  function clear() {
    for (const select of selects) {
      select.removeAttribute('aria-invalid');
      itemFeedback(select.dataset.answer).textContent = '';
      delete itemFeedback(select.dataset.answer).dataset.right;
    }
    feedback.textContent = '';
    delete feedback.dataset.correct;
  }

  function grade() {
    clear();
    const result = gradeSorting(answers(), t);
    if (result.errors) {
      for (const [name, message] of Object.entries(result.errors)) {
        itemFeedback(name).textContent = message;
        element.querySelector(`select[data-answer="${name}"]`).setAttribute('aria-invalid', 'true');
      }
      feedback.textContent = t('lessonMsg.sortUnchecked');
      return null;
    }
    for (const [name, item] of Object.entries(result.items)) {
      itemFeedback(name).textContent = item.text;
      itemFeedback(name).dataset.right = String(item.right);
    }
    const wrong = Object.values(result.items).filter((item) => !item.right).length;
    feedback.textContent = wrong === 0 ? t('lessonMsg.sortAllRight') : t('lessonMsg.sortSomeWrong', { wrong, count: selects.length });
    feedback.dataset.correct = String(result.correct);
    return result;
  }

  element.querySelector('[data-check]').addEventListener('click', () => {
    const result = grade();
    if (result) onCheck({ correct: result.correct }, answers());
  });
  for (const select of selects) select.addEventListener('change', () => onInput(answers()));

  return {
    // After a language switch: the kinds' names, and what the check said, said again.
    translate() {
      nameKinds(selects);
      if (feedback.textContent) grade();
    },
    restore(record) {
      for (const select of selects) select.value = record.answers[select.dataset.answer] ?? '';
      clear();
      if (record.checked) grade();
    },
  };
}
