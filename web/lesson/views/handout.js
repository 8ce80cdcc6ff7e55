// The printed lesson, a handout (on printing, or with print=1 on screen):
// the case in words, the plot with the band at a third of the page or more
// and its readouts (a lab of its own, nothing hidden, no controls), then
// the lesson's questions with room to answer. The questions are copies of
// the page's own (their words and numbers as the page shows them, in its
// language), made again before each print; a choice becomes a box to tick,
// a typed answer a line to write on. No answer is in it that the plot does
// not show: the checks' feedback and the certified views stay on screen.
// Its lab holds back the band and the numbers (hide=) except while printing
// or with print=1, so an answer is never on the page before its check.
import { mountLab } from '../../lab/entry/mount-lab.js';

// What each task contributes: its heading, statement, parameters, and questions.
const QUESTION_PARTS = ':scope > :is(h2, h3, p:not(.feedback, .step-status, .answer-error, .practice-seed)), :scope > ul.params, '
  + ':scope > .question, :scope > .answers, :scope > ol.sorting';

// A copy that prints as a worksheet: no ids or names to clash with the
// page's, a box for each choice, a line for each answer.
function worksheetCopy(element) {
  const copy = element.cloneNode(true);
  for (const node of [copy, ...copy.querySelectorAll('[id], [for], [aria-describedby], [aria-labelledby]')]) {
    for (const name of ['id', 'for', 'aria-describedby', 'aria-labelledby']) node.removeAttribute?.(name);
  }
  for (const input of copy.querySelectorAll('input[type="radio"]')) {
    input.replaceWith(Object.assign(document.createElement('span'), { className: 'handout-box', textContent: '☐' }));
  }
  // A select's choices are written out above its line (the sorting task's kinds).
  for (const field of copy.querySelectorAll('input[type="text"], select')) {
    const choices = [...(field.options ?? [])].filter((option) => option.value).map((option) => option.textContent);
    const line = Object.assign(document.createElement('span'), { className: 'handout-line' });
    if (choices.length) line.append(Object.assign(document.createElement('span'), { className: 'handout-choices', textContent: choices.join(' · ') }));
    field.replaceWith(line);
  }
  copy.querySelectorAll('.answer-error, .item-feedback').forEach((node) => node.remove());
  return copy;
}

/** main: the lesson; lang: the lab's; hidden: the parts its lab holds back until shown. */
export async function createHandout(main, { lang, labPage, hidden }) {
  const handout = Object.assign(document.createElement('section'), { className: 'handout' });
  handout.setAttribute('aria-hidden', 'true');
  const caseLine = Object.assign(document.createElement('p'), { className: 'handout-case' });
  const figure = Object.assign(document.createElement('div'), { className: 'handout-lab' });
  const questions = Object.assign(document.createElement('div'), { className: 'handout-questions' });
  handout.append(caseLine, figure, questions);
  main.before(handout);
  const lab = await mountLab(figure, { id: 'handout', embed: true, theme: 'light', lang, controls: [], presets: [], hide: hidden, linkBase: labPage });
  return {
    lab,
    // The band and the numbers, for the printout; held back again after it.
    show(shown) {
      if (shown) lab.reveal();
      else lab.hide(hidden);
    },
    // The lesson's case (the text's), its sentence, and the questions as the page has them now.
    render(params, caseText) {
      lab.setState(params);
      caseLine.replaceChildren(...caseText.cloneNode(true).childNodes);
      questions.replaceChildren(...[...main.querySelectorAll('[data-step], [data-exercise]')].map((task) => {
        const item = Object.assign(document.createElement('section'), { className: 'handout-task' });
        item.append(...[...task.querySelectorAll(QUESTION_PARTS)].map(worksheetCopy));
        return item;
      }));
    },
  };
}
