// Every code block of the README and docs/ is run, so the docs cannot rot:
// console sessions with their output, JS modules with their //=> values and
// printed output, C++ programs with their output. HTML blocks run in the
// browser suite (tests/browser/docs-examples.test.mjs); sh and text blocks are
// shown, not run. The conventions are in docs/testing.md.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { test } from 'node:test';
import { pathToFileURL } from 'node:url';
import { DOC_BLOCKS, DOC_PAGES, ROOT, blockName } from './doc-blocks.mjs';

const LANGUAGES = { run: ['console', 'js', 'cpp'], browser: ['html'], shown: ['sh', 'text'] };
const SCRATCH = `${ROOT}build/docs-examples/`;
mkdirSync(SCRATCH, { recursive: true });

const fileFor = (block, extension) => `${SCRATCH}${block.page.replace(/\W/g, '_')}-${block.line}.${extension}`;

function run(command, args, options = {}) {
  const result = spawnSync(command, args, { cwd: ROOT, encoding: 'utf8', ...options });
  if (result.error) throw result.error;
  return result;
}

// A command is complete once bash can parse it: a quoted argument may span lines.
const parses = (command) => run('bash', ['-n'], { input: command }).status === 0;

// "$ command" lines (continued while the command is incomplete), each
// followed by what the terminal shows: its stdout and stderr, in order.
function sessions(block) {
  const lines = block.text.split('\n');
  const found = [];
  for (let i = 0; i < lines.length;) {
    assert.ok(lines[i].startsWith('$ '), `${blockName(block)}: line ${i + 1} should start with "$ "`);
    let command = lines[i++].slice(2);
    while (!parses(command)) {
      assert.ok(i < lines.length, `${blockName(block)}: the command "${command}" never ends`);
      command += `\n${lines[i++]}`;
    }
    const output = [];
    while (i < lines.length && !lines[i].startsWith('$ ')) output.push(lines[i++]);
    found.push({ command, output: output.join('\n') });
  }
  return found;
}

// `expression; //=> value`, or the value on the line after the expression,
// becomes a check that the expression deep-equals the value (a typed array
// matching an array of the same numbers).
function withChecks(block) {
  const lines = block.text.split('\n');
  const checked = [];
  for (const [index, line] of lines.entries()) {
    const where = `${block.page}:${block.line + 1 + index}`;
    const trailing = /^(\s*)(\S.*?);\s*\/\/=> (.*)$/.exec(line);
    const alone = /^\s*\/\/=> (.*)$/.exec(line);
    if (trailing) {
      checked.push(`${trailing[1]}__expect(${trailing[2]}, ${trailing[3]}, '${where}');`);
    } else if (alone) {
      const previous = checked.pop();
      const statement = /^(\s*)(\S.*);$/.exec(previous ?? '');
      assert.ok(statement, `${where}: //=> needs an expression statement on the line before`);
      checked.push(`${statement[1]}__expect(${statement[2]}, ${alone[1]}, '${where}');`);
    } else {
      checked.push(line);
    }
  }
  // Imports and function declarations are hoisted, so they may come last.
  return `${checked.join('\n')}
import { deepStrictEqual as __deepStrictEqual } from 'node:assert/strict';
function __expect(actual, expected, where) {
  const plain = ArrayBuffer.isView(actual) ? Array.from(actual) : actual;
  __deepStrictEqual(plain, expected, where);
}
`;
}

// The block's relative imports are relative to the repository root, as the docs say.
const fromRoot = (source) => source.replaceAll(/from '\.\//g, `from '${pathToFileURL(ROOT).href}`);

function checkOutput(block, stdout) {
  if (block.output !== undefined) assert.equal(stdout.trimEnd(), block.output.trimEnd(), blockName(block));
}

const runners = {
  console(block) {
    for (const { command, output } of sessions(block)) {
      const result = run('bash', ['-c', `{ ${command}\n} 2>&1`]);
      assert.equal(result.stdout.trimEnd(), output.trimEnd(), `${blockName(block)}: $ ${command}`);
    }
  },
  js(block) {
    const file = fileFor(block, 'mjs');
    writeFileSync(file, fromRoot(withChecks(block)));
    const result = run(process.execPath, [file]);
    assert.equal(result.status, 0, `${blockName(block)}:\n${result.stderr}`);
    checkOutput(block, result.stdout);
  },
  cpp(block) {
    const file = fileFor(block, 'cpp');
    writeFileSync(file, block.text);
    const compiled = run('c++', ['-std=c++20', '-Wall', '-Wextra', '-Werror', '-ffp-contract=off', '-Icore/include',
      file, 'build/core/libaccel_core.a', '-o', `${file}.out`]);
    assert.equal(compiled.status, 0, `${blockName(block)} does not compile:\n${compiled.stderr}`);
    const result = run(`${file}.out`, []);
    assert.equal(result.status, 0, `${blockName(block)}:\n${result.stderr}`);
    checkOutput(block, result.stdout);
  },
};

test('every code block says what it is: run here, run in the browser, or shown', () => {
  const known = Object.values(LANGUAGES).flat();
  const unknown = DOC_BLOCKS.filter((block) => !known.includes(block.language)).map(blockName);
  assert.deepEqual(unknown, []);
  const orphans = DOC_BLOCKS.filter((block) => block.output !== undefined && !LANGUAGES.run.includes(block.language))
    .map(blockName);
  assert.deepEqual(orphans, [], 'an output block follows a block that is not run');
});

for (const block of DOC_BLOCKS.filter((b) => LANGUAGES.run.includes(b.language))) {
  test(blockName(block), () => runners[block.language](block));
}

// GitHub's anchor for a heading: lower case, punctuation dropped, spaces as hyphens.
const anchorOf = (heading) => heading.toLowerCase().replace(/[^\p{L}\p{N} _-]/gu, '').replaceAll(' ', '-');
const anchorsIn = (page) => readFileSync(`${ROOT}${page}`, 'utf8').split('\n')
  .filter((line) => /^#+ /.test(line)).map((line) => anchorOf(line.replace(/^#+ /, '')));

test('every relative link names a file that exists, and a heading in it', () => {
  const broken = [];
  for (const page of DOC_PAGES) {
    const text = readFileSync(`${ROOT}${page}`, 'utf8').replace(/```[\s\S]*?```/g, '');
    for (const [, target] of text.matchAll(/\]\(([^)\s]+)\)/g)) {
      if (/^[a-z]+:/.test(target)) continue;
      const [path, anchor] = target.split('#');
      const linked = path ? relative(ROOT, join(ROOT, dirname(page), path)) : page;
      if (!existsSync(`${ROOT}${linked}`)) broken.push(`${page}: ${target} (no such file)`);
      else if (anchor && !(linked.endsWith('.md') && anchorsIn(linked).includes(anchor))) {
        broken.push(`${page}: ${target} (no such heading)`);
      }
    }
  }
  assert.deepEqual(broken, []);
});
