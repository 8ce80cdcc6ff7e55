// The message catalogues (web/lab/i18n/*.js): each language has exactly
// English's keys, the same values put in ({{name}}) and the same marks
// (_{x}, [[x]], the slot), none empty; and every key the lab's code asks for
// by name is in English, so no page can ask for a message no catalogue has:
// the lab's and the lesson's code, and lesson.html's data-text keys.
import assert from 'node:assert/strict';
import { readFile, readdir } from 'node:fs/promises';
import { test } from 'node:test';
import { LANGUAGES, translate } from '../../web/lab/state/i18n.js';

const en = LANGUAGES.en.messages;
const placeholders = (text) => [...text.matchAll(/\{\{(\w+)\}\}/g)].map((m) => m[1]).sort();
const marks = (text) => [...text.matchAll(/_\{|\[\[/g)].length;

test('every catalogue has English keys, placeholders and slots, and no empty message', () => {
  assert.ok(Object.keys(LANGUAGES).length >= 2);
  for (const [code, { messages }] of Object.entries(LANGUAGES)) {
    assert.deepEqual(Object.keys(messages).sort(), Object.keys(en).sort(), code);
    for (const [key, text] of Object.entries(messages)) {
      assert.deepEqual(placeholders(text), placeholders(en[key]), `${code} ${key}`);
      // A separator may be empty where the language needs none (de chart.heldOnly).
      if (key !== 'chart.heldOnly') assert.ok(text.trim().length > 0, `${code} ${key} is empty`);
    }
  }
  // Each words its keys' marks as English does, except the names of its own keyboard's keys.
  for (const [code, { messages }] of Object.entries(LANGUAGES)) {
    for (const key of Object.keys(en).filter((name) => !name.startsWith('help.'))) {
      assert.equal(marks(messages[key]), marks(en[key]), `${code} ${key}`);
    }
  }
});

test('a message puts its values in and refuses an unknown key', () => {
  assert.equal(translate('en', 'share.measured', { width: 720, height: 639 }),
    '720 × 639 px: the frame fits its content at this width, with no script on the host page.');
  assert.equal(translate('de', 'waiting.one', { parts: 'das Band' }),
    'Warte auf deine Vorhersage: das Band bleibt verborgen, bis du es aufdeckst.');
  assert.throws(() => translate('de', 'no.such.key'), /no message no\.such\.key in de/);
});

// Every literal key in the lab's code: t('x'), translate(lang, 'x'), words('x'),
// the tables of lab-text.js, and the keys built from a prefix and a name.
test('every message key the lab and the lesson ask for is in the catalogues', async () => {
  const roots = ['../../web/lab/', '../../web/lesson/'].map((path) => new URL(path, import.meta.url));
  const files = (await Promise.all(roots.map(async (root) => (await readdir(root, { recursive: true }))
    .filter((name) => name.endsWith('.js') && !name.startsWith('i18n')).map((name) => new URL(name, root))))).flat();
  const asked = new Set();
  for (const file of files) {
    const text = await readFile(file, 'utf8');
    for (const match of text.matchAll(/\b(?:t|words|translate\(\w+(?:\.\w+)*\??,)\(?\s*'([a-z][\w.-]*)'/g)) asked.add(match[1]);
    for (const match of text.matchAll(/\[\s*(?:`[^`]*`|'[^']*'),\s*(?:'[\w-]+',\s*)?'([a-z][\w]*\.[\w.]+)'\]/g)) asked.add(match[1]);
    for (const match of text.matchAll(/t\((?:[^()]*\? )?'([a-z]+\.[\w.]+)' : '([a-z]+\.[\w.]+)'/g)) asked.add(match[1]).add(match[2]);
    // Message keys as values (the lesson's tables of them) and data-text keys.
    for (const match of text.matchAll(/'(lessonMsg\.[\w.]+)'/g)) asked.add(match[1]);
    for (const match of text.matchAll(/text: '([a-z][\w]*\.[\w.]+)'/g)) asked.add(match[1]);
  }
  const lessonPage = await readFile(new URL('../../public/lesson.html', import.meta.url), 'utf8');
  const pageKeys = [...lessonPage.matchAll(/data-text="([^"]+)"/g)].map((match) => match[1]);
  assert.ok(pageKeys.length > 150, `lesson.html has ${pageKeys.length} keys`);
  [...pageKeys, 'lessonText.document.1'].forEach((key) => asked.add(key));
  assert.ok(asked.size > 60, `found ${asked.size} keys`);
  const missing = [...asked].filter((key) => !(key in en) && !key.endsWith('.'));
  assert.deepEqual(missing, []);
  const { QUANTITIES } = await import('../../web/lab/state/quantities.js');
  const { PRESETS, POSITIONS, presetSlug } = await import('../../web/lab/state/presets.js');
  const { HIDEABLE_PARTS } = await import('../../web/lab/state/hidden-parts.js');
  const built = [
    ...Object.keys(QUANTITIES).map((key) => `quantity.${key}`),
    ...[...PRESETS, ...POSITIONS].map((named) => `${PRESETS.includes(named) ? 'preset' : 'position'}.${presetSlug(named)}`),
    ...[...HIDEABLE_PARTS, 'positions', 'reset', 'actions', 'reveal'].map((part) => `part.${part}`),
    ...['inertia', 'damping', 'torque', 'velocity', 'acceleration'].map((unit) => `unit.${unit}`),
    ...['light', 'dark', 'auto'].map((theme) => `share.theme.${theme}`),
    ...(await import('../../web/lesson/check/sources.js')).KINDS.flatMap((kind) => [`lessonMsg.kind.${kind}`, `lessonMsg.kind.${kind}.changes`]),
    ...Object.keys((await import('../../web/lesson/check/sources.js')).EXAMPLES).map((name) => `lessonMsg.example.${name}`),
  ];
  assert.deepEqual(built.filter((key) => !(key in en)), []);
});
