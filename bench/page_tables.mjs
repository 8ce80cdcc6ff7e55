// The page step's tables and targets, from build/bench/page.json: printed by
// bench/page_bench.mjs and by bench/report.mjs in the combined report.
import { table } from './table.mjs';

const ms = (x) => x.toFixed(1);
const kB = (bytes) => (bytes / 1000).toFixed(1);
const ratio = ({ redraw, alone }, at = 'p95') => redraw[at] / alone[at];

export function pageTables({ redraw, coldLoad, bytes }) {
  const { median } = coldLoad;
  const { minified } = bytes;
  const redrawTable = table(
    ['sweep points', 'band points', 'input to redrawn p50 ms', 'p95', 'max', 'before Chart.js p50',
      "Chart.js update('none') p50 ms", 'p95', 'max', 'p50 ratio', 'p95 ratio'],
    redraw.map((r) => [r.points, r.bandPoints, ms(r.redraw.p50), ms(r.redraw.p95), ms(r.redraw.max), ms(r.before.p50),
      ms(r.alone.p50), ms(r.alone.p95), ms(r.alone.max), `${ratio(r, 'p50').toFixed(2)}x`, `${ratio(r).toFixed(2)}x`]),
  );
  const loadTable = table(
    [`cold load, median of ${coldLoad.runs}, ms`, 'HTML received', 'bundle received', 'wasm requested',
      'wasm received', 'first band drawn', 'slowest band'],
    [['localhost', ...['html', 'script', 'wasmAsked', 'wasm', 'band'].map((key) => ms(median[key])),
      ms(Math.max(...coldLoad.band))]],
  );
  const bytesTable = table(
    ['part', 'files', 'kB', 'kB gzip 6', 'kB gzip 9', 'kB brotli 11'],
    [...bytes.rows, { kind: 'total', files: bytes.rows.reduce((n, row) => n + row.files, 0), size: bytes.total }]
      .map(({ kind, files, size }) => [kind, files, kB(size.raw), kB(size.gzip6), kB(size.gzip9), kB(size.brotli)]),
  );
  return [
    `Slider input to chart redrawn, ${redraw[0].moves} moves of the ${redraw[0].slider} slider, ` +
      'next to Chart.js alone updating the same datasets (performance.now(): 0.1 ms steps):',
    redrawTable, '', loadTable, '',
    'Bytes the page transfers (kB = 1000 bytes; Chart.js: what it adds to the compressed bundle):',
    bytesTable,
    `Minified, the bundle holds Chart.js ${kB(minified.chartJs)} kB, the page's modules ${kB(minified.lab)}, ` +
      `the Emscripten glue ${kB(minified.glue)} and the JS API ${kB(minified.api)}.`,
  ].join('\n');
}

// [target, checks] pairs for report.mjs's target(), each check { holds, text }.
export function pageTargets({ redraw, coldLoad, bytes }) {
  const big = redraw.find((r) => r.points === 1000);
  return [
    ['slider to redraw p95 under 8 ms at a 1000-point sweep',
      [{ holds: big.redraw.p95 < 8, text: `${ms(big.redraw.p95)} ms` }]],
    ["slider to redraw p95 within 1.5x Chart.js's update('none')",
      redraw.map((r) => ({ holds: ratio(r) <= 1.5, text: `${r.points}: ${ratio(r).toFixed(2)}x` }))],
    ['cold load to first band under 300 ms on localhost',
      [{ holds: coldLoad.median.band < 300, text: `median ${ms(coldLoad.median.band)} ms` }]],
    ['whole page under 120 kB gzipped',
      [{ holds: bytes.total.gzip6 < 120_000, text: `${kB(bytes.total.gzip6)} kB at gzip 6 (${kB(bytes.total.gzip9)} at 9)` }]],
  ];
}
