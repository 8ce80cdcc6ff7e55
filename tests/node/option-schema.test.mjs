// The lab's option schema (web/lab/state/option-schema.js): the docs' table
// of link parameters names exactly the options a link takes, and each list's
// names that are no parameter themselves; a link written from any state and
// view reads back as the same options; and a link's text and a mount
// option's value are checked by the same types.
import assert from 'node:assert/strict';
import { readFile, readdir } from 'node:fs/promises';
import { test } from 'node:test';
import { CONTROL_NAMES, DEFAULT_VIEW, OPTIONS, optionsIn } from '../../web/lab/state/option-schema.js';
import { applyState, readOptions } from '../../web/lab/state/options.js';
import { queryFor, readQuery } from '../../web/lab/state/url.js';

const root = new URL('../../', import.meta.url);

// The one table in the README or docs/ headed "| Parameter | Meaning |", as
// rows of [the names in its first cell, the whole row].
async function parameterTable() {
  const docs = (await readdir(new URL('docs/', root))).filter((name) => name.endsWith('.md')).map((name) => `docs/${name}`);
  const tables = [];
  for (const path of ['README.md', ...docs]) {
    const lines = (await readFile(new URL(path, root), 'utf8')).split('\n');
    const start = lines.findIndex((line) => /^\| Parameter \| Meaning \|$/.test(line.trim()));
    if (start < 0) continue;
    const end = lines.findIndex((line, i) => i > start && !line.startsWith('|'));
    const rows = lines.slice(start + 2, end < 0 ? undefined : end);
    tables.push({ path, rows: rows.map((row) => [[...row.split('|')[1].matchAll(/`([^`]+)`/g)].map((m) => m[1]), row]) });
  }
  assert.equal(tables.length, 1, `one table of link parameters, found ${tables.map((t) => t.path).join(', ') || 'none'}`);
  return tables[0];
}

test('the docs table names every link parameter once and no other', async () => {
  const { path, rows } = await parameterTable();
  const documented = rows.flatMap(([names]) => names);
  assert.deepEqual([...documented].sort(), optionsIn('url').map(({ name }) => name).sort(), path);
  // A list's names that are no parameter (controls=positions, ...) are in its row.
  const parameters = new Set(documented);
  for (const { name, type, values } of optionsIn('url').filter((option) => option.type === 'list')) {
    const [, row] = rows.find(([names]) => names.includes(name));
    for (const value of values.filter((item) => !parameters.has(item))) {
      assert.ok(row.includes(`\`${value}\``), `the ${name} row names \`${value}\` (${type}): ${row}`);
    }
  }
});

test('every option has a known type and place; controls= names are the controlled options and the parts', () => {
  const places = new Set(['url', 'mount', 'controls']);
  for (const option of OPTIONS) {
    assert.ok(option.in.every((place) => places.has(place)), option.name);
    // A part is only a name in controls=; every option sets a role's value and is a mount option.
    if (option.type === 'part') assert.deepEqual([option.in, option.role], [['controls'], undefined], option.name);
    else assert.ok(option.role && option.in.includes('mount'), option.name);
  }
  assert.deepEqual(CONTROL_NAMES, optionsIn('controls').map(({ name }) => name));
  assert.deepEqual(new Set(OPTIONS.map(({ name }) => name)).size, OPTIONS.length);
});

// Options as mountLab reads them, from a link.
const fromLink = (query) => readOptions(readQuery(query).options);

test('the default lab writes an empty link, and every option read from a link reads back from the link written', () => {
  const initial = readOptions({});
  assert.equal(queryFor(initial.state, initial.view), '');
  assert.deepEqual(initial.view, DEFAULT_VIEW);
  // One value other than the default for each option a link takes.
  const query = '?preset=negative-acceleration&jHat=1.5&rJ=0.3&bHat=0.4&rB=0.05&dMax=0.1&v=-2&aDes=0.5&sJ=-1&sB=0.25'
    + '&sD=1&aFrom=-3&aTo=4&actualJ=0.1&actualB=0.2&actualD=0&certified=1&hide=selected,band&embed=1'
    + '&controls=aDes,rJ,certified,reset&presets=zero-acceleration-command&lock=rJ,certified&lang=de&theme=dark&events=1'
    + '&vFrom=-1&vTo=3&samples=500&sampleSeed=9&sampleDist=corners&sweep=v&pin=negative-acceleration~rJ_0.4,default-example&yLock=0'
    + '&fcMin=0.1&fcMax=0.2&fcHat=0.1&vErr=0.05&pctJ=10&jMin=0.9&jMax=1.4&pctB=30&bMin=0.2&bMax=0.5&dMin=-0.1'
    + '&jForm=range&bForm=pct&dForm=range&vFrame=measured';
  const read = fromLink(query);
  assert.deepEqual(readQuery(query).notes, []);
  const again = fromLink(queryFor(read.state, read.view));
  assert.deepEqual(again, read);
  assert.deepEqual(read.view, {
    embed: true, controls: ['rJ', 'aDes', 'certified', 'reset'], presets: ['zero-acceleration-command'], theme: 'dark', events: true,
  });
  assert.deepEqual([read.state.actualJ, read.state.actualD, read.state.hide, read.state.lock, read.state.lang],
    [0.1, 0, ['band', 'selected'], ['rJ', 'certified'], 'de']);
  for (const { name, role } of optionsIn('url')) {
    if (name !== 'preset') assert.notDeepEqual((role === 'view' ? read.view : read.state)[name], (role === 'view' ? DEFAULT_VIEW : initial.state)[name], name);
  }
});

test('a link and a mount option are checked by the same type', () => {
  assert.deepEqual(readQuery('?rJ=abc&certified=yes&controls=nope&preset=nope&x=1').notes, [
    'rJ="abc" is not a number', 'certified="yes" is not 0 or 1', 'unknown controls name "nope"', 'unknown preset "nope"',
    'unknown parameter "x"',
  ]);
  const errors = [{ rJ: 'abc' }, { certified: 1 }, { controls: ['nope'] }, { preset: 'nope' }, { x: 1 }, { id: '1a' }].map((options) => {
    try {
      readOptions(options);
      return 'no error';
    } catch (error) {
      return `${error.name}: ${error.message}`;
    }
  });
  assert.deepEqual(errors, [
    'TypeError: rJ must be a number, got string',
    'TypeError: certified must be a boolean, got number',
    'TypeError: unknown controls name nope',
    'TypeError: unknown preset nope',
    'TypeError: unknown lab option x',
    'TypeError: id must be a letter followed by up to 39 letters, digits, _ or -, got 1a',
  ]);
});

test('an explicit model value takes precedence over its position; setting the position alone releases it', () => {
  const both = fromLink('?sJ=1&actualJ=0.1').state;
  assert.deepEqual([both.sJ, both.actualJ], [1, 0.1]);
  const released = applyState(both, { sJ: -1 });
  assert.deepEqual([released.sJ, released.actualJ], [-1, null]);
  const kept = applyState(both, { preset: 'negative-acceleration', sB: 0 });
  assert.deepEqual([kept.aDes, kept.actualJ, kept.actualB], [-1, 0.1, null]);
});
