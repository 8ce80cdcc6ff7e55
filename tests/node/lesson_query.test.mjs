// The lesson's link: the task it opens, embed mode, the practice seed, and a
// note for each part it cannot use (never a failure); its language and events=1.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { embeddedTask, readLessonQuery } from '../../web/lesson/state/lesson-query.js';

test('a step, an exercise, embed mode and a practice seed', () => {
  assert.deepEqual(readLessonQuery('?step=negative-acceleration&embed=1'), {
    options: { embed: true, practice: false, events: false, print: false, lang: 'en', step: 'negative-acceleration' }, notes: [],
  });
  assert.deepEqual(embeddedTask(readLessonQuery('?step=outside-box&embed=1').options), ['data-step', 'outside-box']);
  assert.deepEqual(embeddedTask(readLessonQuery('?exercise=1&embed=1').options), ['data-exercise', '1']);
  assert.equal(embeddedTask(readLessonQuery('?exercise=1').options), null);
  assert.deepEqual(readLessonQuery('?practice=1&seed=42').options, { embed: false, practice: true, events: false, print: false, lang: 'en', seed: 42, exercise: 'practice' });
  assert.deepEqual(readLessonQuery('?page=lesson').notes, []);
  assert.deepEqual(readLessonQuery('?exercise=1&embed=1&events=1&lang=de').options,
    { embed: true, practice: false, events: true, print: false, lang: 'de', exercise: '1' });
  assert.equal(readLessonQuery('?print=1').options.print, true);
});

test('what a link cannot use is noted and left out', () => {
  const { options, notes } = readLessonQuery('?step=nope&exercise=3&seed=-1&embed=yes&constructor=1&x=<b>&step=zero-acceleration-command&exercise=2&lang=fr&events=2');
  assert.deepEqual(options, { embed: false, practice: false, events: false, print: false, lang: 'en', step: 'zero-acceleration-command' });
  assert.deepEqual(notes, [
    'step="nope" is not a comparison (negative-acceleration, zero-acceleration-command, inertia-uncertainty-only, exact-nominal-model, outside-box)',
    'exercise="3" is not an exercise (sources, 1, 2, practice)',
    'seed="-1" is not a whole number from 0 to 4294967295',
    'embed="yes" is not 0 or 1',
    'unknown parameter "constructor"',
    'unknown parameter "x"',
    'lang="fr" is not a language (en, es, de)',
    'events="2" is not 0 or 1',
    'step and exercise are both given; the step is used',
  ]);
});
