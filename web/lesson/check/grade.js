// Checks one exercise's typed answers against the core: each text parsed
// (answer-parser.js), each number compared with the core's value
// (tolerance.js), each wrong one explained (mistakes.js). DOM-free, so the
// page and the Node tests grade alike.
import { parseAnswer } from './answer-parser.js';
import { exerciseTruth, recogniseMistakes } from './mistakes.js';
import { isClose } from './tolerance.js';

/**
 * texts: { key: typed text } for keys, the answers asked. Returns
 *   errors:   { key: sentence } for texts that are not an answer (then
 *             nothing is graded: the student fixes the text first),
 *   values:   { key: number } the parsed answers,
 *   right:    { key: boolean },
 *   correct:  every answer right,
 *   findings: what is wrong and why (mistakes.js), empty when correct,
 *   truth:    the core's values and its bounds.
 * t and lang: the sentences' words and the decimal mark read (English by default).
 */
export function gradeAnswers(core, params, keys, texts, t = undefined, lang = 'en') {
  const parsed = Object.fromEntries(keys.map((key) => [key, parseAnswer(texts[key] ?? '', t, lang)]));
  const errors = Object.fromEntries(keys.filter((key) => 'error' in parsed[key]).map((key) => [key, parsed[key].error]));
  if (Object.keys(errors).length > 0) return { errors, correct: false };

  const values = Object.fromEntries(keys.map((key) => [key, parsed[key].value]));
  const truth = exerciseTruth(core, params);
  const right = Object.fromEntries(keys.map((key) => [key, isClose(values[key], truth[key])]));
  const wrong = keys.filter((key) => !right[key]);
  return {
    errors,
    values,
    right,
    correct: wrong.length === 0,
    findings: recogniseMistakes(core, params, values, truth, wrong, t),
    truth,
  };
}
