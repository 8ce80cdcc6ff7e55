// A Markdown table, padded so that it also reads well in a terminal.
export function table(header, rows) {
  const cells = [header, ...rows].map((row) => row.map(String));
  const widths = header.map((_, column) => Math.max(...cells.map((row) => row[column].length)));
  const line = (row) => `| ${row.map((cell, column) => cell.padEnd(widths[column])).join(' | ')} |`;
  const rule = `|${widths.map((width) => '-'.repeat(width + 2)).join('|')}|`;
  return [line(cells[0]), rule, ...cells.slice(1).map(line)].join('\n');
}

// Nanoseconds with three significant digits.
export const ns = (x) => (x >= 100 ? x.toFixed(0) : x.toPrecision(3));
export const percent = (x) => `${(100 * x).toFixed(0)} %`;
