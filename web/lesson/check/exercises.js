// The lesson's two exercises: their numbers (the lesson's default box with
// its changes, as the lab's presets are written) and what each asks. The
// answers are never here: the core gives them when an answer is checked.
import { INITIAL_STATE, PARAMETER_KEYS, pick } from '../../lab/state/quantities.js';

const DEFAULT_CASE = pick(INITIAL_STATE, PARAMETER_KEYS);

export const INTERVAL_ANSWERS = ['torque', 'aMin', 'aMax', 'worstError'];

export const EXERCISES = {
  // Inertia uncertainty only (B = B̂, d = 0), a negative request at negative speed.
  1: { params: { ...DEFAULT_CASE, rB: 0, dMax: 0, v: -2, aDes: -1 }, answers: INTERVAL_ANSWERS },
  // The default box, a zero request at negative speed; and a question on probability.
  2: { params: { ...DEFAULT_CASE, v: -2, aDes: 0 }, answers: ['torque', 'aMin', 'aMax'], choice: 'probability' },
};

// Exercise 2's question: can the interval justify "negative with 50 %
// probability"? The box is a set of allowed models with no distribution on
// it, so no: whatever the symmetry of its ends. The words are message keys.
export const PROBABILITY_QUESTION = {
  right: 'no-distribution',
  explanation: 'lessonMsg.probability.explanation',
  wrong: { symmetric: 'lessonMsg.probability.symmetric', independent: 'lessonMsg.probability.independent' },
};
