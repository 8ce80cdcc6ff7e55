// The beyond-box band as its pieces (docs/beyond-box.md): at each point of
// the sweep, each piece is shaded over the point's share of the axis, so a
// gap between pieces stays unshaded; the hull's ends are the dashed a_min
// and a_max lines (chart.js). One path, drawn under the lines.
const drawn = new WeakMap();

// pieces: { x, offsets, ends } of the sweep, or undefined for the seed's band.
export function setBandPieces(chart, pieces) {
  drawn.set(chart, pieces);
}

export const bandPiecesPlot = {
  id: 'bandPieces',
  beforeDatasetsDraw(chart, _args, { color }) {
    const pieces = drawn.get(chart);
    if (!pieces) return;
    const { ctx, chartArea: area, scales } = chart;
    const { x, offsets, ends } = pieces;
    const px = (i) => scales.x.getPixelForValue(x[i]);
    const py = (a) => scales.y.getPixelForValue(Number.isFinite(a) ? a : Math.sign(a) * Number.MAX_VALUE);
    ctx.save();
    ctx.beginPath();
    ctx.rect(area.left, area.top, area.right - area.left, area.bottom - area.top);
    ctx.clip();
    ctx.fillStyle = color;
    ctx.beginPath();
    for (let i = 0; i < x.length; ++i) {
      // From halfway to the previous point to halfway to the next.
      const left = i > 0 ? (px(i - 1) + px(i)) / 2 : px(i);
      const right = i < x.length - 1 ? (px(i) + px(i + 1)) / 2 : px(i);
      for (let k = offsets[i]; k < offsets[i + 1]; ++k) {
        const top = py(ends[2 * k + 1]);
        const bottom = py(ends[2 * k]);
        ctx.rect(left, top, right - left, Math.max(bottom - top, 1));
      }
    }
    ctx.fill();
    ctx.restore();
  },
};
