// The bare baseline page of the cold-load benchmark (page_bench.mjs bundles
// it with the same Chart.js from node_modules): the lesson's band over the
// page's sweep, computed in plain JS, drawn once by Chart.js with the lab's
// datasets' kind (two lines and the fill between), nothing else. It publishes
// window.accelLab = { chart } as the lab does once its first band is drawn.
import { CategoryScale, Chart, Filler, LinearScale, LineController, LineElement, PointElement } from 'chart.js';

Chart.register(CategoryScale, Filler, LinearScale, LineController, LineElement, PointElement);

const [jHat, bHat, rJ, rB, dMax, v] = [1, 0.2, 0.2, 0.1, 0.2, 1];
const points = 203;
const lo = [];
const hi = [];
for (let i = 0; i < points; ++i) {
  const a = -2 + (4 * i) / (points - 1);
  const tau = jHat * a + bHat * v;
  const nMin = tau - (bHat + rB) * v - dMax;
  const nMax = tau - (bHat - rB) * v + dMax;
  const q = [nMin / (jHat - rJ), nMin / (jHat + rJ), nMax / (jHat - rJ), nMax / (jHat + rJ)];
  lo.push({ x: a, y: Math.min(...q) });
  hi.push({ x: a, y: Math.max(...q) });
}
const canvas = document.querySelector('canvas');
const chart = new Chart(canvas, {
  type: 'line',
  data: {
    datasets: [
      { label: 'a_min', data: lo, pointRadius: 0, borderColor: '#1f77b4' },
      { label: 'a_max', data: hi, pointRadius: 0, borderColor: '#1f77b4', fill: '-1', backgroundColor: 'rgba(31,119,180,0.2)' },
    ],
  },
  options: { animation: false, parsing: false, normalized: true, scales: { x: { type: 'linear' }, y: { type: 'linear' } } },
});
window.accelLab = { chart };
