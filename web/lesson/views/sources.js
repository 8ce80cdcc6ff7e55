// The sorting task (data-exercise="sources"): a kind chosen per example, then
// feedback on each saying what its kind changes in the equation.
import { KINDS, gradeSorting } from '../check/sources.js';

export function createSources(element, { onInput, onCheck }) {
  const selects = [...element.querySelectorAll('select[data-answer]')];
  for (const select of selects) {
    const named = (text) => text[0].toUpperCase() + text.slice(1);
    const options = [['', 'Choose a kind'], ...Object.entries(KINDS).map(([value, kind]) => [value, named(kind.name)])];
    select.replaceChildren(...options.map(([value, text]) => Object.assign(document.createElement('option'), { value, textContent: text })));
  }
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
    const result = gradeSorting(answers());
    if (result.errors) {
      for (const [name, message] of Object.entries(result.errors)) {
        itemFeedback(name).textContent = message;
        element.querySelector(`select[data-answer="${name}"]`).setAttribute('aria-invalid', 'true');
      }
      feedback.textContent = 'Nothing was checked yet: choose a kind for every example first.';
      return null;
    }
    for (const [name, item] of Object.entries(result.items)) {
      itemFeedback(name).textContent = item.text;
      itemFeedback(name).dataset.right = String(item.right);
    }
    const wrong = Object.values(result.items).filter((item) => !item.right).length;
    feedback.textContent = wrong === 0 ? 'All sorted right.' : `${wrong} of ${selects.length} not yet right: see each example.`;
    feedback.dataset.correct = String(result.correct);
    return result;
  }

  element.querySelector('[data-check]').addEventListener('click', () => {
    const result = grade();
    if (result) onCheck({ correct: result.correct }, answers());
  });
  for (const select of selects) select.addEventListener('change', () => onInput(answers()));

  return {
    restore(record) {
      for (const select of selects) select.value = record.answers[select.dataset.answer] ?? '';
      clear();
      if (record.checked) grade();
    },
  };
}
