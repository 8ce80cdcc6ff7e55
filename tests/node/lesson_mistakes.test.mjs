// The lesson's answer checking against the core: the exercises' numbers are
// the fixture's, right answers (decimals, fractions, expressions) pass, and
// each recognised mistake is named for the answers it explains, with the
// numbers the core gives for that mistake. Practice seeds reproduce.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from '../../web/api/index.mjs';
import { EXERCISES } from '../../web/lesson/check/exercises.js';
import { gradeAnswers } from '../../web/lesson/check/grade.js';
import { MAX_SEED, practiceCase, readSeed } from '../../web/lesson/check/practice.js';
import { fixtures, sixDecimals } from './fixtures.mjs';

const core = await loadCore();
const fixtureCase = (prefix) => fixtures.cases.find((c) => c.name.startsWith(prefix));
const one = EXERCISES[1];
const two = EXERCISES[2];
const grade = (exercise, texts) => gradeAnswers(core, exercise.params, exercise.answers, texts);
// The findings as [kind, keys], and their text, for one check.
const kinds = (result) => result.findings.map((f) => [f.kind, f.keys]);
const texts = (result) => result.findings.map((f) => f.text).join(' ');

test('the exercises are the fixture\'s cases, and the core\'s answers are the lesson\'s', () => {
  assert.deepEqual(one.params, fixtureCase('exercise 1').params);
  assert.deepEqual(two.params, fixtureCase('exercise 2').params);
  for (const [exercise, prefix] of [[one, 'exercise 1'], [two, 'exercise 2']]) {
    const { truth } = grade(exercise, { torque: '0', aMin: '0', aMax: '0', worstError: '0' });
    const { expect } = fixtureCase(prefix);
    assert.equal(sixDecimals(truth.torque), expect.torque);
    assert.deepEqual([truth.aMin, truth.aMax].map(sixDecimals), expect.acceleration);
    assert.equal(sixDecimals(truth.worstError), expect.worstError);
  }
});

test('right answers as decimals, fractions and expressions', () => {
  for (const answers of [
    { torque: '-1.4', aMin: '-1.25', aMax: '-0.8333', worstError: '0.25' },
    { torque: '-1 + 0.2*(-2)', aMin: '-1/0.8', aMax: '-5/6', worstError: '1/4' },
    { torque: '−1.4', aMin: '(-1.4 + 0.4)/0.8', aMax: '-1/1.2', worstError: '-1 - (-1.25)' },
  ]) {
    const result = grade(one, answers);
    assert.equal(result.correct, true, JSON.stringify(answers));
    assert.deepEqual(result.findings, []);
  }
  const result = grade(two, { torque: '0.2*(-2)', aMin: '-0.4/0.8', aMax: '0.5' });
  assert.equal(result.correct, true);
});

test('bad text: a sentence per answer and nothing graded', () => {
  const result = grade(one, { torque: 'abc', aMin: '1/0', aMax: '', worstError: '0.25' });
  assert.equal(result.correct, false);
  assert.deepEqual(result.errors, {
    torque: 'Only numbers and + − * / ( ) are allowed; “a” is not.',
    aMin: 'Division by zero.',
    aMax: 'Enter a number.',
  });
  assert.equal(result.findings, undefined);
});

test('ends swapped', () => {
  const result = grade(two, { torque: '-0.4', aMin: '0.5', aMax: '-0.5' });
  assert.deepEqual(kinds(result), [['ends-swapped', ['aMin', 'aMax']]]);
  assert.match(texts(result), /swapped/);
});

test('the other inertia end for a negative numerator', () => {
  // Exercise 1: N = −1, so N_min/J_max = −0.833333 is the upper end, N_max/J_min = −1.25 the lower.
  let result = grade(one, { torque: '-1.4', aMin: '-1/1.2', aMax: '-1/1.2', worstError: '0.25' });
  assert.deepEqual(kinds(result), [['other-inertia-end', ['aMin']]]);
  assert.match(texts(result), /a_min = −0\.833333 is N_min\/J_max\. N_min = −1 is negative/);
  result = grade(one, { torque: '-1.4', aMin: '-1/1.2', aMax: '-1/0.8', worstError: '0.25' });
  assert.deepEqual(kinds(result), [['other-inertia-end', ['aMin']], ['other-inertia-end', ['aMax']]]);
  assert.match(texts(result), /a_max = −1\.25 is N_max\/J_min\. N_max = −1 is negative/);
  // Exercise 2: N_min = −0.4 < 0, N_max = 0.4 > 0: only the lower end can be this mistake.
  result = grade(two, { torque: '-0.4', aMin: '-0.4/1.2', aMax: '0.4/0.8' });
  assert.deepEqual(kinds(result), [['other-inertia-end', ['aMin']]]);
  result = grade(two, { torque: '-0.4', aMin: '-0.5', aMax: '0.4/1.2' });
  assert.deepEqual(kinds(result), [['off', ['aMax']]]);
});

test('damping compensation forgotten: τ = Ĵ a_des, and the range that follows from it', () => {
  // Exercise 1: τ = −1; then N = −1 − 0.2(−2) = −0.6 and a ∈ [−0.75, −0.5].
  let result = grade(one, { torque: '-1', aMin: '-0.6/0.8', aMax: '-0.6/1.2', worstError: '0.5' });
  assert.deepEqual(kinds(result).slice(0, 2), [['damping-forgotten', ['torque']], ['damping-forgotten', ['aMin', 'aMax']]]);
  assert.match(texts(result), /τ = −1 is Ĵ a_des alone\. .*τ = Ĵ a_des \+ B̂ v, and B̂ v is not zero at v = −2\./);
  assert.match(texts(result), /range for τ = Ĵ a_des = −1, without B̂ v/);
  // Exercise 2: τ = 0; N = 2B + d ∈ [0, 0.8], a ∈ [0, 1].
  result = grade(two, { torque: '0', aMin: '0', aMax: '0.8/0.8' });
  assert.deepEqual(kinds(result), [['damping-forgotten', ['torque']], ['damping-forgotten', ['aMin', 'aMax']]]);
});

test('the sign of v dropped, in τ, in −B v or in both', () => {
  // Exercise 1 at v = +2: τ = −0.6; with the right numerator, N = −0.6 + 0.4 = −0.2.
  let result = grade(one, { torque: '-0.6', aMin: '-0.2/0.8', aMax: '-0.2/1.2', worstError: '0.75' });
  assert.deepEqual(kinds(result).slice(0, 2), [['velocity-sign', ['torque']], ['velocity-sign', ['aMin', 'aMax']]]);
  assert.match(texts(result), /τ = −0\.6 is what v = 2 would give\. Here v = −2, so B̂ v is negative\./);
  // Exercise 2 with v = +2 throughout: τ = 0.4, N = 0.4 − 2B + d ∈ [−0.4, 0.4]: the same range, so only τ is wrong.
  result = grade(two, { torque: '0.4', aMin: '-0.5', aMax: '0.5' });
  assert.deepEqual(kinds(result), [['velocity-sign', ['torque']]]);
  // Exercise 2, the sign dropped in −B v only: N = −0.4 − 2B + d ∈ [−1.2, −0.4].
  result = grade(two, { torque: '-0.4', aMin: '-1.2/0.8', aMax: '-0.4/1.2' });
  assert.deepEqual(kinds(result), [['velocity-sign', ['aMin', 'aMax']]]);
});

test('a symmetric range assumed: a mirrored end, the half-width as the worst error', () => {
  // Exercise 1: a_min = −1.25 mirrored about −1 gives a_max = −0.75.
  let result = grade(one, { torque: '-1.4', aMin: '-1.25', aMax: '-0.75', worstError: '0.25' });
  assert.deepEqual(kinds(result), [['symmetric-range', ['aMax']]]);
  assert.match(texts(result), /a_max = −0\.75 mirrors a_min about a_des = −1/);
  result = grade(one, { torque: '-1.4', aMin: '-1 - (-0.8333 + 1)', aMax: '-5/6', worstError: '0.25' });
  assert.deepEqual(kinds(result), [['symmetric-range', ['aMin']]]);
  // Half the width, (−5/6 + 5/4)/2 = 5/24.
  result = grade(one, { torque: '-1.4', aMin: '-1.25', aMax: '-5/6', worstError: '5/24' });
  assert.deepEqual(kinds(result), [['symmetric-range', ['worstError']]]);
  assert.match(texts(result), /half the width/);
});

test('the worst error from the nearer end or from a wrong range; otherwise how far off', () => {
  let result = grade(one, { torque: '-1.4', aMin: '-1.25', aMax: '-5/6', worstError: '1/6' });
  assert.deepEqual(kinds(result), [['nearer-end', ['worstError']]]);
  result = grade(one, { torque: '-1.4', aMin: '-1.5', aMax: '-5/6', worstError: '0.5' });
  assert.deepEqual(kinds(result), [['follows-from-range', ['worstError']], ['off', ['aMin']]]);
  result = grade(one, { torque: '-1.3', aMin: '-1.25', aMax: '-5/6', worstError: '0.25' });
  assert.deepEqual(kinds(result), [['off', ['torque']]]);
  assert.equal(result.findings[0].text, 'τ is too high by 0.1 (7.1 %).');
  result = grade(two, { torque: '-0.4', aMin: '-0.6', aMax: '0.5' });
  assert.equal(result.findings[0].text, 'a_min is too low by 0.1 (20.0 %).');
});

test('practice: a seed gives the same hand-workable numbers, every kind, a valid box', () => {
  // Pinned: docs/lesson.md restates the generator, and old links must keep their numbers.
  assert.deepEqual(practiceCase(42), {
    seed: 42, kind: 'zero command', params: { jHat: 1.5, bHat: 0.4, rJ: 0.5, rB: 0.05, dMax: 0.3, v: -2, aDes: 0 },
  });
  assert.deepEqual(practiceCase(12345), practiceCase(12345));
  assert.notDeepEqual(practiceCase(1).params, practiceCase(2).params);
  const seen = new Set();
  for (let seed = 0; seed < 300; seed += 1) {
    const { kind, params } = practiceCase(seed);
    seen.add(kind);
    const bounds = core.bounds(params);
    assert.ok(bounds.box.inertia[0] > 0 && bounds.box.damping[0] >= 0, `seed ${seed}`);
    // Every input a short decimal.
    for (const value of Object.values(params)) assert.match(String(value), /^-?\d+(\.\d{1,2})?$/, `seed ${seed}`);
    if (kind === 'inertia only') assert.deepEqual([params.rB, params.dMax], [0, 0]);
    if (kind === 'zero command') assert.equal(params.aDes, 0);
  }
  assert.deepEqual([...seen].sort(), ['inertia only', 'whole box', 'zero command']);
  assert.deepEqual([practiceCase(MAX_SEED).seed, readSeed('42'), readSeed(String(MAX_SEED))], [MAX_SEED, 42, MAX_SEED]);
  for (const bad of ['', '-1', '1.5', '0x10', '4294967296', '12345678901', ' 1']) assert.equal(readSeed(bad), undefined, bad);
  assert.throws(() => practiceCase(-1), /seed must be an integer from 0 to 4294967295, got -1/);
});
