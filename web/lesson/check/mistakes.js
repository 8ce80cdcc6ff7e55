// Which mistake a wrong answer most likely comes from. Each recogniser asks
// the core what the answer would be had the student made that mistake (the
// torque without B̂ v, the box at −v, the other inertia end's quotient ...)
// and compares: nothing here is a canned answer, so the same recognisers
// work for the exercises and for any practice numbers. An answer is
// explained by the first recogniser that matches it; a wrong answer none
// explains gets how far off it is. t words the findings (English by default).
import { translator } from '../../lab/state/i18n.js';
import { shortText as s } from './number-text.js';
import { isClose } from './tolerance.js';

// The answers an exercise can ask for, as the lesson writes them.
export const ANSWER_SYMBOLS = { torque: 'τ', aMin: 'a_min', aMax: 'a_max', worstError: 'the worst error' };
// ... in t's words: only the worst error has a name rather than a symbol.
export const answerSymbol = (key, t) => (key === 'worstError' ? t('lessonMsg.worstError') : ANSWER_SYMBOLS[key]);
const ENGLISH = translator('en');

const BOX_KEYS = ['jHat', 'bHat', 'rJ', 'rB', 'dMax'];
const box = (params) => Object.fromEntries(BOX_KEYS.map((key) => [key, params[key]]));

// The answers the core gives for params: what the student is asked for.
export function exerciseTruth(core, params) {
  const bounds = core.bounds(params);
  const [aMin, aMax] = bounds.acceleration;
  return { torque: bounds.torque, aMin, aMax, worstError: bounds.worstError, bounds };
}

// The acceleration range for the box at speed v under an applied torque.
const rangeFor = (core, params, v, torque) => core.bounds({ ...box(params), v, torque }).acceleration;

// A mistaken value counts only where it differs from the right one;
// otherwise that "mistake" gives the right answer and is no mistake here.
const differs = (mistaken, right) => !isClose(mistaken, right);
const gave = (answers, key, value) => answers[key] !== undefined && isClose(answers[key], value);
const gaveRange = (answers, [lo, hi]) => gave(answers, 'aMin', lo) && gave(answers, 'aMax', hi);
const rangeDiffers = (range, truth) => differs(range[0], truth.aMin) || differs(range[1], truth.aMax);

// τ = Ĵ a_des without + B̂ v. The core's torque at v = 0 is exactly Ĵ a_des.
function dampingForgotten(core, params, answers, truth, t) {
  const findings = [];
  const torque = core.bounds({ ...params, v: 0 }).torque;
  if (!differs(torque, truth.torque)) return findings;
  if (gave(answers, 'torque', torque)) {
    findings.push({
      kind: 'damping-forgotten',
      keys: ['torque'],
      text: t('lessonMsg.dampingForgotten.torque', { torque: s(answers.torque), v: s(params.v) }),
    });
  }
  const range = rangeFor(core, params, params.v, torque);
  if (rangeDiffers(range, truth) && gaveRange(answers, range)) {
    findings.push({
      kind: 'damping-forgotten',
      keys: ['aMin', 'aMax'],
      text: t('lessonMsg.dampingForgotten.range', { torque: s(torque) }),
    });
  }
  return findings;
}

// v taken as |v| (or its sign flipped) in τ, in −B v, or in both.
function velocitySignDropped(core, params, answers, truth, t) {
  const findings = [];
  const { v } = params;
  if (v === 0) return findings;
  const flipped = core.bounds({ ...params, v: -v });
  if (differs(flipped.torque, truth.torque) && gave(answers, 'torque', flipped.torque)) {
    findings.push({
      kind: 'velocity-sign',
      keys: ['torque'],
      text: t(v < 0 ? 'lessonMsg.velocitySign.torqueNegative' : 'lessonMsg.velocitySign.torquePositive', { torque: s(answers.torque), flipped: s(-v), v: s(v) }),
    });
  }
  const ranges = [
    flipped.acceleration,
    rangeFor(core, params, v, flipped.torque),
    rangeFor(core, params, -v, truth.torque),
  ];
  if (ranges.some((range) => rangeDiffers(range, truth) && gaveRange(answers, range))) {
    findings.push({
      kind: 'velocity-sign',
      keys: ['aMin', 'aMax'],
      text: t('lessonMsg.velocitySign.range', { flipped: s(-v), v: s(v) }),
    });
  }
  return findings;
}

// The rule "N_min/J_max, N_max/J_min", right for nonnegative numerators,
// applied to a negative one.
const SHORTCUT = [
  { key: 'aMin', numerator: 'min', inertia: 'max', why: 'lessonMsg.otherEnd.min' },
  { key: 'aMax', numerator: 'max', inertia: 'min', why: 'lessonMsg.otherEnd.max' },
];

function otherInertiaEnd(core, params, answers, truth, t) {
  const { numerator, candidates } = truth.bounds;
  return SHORTCUT.flatMap(({ key, numerator: end, inertia, why }) => {
    const quotient = candidates.find((c) => c.numerator === end && c.inertia === inertia).acceleration;
    const n = numerator[end === 'min' ? 0 : 1];
    if (!(n < 0 && differs(quotient, truth[key]) && gave(answers, key, quotient))) return [];
    return [{
      kind: 'other-inertia-end',
      keys: [key],
      text: t('lessonMsg.otherEnd', { symbol: ANSWER_SYMBOLS[key], answer: s(answers[key]), end, inertia, n: s(n), why: t(why) }),
    }];
  });
}

function endsSwapped(core, params, answers, truth, t) {
  if (!differs(truth.aMin, truth.aMax) || !gaveRange(answers, [truth.aMax, truth.aMin])) return [];
  return [{
    kind: 'ends-swapped',
    keys: ['aMin', 'aMax'],
    text: t('lessonMsg.endsSwapped'),
  }];
}

// A range taken to be centred on a_des: one end mirrored from the other, or
// the worst error taken as half the width.
function symmetricAssumed(core, params, answers, truth, t) {
  const { aDes } = params;
  const findings = [];
  const mirrored = { aMin: 2 * aDes - truth.aMax, aMax: 2 * aDes - truth.aMin };
  for (const [key, other] of [['aMin', 'a_max'], ['aMax', 'a_min']]) {
    if (differs(mirrored[key], truth[key]) && gave(answers, key, mirrored[key])) {
      findings.push({
        kind: 'symmetric-range',
        keys: [key],
        text: t('lessonMsg.mirrored', { symbol: ANSWER_SYMBOLS[key], answer: s(answers[key]), other, aDes: s(aDes) }),
      });
    }
  }
  const halfWidth = (truth.aMax - truth.aMin) / 2;
  if (differs(halfWidth, truth.worstError) && gave(answers, 'worstError', halfWidth)) {
    findings.push({
      kind: 'symmetric-range',
      keys: ['worstError'],
      text: t('lessonMsg.halfWidth', { answer: s(answers.worstError) }),
    });
  }
  return findings;
}

// The worst error from the nearer end, or from the student's own range.
function worstErrorSlips(core, params, answers, truth, t) {
  if (answers.worstError === undefined) return [];
  const { aDes } = params;
  const nearer = Math.min(Math.abs(truth.aMin - aDes), Math.abs(truth.aMax - aDes));
  if (differs(nearer, truth.worstError) && gave(answers, 'worstError', nearer)) {
    return [{
      kind: 'nearer-end',
      keys: ['worstError'],
      text: t('lessonMsg.nearerEnd', { answer: s(answers.worstError) }),
    }];
  }
  if (answers.aMin === undefined || answers.aMax === undefined) return [];
  const fromOwnRange = Math.max(Math.abs(answers.aMin - aDes), Math.abs(answers.aMax - aDes));
  if (rangeDiffers([answers.aMin, answers.aMax], truth) && gave(answers, 'worstError', fromOwnRange)) {
    return [{
      kind: 'follows-from-range',
      keys: ['worstError'],
      text: t('lessonMsg.followsFromRange'),
    }];
  }
  return [];
}

const RECOGNISERS = [dampingForgotten, velocitySignDropped, otherInertiaEnd, endsSwapped, symmetricAssumed, worstErrorSlips];

function offBy(key, answer, right, t) {
  const difference = answer - right;
  const percent = right === 0 ? '' : ` (${Math.abs((100 * difference) / right).toFixed(1)} %)`;
  return {
    kind: 'off',
    keys: [key],
    text: t(difference > 0 ? 'lessonMsg.tooHigh' : 'lessonMsg.tooLow', { symbol: key === 'worstError' ? t('lessonMsg.theWorstError') : ANSWER_SYMBOLS[key],
      by: s(Math.abs(difference)), percent }),
  };
}

/**
 * answers: { key: number } for the keys asked; wrong: the keys that are not
 * within tolerance. Returns the findings, in order, each { kind, keys, text };
 * every wrong key is in exactly one.
 */
export function recogniseMistakes(core, params, answers, truth, wrong, t = ENGLISH) {
  const unexplained = new Set(wrong);
  const findings = [];
  for (const recognise of RECOGNISERS) {
    for (const finding of recognise(core, params, answers, truth, t)) {
      // Each wrong answer is explained once, by the first finding that
      // names it; a finding is about the wrong answers it names, and says
      // nothing if it names none left.
      const keys = finding.keys.filter((key) => unexplained.has(key));
      if (keys.length === 0) continue;
      keys.forEach((key) => unexplained.delete(key));
      findings.push({ ...finding, keys });
    }
  }
  for (const key of wrong.filter((k) => unexplained.has(k))) findings.push(offBy(key, answers[key], truth[key], t));
  return findings;
}
