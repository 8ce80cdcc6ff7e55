// The lesson's answer parser: decimals, fractions and + - * / ( ) expressions
// give their value; anything else gives a sentence saying what is wrong, and
// nothing typed can run as code.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { MAX_ANSWER_LENGTH, parseAnswer } from '../../web/lesson/check/answer-parser.js';
import { isClose } from '../../web/lesson/check/tolerance.js';

test('decimals, fractions and expressions', () => {
  const cases = [
    ['-0.8333', -0.8333], ['  1.25 ', 1.25], ['.5', 0.5], ['3.', 3], ['+2', 2], ['0', 0], ['-0', 0],
    ['-5/6', -5 / 6], ['−5/6', -5 / 6], ['-1/0.8', -1.25], ['1/1.2', 1 / 1.2],
    ['-1 + 0.2*(-2)', -1.4], ['-1 + 0.2 × (−2)', -1.4], ['1.2 - 0.3 - 0.2', 1.2 - 0.3 - 0.2],
    ['(1.2 - 0.1 + 0.2) / 0.8', (1.2 - 0.1 + 0.2) / 0.8], ['--1', 1], ['2*-3', -6], ['8/2/2', 2], ['1-2-3', -4],
    ['((((1))))', 1], ['6 ÷ 4', 1.5], ['-(1 - 3)', 2],
  ];
  for (const [text, value] of cases) assert.deepEqual(parseAnswer(text), { value }, text);
});

test('bad text gives a clear sentence, never a number', () => {
  const cases = [
    ['', 'Enter a number.'],
    ['   ', 'Enter a number.'],
    ['abc', 'Only numbers and + − * / ( ) are allowed; “a” is not.'],
    ['1e-3', 'Only numbers and + − * / ( ) are allowed; “e” is not.'],
    ['2^2', 'Only numbers and + − * / ( ) are allowed; “^” is not.'],
    ['Math.PI', 'Only numbers and + − * / ( ) are allowed; “M” is not.'],
    ['alert(1)', 'Only numbers and + − * / ( ) are allowed; “a” is not.'],
    ['1/0', 'Division by zero.'],
    ['1/(2-2)', 'Division by zero.'],
    ['0,5', 'Write decimals with a point: “0,5” is not a number here.'],
    ['1..2', '“1..2” is not a number.'],
    ['1 2', 'An operator is missing before “2”.'],
    ['1+', 'The answer ends after “+”: a number is missing.'],
    ['(1', 'A “(” is not closed.'],
    ['1)', 'A “)” has no “(” before it.'],
    ['()', 'A number is missing before “)”.'],
    ['*2', 'A number is missing before “*”.'],
    ['😀', 'Only numbers and + − * / ( ) are allowed; “😀” is not.'],
    ['9'.repeat(400), `The answer is too long (at most ${MAX_ANSWER_LENGTH} characters).`],
    [`${'('.repeat(21)}1${')'.repeat(21)}`, 'Parentheses nest more than 20 deep.'],
  ];
  for (const [text, error] of cases) assert.deepEqual(parseAnswer(text), { error }, text);
  assert.deepEqual(parseAnswer(undefined), { error: 'Enter a number.' });
});

test('within the length limit every value is finite', () => {
  for (const text of [`${'9'.repeat(50)}*${'9'.repeat(49)}`, `1/0.${'0'.repeat(95)}1`, `-1/0.${'0'.repeat(94)}1`]) {
    assert.equal(text.length, MAX_ANSWER_LENGTH);
    assert.ok(Number.isFinite(parseAnswer(text).value), text);
  }
});

test('the tolerance: 5e-4 relative, 1e-6 absolute near zero', () => {
  assert.ok(isClose(-0.8333, -5 / 6));
  assert.ok(isClose(-0.833, -5 / 6));
  assert.ok(!isClose(-0.8329, -5 / 6));
  assert.ok(isClose(1.6258, 1.625));
  assert.ok(!isClose(1.6259, 1.625));
  assert.ok(isClose(1e-7, 0));
  assert.ok(isClose(-1e-6, 0));
  assert.ok(!isClose(2e-6, 0));
});
