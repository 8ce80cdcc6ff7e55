// The lab's beyond-box state (web/lab/state/beyond-box.js): the seed's lab
// is not beyond the box, a state's core parameters follow its forms and its
// framing, and switching a range's form keeps the range.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { beyondActive, beyondParameters, shownInForm, withRangeForms } from '../../web/lab/state/beyond-box.js';
import { INITIAL_STATE } from '../../web/lab/state/quantities.js';
import { readOptions } from '../../web/lab/state/options.js';
import { queryFor, readQuery } from '../../web/lab/state/url.js';

const fixture = JSON.parse(readFileSync(new URL('../fixtures/beyond_box_cases.json', import.meta.url), 'utf8'));
const at = (patch) => ({ ...INITIAL_STATE, ...patch });

test("the seed's lab is not beyond the box; any new value or form is", () => {
  assert.equal(beyondActive(INITIAL_STATE), false);
  for (const patch of [{ fcMax: 0.1 }, { vErr: 0.1 }, { fcHat: 0.2 }, { jForm: 'pct' }, { dForm: 'range' }, { vFrame: 'measured' }]) {
    assert.equal(beyondActive(at(patch)), true, JSON.stringify(patch));
  }
});

test("the worked example's link gives the fixture's parameters", () => {
  const { state } = readOptions(readQuery('?dMax=0.05&v=0.02&vFrame=measured&vErr=0.1&fcMin=0.3&fcMax=0.4&aDes=0.5').options);
  assert.deepEqual(beyondParameters(state), { ...fixture.cases[0].params, fcHat: 0 });
  const { state: ranged, view } = readOptions({ jForm: 'range', jMin: 0.9, jMax: 1.4, bForm: 'pct', pctB: 30, dForm: 'range', dMin: -0.1 });
  const params = beyondParameters(ranged);
  assert.deepEqual([params.jMin, params.jMax, params.pctB, params.dMin, params.dMax, 'rJ' in params, 'rB' in params], [0.9, 1.4, 30, -0.1, 0.2, false, false]);
  // The link written reads back.
  assert.deepEqual(readOptions(readQuery(queryFor(ranged, view)).options).state, ranged);
});

test('switching a form keeps the range; ± and % of an off-centre range hold it symmetrically', () => {
  const ranged = at(withRangeForms(INITIAL_STATE, { jForm: 'range' }));
  assert.deepEqual([ranged.jMin, ranged.jMax], [0.8, 1.2]);
  const pct = withRangeForms({ ...ranged, jMin: 0.7 }, { jForm: 'pct' });
  assert.equal(pct.pctJ, 30);
  const pm = withRangeForms(at({ jForm: 'pct', pctJ: 15 }), { jForm: 'pm' });
  assert.equal(pm.rJ, 0.15);
  const d = withRangeForms(at({ dMax: 0.3 }), { dForm: 'range' });
  assert.deepEqual([d.dMin, d.dMax], [-0.3, 0.3]);
  assert.deepEqual(['rJ', 'pctJ', 'jMin', 'dMax', 'dMin'].map((key) => shownInForm(key, at({ jForm: 'pct' }))), [false, true, false, true, false]);
});
