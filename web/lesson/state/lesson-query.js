// The lesson's link: which task to open and how. Like the lab's links it
// never fails: what it cannot use is left out with a note.
//   step=NAME      a comparison (negative-acceleration, ..., outside-box): set up and scrolled to
//   exercise=NAME  sources, 1, 2 or practice: scrolled to
//   embed=1        only that task (and the lab it drives), for an iframe
//   practice=1     open the practice exercise, with seed=N its numbers
//   page=lesson    the single file's lesson mode (accel-lab.html?page=lesson)
//   lang=CODE      the lesson's language (en, es, de), as the lab's lang=
//   events=1       in a frame, each attempt also posted as an accel-lab:event
//   print=1        the handout, as printing lays it out, on screen
import { LANGUAGE_CODES } from '../../lab/state/i18n.js';
import { quoted } from '../../lab/state/url.js';
import { STEP_NAMES } from '../check/comparisons.js';
import { MAX_SEED, readSeed } from '../check/practice.js';

export const EXERCISE_NAMES = ['sources', '1', '2', 'practice'];
const SWITCHES = ['embed', 'practice', 'events', 'print'];
const BOOLEANS = new Map([['1', true], ['true', true], ['0', false], ['false', false]]);
// What each key takes, for the note on a value it cannot use.
const RULES = {
  step: `a comparison (${STEP_NAMES.join(', ')})`,
  exercise: `an exercise (${EXERCISE_NAMES.join(', ')})`,
  seed: `a whole number from 0 to ${MAX_SEED}`,
  embed: '0 or 1',
  practice: '0 or 1',
  events: '0 or 1',
  print: '0 or 1',
  page: 'lesson',
  lang: `a language (${LANGUAGE_CODES.join(', ')})`,
};

export function readLessonQuery(search) {
  const options = { embed: false, practice: false, events: false, print: false, lang: 'en' };
  const notes = [];
  for (const [key, text] of new URLSearchParams(search)) {
    if (key === 'step' && STEP_NAMES.includes(text)) options.step = text;
    else if (key === 'exercise' && EXERCISE_NAMES.includes(text)) options.exercise = text;
    else if (key === 'seed' && readSeed(text) !== undefined) options.seed = readSeed(text);
    else if (SWITCHES.includes(key) && BOOLEANS.has(text)) options[key] = BOOLEANS.get(text);
    else if (key === 'page' && text === 'lesson') continue;
    else if (key === 'lang' && LANGUAGE_CODES.includes(text)) options.lang = text;
    else if (Object.hasOwn(RULES, key)) notes.push(`${key}=${quoted(text)} is not ${RULES[key]}`);
    else notes.push(`unknown parameter ${quoted(key)}`);
  }
  if (options.step && options.exercise) {
    notes.push('step and exercise are both given; the step is used');
    delete options.exercise;
  }
  if (options.practice || options.seed !== undefined) options.exercise ??= options.step ? undefined : 'practice';
  return { options, notes };
}

// The task a link opens alone in embed mode, as [attribute, value], or null.
export function embeddedTask({ embed, step, exercise }) {
  if (!embed) return null;
  if (step) return ['data-step', step];
  return exercise ? ['data-exercise', exercise] : null;
}
