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
// it, so no: whatever the symmetry of its ends.
export const PROBABILITY_QUESTION = {
  right: 'no-distribution',
  explanation: 'The box only says which J, B and d are allowed. It gives no distribution over them, so it cannot say '
    + 'how often a is negative: symmetric ends are a fact about the extremes, not about probabilities. A probability '
    + 'would need a probability model of J, B and d, which this lesson does not have.',
  wrong: {
    symmetric: 'Symmetric ends say how far a can go each way, not how often it goes there.',
    independent: 'Independence is a statement about probabilities, and the box has none; it allows every combination '
      + 'without saying how likely any is.',
  },
};
