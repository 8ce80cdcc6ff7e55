// The sampled models on the plot, drawn under the band: each model's line as
// one faint segment (its acceleration is linear in the swept quantity, so
// the core's two end values are the whole line), all in one path, and a short
// mark per model at the current request, where the band's end circles show
// how far the samples stop short. One path each, not a dataset a model, so
// 10,000 models redraw within a frame. Reddish purple (Okabe–Ito) stays apart
// from the band's blue and the selected model's vermillion for colour-blind
// readers, and the thin lines and marks differ from both in form too.
const MARK_HALF_WIDTH = 7;

// Each chart's samples and request, beside its options: Chart.js resolves
// option objects through proxies, which 10,000-element arrays must not go through.
const drawn = new WeakMap();
export function setSampledModels(chart, samples) {
  drawn.set(chart, samples);
}

export const sampledModelsPlot = {
  id: 'sampledModels',
  beforeDatasetsDraw(chart, _args, { color }) {
    const samples = drawn.get(chart);
    if (!samples) return;
    const { ctx, chartArea: area, scales } = chart;
    const px = (value) => scales.x.getPixelForValue(value);
    // The y scale is linear: its pixel is y0 + dy a, without a call per point.
    const y0 = scales.y.getPixelForValue(0);
    const dy = scales.y.getPixelForValue(1) - y0;
    ctx.save();
    ctx.beginPath();
    ctx.rect(area.left, area.top, area.right - area.left, area.bottom - area.top);
    ctx.clip();
    ctx.strokeStyle = color;
    ctx.lineWidth = 1;
    ctx.globalAlpha = 0.16;
    const [x0, x1] = [px(samples.from), px(samples.to)];
    ctx.beginPath();
    for (let m = 0; m < samples.count; ++m) {
      ctx.moveTo(x0, y0 + dy * samples.atFrom[m]);
      ctx.lineTo(x1, y0 + dy * samples.atTo[m]);
    }
    ctx.stroke();
    const x = px(samples.at);
    ctx.globalAlpha = 0.7;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (const a of samples.atRequest) {
      const y = y0 + dy * a;
      ctx.moveTo(x - MARK_HALF_WIDTH, y);
      ctx.lineTo(x + MARK_HALF_WIDTH, y);
    }
    ctx.stroke();
    ctx.restore();
  },
};
