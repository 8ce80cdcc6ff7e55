// The practice exercise: an exercise view (exercise.js) on the numbers of a
// seed (practice.js), with New numbers and a link that reopens the same ones.
import { INTERVAL_ANSWERS } from '../check/exercises.js';
import { MAX_SEED, practiceCase } from '../check/practice.js';
import { lessonWords as t } from '../state/language.js';
import { createExercise } from './exercise.js';

const KIND_WORDS = { 'inertia only': 'lessonMsg.practice.inertiaOnly', 'zero command': 'lessonMsg.practice.zeroCommand', 'whole box': 'lessonMsg.practice.wholeBox' };

const freshSeed = () => crypto.getRandomValues(new Uint32Array(1))[0] % (MAX_SEED + 1);

// The lesson's address with only the practice's keys (and the single
// file's page=lesson), so the link reopens these numbers and nothing else.
function seedLink(seed) {
  const url = new URL(location.href);
  const page = url.searchParams.get('page');
  url.search = '';
  if (page) url.searchParams.set('page', page);
  url.searchParams.set('practice', '1');
  url.searchParams.set('seed', String(seed));
  url.hash = 'practice';
  return url.href;
}

export function createPractice(element, core, { seed, onNewNumbers, onInput, onCheck }) {
  const exercise = createExercise(element, core, { answers: INTERVAL_ANSWERS }, { onInput, onCheck });
  const kindWords = element.querySelector('[data-part="practice-kind"]');
  const seedWords = element.querySelector('[data-part="seed-words"]');
  const link = element.querySelector('[data-part="seed-link"]');
  let current = null;

  const showWords = () => {
    kindWords.textContent = t(KIND_WORDS[current.kind]);
    seedWords.textContent = t('lessonMsg.practice.seed', { seed: current.seed });
  };
  function show(next) {
    current = practiceCase(next);
    showWords();
    link.href = seedLink(current.seed);
    element.dataset.seed = String(current.seed);
    exercise.setCase(current.params);
  }

  element.querySelector('[data-action="new-numbers"]').addEventListener('click', () => {
    show(freshSeed());
    onNewNumbers(current.seed);
  });
  show(seed ?? freshSeed());

  return {
    seed: () => current.seed,
    restore: (record) => exercise.restore(record),
    translate() {
      showWords();
      exercise.translate();
    },
    newNumbers(next) {
      show(next ?? freshSeed());
      return current.seed;
    },
  };
}
