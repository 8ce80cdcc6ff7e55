// The lesson page (lesson.html, served or as the single file's second
// mode): reads its link, mounts the one lab the comparisons drive, fills the
// text's numbers for the lab's case, and wires every task to progress and to
// the host's attempt messages. With embed=1 and a step or an exercise, the
// page is that task alone (and the lab it drives), for an iframe.
import { reportHeight } from '../../lab/entry/embed-height.js';
import { mountLab } from '../../lab/entry/mount-lab.js';
import { sharedCore } from '../../lab/state/core.js';
import { CONTROL_NAMES } from '../../lab/state/option-schema.js';
import { INITIAL_STATE, PARAMETER_KEYS, pick } from '../../lab/state/quantities.js';
import { ignoredNote } from '../../lab/state/url.js';
import { showNote } from '../../lab/views/note.js';
import { followTheme } from '../../lab/views/theme.js';
import { INTERIOR, STEP_NAMES } from '../check/comparisons.js';
import { EXERCISES } from '../check/exercises.js';
import { RELATIVE_TOLERANCE } from '../check/tolerance.js';
import { postAttempt } from '../state/attempts.js';
import { embeddedTask, readLessonQuery } from '../state/lesson-query.js';
import { createProgress, storageKeyFor } from '../state/progress.js';
import { createExercise } from '../views/exercise.js';
import { createLiveText } from '../views/live-text.js';
import { createPractice } from '../views/practice.js';
import { createRequestsTable } from '../views/requests-table.js';
import { createSources } from '../views/sources.js';
import { HIDDEN_PARTS, createSteps } from '../views/steps.js';

// Start over puts the lab back at the lesson's case with its interior example.
const LESSON_CASE = { preset: 'default-example', ...INTERIOR };
const CHECKED_TASKS = ['exercise:sources', 'exercise:1', 'exercise:2'];

// Embed mode with a task: the page is that task alone; everything else is
// removed, not hidden, so no other answer or id is in the frame.
// Its heading moves up a level, to follow the page's title.
function keepOnly(main, task) {
  const target = task && main.querySelector(`[${task[0]}="${task[1]}"]`);
  if (!target) return;
  main.replaceChildren(target);
  const heading = target.querySelector('h3');
  const raised = document.createElement('h2');
  for (const { name, value } of heading.attributes) raised.setAttribute(name, value);
  raised.append(...heading.childNodes);
  heading.replaceWith(raised);
}

function summary(progress) {
  const tasks = progress.all();
  const predicted = STEP_NAMES.filter((name) => tasks[`step:${name}`]?.checked).length;
  const solved = CHECKED_TASKS.filter((name) => tasks[name]?.correct).length;
  const practice = tasks['exercise:practice']?.solvedSeeds?.length ?? 0;
  return `Progress: ${predicted} of ${STEP_NAMES.length} comparisons predicted, ${solved} of ${CHECKED_TASKS.length} tasks `
    + `right, ${practice} practice ${practice === 1 ? 'exercise' : 'exercises'} solved.`;
}

/** labPage: the address of the lab's own page, for the links to it. */
export async function startLesson({ labPage }) {
  const { options, notes } = readLessonQuery(location.search);
  const urlNote = document.getElementById('url-note');
  showNote(urlNote, ignoredNote(notes));
  document.documentElement.classList.toggle('is-embed', options.embed);
  // The lesson's styles follow the reader's system (lesson.css), and so do its page and lab.
  followTheme(document.documentElement, 'auto');
  const main = document.getElementById('lesson');
  keepOnly(main, embeddedTask(options));
  if (options.embed) reportHeight();
  document.querySelector('[data-link="lab"]').href = labPage;
  for (const element of document.querySelectorAll('[data-part="tolerance"]')) {
    element.textContent = `${RELATIVE_TOLERANCE * 100} %`;
  }

  let core;
  try {
    core = await sharedCore();
  } catch (error) {
    showNote(urlNote, `The lesson could not start: ${error.message}`);
    throw error;
  }
  const progress = createProgress(storageKeyFor(location));
  const progressLine = document.querySelector('[data-part="progress"]');
  const showProgress = () => { progressLine.textContent = summary(progress); };
  const saveAnswers = (task) => (answers) => progress.update(task, { answers, checked: false });

  // The lab, if a comparison is on the page: hidden from the start, as its
  // sweep holds every comparison's answer. Its home is the explore section,
  // or the one comparison of an embed (it moves into the step's slot).
  const labHome = main.querySelector('[data-lab-home]') ?? main.querySelector('[data-step]');
  const labElement = labHome && Object.assign(document.createElement('div'), { className: 'lesson-lab' });
  let lab = null;
  if (labElement) {
    labHome.append(labElement);
    lab = await mountLab(labElement, {
      id: 'lab', embed: true, theme: 'auto', hide: HIDDEN_PARTS, controls: CONTROL_NAMES.filter((name) => name !== 'actions'), linkBase: labPage,
    });
    // The lesson's lab, for tests and the console, as on the lab's page.
    window.accelLab = lab;
  }

  // The text follows the lab's case, except while a comparison waits for a prediction.
  const liveText = createLiveText(main, core);
  const requestsTable = main.querySelector('[data-part="requests"]');
  const requests = requestsTable && createRequestsTable(requestsTable, core);
  const predicted = (name) => progress.task(`step:${name}`).checked;
  let textCase = pick(INITIAL_STATE, PARAMETER_KEYS);
  const renderText = () => {
    liveText.render(textCase);
    requests?.render(textCase, predicted);
  };
  const lessonCaseButton = main.querySelector('[data-action="lesson-case"]');

  const steps = lab && createSteps(main, {
    core,
    lab,
    labElement,
    onPending(name) {
      if (lessonCaseButton) lessonCaseButton.disabled = Boolean(name);
      if (name) return;
      textCase = pick(lab.getState(), PARAMETER_KEYS);
      renderText();
    },
    onInput: (name, answers) => saveAnswers(`step:${name}`)(answers),
    onCheck(name, result, answers) {
      progress.update(`step:${name}`, { answers, checked: true, correct: result.correct });
      renderText();
      showProgress();
      postAttempt({ step: name, correct: result.correct, answers });
    },
  });
  lab?.on('change', (state) => {
    if (steps.pending()) return;
    textCase = pick(state, PARAMETER_KEYS);
    renderText();
  });
  lessonCaseButton?.addEventListener('click', () => lab?.setState(LESSON_CASE));

  const checked = (task, extra = () => ({})) => (result, answers) => {
    progress.update(`exercise:${task}`, { answers, checked: true, correct: result.correct, ...extra(result) });
    showProgress();
    postAttempt({ exercise: task, correct: result.correct, answers, ...(task === 'practice' ? { seed: practice.seed() } : {}) });
  };
  const sourcesElement = main.querySelector('[data-exercise="sources"]');
  const sources = sourcesElement && createSources(sourcesElement, { onInput: saveAnswers('exercise:sources'), onCheck: checked('sources') });
  const exercises = Object.entries(EXERCISES).flatMap(([name, exercise]) => {
    const element = main.querySelector(`[data-exercise="${name}"]`);
    if (!element) return [];
    const view = createExercise(element, core, exercise, { onInput: saveAnswers(`exercise:${name}`), onCheck: checked(name) });
    view.setCase(exercise.params);
    return [[name, view]];
  });

  // Practice: the link's seed, else the one last worked on. Each seed solved counts once.
  const practiceElement = main.querySelector('[data-exercise="practice"]');
  const practice = practiceElement && createPractice(practiceElement, core, {
    seed: options.seed ?? progress.task('exercise:practice').seed,
    onNewNumbers: (seed) => progress.update('exercise:practice', { seed, answers: {}, checked: false, correct: false }),
    onInput: (answers) => progress.update('exercise:practice', { seed: practice.seed(), answers, checked: false }),
    onCheck: checked('practice', (result) => {
      const solved = new Set(progress.task('exercise:practice').solvedSeeds);
      if (result.correct) solved.add(practice.seed());
      return { seed: practice.seed(), solvedSeeds: [...solved] };
    }),
  });

  function restoreAll() {
    for (const name of STEP_NAMES) steps?.restore(name, progress.task(`step:${name}`));
    sources?.restore(progress.task('exercise:sources'));
    for (const [name, view] of exercises) view.restore(progress.task(`exercise:${name}`));
    const record = progress.task('exercise:practice');
    if (practice && record.seed === practice.seed()) practice.restore(record);
    else if (practice) progress.update('exercise:practice', { seed: practice.seed(), answers: {}, checked: false, correct: false });
  }
  restoreAll();
  renderText();
  showProgress();

  document.querySelector('[data-action="start-over"]').addEventListener('click', () => {
    progress.clear();
    steps?.reset(labHome, LESSON_CASE);
    practice?.newNumbers();
    restoreAll();
    renderText();
    showProgress();
  });

  if (options.step && steps) steps.setUp(options.step);
  const target = options.step ? main.querySelector(`[data-step="${options.step}"]`)
    : options.exercise && main.querySelector(`[data-exercise="${options.exercise}"]`);
  if (target && !options.embed) target.scrollIntoView();
  document.body.dataset.ready = 'true';
}
