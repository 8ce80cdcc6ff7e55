// The plot: the band between a_min and a_max over the sweep, the nominal
// prediction, the selected model, and a marker at the current request. The
// live chart and the PNG export (figure-png.js) are built and filled by the
// same functions here, so the file shows what the screen shows.
// Chart.js is imported piece by piece; Filler draws the band, without it the
// band silently disappears. On the page the legend is HTML beside the canvas
// (it wraps on a phone and can write subscripts); Legend, Title and SubTitle
// are for the exported figure, which has no HTML around it.
import {
  Chart, Filler, Legend, LineController, LineElement, LinearScale, PointElement, SubTitle, Title, Tooltip,
} from 'chart.js';
import { caseSentence } from './case-text.js';
import { intervalText, quantityText, sixDecimals } from './format.js';
import { UNIT_TEXT } from './quantities.js';

Chart.register(LineController, LineElement, PointElement, LinearScale, Filler, Tooltip, Legend, Title, SubTitle);

// Chart.js draws dataset 0 last, i.e. on top: the marker, then the dashed
// nominal line over the orange one (they coincide when the box collapses).
const MARKER = 0;
const NOMINAL = 1;
const SELECTED = 2;
const BAND_MAX = 3;
const BAND_MIN = 4;

// A dashed vertical line at the current request across the plot area.
const requestLine = {
  id: 'requestLine',
  afterDatasetsDraw(chart, _args, options) {
    const { x } = options;
    const { ctx, chartArea: area, scales } = chart;
    if (x === null || x < scales.x.min || x > scales.x.max) return;
    const px = scales.x.getPixelForValue(x);
    ctx.save();
    ctx.strokeStyle = options.color;
    ctx.lineWidth = 1;
    ctx.setLineDash([2, 3]);
    ctx.beginPath();
    ctx.moveTo(px, area.top);
    ctx.lineTo(px, area.bottom);
    ctx.stroke();
    ctx.restore();
  },
};

const toPoints = (xs, ys) => Array.from(xs, (x, i) => ({ x, y: ys[i] }));

// Limits rounded out to a tick step, so small changes to the inputs do not
// make the axis jitter; the band and both lines always fit.
function niceLimits(arrays) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const values of arrays) {
    for (const value of values) {
      lo = Math.min(lo, value);
      hi = Math.max(hi, value);
    }
  }
  const span = hi - lo || Math.abs(hi) || 1;
  const raw = span / 6;
  const magnitude = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * magnitude).find((s) => s >= raw);
  const pad = span * 0.02;
  return { min: Math.floor((lo - pad) / step) * step, max: Math.ceil((hi + pad) / step) * step };
}

// The chart's colours are the lab's CSS custom properties.
export function paletteOf(element) {
  const style = getComputedStyle(element);
  const read = (name) => style.getPropertyValue(name).trim();
  return {
    band: read('--band'), bandFill: read('--band-fill'), nominal: read('--nominal'), selected: read('--selected'),
    marker: read('--marker'), text: read('--text'), grid: read('--grid'), axis: read('--axis'), font: style.fontFamily,
  };
}

// label names a dataset's values, in tooltips and for tests reading the chart.
function datasets(c) {
  const line = { pointRadius: 0, pointHoverRadius: 0, fill: false, data: [] };
  return [
    { ...line, label: 'band end', showLine: false, pointRadius: 5, pointHoverRadius: 6,
      backgroundColor: c.marker, borderColor: '#ffffff', borderWidth: 1.5 },
    { ...line, label: 'nominal a', borderColor: c.nominal, backgroundColor: c.nominal, borderWidth: 1.75, borderDash: [7, 5] },
    { ...line, label: 'selected a', borderColor: c.selected, backgroundColor: c.selected, borderWidth: 3 },
    { ...line, label: 'a_max', borderColor: c.band, backgroundColor: c.bandFill, borderWidth: 1.5, fill: '+1' },
    { ...line, label: 'a_min', borderColor: c.band, backgroundColor: c.bandFill, borderWidth: 1.5 },
  ];
}

function axis(title, c) {
  return {
    type: 'linear',
    title: { display: true, text: title, color: c.text, font: { size: 13 } },
    ticks: { color: c.text },
    // The zero line matters here: the lesson asks about the sign of a.
    grid: { color: (context) => (context.tick?.value === 0 ? c.axis : c.grid) },
  };
}

function options(c, { plugins, ...extra }) {
  return {
    animation: false,
    parsing: false,
    responsive: true,
    maintainAspectRatio: false,
    interaction: { mode: 'nearest', axis: 'x', intersect: false },
    scales: {
      x: axis(`requested acceleration a_des (${UNIT_TEXT.acceleration})`, c),
      y: axis(`acceleration a (${UNIT_TEXT.acceleration})`, c),
    },
    ...extra,
    plugins: {
      tooltip: {
        callbacks: {
          title: (items) => `a_des = ${quantityText(items[0].parsed.x, UNIT_TEXT.acceleration)}`,
          label: (item) => `${item.dataset.label} = ${sixDecimals(item.parsed.y)}`,
        },
      },
      legend: { display: false },
      requestLine: { x: null, color: c.marker },
      ...plugins,
    },
  };
}

// The plot in words: the case, then the band and the selected model at the
// current request. Shown under the plot (what a phone user reads while
// dragging, and a printout's record of the inputs), read as the canvas's
// description, and the subtitle of an exported figure.
export function captionLines({ bounds, actual, sweep }, state) {
  if (!sweep) return ['No band while an input breaks a rule.'];
  const unit = UNIT_TEXT.acceleration;
  let atRequest = `At a_des = ${quantityText(state.aDes, unit)} the band is ${intervalText(bounds.acceleration, unit)}`;
  if (actual) atRequest += ` and the selected model gives ${quantityText(actual.acceleration, unit)}`;
  return [`${caseSentence(state)}.`, `${atRequest}.`];
}

// A chart of the lab's datasets; extra adds to its options and plugins to its
// plugins (the exported figure's size, legend, title and background).
export function buildChart(canvas, palette, extra = {}, plugins = []) {
  Chart.defaults.font.family = palette.font;
  return new Chart(canvas, {
    type: 'line', data: { datasets: datasets(palette) }, options: options(palette, extra), plugins: [requestLine, ...plugins],
  });
}

// Puts one evaluated state on chart; an empty chart when there is no band.
export function plot(chart, result, state) {
  const { bounds, sweep } = result;
  const sets = chart.data.datasets;
  for (const set of sets) set.data = [];
  chart.options.plugins.requestLine.x = null;
  if (sweep) {
    sets[BAND_MIN].data = toPoints(sweep.aDes, sweep.lo);
    sets[BAND_MAX].data = toPoints(sweep.aDes, sweep.hi);
    sets[NOMINAL].data = toPoints(sweep.aDes, sweep.nominal);
    if (sweep.selected) sets[SELECTED].data = toPoints(sweep.aDes, sweep.selected);
    const [lo, hi] = bounds.acceleration;
    sets[MARKER].data = [{ x: state.aDes, y: lo }, { x: state.aDes, y: hi }];
    chart.options.plugins.requestLine.x = state.aDes;
    Object.assign(chart.options.scales.x, { min: sweep.aDes[0], max: sweep.aDes.at(-1) });
    Object.assign(chart.options.scales.y, niceLimits([sweep.lo, sweep.hi, sweep.nominal, sweep.selected ?? []]));
  }
  chart.update('none');
}

// Paper has several times a screen's pixel density: a canvas drawn at the
// screen's would print blurred, so the chart is redrawn finer for printing.
const PRINT_PIXEL_RATIO = 3;

export function createChart(canvas, { emptyNote, captionText }) {
  const chart = buildChart(canvas, paletteOf(canvas));
  const forPrint = (ratio) => () => {
    chart.options.devicePixelRatio = ratio;
    chart.resize();
  };
  const sharpen = forPrint(PRINT_PIXEL_RATIO);
  const restore = forPrint(undefined);
  addEventListener('beforeprint', sharpen);
  addEventListener('afterprint', restore);
  return {
    chart,
    render(result, state) {
      plot(chart, result, state);
      emptyNote.hidden = Boolean(result.sweep);
      // One span a line, so a phone's sticky plot can drop the case, which
      // the controls under it show anyway.
      captionText.replaceChildren(...captionLines(result, state).map((line, i) => {
        const span = document.createElement('span');
        span.className = i === 0 && result.sweep ? 'caption-case' : 'caption-request';
        span.textContent = `${line} `;
        return span;
      }));
    },
    destroy() {
      removeEventListener('beforeprint', sharpen);
      removeEventListener('afterprint', restore);
      chart.destroy();
    },
  };
}
