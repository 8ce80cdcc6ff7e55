// The code blocks of README.md and docs/*.md, for the tests that run them
// (docs/testing.md states the conventions): each block's language, its text,
// where it is, and the `text` block that follows it as its output, if any.
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));

export const DOC_PAGES = ['README.md', ...readdirSync(`${ROOT}docs`).filter((name) => name.endsWith('.md')).sort()
  .map((name) => `docs/${name}`)];

const FENCE = /^```(\S*)\s*$/;

// Blocks in order; a `text` block separated from the block before it by
// blank lines only is that block's output and no block of its own.
function blocksOf(page) {
  const lines = readFileSync(`${ROOT}${page}`, 'utf8').split('\n');
  const blocks = [];
  let open = null;
  let lastEnd = -2;
  for (const [index, line] of lines.entries()) {
    const fence = FENCE.exec(line);
    if (open) {
      if (line === '```') {
        const block = { page, line: open.line, language: open.language, text: open.body.join('\n') };
        const previous = blocks.at(-1);
        const adjacent = previous && lines.slice(lastEnd + 1, open.line - 1).every((between) => between.trim() === '');
        if (block.language === 'text' && adjacent && previous.output === undefined) previous.output = block.text;
        else blocks.push(block);
        lastEnd = index;
        open = null;
      } else {
        open.body.push(line);
      }
    } else if (fence) {
      open = { line: index + 1, language: fence[1], body: [] };
    }
  }
  if (open) throw new Error(`${page}:${open.line}: code block never closed`);
  return blocks;
}

export const DOC_BLOCKS = DOC_PAGES.flatMap(blocksOf);

export const blockName = (block) => `${block.page}:${block.line} (${block.language || 'no language'})`;
