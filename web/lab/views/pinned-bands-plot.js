// The pinned bands on the plot: each an outline of its a_min and a_max, over
// the band and the lines so it stays visible, numbered at its right end
// ("1", "2", "3"; the readouts name each case). Grey, and each pin in its own
// dash pattern, so they differ from the band, the lines and one another
// without colour.
export const PIN_DASHES = [[2, 3], [9, 3, 2, 3], [5, 5]];

// Each chart's pins, beside its options (see sampled-models-plot.js).
const drawn = new WeakMap();
export function setPinnedBands(chart, pins) {
  drawn.set(chart, pins);
}

export const pinnedBandsPlot = {
  id: 'pinnedBands',
  afterDatasetsDraw(chart, _args, { color, font }) {
    const pins = drawn.get(chart) ?? [];
    const { ctx, chartArea: area, scales } = chart;
    ctx.save();
    ctx.beginPath();
    ctx.rect(area.left, area.top, area.right - area.left, area.bottom - area.top);
    ctx.clip();
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = 2;
    ctx.font = `600 12px ${font}`;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'bottom';
    pins.forEach((pin, index) => {
      if (!pin.x) return;
      ctx.setLineDash(PIN_DASHES[index]);
      for (const ends of [pin.lo, pin.hi]) {
        ctx.beginPath();
        pin.x.forEach((x, i) => {
          const px = scales.x.getPixelForValue(x);
          const py = scales.y.getPixelForValue(ends[i]);
          if (i === 0) ctx.moveTo(px, py);
          else ctx.lineTo(px, py);
        });
        ctx.stroke();
      }
      const y = Math.max(area.top + 14, scales.y.getPixelForValue(pin.hi.at(-1)) - 3);
      ctx.fillText(String(index + 1), area.right - 4 - 14 * index, y);
    });
    ctx.restore();
  },
};
