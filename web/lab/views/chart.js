// The plot: the band between a_min and a_max over the sweep, the nominal
// prediction, the selected model, and a marker at the current request. The
// live chart and the PNG export (figure-png.js) are built and filled by the
// same functions here, so the file shows what the screen shows.
// Chart.js is imported piece by piece; Filler draws the band, without it the
// band silently disappears. On the page the legend is HTML beside the canvas
// (it wraps on a phone and can write subscripts); Legend and Title are the
// exported figure's, which has no HTML around it, and figure-png.js, loaded
// when a figure is first exported, registers them.
import {
  Chart, Filler, LineController, LineElement, LinearScale, PointElement, Tooltip,
} from 'chart.js';
import { caseSentence } from './case-text.js';
import { hatNodes } from './hats.js';
import { bandText, quantityText, rangeText, sixDecimals } from './format.js';
import { localNumber, localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';
import { UNIT_TEXT } from '../state/quantities.js';
import { sampledModelsPlot, setSampledModels } from './sampled-models-plot.js';
import { pinnedBandsPlot, setPinnedBands } from './pinned-bands-plot.js';
import { bandPiecesPlot, setBandPieces } from './band-pieces-plot.js';
import { samplesSentence } from './sample-readouts.js';

Chart.register(LineController, LineElement, PointElement, LinearScale, Filler, Tooltip);

// Chart.js draws dataset 0 last, i.e. on top: the marker, then the dashed
// nominal line over the selected one (they coincide when the box collapses).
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

// A certified band end beyond the doubles is an infinity; it is drawn at the
// edge of the plot, and keeps its value for the tooltip.
const toEdgePoints = (xs, ys, { min, max }) => Array.from(xs, (x, i) => (Number.isFinite(ys[i])
  ? { x, y: ys[i] } : { x, y: ys[i] > 0 ? max : min, value: ys[i] }));
const valueOf = (point) => point.value ?? point.y;

// A tooltip prints a band end as the data table does, by the rounding of the
// result the chart shows (format.js): certified, the point's two ends rounded
// outward. The lines are values, to the nearest.
const roundings = new WeakMap();
const BAND_END = {
  a_min: (sets, index) => [valueOf(sets[BAND_MIN].data[index]), valueOf(sets[BAND_MAX].data[index]), 0],
  a_max: (sets, index) => [valueOf(sets[BAND_MIN].data[index]), valueOf(sets[BAND_MAX].data[index]), 1],
  'band end': (sets, index) => [valueOf(sets[MARKER].data[0]), valueOf(sets[MARKER].data[1]), index],
};
function pointText({ chart, dataset, dataIndex, parsed }) {
  const end = BAND_END[dataset.label]?.(chart.data.datasets, dataIndex);
  if (!end) return sixDecimals(parsed.y);
  const [lo, hi, which] = end;
  return roundings.get(chart).band(lo, hi, 6)[which];
}

// Limits rounded out to a tick step, so small changes to the inputs do not
// make the axis jitter; the band and both lines always fit, but for the
// infinite ends of a certified band, which reach the edge.
function niceLimits(arrays) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const values of arrays) {
    for (const value of values) {
      if (!Number.isFinite(value)) continue;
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

// The chart's colours are the lab's CSS custom properties, so the plot
// follows the page's light or dark palette.
export function paletteOf(element) {
  const style = getComputedStyle(element);
  const read = (name) => style.getPropertyValue(name).trim();
  return {
    band: read('--band'), bandFill: read('--band-fill'), nominal: read('--nominal'), selected: read('--selected'),
    sampled: read('--sampled'), pinned: read('--pinned'), marker: read('--marker'), panel: read('--panel'), text: read('--text'), grid: read('--grid'), axis: read('--axis'),
    font: style.fontFamily,
  };
}

// The light palette whatever the screen's: for paper (printing, the PNG).
// A .paper element keeps the light values (lab.css).
function paperPalette(holder) {
  const paper = document.createElement('div');
  paper.className = 'paper';
  holder.append(paper);
  const palette = paletteOf(paper);
  paper.remove();
  return palette;
}

// About ten diamonds along the selected line, whatever the sweep's length,
// so it differs from the nominal line by more than its colour.
const SELECTED_MARKS = 10;
const selectedMark = (size) => (context) => {
  const every = Math.max(1, Math.round(context.dataset.data.length / SELECTED_MARKS));
  return context.dataIndex % every === Math.floor(every / 2) ? size : 0;
};

// Three looks a reader tells apart without colour: the band a filled area
// between solid edges, the nominal line dashed, the selected line solid with
// diamonds; the band ends at the request are circles. label names a dataset's
// values, in tooltips and for tests reading the chart.
function datasets() {
  const line = { pointRadius: 0, pointHoverRadius: 0, fill: false, data: [] };
  return [
    { ...line, label: 'band end', showLine: false, pointRadius: 5, pointHoverRadius: 6, borderWidth: 1.5 },
    { ...line, label: 'nominal a', borderWidth: 1.75, borderDash: [7, 5] },
    { ...line, label: 'selected a', borderWidth: 3, pointStyle: 'rectRot', pointRadius: selectedMark(4.5),
      pointHoverRadius: selectedMark(5.5), pointBorderWidth: 1 },
    { ...line, label: 'a_max', borderWidth: 1.5, fill: '+1' },
    { ...line, label: 'a_min', borderWidth: 1.5 },
  ];
}

// A tick's label with as many decimals as the step between ticks needs, as
// Chart.js's own formatter gives it, but without Intl, whose first number
// format was among the costliest calls of the page's load: in the language's
// writing (decimal-comma.js), with no digit grouping in any language.
function tickLabel(lang) {
  return (value, _index, ticks) => {
    if (value === 0) return '0';
    let step = value;
    if (ticks.length > 1) {
      step = ticks.length > 3 ? ticks[2].value - ticks[1].value : ticks[1].value - ticks[0].value;
      if (Math.abs(step) >= 1 && value !== Math.floor(value)) step = value - Math.floor(value);
    }
    const magnitude = Math.log10(Math.abs(step));
    const decimals = Number.isNaN(magnitude) ? 1 : Math.max(Math.min(-Math.floor(magnitude), 20), 0);
    return localNumber(value.toFixed(decimals), lang);
  };
}

function axis(title) {
  return { type: 'linear', title: { display: true, text: title, font: { size: 13 } }, ticks: {}, grid: {} };
}

// Colours a chart, or the config it is built from (both hold data and options).
function paint({ data, options }, c) {
  const sets = data.datasets;
  Object.assign(sets[MARKER], { backgroundColor: c.marker, borderColor: c.panel });
  Object.assign(sets[NOMINAL], { borderColor: c.nominal, backgroundColor: c.nominal });
  Object.assign(sets[SELECTED], { borderColor: c.selected, backgroundColor: c.selected, pointBorderColor: c.panel });
  for (const band of [sets[BAND_MAX], sets[BAND_MIN]]) Object.assign(band, { borderColor: c.band, backgroundColor: c.bandFill });
  for (const scale of [options.scales.x, options.scales.y]) {
    scale.title.color = c.text;
    scale.ticks.color = c.text;
    // The zero line matters here: the lesson asks about the sign of a.
    scale.grid.color = (context) => (context.tick?.value === 0 ? c.axis : c.grid);
  }
  options.plugins.requestLine.color = c.marker;
  options.plugins.sampledModels.color = c.sampled;
  options.plugins.bandPieces.color = c.bandFill;
  Object.assign(options.plugins.pinnedBands, { color: c.pinned, font: c.font });
}

function options({ plugins, ...extra }) {
  return {
    animation: false,
    parsing: false,
    responsive: true,
    maintainAspectRatio: false,
    interaction: { mode: 'nearest', axis: 'x', intersect: false },
    scales: {
      x: axis(`requested acceleration a_des (${UNIT_TEXT.acceleration})`),
      y: axis(`acceleration a (${UNIT_TEXT.acceleration})`),
    },
    ...extra,
    plugins: {
      tooltip: {
        callbacks: {
          title: (items) => `a_des = ${quantityText(items[0].parsed.x, UNIT_TEXT.acceleration)}`,
          label: (item) => localNumbers(`${translator(languages.get(item.chart))(TIP_KEYS[item.dataset.label])} = ${pointText(item)}`,
            languages.get(item.chart)),
        },
      },
      legend: { display: false },
      requestLine: { x: null },
      sampledModels: {},
      pinnedBands: {},
      bandPieces: {},
      ...plugins,
    },
  };
}

// The datasets' names in a tooltip.
const TIP_KEYS = { 'band end': 'chart.tip.bandEnd', 'nominal a': 'chart.tip.nominal', 'selected a': 'chart.tip.selected',
  a_max: 'chart.tip.aMax', a_min: 'chart.tip.aMin' };
const languages = new WeakMap();

const bandName = (t, certified) => t(certified ? 'chart.certifiedBand' : 'chart.band');

// "the band is hidden until you reveal it", for what a lab holds back.
function hiddenClause(t, names) {
  return t(names.length > 1 ? 'chart.hiddenMany' : 'chart.hiddenOne', { names: names.join(` ${t('list.and')} `) });
}

// The plot in words: the case, then the band and the selected model at the
// current request, as far as they are shown. Shown under the plot (what a
// phone user reads while dragging, and a printout's record of the inputs),
// read as the canvas's description, and the subtitle of an exported figure.
export function captionLines({ certified, round, bounds, actual, sweep, shown, lang }, state) {
  const t = translator(lang);
  if (!sweep) return [t('chart.noBand')];
  const unit = UNIT_TEXT.acceleration;
  const said = [];
  if (shown.band) {
    const band = rangeText(bounds.acceleration, bounds.ends?.acceleration, unit, round);
    said.push(t('chart.bandIs', { band: bandName(t, certified), range: `${band.text}${band.enclosure ? ' ✓' : ''}` }));
  }
  if (actual && shown.selected) {
    const outside = actual.insideBox ? '' : t('chart.outside');
    said.push(t('chart.selectedGives', { outside, value: quantityText(actual.acceleration, unit) }));
  }
  const held = [!shown.band && bandName(t, certified), actual && !shown.selected && t('chart.selectedModel')].filter(Boolean);
  let atRequest = t('chart.atRequest', { value: quantityText(state.aDes, unit) });
  if (said.length) atRequest += ` ${said.join(` ${t('list.and')} `)}`;
  if (held.length) atRequest += `${said.length ? ';' : t('chart.heldOnly')} ${hiddenClause(t, held)}`;
  return [`${caseSentence(state)}.`, `${atRequest}.`].map((line) => localNumbers(line, lang));
}

// The plot's shape in words, for its description: the band at both ends of
// the sweep (the caption gives it at the current request) and the lines in it.
// A model outside the box need not lie inside the band.
export function shapeSentence({ certified, round, sweep, actual, shown, lang }) {
  if (!sweep) return '';
  const t = translator(lang);
  const unit = UNIT_TEXT.acceleration;
  const selected = Boolean(sweep.selected) && shown.selected;
  if (!shown.band) {
    const lines = t(selected ? 'chart.linesBoth' : 'chart.linesNominal');
    return t('chart.shapeHidden', { lines, hidden: hiddenClause(t, [bandName(t, certified)]) });
  }
  const { axis } = sweep;
  const at = (i) => t('chart.at', { band: bandText(sweep.lo[i], sweep.hi[i], unit, round), symbol: axis.symbol, value: quantityText(sweep.x[i], axis.unit) });
  let lines = t('chart.insideNominal');
  if (selected) lines = t(actual.insideBox ? 'chart.insideBoth' : 'chart.outsideSelected');
  return t('chart.across', { band: bandName(t, certified), from: at(0), to: at(sweep.x.length - 1), lines });
}

// A chart of the lab's datasets in palette; extra adds to its options and
// plugins to its plugins (the exported figure's size, legend, title and
// background).
export function buildChart(canvas, palette, extra = {}, plugins = []) {
  Chart.defaults.font.family = palette.font;
  const config = { type: 'line', data: { datasets: datasets() }, options: options(extra), plugins: [sampledModelsPlot, bandPiecesPlot, requestLine, pinnedBandsPlot, ...plugins] };
  paint(config, palette);
  return new Chart(canvas, config);
}

// Puts one evaluated state on chart, for its next update; an empty chart
// when there is no band. A hidden part gets no data, and the axes fit only
// what is drawn, so not even their limits tell where a hidden band lies.
function fill(chart, result, state) {
  const { bounds, sweep, shown } = result;
  roundings.set(chart, result.round);
  languages.set(chart, result.lang);
  const t = translator(result.lang);
  for (const scale of [chart.options.scales.x, chart.options.scales.y]) scale.ticks.callback = tickLabel(result.lang);
  chart.options.scales.x.title.text = t('chart.x', { unit: UNIT_TEXT.acceleration });
  chart.options.scales.y.title.text = t('chart.y', { unit: UNIT_TEXT.acceleration });
  const sets = chart.data.datasets;
  for (const set of sets) set.data = [];
  chart.options.plugins.requestLine.x = null;
  setSampledModels(chart, result.samples);
  setPinnedBands(chart, result.pins ?? []);
  setBandPieces(chart, undefined);
  if (sweep) {
    const selected = sweep.selected && shown.selected;
    // yLock holds the y-axis to the pins (and the nominal line), so it stays
    // still while the student changes the lab and widths compare by eye.
    const pinned = result.pins?.filter((pin) => pin.x) ?? [];
    const locked = state.yLock && pinned.length > 0;
    const limits = niceLimits(locked ? [sweep.nominal, ...pinned.flatMap((pin) => [pin.lo, pin.hi])]
      : [sweep.nominal, ...(shown.band ? [sweep.lo, sweep.hi] : []), ...(selected ? [sweep.selected] : []), ...pinned.flatMap((pin) => [pin.lo, pin.hi])]);
    // The current state on the swept axis: a_des, or v.
    const now = state[sweep.axis.key];
    sets[NOMINAL].data = toPoints(sweep.x, sweep.nominal);
    // Beyond the box the band is its pieces, the hull only outlined (band-pieces-plot.js).
    const pieces = shown.band && sweep.pieces;
    setBandPieces(chart, pieces ? { x: sweep.x, ...sweep.pieces } : undefined);
    sets[BAND_MAX].fill = pieces ? false : '+1';
    for (const edge of [sets[BAND_MAX], sets[BAND_MIN]]) edge.borderDash = pieces ? [5, 4] : [];
    if (shown.band) {
      sets[BAND_MIN].data = toEdgePoints(sweep.x, sweep.lo, limits);
      sets[BAND_MAX].data = toEdgePoints(sweep.x, sweep.hi, limits);
      sets[MARKER].data = toEdgePoints([now, now], bounds.acceleration, limits);
    }
    if (selected) sets[SELECTED].data = toPoints(sweep.x, sweep.selected);
    chart.options.plugins.requestLine.x = now;
    Object.assign(chart.options.scales.x, { min: sweep.x[0], max: sweep.x.at(-1) });
    chart.options.scales.x.title.text = t(sweep.axis.titleKey, { unit: sweep.axis.unit });
    chart.options.plugins.tooltip.callbacks.title = (items) => localNumbers(`${sweep.axis.symbol} = ${quantityText(items[0].parsed.x, sweep.axis.unit)}`, result.lang);
    Object.assign(chart.options.scales.y, limits);
  }
}

// Draws one evaluated state on chart.
export function plot(chart, result, state) {
  fill(chart, result, state);
  chart.update('none');
}

// A chart that holds result from its start (filled before Chart.js's first
// layout), so its first draw, in the constructor, is the band and no empty
// frame is laid out and drawn before it.
function chartWith(canvas, palette, result, state) {
  return buildChart(canvas, palette, {}, [{ id: 'firstResult', beforeInit: (chart) => fill(chart, result, state) }]);
}

// Paper has several times a screen's pixel density: a canvas drawn at the
// screen's would print blurred, so the chart is redrawn finer for printing.
const PRINT_PIXEL_RATIO = 3;


// The live chart: built at the first render, with its result, since the lab
// renders only once the core has arrived; repainted when the screen turns
// dark or light, and for printing in the paper palette at three times the
// screen's density. legend: the page's legend; an item marked data-shows
// hides with its part.
export function createChart(canvas, { emptyNote, captionText, description, legend }) {
  let chart = null;
  const repaint = (palette, pixelRatio) => {
    if (!chart) return;
    paint(chart, palette);
    chart.options.devicePixelRatio = pixelRatio;
    chart.resize();
    chart.update('none');
  };
  const toScreen = () => repaint(paletteOf(canvas), undefined);
  const toPaper = () => repaint(paperPalette(canvas.parentElement), PRINT_PIXEL_RATIO);
  const scheme = matchMedia('(prefers-color-scheme: dark)');
  scheme.addEventListener('change', toScreen);
  addEventListener('beforeprint', toPaper);
  addEventListener('afterprint', toScreen);
  return {
    // The Chart.js instance, once rendered.
    get chart() {
      return chart;
    },
    // After the lab's theme switched its palette (theme.js).
    repaint: toScreen,
    render(result, state) {
      if (chart) plot(chart, result, state);
      else chart = chartWith(canvas, paletteOf(canvas), result, state);
      for (const item of legend.querySelectorAll('[data-shows]')) item.hidden = !result.shown[item.dataset.shows];
      emptyNote.hidden = Boolean(result.sweep);
      // One span a line, so a phone's sticky plot can drop the case, which
      // the controls under it show anyway.
      captionText.replaceChildren(...captionLines(result, state).map((line, i) => {
        const span = document.createElement('span');
        span.className = i === 0 && result.sweep ? 'caption-case' : 'caption-request';
        span.append(...hatNodes(`${line} `));
        return span;
      }));
      description.textContent = localNumbers([shapeSentence(result), samplesSentence(result.samples, result.lang)].filter(Boolean).join(' '), result.lang);
    },
    destroy() {
      scheme.removeEventListener('change', toScreen);
      removeEventListener('beforeprint', toPaper);
      removeEventListener('afterprint', toScreen);
      chart?.destroy();
    },
  };
}
