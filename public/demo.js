// The mount API in use, as a host page would write it: two labs from the same
// bundle, each in its own element. "Same box and speed in both" copies the box
// and v from one lab to the other through getState/setState/on('change'); the
// requests (a_des) stay each lab's own.
import { mountLab } from './accel-lab.js';

const SHARED_KEYS = ['jHat', 'rJ', 'bHat', 'rB', 'dMax', 'v'];
// The demo page and its labs are light or dark as the reader's system is (page.css).
const view = { embed: true, theme: 'auto', presets: 'none', controls: [...SHARED_KEYS, 'aDes', 'actions'] };
const system = matchMedia('(prefers-color-scheme: dark)');
const followSystem = () => { document.documentElement.dataset.scheme = system.matches ? 'dark' : 'light'; };
followSystem();
system.addEventListener('change', followSystem);

const labs = await Promise.all([
  mountLab(document.getElementById('positive'), { ...view, id: 'positive', aDes: 1 }),
  mountLab(document.getElementById('negative'), { ...view, id: 'negative', preset: 'negative-acceleration' }),
]);

const sameBox = document.getElementById('same-box');
const pick = (state, keys) => Object.fromEntries(keys.map((key) => [key, state[key]]));
for (const [from, to] of [[labs[0], labs[1]], [labs[1], labs[0]]]) {
  // Setting values a lab already has changes nothing and fires no change, so
  // the copy back stops there.
  from.on('change', (state) => {
    if (sameBox.checked) to.setState(pick(state, SHARED_KEYS));
  });
}
sameBox.addEventListener('change', () => {
  if (sameBox.checked) labs[1].setState(pick(labs[0].getState(), SHARED_KEYS));
});
document.body.dataset.ready = 'true';
