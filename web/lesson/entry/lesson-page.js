// The lesson page (lesson.html, served or as the single file's second
// mode): reads its link, mounts the one lab the comparisons drive, fills the
// text's numbers for the lab's case, and wires every task to progress and to
// the host's attempt messages. With embed=1 and a step or an exercise, the
// page is that task alone (and the lab it drives), for an iframe. Its words
// are in the link's language (lang=), switched at run time by its menu or
// the lab's, the progress and the answers kept.
import { reportHeight } from '../../lab/entry/embed-height.js';
import { mountLab } from '../../lab/entry/mount-lab.js';
import { sharedCore } from '../../lab/state/core.js';
import { CONTROL_NAMES } from '../../lab/state/option-schema.js';
import { INITIAL_STATE, PARAMETER_KEYS, pick } from '../../lab/state/quantities.js';
import { ignoredNote } from '../../lab/state/url.js';
import { LANGUAGES } from '../../lab/state/i18n.js';
import { localNumbers } from '../../lab/state/decimal-comma.js';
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
import { lessonLanguage, lessonWords as t, onLessonLanguage, setLessonLanguage } from '../state/language.js';
import { translateLesson } from '../views/lesson-text.js';
import { createHandout } from '../views/handout.js';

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
  const count = tasks['exercise:practice']?.solvedSeeds?.length ?? 0;
  const practice = t(count === 1 ? 'lessonMsg.practiceSolvedOne' : 'lessonMsg.practiceSolved', { count });
  return t('lessonMsg.progress', { predicted, steps: STEP_NAMES.length, solved, tasks: CHECKED_TASKS.length, practice });
}

// The header's language menu, each language named in itself.
function languageMenu(onChoose) {
  const menu = document.querySelector('[data-part="language"]');
  for (const [code, { name }] of Object.entries(LANGUAGES)) {
    menu.append(Object.assign(document.createElement('option'), { value: code, lang: code, textContent: name }));
  }
  menu.addEventListener('change', () => onChoose(menu.value));
  return menu;
}

// The address keeps the language, as the lab's does, without a history entry.
function keepLanguageInAddress(lang) {
  const url = new URL(location.href);
  if (lang === 'en') url.searchParams.delete('lang');
  else url.searchParams.set('lang', lang);
  if (url.href !== location.href) history.replaceState(history.state, '', url);
}

/** labPage: the address of the lab's own page, for the links to it. */
export async function startLesson({ labPage }) {
  const { options, notes } = readLessonQuery(location.search);
  setLessonLanguage(options.lang);
  translateLesson(document, lessonLanguage(), t);
  // The handout's layout: for printing, before any chart repaints for paper,
  // and on screen with print=1.
  const root = document.documentElement;
  root.classList.toggle('is-handout', options.print);
  addEventListener('beforeprint', () => root.classList.add('is-handout'));
  addEventListener('afterprint', () => root.classList.toggle('is-handout', options.print));
  const urlNote = document.getElementById('url-note');
  showNote(urlNote, ignoredNote(notes));
  document.documentElement.classList.toggle('is-embed', options.embed);
  // The lesson's styles follow the reader's system (lesson.css), and so do its page and lab.
  followTheme(document.documentElement, 'auto');
  const main = document.getElementById('lesson');
  keepOnly(main, embeddedTask(options));
  if (options.embed) reportHeight();
  document.querySelector('[data-link="lab"]').href = labPage;
  const showTolerance = () => {
    for (const element of document.querySelectorAll('[data-part="tolerance"]')) {
      element.textContent = localNumbers(`${RELATIVE_TOLERANCE * 100} %`, lessonLanguage());
    }
  };
  showTolerance();

  let core;
  try {
    core = await sharedCore();
  } catch (error) {
    showNote(urlNote, t('lessonMsg.couldNotStart', { message: error.message }));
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
      id: 'lab', embed: true, theme: 'auto', lang: lessonLanguage(), hide: HIDDEN_PARTS, controls: CONTROL_NAMES.filter((name) => name !== 'actions'), linkBase: labPage,
    });
    // The lesson's lab, for tests and the console, as on the lab's page.
    window.accelLab = lab;
  }

  // With events=1 an attempt is an accel-lab:event too, with the lab's state.
  const attemptEvents = () => ({ events: options.events, state: lab?.getState() ?? null });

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
      postAttempt({ step: name, correct: result.correct, answers }, attemptEvents());
    },
  });
  lab?.on('change', (state) => {
    setLessonLanguage(state.lang);
    if (steps.pending()) return;
    textCase = pick(state, PARAMETER_KEYS);
    renderText();
  });
  lessonCaseButton?.addEventListener('click', () => lab?.setState(LESSON_CASE));

  const checked = (task, extra = () => ({})) => (result, answers) => {
    progress.update(`exercise:${task}`, { answers, checked: true, correct: result.correct, ...extra(result) });
    showProgress();
    postAttempt({ exercise: task, correct: result.correct, answers, ...(task === 'practice' ? { seed: practice.seed() } : {}) },
      attemptEvents());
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

  // Another language: every word written again, the answers, the progress
  // and the lab's state kept; the lab follows the menu, the menu the lab.
  const menu = languageMenu(setLessonLanguage);
  menu.value = lessonLanguage();
  onLessonLanguage((lang) => {
    translateLesson(document, lang, t);
    menu.value = lang;
    showTolerance();
    steps?.translate();
    sources?.translate();
    for (const [, view] of exercises) view.translate();
    practice?.translate();
    renderText();
    showProgress();
    showNote(urlNote, ignoredNote(notes));
    if (lab && lab.getState().lang !== lang) lab.setState({ lang });
    keepLanguageInAddress(lang);
  });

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

  // The handout (not for an embedded task): its own lab on the text's case,
  // the questions copied anew before each print and in each language.
  if (options.embed) return;
  const handout = await createHandout(main, { lang: lessonLanguage(), labPage, hidden: HIDDEN_PARTS });
  const caseWords = main.querySelector('[data-part="case-words"]');
  const renderHandout = () => handout.render({ ...textCase, lang: lessonLanguage() }, caseWords);
  renderHandout();
  handout.show(options.print);
  addEventListener('beforeprint', () => {
    renderHandout();
    handout.show(true);
  });
  addEventListener('afterprint', () => handout.show(options.print));
  onLessonLanguage(renderHandout);
  document.body.dataset.handout = 'ready';
}
