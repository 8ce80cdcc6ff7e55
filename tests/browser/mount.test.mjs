// The mount API: the demo page's two labs stay independent (ids, inputs,
// readouts, radio groups), the handle's getState/setState/on/destroy do what
// the README says, and a bad option is a TypeError, not a broken page.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { SCREENSHOTS, axeViolations, exactBounds, fixtures, openLab, readouts, startLab } from './harness.mjs';

const defaults = fixtures.defaults;

let lab;
before(async () => { lab = await startLab(); });
after(async () => { await lab?.close(); });

async function openDemo() {
  const page = await openLab(lab, 'demo.html');
  assert.equal(await page.locator('.accel-lab[data-ready="true"]').count(), 2);
  return page;
}

// Every id once in the document, and every label and ARIA reference naming an
// element of its own lab.
function idProblems(page) {
  return page.evaluate(() => {
    const problems = [];
    const ids = [...document.querySelectorAll('[id]')].map((element) => element.id);
    ids.filter((id, i) => ids.indexOf(id) !== i).forEach((id) => problems.push(`duplicate id ${id}`));
    for (const name of ['for', 'aria-labelledby', 'aria-describedby', 'aria-controls', 'aria-details']) {
      for (const element of document.querySelectorAll(`.accel-lab [${name}]`)) {
        for (const id of element.getAttribute(name).split(/\s+/)) {
          const target = document.getElementById(id);
          if (!target || target.closest('.accel-lab') !== element.closest('.accel-lab')) problems.push(`${name}=${id}`);
        }
      }
    }
    return problems;
  });
}

test('the demo: two labs, their own ids, readouts and inputs; "Same box" goes through the API', async () => {
  const page = await openDemo();
  await page.screenshot({ path: `${SCREENSHOTS}demo.png`, fullPage: true });
  assert.deepEqual(await idProblems(page), []);
  const negative = { ...defaults, aDes: -1 };
  assert.equal((await readouts(page, '#positive')).acceleration.value, exactBounds(defaults).acceleration);
  assert.equal((await readouts(page, '#negative')).acceleration.value, exactBounds(negative).acceleration);

  // A request is each lab's own.
  await page.fill('#positive-aDes-box', '0.5');
  assert.equal((await readouts(page, '#positive')).acceleration.value, exactBounds({ ...defaults, aDes: 0.5 }).acceleration);
  assert.equal((await readouts(page, '#negative')).acceleration.value, exactBounds(negative).acceleration);
  assert.equal(await page.inputValue('#negative-aDes-box'), '-1');

  // The box is copied while "Same box" is on, and only then.
  await page.fill('#negative-rJ-box', '0.3');
  assert.equal(await page.inputValue('#positive-rJ-box'), '0.3');
  assert.equal((await readouts(page, '#positive')).acceleration.value,
    exactBounds({ ...defaults, aDes: 0.5, rJ: 0.3 }).acceleration);
  await page.uncheck('#same-box');
  await page.fill('#positive-dMax-box', '0.5');
  assert.equal(await page.inputValue('#negative-dMax-box'), '0.2');
  assert.equal((await readouts(page, '#negative')).acceleration.value, exactBounds({ ...negative, rJ: 0.3 }).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the demo has no axe violations', async () => {
  const page = await openDemo();
  assert.deepEqual(await axeViolations(page), []);
  await page.close();
});

test('the handle: getState, setState, on("change"), link, destroy, and labs that never meet', async () => {
  const page = await openDemo();
  const outcome = await page.evaluate(async () => {
    const { mountLab } = await import('./accel-lab.js');
    const place = (id) => document.body.appendChild(Object.assign(document.createElement('div'), { id }));
    const a = await mountLab(place('host-a'), { id: 'a', controls: ['sJ', 'positions'], presets: 'none' });
    const b = await mountLab(place('host-b'), { id: 'b', preset: 'negative-acceleration', controls: ['positions'] });
    const seen = { a: [], b: [] };
    const stopA = a.on('change', (state) => seen.a.push(state));
    b.on('change', (state) => seen.b.push(state));

    const before = b.getState();
    a.setState({ preset: 'exact-nominal-model', sJ: -1 });
    const afterSet = { a: a.getState(), b: b.getState() };
    // Radios of one lab form their own group: checking one in a leaves b's checked one.
    document.querySelector('#host-a input[type="radio"][value="1"]').click();
    const checked = [...document.querySelectorAll('input[type="radio"]:checked')].map((r) => r.closest('.accel-lab').parentElement.id);
    stopA();
    a.setState({ sJ: 0.25 });
    const link = a.link();
    const errors = [];
    for (const call of [() => a.setState({ rj: 1 }), () => a.setState({ rJ: '1' }), () => a.setState({ preset: 'nope' }),
      () => a.on('click', () => {}), () => mountLab(place('host-c'), { id: 'a' }), () => mountLab(place('host-d'), { controls: ['x'] }),
      () => mountLab(place('host-e'), { embed: 'yes' }), () => mountLab(document.createElement('div'))]) {
      try {
        await call();
        errors.push('no error');
      } catch (error) {
        errors.push(`${error.name}: ${error.message}`);
      }
    }
    a.destroy();
    const afterDestroy = { gone: !document.querySelector('#host-a .accel-lab'), bStillWorks: (b.setState({ aDes: -2 }), b.getState().aDes) };
    let setAfterDestroy;
    try { a.setState({ sJ: 0 }); } catch (error) { setAfterDestroy = error.message; }
    return { before, afterSet, seen, checked, link, errors, afterDestroy, setAfterDestroy, keys: Object.keys(before) };
  });

  assert.equal(outcome.before.preset, 'negative-acceleration');
  assert.equal(outcome.before.aDes, -1);
  assert.deepEqual(outcome.keys.sort(), ['aDes', 'aFrom', 'aTo', 'actualB', 'actualD', 'actualJ', 'bHat', 'certified', 'dMax', 'hide',
    'jHat', 'lang', 'lock', 'preset', 'rB', 'rJ', 'sB', 'sD', 'sJ', 'v', 'vFrom', 'vTo', 'samples', 'sampleSeed', 'sampleDist', 'sweep', 'pin',
    'yLock', 'fcMin', 'fcMax', 'fcHat', 'vErr', 'pctJ', 'jMin', 'jMax', 'pctB', 'bMin', 'bMax', 'dMin', 'jForm', 'bForm', 'dForm',
    'vFrame'].sort());
  assert.deepEqual(outcome.afterSet.a, { ...outcome.before, aDes: 1, rJ: 0, rB: 0, dMax: 0, sJ: -1, preset: 'exact-nominal-model' });
  assert.deepEqual(outcome.afterSet.b, outcome.before);
  // a heard its own two changes (setState, the radio); b heard only its own.
  assert.deepEqual(outcome.seen.a.map((s) => s.sJ), [-1, 1]);
  assert.deepEqual(outcome.seen.b.map((s) => s.aDes), [-2]);
  assert.deepEqual(outcome.checked.sort(), ['host-a', 'host-b']);
  // Links open the full lab, index.html beside the bundle.
  assert.equal(outcome.link, `${lab.url}?preset=exact-nominal-model&sJ=0.25&sB=1&sD=-1&controls=sJ,positions&presets=none`);
  assert.deepEqual(outcome.errors, [
    'TypeError: unknown state key rj',
    'TypeError: rJ must be a number, got string',
    'TypeError: unknown preset nope',
    'TypeError: unknown lab event click; there are only change, reveal, preset, certified',
    'TypeError: a lab with id a is already mounted',
    'TypeError: unknown controls name x',
    'TypeError: embed must be a boolean, got string',
    'TypeError: mountLab needs an element that is in the document',
  ]);
  assert.deepEqual(outcome.afterDestroy, { gone: true, bStillWorks: -2 });
  assert.equal(outcome.setAfterDestroy, 'the lab a was destroyed');
  assert.equal((await readouts(page, '#host-b')).acceleration.value, exactBounds({ ...defaults, aDes: -2 }).acceleration);
  assert.deepEqual(page.problems, []);
  await page.close();
});
