// The figure as a PNG for slides and handouts: the lab's chart drawn again off
// screen at a fixed size, with a legend and the case as its title (on the page
// both are HTML, which a canvas export would lose), on white and in the light
// palette whatever the screen's: a transparent PNG loses its dark text on a
// dark slide or in a dark-mode viewer.
import { Chart, Legend, Title, defaults, layouts } from 'chart.js';
import { translate } from '../state/i18n.js';
import { plainText } from '../views/rich-text.js';
import { buildChart, captionLines, paletteOf, plot } from '../views/chart.js';
import { fillHatted, measureHatted } from '../views/hats.js';

// The page's chart needs neither: this module is loaded, and registers them,
// when a figure is first exported (actions.js).
Chart.register(Legend, Title);

const SIZE = { width: 960, height: 600 };
const PIXEL_RATIO = 2;

// The page's legend, in the same order and words: each item drawn like its
// dataset (the dashed line, the diamond), so print in grey still tells them
// apart; part: the hidden part (hidden-parts.js) that takes the item with it.
const LEGEND = [
  { label: 'a_max', key: 'legend.band', pointStyle: 'rect', part: 'band' },
  { label: 'nominal a', key: 'legend.nominal', pointStyle: 'line' },
  { label: 'selected a', key: 'legend.selected', pointStyle: 'rectRot', part: 'selected' },
  { label: 'band end', key: 'legend.marker', pointStyle: 'circle', part: 'band' },
];

// Chart.js styles a point-style legend item like the dataset's points, which
// have no dashes; the nominal line's dash comes from the dataset itself.
// The sampled models are no dataset (sampled-models-plot.js): their item is drawn as a thin line.
const legendLabels = ({ shown, samples, pins = [], lang }) => (chart) => {
  const items = Legend.defaults.labels.generateLabels(chart);
  const labels = LEGEND.filter(({ part }) => !part || shown[part]).map(({ label, key, pointStyle }) => ({
    ...items.find((item) => item.text === label),
    lineDash: chart.data.datasets.find((set) => set.label === label).borderDash,
    text: plainText(translate(lang, key)),
    pointStyle,
  }));
  const color = chart.options.plugins.sampledModels.color;
  const sampled = { text: plainText(translate(lang, 'legend.sampled')), pointStyle: 'line', strokeStyle: color, fillStyle: color, lineWidth: 1.5 };
  const pinColor = chart.options.plugins.pinnedBands.color;
  const pinned = { text: plainText(translate(lang, 'figure.pinned')), pointStyle: 'line', strokeStyle: pinColor,
    fillStyle: pinColor, lineWidth: 2, lineDash: [2, 3] };
  const extra = [samples && sampled, pins.length > 0 && pinned].filter(Boolean);
  const ends = labels.findIndex(({ pointStyle }) => pointStyle === 'circle');
  return ends < 0 ? [...labels, ...extra] : [...labels.slice(0, ends), ...extra, ...labels.slice(ends)];
};

// The case under the title, centred, one line each: a layout box of the
// chart's, placed where Chart.js's subtitle would be (between the title and
// the legend), and drawn by fillHatted, because Chart.js's own text loses
// the hat of B̂ in WebKit.
function caseLines(lines, { size, color, paddingBottom }) {
  const lineHeight = size * 1.2;
  return {
    id: 'caseLines',
    beforeInit(chart) {
      const box = {
        position: 'top',
        weight: 1500,
        fullSize: true,
        options: {},
        isHorizontal: () => true,
        update(width) {
          box.width = width;
          box.height = lines.length * lineHeight + paddingBottom;
        },
        draw() {
          const { ctx } = chart;
          ctx.save();
          ctx.font = `${size}px ${defaults.font.family}`;
          ctx.fillStyle = color;
          ctx.textAlign = 'left';
          ctx.textBaseline = 'middle';
          lines.forEach((line, i) => {
            const left = box.left + (box.width - measureHatted(ctx, line)) / 2;
            fillHatted(ctx, line, left, box.top + lineHeight * (i + 0.5));
          });
          ctx.restore();
        },
      };
      layouts.addBox(chart, box);
    },
  };
}

const paper = {
  id: 'paper',
  beforeDraw({ ctx, width, height }) {
    ctx.save();
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, width, height);
    ctx.restore();
  },
};

// The PNG of one evaluated state. holder is an element of the lab: the
// canvas is laid out inside it, hidden, so it takes the lab's fonts.
export function figurePng(holder, result, state) {
  const frame = document.createElement('div');
  frame.className = 'figure-render paper';
  const canvas = document.createElement('canvas');
  frame.append(canvas);
  holder.append(frame);
  const palette = paletteOf(frame);
  const chart = buildChart(canvas, palette, {
    responsive: false,
    devicePixelRatio: PIXEL_RATIO,
    layout: { padding: 16 },
    plugins: {
      title: { display: true, text: translate(result.lang, 'figure.title'), font: { size: 18, weight: '600' }, color: palette.text },
      legend: { display: true, labels: { usePointStyle: true, generateLabels: legendLabels(result), color: palette.text } },
    },
  }, [paper, caseLines(captionLines(result, state), { size: 13, color: palette.text, paddingBottom: 8 })]);
  chart.resize(SIZE.width, SIZE.height);
  plot(chart, result, state);
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => {
      chart.destroy();
      frame.remove();
      if (blob) resolve(blob);
      else reject(new Error('the browser could not encode the figure as PNG'));
    }, 'image/png');
  });
}
