// Bad input: a value that breaks a rule shows the core's message, in the
// lesson's notation, beside its control, the plot shows no band (never a stale one), and the lab recovers
// when the value is fixed. A bad link opens the defaults with a note.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { EVERY_ENGINE, PORTABLE, datasets, exactBounds, fixtures, messageText, openLab, readouts, startLab } from './harness.mjs';

const defaults = fixtures.defaults;
const messageOf = (params) => fixtures.errors.find((e) => Object.entries(params)
  .every(([key, value]) => e.params[key] === value) && Object.keys(e.params).length === 7)?.lessonMessage;

// What a student sees of one control and of the plot.
async function look(page, key) {
  return {
    message: await messageText(page, key),
    role: await page.getAttribute(`#lab-${key}-message`, 'role'),
    invalid: await page.getAttribute(`#lab-${key}-box`, 'aria-invalid'),
    band: (await datasets(page)).a_max.length,
    emptyNote: await page.isVisible('#lab-plot-empty'),
    acceleration: (await readouts(page)).acceleration.value,
  };
}

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

for (const [key, bad] of [['rJ', 1], ['rB', 0.3], ['rJ', -0.1], ['dMax', -1]]) {
  test(`${key} = ${bad}: the core's message beside ${key}, no band, then recovery`, EVERY_ENGINE, async () => {
    const page = await openLab(lab);
    const message = messageOf({ [key]: bad });
    assert.ok(message, 'the fixture has this error');
    await page.fill(`#lab-${key}-box`, String(bad));
    assert.deepEqual(await look(page, key), {
      message, role: 'alert', invalid: 'true', band: 0, emptyNote: true, acceleration: '',
    });
    assert.equal((await readouts(page)).acceleration.text, '—');

    await page.fill(`#lab-${key}-box`, String(defaults[key]));
    const { band, ...recovered } = await look(page, key);
    assert.deepEqual(recovered, {
      message: '', role: 'alert', invalid: 'false', emptyNote: false, acceleration: exactBounds(defaults).acceleration,
    });
    assert.ok(band > 200);
    assert.deepEqual(page.problems, []);
    await page.close();
  });
}

test('moving the r_J slider past Jhat breaks the box, moving it back recovers', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  const slider = page.locator('#lab-rJ-slider');
  await slider.fill('1.2');
  assert.equal(await messageText(page, 'rJ'), 'J_min = Ĵ − r_J = 1 − 1.2 = −0.2 must be > 0');
  assert.equal((await datasets(page)).a_max.length, 0);
  await slider.fill('0.2');
  assert.equal(await messageText(page, 'rJ'), '');
  assert.deepEqual((await readouts(page)).acceleration.value, exactBounds(defaults).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('lowering Jhat below r_J puts the message beside Jhat, the control just moved', PORTABLE, async () => {
  const page = await openLab(lab);
  await page.fill('#lab-jHat-box', '0.2');
  assert.equal(await messageText(page, 'jHat'), 'J_min = Ĵ − r_J = 0.2 − 0.2 = 0 must be > 0');
  assert.equal(await messageText(page, 'rJ'), '');
  assert.equal(await page.getAttribute('#lab-rJ-box', 'aria-invalid'), 'true');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a Ĵ whose band leaves the doubles: the message in words beside Ĵ, the sweep range marked', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  await page.fill('#lab-jHat-box', '1e308');
  assert.equal(await messageText(page, 'jHat'), 'the band at a_des = −2: Ĵ·a_des = 1e+308·(−2) is beyond the largest '
    + 'number this lab can hold (about 1.8e308)');
  for (const key of ['aFrom', 'aTo']) {
    assert.equal(await messageText(page, key), '');
    assert.equal(await page.getAttribute(`#lab-${key}-box`, 'aria-invalid'), 'true');
  }
  assert.equal((await datasets(page)).a_max.length, 0);
  await page.fill('#lab-jHat-box', '1');
  assert.equal(await messageText(page, 'jHat'), '');
  assert.ok((await datasets(page)).a_max.length > 200);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('an empty number box asks for a number and removes the band', EVERY_ENGINE, async () => {
  const page = await openLab(lab);
  await page.fill('#lab-v-box', '');
  assert.equal(await messageText(page, 'v'), 'Enter a number.');
  assert.equal((await datasets(page)).a_max.length, 0);
  await page.fill('#lab-v-box', '-2');
  assert.equal(await messageText(page, 'v'), '');
  assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, v: -2 }).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('an empty sweep range keeps the readouts but draws no band', PORTABLE, async () => {
  const page = await openLab(lab);
  await page.fill('#lab-aFrom-box', '1');
  await page.fill('#lab-aTo-box', '1');
  const messages = await page.$$eval('.sweep .control-message', (elements) => elements.map((e) => e.textContent).join(''));
  assert.equal(messages, fixtures.sweepErrors.find((e) => e.sweep.from === 1).lessonMessage);
  assert.equal((await datasets(page)).a_max.length, 0);
  assert.equal((await readouts(page)).acceleration.value, exactBounds(defaults).acceleration);
  await page.fill('#lab-aTo-box', '2');
  assert.ok((await datasets(page)).a_max.length > 100);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a position outside [-1, 1] drops the selected model but keeps the band', PORTABLE, async () => {
  const page = await openLab(lab);
  await page.fill('#lab-sJ-box', '2');
  assert.equal(await messageText(page, 'sJ'), fixtures.positionErrors[0].lessonMessage);
  const sets = await datasets(page);
  assert.ok(sets.a_max.length > 200);
  assert.equal(sets['selected a'].length, 0);
  const shown = await readouts(page);
  assert.equal(shown['selected-acceleration'].text, '—');
  assert.equal(shown.acceleration.value, exactBounds(defaults).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a link that breaks a rule opens on that case with the message', EVERY_ENGINE, async () => {
  const page = await openLab(lab, '?rJ=1');
  assert.equal(await messageText(page, 'rJ'), messageOf({ rJ: 1 }));
  assert.equal(await page.inputValue('#lab-rJ-box'), '1');
  assert.equal((await datasets(page)).a_max.length, 0);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('garbage in the link gives a note and the defaults, never a blank page', PORTABLE, async () => {
  const page = await openLab(lab, '?jHat=abc&rJ=&v=1e999&preset=nonsense&colour=red&aDes=-1');
  const note = await page.textContent('#url-note');
  assert.ok(await page.isVisible('#url-note'));
  for (const part of ['jHat="abc"', 'rJ=""', 'v="1e999"', 'unknown preset "nonsense"', 'unknown parameter "colour"']) {
    assert.ok(note.includes(part), `note mentions ${part}: ${note}`);
  }
  // The usable value is kept; the rest are the defaults.
  assert.equal((await readouts(page)).acceleration.value, exactBounds({ ...defaults, aDes: -1 }).acceleration);
  assert.ok((await datasets(page)).a_max.length > 200);
  assert.deepEqual(page.problems, []);
  await page.close();
});
