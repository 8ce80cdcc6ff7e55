// Wires the lab: loads the core, builds the controls, and redraws every view
// from the one state on each input.
import { loadCore } from '../api/index.mjs';
import { createChart } from './chart.js';
import { createChoices } from './choices.js';
import { createControls } from './controls.js';
import { evaluate } from './evaluate.js';
import { createPlotTable } from './plot-table.js';
import { createReadouts } from './readouts.js';
import { createState } from './state.js';
import { createUrlWriter, readQuery } from './url.js';

const byId = (id) => document.getElementById(id);

function showNote(element, text) {
  element.textContent = text;
  element.hidden = !text;
}

async function start() {
  // Resolved against this bundle, so the page works from any folder.
  const core = await loadCore({ wasmUrl: new URL('accel_core.wasm', import.meta.url).href });

  const { state: initial, notes } = readQuery(location.search);
  if (notes.length) showNote(byId('url-note'), `The link was partly ignored: ${notes.join('; ')}.`);

  const state = createState(initial);
  let lastEdited = null;
  const controls = createControls(byId('control-template'), (key, value) => {
    lastEdited = key;
    state.set({ [key]: value });
  });
  controls.mount(byId('box-controls'), ['jHat', 'rJ', 'bHat', 'rB', 'dMax']);
  controls.mount(byId('command-controls'), ['v', 'aDes']);
  controls.mount(byId('sweep-controls'), ['aFrom', 'aTo']);
  controls.mount(byId('position-controls'), ['sJ', 'sB', 'sD']);
  const choices = createChoices(
    { presetList: byId('presets'), positionList: byId('positions'), resetButton: byId('reset') },
    state,
  );
  const chart = createChart(byId('plot'), { emptyNote: byId('plot-empty'), captionText: byId('plot-caption') });
  const readouts = createReadouts(byId('readouts'));
  const table = createPlotTable(byId('plot-data'));
  const writeUrl = createUrlWriter();

  function render(current) {
    const result = evaluate(core, current);
    controls.sync(current);
    choices.sync(current);
    showNote(byId('global-error'), controls.showErrors(result.errors, lastEdited).join(' '));
    readouts.render(result);
    chart.render(result, current);
    table.render(result);
  }

  state.subscribe((current) => {
    render(current);
    writeUrl(current);
  });
  render(state.get());
  // Tests and embedding pages read the plotted datasets from here.
  window.accelLab = { chart: chart.chart, state };
  document.body.dataset.ready = 'true';
}

start().catch((error) => {
  showNote(byId('global-error'), `The lab could not start: ${error.message}`);
  throw error;
});
