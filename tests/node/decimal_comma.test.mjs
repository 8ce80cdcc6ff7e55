// The decimal comma of German and Spanish (web/lab/state/decimal-comma.js):
// numbers shown with a comma and intervals with a semicolon, typed "0,2" read
// as the invariant text "0.2" (so certified mode gets the typed digits), no
// thousands separator written or read, and no catalogue of a comma language
// writing a decimal point or an interval's comma itself.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { countText, invariantNumber, localNumber, localNumbers, usesDecimalComma } from '../../web/lab/state/decimal-comma.js';
import { LANGUAGES } from '../../web/lab/state/i18n.js';
import { plainText } from '../../web/lab/views/rich-text.js';
import { DECIMAL, textBeyondDouble } from '../../web/lab/state/typed-numbers.js';

test('German and Spanish write a decimal comma, English a point', () => {
  assert.deepEqual(Object.keys(LANGUAGES).filter(usesDecimalComma), ['es', 'de']);
  for (const lang of ['de', 'es']) {
    assert.equal(localNumbers('[0.583333, 1.625000] rad/s²', lang), '[0,583333; 1,625000] rad/s²');
    assert.equal(localNumbers('[-1.625000, -0.583333]', lang), '[-1,625000; -0,583333]');
    assert.equal(localNumbers('at most 0.625001; 1.2e-320 and 1.8e308', lang), 'at most 0,625001; 1,2e-320 and 1,8e308');
    assert.equal(localNumbers('J_min = Ĵ − r_J = 1 − 1.2 = -0.2 must be > 0.', lang), 'J_min = Ĵ − r_J = 1 − 1,2 = -0,2 must be > 0.');
    // Only a point between digits: sentences, ellipses and integers stay.
    assert.equal(localNumbers('Teilen und einbetten… 10 Schritte. Ende.', lang), 'Teilen und einbetten… 10 Schritte. Ende.');
    assert.equal(localNumber('-0.05', lang), '-0,05');
  }
  assert.equal(localNumbers('[0.583333, 1.625000]', 'en'), '[0.583333, 1.625000]');
});

test('a typed decimal comma reaches the core as the same digits with a point', () => {
  const cases = [['0,2', '0.2'], [' -1,625 ', '-1.625'], ['0.2', '0.2'], ['1,23456789e-320', '1.23456789e-320'], [',5', '.5'], ['3', '3']];
  for (const [typed, invariant] of cases) {
    assert.equal(invariantNumber(typed, 'de'), invariant, typed);
    assert.ok(DECIMAL.test(invariantNumber(typed, 'es')), typed);
  }
  // Certified reads such a text as typed: its digits, not the double's.
  assert.equal(textBeyondDouble(invariantNumber('1,23456789e-320', 'de'), 1.23456789e-320), '1.23456789e-320');
  // Two marks are a grouping or a slip, never guessed: the text stays no number.
  for (const typed of ['1.000,5', '1,000.5', '1,2,3', '1.2.3']) assert.equal(DECIMAL.test(invariantNumber(typed, 'de')), false, typed);
  // English reads a point only, as a number box does.
  assert.equal(DECIMAL.test(invariantNumber('0,2', 'en')), false);
});

test('counts are grouped by a narrow space where the decimal mark is a comma', () => {
  assert.equal(countText(10000, 'en'), '10,000');
  assert.equal(countText(10000, 'de'), '10\u202f000');
  assert.equal(localNumbers(countText(10000, 'es'), 'es'), '10\u202f000');
  assert.equal(countText(300, 'de'), '300');
});

test('a comma language\'s catalogue writes its own numbers and intervals as it shows them', () => {
  for (const lang of ['de', 'es']) {
    for (const [key, text] of Object.entries(LANGUAGES[lang].messages)) {
      const plain = plainText(text);
      assert.doesNotMatch(plain, /\d\.\d/, `${lang} ${key}`);
      assert.doesNotMatch(plain, /\[[^[\];]*, [^[\];]*\]/, `${lang} ${key}`);
    }
  }
});
