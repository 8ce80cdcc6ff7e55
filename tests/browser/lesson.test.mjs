// The lesson page (lesson.html) as a student and a teacher use it. Each
// comparison holds its answer back until the prediction is checked: not in
// the DOM, its text or its attributes (no 1.625 in the negative step, no
// 0.375 in the zero step ...), then reveals the band and says why. The
// exercises take decimals, fractions and expressions, name each recognised
// mistake and refuse bad text with a clear message; a practice seed
// reproduces its numbers; progress survives a reload and Start over clears
// it (and a page without storage works); an embedded step posts its attempt
// to a host on another origin; the outside-box joint reads 10 rad/s² and
// outside; the single file carries the lesson; axe finds nothing in any
// state; exercise 1 can be done with the keyboard alone. Screenshots of
// every step before and after its reveal go to build/screenshots/lesson-*.
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { copyFile, mkdir, mkdtemp, readdir, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import { translate } from '../../web/lab/state/i18n.js';
import { practiceCase } from '../../web/lesson/check/practice.js';
import {
  SCREENSHOTS, VIEWPORTS, axeViolations, core, cspViolations, exactBounds, fixtures, openEmbed, openLab, readouts, recordViolations,
  startLabWithHost, watchedPage,
} from './harness.mjs';

let lab;
let host;
let site;
before(async () => {
  site = await startLabWithHost();
  ({ lab, host } = site);
});
after(() => site?.close());

const openLesson = (query = '', options = {}) => openLab(lab, `lesson.html${query}`, { viewport: { width: 1280, height: 900 }, ...options });
const step = (name) => `[data-step="${name}"]`;
const exercise = (name) => `[data-exercise="${name}"]`;
// Everything the page holds: text, attributes, input values.
const wholePage = (page) => page.evaluate(() => document.documentElement.outerHTML
  + [...document.querySelectorAll('input')].map((input) => input.value).join(' '));
const partText = (page, selector) => page.$eval(selector, (element) => element.outerHTML);
const feedbackOf = (page, selector) => page.$eval(`${selector} [data-feedback]`, (element) => ({
  text: element.textContent, correct: element.dataset.correct,
}));
const fixtureCase = (prefix) => fixtures.cases.find((c) => c.name.startsWith(prefix));
// A screenshot of an element's rows across the whole width (the lab is wider than a step).
async function shoot(page, selector, name) {
  const box = await page.locator(selector).boundingBox();
  const { width } = page.viewportSize();
  const top = box.y + await page.evaluate(() => window.scrollY);
  await page.screenshot({ path: `${SCREENSHOTS}lesson-${name}.png`, fullPage: true, clip: { x: 0, y: top, width, height: box.height } });
}

// Each comparison: a right and a wrong prediction, what must not be on the
// page before the check (anywhere, and in the step and the lab), and what
// the revealed feedback says.
const COMPARISONS = [
  {
    name: 'negative-acceleration',
    right: { inertia: 'j-min' },
    wrong: { inertia: 'j-max' },
    hiddenEverywhere: ['−1.625', '-1.625'],
    hiddenInLab: ['1.625', '0.583333'],
    says: /a_?min = N_?min\/J_?min = −1\.625 rad\/s², the lower edge of the band at a_?des = −1/,
  },
  {
    name: 'zero-acceleration-command',
    right: { signs: 'both' },
    wrong: { signs: 'zero-only' },
    hiddenEverywhere: ['0.375'],
    hiddenInLab: ['0.375'],
    says: /the band runs from −0\.375 to 0\.375 rad\/s²: both signs are possible/,
  },
  {
    name: 'inertia-uncertainty-only',
    right: { width: 'point' },
    wrong: { width: 'as-wide' },
    hiddenEverywhere: ['[0.000000, 0.000000]', 'interval is [0, 0]'],
    hiddenInLab: ['0.833333'],
    says: /the interval is \[0, 0\] rad\/s².*the band pinches to a point where a_?des = 0/,
  },
  {
    name: 'exact-nominal-model',
    right: { band: 'on-nominal' },
    wrong: { band: 'around-nominal' },
    hiddenEverywhere: ['a ∈ [1, 1]', '[1.000000, 1.000000]'],
    hiddenInLab: ['gives 1.000000'],
    says: /a ∈ \[1, 1\] rad\/s²\. The band has collapsed onto the dashed nominal line/,
  },
  {
    name: 'outside-box',
    right: { acceleration: '(1.2 - 0.2)/0.1', verdict: 'assumptions' },
    wrong: { acceleration: '10', verdict: 'contradicts' },
    hiddenEverywhere: ['10.000000', '= 10 rad/s²'],
    hiddenInLab: ['10.000000', 'below J'],
    says: /a = \(τ − B v \+ d\) \/ J = 10 rad\/s².*J = 0\.1 is below J_?min = 0\.8: this joint is not in the box/,
  },
];

async function answerStep(page, name, answers) {
  for (const [key, value] of Object.entries(answers)) {
    const input = page.locator(`${step(name)} [data-answer="${key}"]`);
    if ((await input.first().getAttribute('type')) === 'radio') await page.check(`${step(name)} [data-answer="${key}"][value="${value}"]`);
    else await input.fill(value);
  }
  await page.click(`${step(name)} [data-check]`);
}

async function answerExercise(page, name, answers) {
  for (const [key, value] of Object.entries(answers)) {
    const radio = `${exercise(name)} input[type="radio"][data-answer="${key}"][value="${value}"]`;
    if (await page.locator(radio).count()) await page.check(radio);
    else await page.fill(`${exercise(name)} [data-answer="${key}"]`, value);
  }
  await page.click(`${exercise(name)} [data-check]`);
  return feedbackOf(page, exercise(name));
}

test('every comparison: nothing of its answer on the page until the check, then the band and why', async () => {
  const page = await openLesson('', { initScript: recordViolations });
  // Before anything, the lab waits too: its sweep would hold every answer.
  for (const { hiddenEverywhere } of COMPARISONS) {
    for (const text of hiddenEverywhere) assert.ok(!(await wholePage(page)).includes(text), `${text} on the fresh page`);
  }
  assert.equal(await page.isVisible('.lesson-lab [data-action="reveal"]'), true);
  const derivedMax = () => page.$eval('[data-live="aMax"]', (element) => element.textContent);

  for (const comparison of COMPARISONS) {
    const { name } = comparison;
    const textBefore = await derivedMax();
    await page.click(`${step(name)} [data-action="setup"]`);
    assert.equal(await page.$eval(`${step(name)} .lesson-lab`, (element) => Boolean(element)), true, `${name}: the lab under the step`);
    const everything = await wholePage(page);
    for (const text of comparison.hiddenEverywhere) assert.ok(!everything.includes(text), `${name}: ${text} before the check`);
    const inStepAndLab = await partText(page, step(name));
    for (const text of comparison.hiddenInLab) assert.ok(!inStepAndLab.includes(text), `${name}: ${text} in the step or its lab`);
    assert.deepEqual(await feedbackOf(page, step(name)), { text: '', correct: undefined });
    // The text waits with the lab: it still shows the case from before.
    assert.equal(await derivedMax(), textBefore, `${name}: the text waits`);
    await shoot(page, step(name), `${name}-before`);

    await answerStep(page, name, comparison.wrong);
    let feedback = await feedbackOf(page, step(name));
    assert.equal(feedback.correct, 'false', name);
    assert.match(feedback.text, /^Your prediction did not hold\./);
    assert.match(feedback.text.replace(/\s+/g, ' '), comparison.says);
    await answerStep(page, name, comparison.right);
    feedback = await feedbackOf(page, step(name));
    assert.equal(feedback.correct, 'true', name);
    assert.match(feedback.text, /^Your prediction held\./);
    assert.equal(await page.isVisible('.lesson-lab [data-action="reveal"]'), false, `${name}: revealed`);
    await shoot(page, step(name), `${name}-after`);
  }
  assert.deepEqual(await cspViolations(page), []);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the revealed lab: the negative band, and the outside joint at 10 rad/s² and outside the box', async () => {
  const page = await openLesson('?step=negative-acceleration');
  await answerStep(page, 'negative-acceleration', { inertia: 'j-min' });
  const negative = fixtureCase('table row a_des = -1');
  assert.equal((await readouts(page, '.lesson-lab')).acceleration.text, `[${negative.expect.acceleration.join(', ')}] rad/s²`);
  // The three-requests table fills its row once predicted.
  assert.match(await page.$eval('[data-part="requests"]', (table) => table.textContent), /−1.*−0\.8.*\[−1\.3, −0\.7\].*\[−1\.625000, −0\.583333\].*0\.625000/s);
  assert.match(await page.$eval('[data-part="requests"]', (table) => table.textContent), /Predict it first in Comparison 2/);

  await page.click(`${step('outside-box')} [data-action="setup"]`);
  await answerStep(page, 'outside-box', { acceleration: '10', verdict: 'assumptions' });
  const shown = await readouts(page, '.lesson-lab');
  const outside = fixtureCase('outside-box');
  assert.equal(shown['selected-acceleration'].text, `${outside.selected.expect.acceleration} rad/s²`);
  assert.equal(Number(shown['selected-acceleration'].value), core.actual(outside.params, outside.selected.model).acceleration);
  assert.match(shown['selected-inside'].text, /J = 0\.1 is below J_min = 0\.8/);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('exercises: right answers as decimals, fractions and expressions; the probability question; the certified view', async () => {
  const page = await openLesson();
  let feedback = await answerExercise(page, '1', { torque: '-1.4', aMin: '-1.25', aMax: '-0.8333', worstError: '0.25' });
  assert.equal(feedback.correct, 'true');
  assert.match(feedback.text, /Every number is right\. a_?min comes from N_?min\/J_?min and a_?max from N_?max\/J_?max\./);
  await page.click(`${exercise('1')} summary`);
  const certified = await page.$eval(`${exercise('1')} [data-part="certified"]`, (element) => element.textContent);
  const expected = core.bounds({ ...Object.fromEntries(Object.entries(fixtureCase('exercise 1').params).map(([k, v]) => [k, String(v)])), certified: true });
  assert.ok(certified.includes(`[${core.formatDown(expected.acceleration[0], 12)}, ${core.formatUp(expected.acceleration[1], 12)}]`), certified);
  // −0.8333 is a rounding of −5/6 from above: right, yet just outside the enclosure.
  assert.match(certified, /a_?max−0\.8333\[.*\]\s*rad\/s²outside: above by 0\.000033/);
  await page.locator(exercise('1')).screenshot({ path: `${SCREENSHOTS}lesson-exercise-1-right.png` });

  feedback = await answerExercise(page, '1', { torque: '-1 + 0.2*(-2)', aMin: '-1/0.8', aMax: '−5/6', worstError: '1/4' });
  assert.equal(feedback.correct, 'true');
  feedback = await answerExercise(page, '2', { torque: '0.2 * (-2)', aMin: '-0.4/0.8', aMax: '(0.4)/(0.8)', probability: 'symmetric' });
  assert.equal(feedback.correct, 'false');
  assert.match(feedback.text, /Every number is right\..*Symmetric ends say how far a can go each way, not how often/s);
  feedback = await answerExercise(page, '2', { probability: 'no-distribution' });
  assert.equal(feedback.correct, 'true');
  assert.match(feedback.text, /Right: no\. The box only says which J, B and d are allowed/);
  await page.locator(exercise('2')).screenshot({ path: `${SCREENSHOTS}lesson-exercise-2-right.png` });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('each recognised mistake, named with the numbers it explains; otherwise how far off', async () => {
  const page = await openLesson();
  const cases = [
    ['1', { torque: '-1.4', aMin: '-1/1.2', aMax: '-1/0.8', worstError: '0.25' }, /a_?min = −0\.833333 is N_?min\/J_?max\. N_?min = −1 is negative/],
    ['2', { torque: '-0.4', aMin: '0.5', aMax: '-0.5', probability: 'no-distribution' }, /Your a_?min and a_?max are swapped/],
    ['1', { torque: '-1', aMin: '-0.75', aMax: '-0.5', worstError: '0.5' }, /τ = −1 is Ĵ a_?des alone\. The command also compensates nominal damping.*range for τ = Ĵ a_?des = −1, without B̂ v/s],
    ['1', { torque: '-0.6', aMin: '-0.25', aMax: '-0.2/1.2', worstError: '0.75' }, /τ = −0\.6 is what v = 2 would give\. Here v = −2, so B̂ v is negative\..*Keep the sign of v/s],
    ['1', { torque: '-1.4', aMin: '-1.25', aMax: '-0.75', worstError: '0.25' }, /a_?max = −0\.75 mirrors a_?min about a_?des = −1\. The range need not be symmetric/],
    ['1', { torque: '-1.4', aMin: '-1.25', aMax: '-5/6', worstError: '5/24' }, /0\.208333 is half the width of the range/],
    ['1', { torque: '-1.3', aMin: '-1.25', aMax: '-5/6', worstError: '0.25' }, /τ is too high by 0\.1 \(7\.1 %\)\./],
  ];
  for (const [name, answers, says] of cases) {
    const feedback = await answerExercise(page, name, answers);
    assert.equal(feedback.correct, 'false', JSON.stringify(answers));
    assert.match(feedback.text.replace(/\s+/g, ' '), says);
  }
  await page.locator(exercise('1')).screenshot({ path: `${SCREENSHOTS}lesson-exercise-1-mistakes.png` });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('bad answer text: a clear message under the answer, nothing checked, nothing posted', async () => {
  const page = await openLesson();
  const feedback = await answerExercise(page, '1', { torque: 'abc', aMin: '1/0', aMax: '', worstError: '0,25' });
  assert.equal(feedback.correct, undefined);
  assert.match(feedback.text, /Nothing was checked yet/);
  const messages = await page.$$eval(`${exercise('1')} [data-answer-error]`, (elements) => elements.map((e) => [e.dataset.answerError, e.textContent]));
  assert.deepEqual(messages, [
    ['torque', 'Only numbers and + − * / ( ) are allowed; “a” is not.'],
    ['aMin', 'Division by zero.'],
    ['aMax', 'Enter a number.'],
    ['worstError', 'Write decimals with a point: “0,25” is not a number here.'],
  ]);
  assert.deepEqual(await page.$$eval(`${exercise('1')} [aria-invalid="true"]`, (inputs) => inputs.map((i) => i.dataset.answer)),
    ['torque', 'aMin', 'aMax', 'worstError']);
  // The first bad answer has the focus, and no certified view gives anything away.
  assert.equal(await page.evaluate(() => document.activeElement.dataset.answer), 'torque');
  assert.equal(await page.$eval(`${exercise('1')} [data-part="certified"]`, (element) => element.textContent), '');
  await page.locator(exercise('1')).screenshot({ path: `${SCREENSHOTS}lesson-exercise-1-bad-text.png` });
  // A step with no choice made is not committed either.
  await page.click(`${step('negative-acceleration')} [data-check]`);
  assert.deepEqual(await feedbackOf(page, step('negative-acceleration')), { text: 'Nothing was checked yet: Choose an answer first.', correct: undefined });
  assert.equal(await page.isVisible('.lesson-lab [data-action="reveal"]'), true);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('practice: a seed reproduces its numbers, New numbers gives others, the link reopens them', async () => {
  const page = await openLesson('?practice=1&seed=42');
  const params = () => page.$$eval(`${exercise('practice')} [data-param]`, (spans) => Object.fromEntries(spans.map((s) => [s.dataset.param, Number(s.dataset.value)])));
  assert.deepEqual(await params(), practiceCase(42).params);
  assert.match(await page.$eval(exercise('practice'), (e) => e.textContent), /Practice: a zero command.*Seed 42\./s);
  // Hand-workable: the core's answers, typed as the working a student writes.
  const b = core.bounds(practiceCase(42).params);
  const feedback = await answerExercise(page, 'practice', {
    torque: String(b.torque), aMin: `${b.numerator[0]}/${b.box.inertia[0]}`, aMax: `${b.numerator[1]}/${b.box.inertia[0]}`, worstError: String(b.worstError),
  });
  assert.equal(feedback.correct, 'true', feedback.text);
  await page.locator(exercise('practice')).screenshot({ path: `${SCREENSHOTS}lesson-practice.png` });

  await page.click(`${exercise('practice')} [data-action="new-numbers"]`);
  const seed = Number(await page.$eval(exercise('practice'), (e) => e.dataset.seed));
  assert.notEqual(seed, 42);
  assert.deepEqual(await params(), practiceCase(seed).params);
  assert.deepEqual(await feedbackOf(page, exercise('practice')), { text: '', correct: undefined });
  const link = await page.$eval(`${exercise('practice')} [data-part="seed-link"]`, (a) => a.href);
  assert.equal(link, `${lab.url}lesson.html?practice=1&seed=${seed}#practice`);
  await page.goto(link);
  await page.waitForSelector('body[data-ready="true"]');
  assert.deepEqual(await params(), practiceCase(seed).params);
  assert.match(await page.$eval('[data-part="progress"]', (e) => e.textContent), /1 practice exercise solved/);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('progress: answers and predictions survive a reload; Start over clears them; no storage still works', async () => {
  const page = await openLesson();
  await page.fill(`${exercise('2')} [data-answer="torque"]`, '-0.4');
  await answerExercise(page, '1', { torque: '-1.4', aMin: '-1.25', aMax: '-5/6', worstError: '0.25' });
  await page.click(`${step('zero-acceleration-command')} [data-action="setup"]`);
  await answerStep(page, 'zero-acceleration-command', { signs: 'both' });
  await page.selectOption(`${exercise('sources')} select[data-answer="push"]`, 'disturbance');

  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue(`${exercise('1')} [data-answer="aMax"]`), '-5/6');
  assert.equal((await feedbackOf(page, exercise('1'))).correct, 'true');
  assert.equal(await page.inputValue(`${exercise('2')} [data-answer="torque"]`), '-0.4');
  assert.equal((await feedbackOf(page, exercise('2'))).correct, undefined);
  assert.equal(await page.isChecked(`${step('zero-acceleration-command')} [value="both"]`), true);
  assert.equal((await feedbackOf(page, step('zero-acceleration-command'))).correct, 'true');
  assert.equal(await page.inputValue(`${exercise('sources')} select[data-answer="push"]`), 'disturbance');
  assert.match(await page.$eval('[data-part="requests"]', (t) => t.textContent), /\[−0\.375000, 0\.375000\]/);
  assert.match(await page.$eval('[data-part="progress"]', (e) => e.textContent), /1 of 5 comparisons predicted, 1 of 3 tasks right/);

  await page.click('[data-action="start-over"]');
  assert.equal(await page.inputValue(`${exercise('1')} [data-answer="aMax"]`), '');
  assert.equal((await feedbackOf(page, exercise('1'))).correct, undefined);
  assert.equal(await page.isChecked(`${step('zero-acceleration-command')} [value="both"]`), false);
  assert.ok(!(await wholePage(page)).includes('0.375'), 'the zero row is hidden again');
  assert.equal(await page.isVisible('[data-lab-home] .lesson-lab [data-action="reveal"]'), true);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue(`${exercise('1')} [data-answer="aMax"]`), '');
  assert.match(await page.$eval('[data-part="progress"]', (e) => e.textContent), /0 of 5 comparisons predicted, 0 of 3 tasks right/);
  assert.deepEqual(page.problems, []);
  await page.close();

  // Storage that refuses everything (a private window, a full disk): the lesson works, quietly.
  const refusing = await openLesson('', {
    initScript: () => {
      const refuse = () => { throw new DOMException('refused', 'QuotaExceededError'); };
      Object.defineProperty(window, 'localStorage', { get: refuse });
    },
  });
  const feedback = await answerExercise(refusing, '1', { torque: '-1.4', aMin: '-1.25', aMax: '-5/6', worstError: '0.25' });
  assert.equal(feedback.correct, 'true');
  await refusing.click('[data-action="start-over"]');
  assert.deepEqual(refusing.problems, []);
  await refusing.close();
});

test('an embedded step and exercise post their attempts to a host on another origin, with events=1 as accel-lab:event too', async () => {
  const { page, frame } = await openEmbed(lab, host, 'lesson.html?step=negative-acceleration&embed=1&events=1', { width: 720, height: 600, fit: true });
  // Only the step and its lab are in the frame; the lab waits, set up by the link.
  assert.deepEqual(await frame.$$eval('[data-step], [data-exercise]', (elements) => elements.map((e) => e.dataset.step ?? e.dataset.exercise)), ['negative-acceleration']);
  assert.equal(await frame.isVisible('.lesson-lab [data-action="reveal"]'), true);
  assert.ok(!(await wholePage(frame)).includes('1.625'));
  await page.screenshot({ path: `${SCREENSHOTS}lesson-embed-step-before.png` });
  await answerStep(frame, 'negative-acceleration', { inertia: 'j-max' });
  await answerStep(frame, 'negative-acceleration', { inertia: 'j-min' });
  await page.waitForFunction(() => window.attempts.length === 2);
  const origin = new URL(lab.url).origin;
  assert.deepEqual(await page.evaluate(() => window.attempts), [
    { origin, message: { type: 'accel-lab:attempt', version: 1, step: 'negative-acceleration', correct: false, answers: { inertia: 'j-max' } } },
    { origin, message: { type: 'accel-lab:attempt', version: 1, step: 'negative-acceleration', correct: true, answers: { inertia: 'j-min' } } },
  ]);
  await page.screenshot({ path: `${SCREENSHOTS}lesson-embed-step-after.png` });
  // events=1: each attempt also in the lab's versioned envelope (docs/embedding.md), with the lab's state.
  const events = await page.evaluate(() => window.otherMessages);
  assert.deepEqual(events.map(({ state, ...event }) => event), [false, true].map((correct) => ({
    type: 'accel-lab:event', version: 1, name: 'attempt',
    detail: { step: 'negative-acceleration', correct, answers: { inertia: correct ? 'j-min' : 'j-max' } },
  })));
  for (const { state } of events) assert.deepEqual([state.aDes, state.lang, state.hide], [-1, 'en', []]);
  assert.deepEqual(page.problems, []);
  await page.close();

  // In German, typed with decimal commas; without events=1, the attempt alone.
  const embedded = await openEmbed(lab, host, 'lesson.html?exercise=1&embed=1&lang=de', { width: 640, height: 480, fit: true });
  assert.equal(await embedded.frame.evaluate(() => document.documentElement.lang), 'de');
  await answerExercise(embedded.frame, '1', { torque: 'x', aMin: '', aMax: '', worstError: '' });
  assert.equal(await embedded.frame.textContent('[data-answer-error="torque"]'), translate('de', 'lessonMsg.answer.notAllowed', { shown: 'x' }));
  await answerExercise(embedded.frame, '1', { torque: '-1,4', aMin: '-1,25', aMax: '-5/6', worstError: '0,25' });
  await embedded.page.waitForFunction(() => window.attempts.length === 1);
  assert.deepEqual((await embedded.page.evaluate(() => window.attempts))[0].message, {
    type: 'accel-lab:attempt', version: 1, exercise: '1', correct: true, answers: { torque: '-1,4', aMin: '-1,25', aMax: '-5/6', worstError: '0,25' },
  });
  assert.match(await embedded.frame.textContent('[data-exercise="1"] [data-feedback]'), /^Alle Zahlen stimmen\. a_?min kommt von N_?min\/J_?min/);
  assert.equal(await embedded.frame.locator('.accel-lab').count(), 0, 'no lab for an exercise');
  await embedded.page.screenshot({ path: `${SCREENSHOTS}lesson-embed-exercise.png` });
  assert.deepEqual(await embedded.page.evaluate(() => window.otherMessages), []);
  assert.deepEqual(embedded.page.problems, []);
  await embedded.page.close();
});

test('exercise 1 with the keyboard alone', async () => {
  const page = await openLesson('?exercise=1');
  // From the top of the page, Tab to the first answer of exercise 1.
  let presses = 0;
  while ((await page.evaluate(() => document.activeElement.id)) !== 'exercise-1-torque') {
    await page.keyboard.press('Tab');
    presses += 1;
    assert.ok(presses < 400, 'the answer is reachable by Tab');
  }
  for (const [text, last] of [['-1 + 0.2*(-2)'], ['-1/0.8'], ['-1/1.2'], ['0.25', true]]) {
    await page.keyboard.type(text);
    if (!last) await page.keyboard.press('Tab');
  }
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Check my answers');
  await page.keyboard.press('Enter');
  assert.equal((await feedbackOf(page, exercise('1'))).correct, 'true');
  // The certified view opens from the keyboard too.
  while (!(await page.evaluate(() => document.activeElement.tagName === 'SUMMARY'))) await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  assert.equal(await page.$eval(`${exercise('1')} details`, (d) => d.open), true);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('no axe violations in any state: waiting, revealed, right, wrong and bad answers, dark on a phone, embed', async () => {
  const page = await openLesson();
  await page.click(`${step('negative-acceleration')} [data-action="setup"]`);
  assert.deepEqual(await axeViolations(page), [], 'fresh, a step waiting');
  // One state with every kind of result on the page at once.
  await answerStep(page, 'negative-acceleration', { inertia: 'j-max' });
  await answerExercise(page, '1', { torque: 'abc', aMin: '1/0', aMax: '', worstError: '1' });
  await answerExercise(page, 'practice', { torque: '1', aMin: '1', aMax: '1', worstError: '1' });
  await answerExercise(page, '2', { torque: '-0.4', aMin: '-0.5', aMax: '0.5', probability: 'symmetric' });
  await page.click(`${exercise('2')} summary`);
  await page.selectOption(`${exercise('sources')} select[data-answer="push"]`, 'parameter');
  await page.click(`${exercise('sources')} [data-check]`);
  assert.deepEqual(await axeViolations(page), [], 'revealed, wrong, bad and right answers, the certified view, unsorted');
  for (const [name, value] of [['sensor', 'measurement'], ['belt', 'parameter'], ['inertia', 'parameter'], ['friction', 'missing'], ['grease', 'parameter']]) {
    await page.selectOption(`${exercise('sources')} select[data-answer="${name}"]`, value);
  }
  await page.click(`${exercise('sources')} [data-check]`);
  await shoot(page, exercise('sources'), 'sources-after');
  await page.close();

  for (const [label, query, options] of [
    ['phone-dark', '?step=outside-box', { viewport: VIEWPORTS.phone, colorScheme: 'dark' }],
    ['embed', '?step=zero-acceleration-command&embed=1', { viewport: VIEWPORTS.phone }],
  ]) {
    const other = await openLesson(query, options);
    assert.deepEqual(await axeViolations(other), [], label);
    await other.screenshot({ path: `${SCREENSHOTS}lesson-${label}.png` });
    assert.deepEqual(other.problems, []);
    await other.close();
  }
});

test('served at /lesson.html, linked both ways; in the single file as ?page=lesson', async () => {
  const labPage = await openLab(lab);
  await labPage.click('a[href="lesson.html"]');
  await labPage.waitForSelector('body[data-ready="true"] [data-step]');
  assert.equal(labPage.url(), `${lab.url}lesson.html`);
  await labPage.click('[data-link="lab"]');
  await labPage.waitForSelector('body[data-ready="true"] #lab');
  await labPage.close();

  const folder = await mkdtemp(join(tmpdir(), 'accel-lesson-'));
  await copyFile(new URL('../../build/dist/accel-lab.html', import.meta.url), join(folder, 'accel-lab.html'));
  const fileUrl = pathToFileURL(join(folder, 'accel-lab.html')).href;
  const page = await watchedPage(lab.browser, (url) => url.startsWith(fileUrl) || url.startsWith('data:'), { initScript: recordViolations });
  await page.goto(`${fileUrl}?page=lesson&step=exact-nominal-model`);
  await page.waitForSelector('body[data-ready="true"]');
  assert.match(await page.title(), /^Lesson/);
  await answerStep(page, 'exact-nominal-model', { band: 'on-nominal' });
  assert.equal((await feedbackOf(page, step('exact-nominal-model'))).correct, 'true');
  assert.equal(await page.$eval('[data-link="lab"]', (a) => a.href), fileUrl);
  await page.goto(fileUrl);
  await page.waitForSelector('body[data-ready="true"] #lab');
  assert.equal(await page.$eval('a[href="?page=lesson"]', (a) => a.href), `${fileUrl}?page=lesson`);
  assert.deepEqual(await cspViolations(page), []);
  assert.deepEqual(page.problems, []);
  await page.close();
  await rm(folder, { recursive: true, force: true });
});

// The handout: printing the lesson (beforeprint) and print=1 lay out the
// case, the plot at a third of an A4 page or more with the core's readouts,
// and every task's questions with a box or a line for each answer. Printed
// to PDF and rendered to PNG by pdftoppm (poppler-utils) for a person to
// look at: build/screenshots/handout-*.png.
test('the handout: the case, a plot a third of the page tall, the readouts and every question with room to answer', async () => {
  const A4_HEIGHT_PX = (297 / 25.4) * 96;
  const page = await openLesson('', { viewport: { width: 794, height: 1123 } });
  await page.waitForSelector('body[data-handout="ready"]');
  const layout = () => page.evaluate(() => {
    const shown = (selector) => [...document.querySelectorAll(selector)].some((element) => getComputedStyle(element).display !== 'none');
    const handout = document.querySelector('.handout');
    return {
      handout: shown('.handout'), lesson: shown('main.lesson'), handoutClass: document.documentElement.classList.contains('is-handout'),
      plot: handout.querySelector('canvas').getBoundingClientRect().height,
      acceleration: handout.querySelector('[data-readout="acceleration"]').dataset.value,
      caseLine: handout.querySelector('.handout-case').textContent,
      tasks: handout.querySelectorAll('.handout-task').length,
      boxes: handout.querySelectorAll('.handout-box').length,
      lines: handout.querySelectorAll('.handout-line').length,
      inputs: handout.querySelectorAll('.handout-questions :is(input, select)').length,
    };
  });
  assert.equal((await layout()).handout, false, 'no handout on screen');
  await page.emulateMedia({ media: 'print' });
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  const printed = await layout();
  assert.deepEqual({ ...printed, plot: undefined }, {
    handout: true, lesson: false, handoutClass: true, plot: undefined,
    acceleration: exactBounds(fixtures.defaults).acceleration,
    caseLine: 'Worked for the lab’s case: Ĵ = 1 ± 0.2 kg·m², B̂ = 0.2 ± 0.1 N·m·s/rad, D = 0.2 N·m, v = 1 rad/s, ades = 1 rad/s².',
    // 5 comparisons, the sorting, 2 exercises and practice; 4+4+3+3+3 choices and 2 in exercise 2... every radio a box.
    tasks: 9, boxes: 4 + 4 + 3 + 3 + 3 + 3, lines: 1 + 6 + 4 + 3 + 4, inputs: 0,
  });
  assert.ok(printed.plot >= A4_HEIGHT_PX / 3, `the plot is ${printed.plot} px of a ${A4_HEIGHT_PX} px page`);
  const pdf = join(SCREENSHOTS, 'handout.pdf');
  await mkdir(SCREENSHOTS, { recursive: true });
  await page.pdf({ path: pdf, format: 'A4', printBackground: true });
  for (const old of (await readdir(SCREENSHOTS)).filter((name) => /^handout-\d+\.png$/.test(name))) await rm(join(SCREENSHOTS, old));
  await promisify(execFile)('pdftoppm', ['-r', '60', '-png', pdf, join(SCREENSHOTS, 'handout')]);
  const pngs = (await readdir(SCREENSHOTS)).filter((name) => /^handout-\d+\.png$/.test(name));
  assert.ok(pngs.length >= 3 && pngs.length <= 6, `${pngs.length} pages`);
  await page.evaluate(() => dispatchEvent(new Event('afterprint')));
  await page.emulateMedia({ media: 'screen' });
  assert.deepEqual([(await layout()).handout, (await layout()).lesson], [false, true]);
  assert.deepEqual(page.problems, []);
  await page.close();

  // print=1: the same layout on screen, in the link's language.
  const preview = await openLesson('?print=1&lang=de', { viewport: { width: 794, height: 1123 } });
  await preview.waitForSelector('body[data-handout="ready"]');
  const onScreen = await preview.evaluate(() => ({
    lesson: getComputedStyle(document.querySelector('main.lesson')).display,
    plot: document.querySelector('.handout canvas').getBoundingClientRect().height,
    first: document.querySelector('.handout-task h3').textContent,
  }));
  assert.equal(onScreen.lesson, 'none');
  assert.ok(onScreen.plot >= A4_HEIGHT_PX / 3, `the plot is ${onScreen.plot} px`);
  assert.equal(onScreen.first, translate('de', 'lessonText.negativeAcceleration.1'));
  if (SCREENSHOTS) await preview.screenshot({ path: `${SCREENSHOTS}handout-screen-de.png`, fullPage: true });
  assert.deepEqual(preview.problems, []);
  await preview.close();
});

