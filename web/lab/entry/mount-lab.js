// mountLab(element, options): one lab inside element. A lab owns everything
// under its root: the markup (from template.js), its ids (prefixed with its
// id), its state and its listeners, so two labs on one page never meet; they
// share only the core, whose calls are pure. The page, the embed, the single
// file and every host page mount labs this way. This module is also the
// mount API's bundle entry (build/site/accel-lab.js).
import { releasingExplicit } from '../state/actual-model.js';
import { createActions } from '../exports/actions.js';
import { createAnnouncer } from '../views/announcer.js';
import { createChart } from '../views/chart.js';
import { createChoices } from '../views/choices.js';
import { createControls } from '../views/controls.js';
import { sharedCore } from '../state/core.js';
import { evaluate } from '../state/evaluate.js';
import { showNote } from '../views/note.js';
import { CONTROL_NAMES } from '../state/option-schema.js';
import { applyState, publicState, readOptions } from '../state/options.js';
import { createPlotTable } from '../views/plot-table.js';
import { ACTUAL_KEYS, QUANTITIES, SAMPLE_KEYS } from '../state/quantities.js';
import { createReadouts } from '../views/readouts.js';
import { createMenus } from '../views/menus.js';
import { createPinControls, createPinReadouts } from '../views/pin-readouts.js';
import { createMoreSamples, createSampleReadouts } from '../views/sample-readouts.js';
import { createState } from '../state/state.js';
import { createSwitches } from '../views/switches.js';
import { createLabMarkup } from '../views/template.js';
import { typedPatch } from '../state/typed-numbers.js';
import { queryFor } from '../state/url.js';
import { createWaiting } from '../views/waiting.js';

// Where each quantity's control sits, in order.
const CONTROL_GROUPS = {
  'box-controls': ['jHat', 'rJ', 'bHat', 'rB', 'dMax'],
  'command-controls': ['v', 'aDes'],
  'sweep-controls': ['aFrom', 'aTo'],
  'v-sweep-controls': ['vFrom', 'vTo'],
  'position-controls': ['sJ', 'sB', 'sD'],
  'actual-controls': ACTUAL_KEYS,
  'sample-controls': SAMPLE_KEYS,
};

// What a handle's on() listens to: every change of the state, and a reveal.
const EVENTS = ['change', 'reveal'];

const mountedIds = new Set();
let mounted = 0;
// accel-lab-1, accel-lab-2, ..., skipping any a caller chose.
function nextId() {
  let id;
  do id = `accel-lab-${++mounted}`; while (mountedIds.has(id));
  return id;
}

// Removes the parts the view does not show, before anything is built in
// them: each control that is not a quantity's is a part of the markup.
function removeUnshown(root, view) {
  const part = (name) => root.querySelector(`[data-part="${name}"]`);
  for (const name of CONTROL_NAMES) if (!(name in QUANTITIES) && !view.controls.includes(name)) part(name).remove();
  if (!ACTUAL_KEYS.some((key) => view.controls.includes(key))) part('actual-hint').remove();
  if (view.presets.length === 0) part('presets-panel').remove();
  if (view.embed) part('lesson').remove();
}

// Then every group and panel left with no control, so no empty frame or
// stray heading remains, and marks the layout the CSS should use.
function removeEmpty(root, view) {
  const empty = (element) => !element.querySelector('.control, .switch, .position, .reset, .menu, .more-samples');
  for (const group of [...root.querySelectorAll('[data-group]')].reverse()) if (empty(group)) group.remove();
  const controls = root.querySelector('[data-part="controls-panel"]');
  if (empty(controls)) controls.remove();
  const tools = root.querySelector('[data-part="figure-tools"]');
  if (tools.children.length === 0) tools.remove();
  root.classList.toggle('is-embed', view.embed);
  root.classList.toggle('no-controls', !root.contains(controls));
  root.classList.toggle('no-presets', view.presets.length === 0);
}

/**
 * Mounts a lab in element (which must be in the document) and resolves, once
 * the core is loaded and the lab has drawn, to its handle. options: the
 * state (jHat, ..., actualJ, actualB, actualD, certified, preset, hide), the
 * view (embed, controls, presets), id (the prefix of its ids) and linkBase
 * (where its links point); option-schema.js lists them all.
 */
export async function mountLab(element, options = {}) {
  if (!(element instanceof Element) || !element.isConnected) {
    throw new TypeError('mountLab needs an element that is in the document');
  }
  const { state: initial, view, id = nextId(), linkBase } = readOptions(options);
  if (mountedIds.has(id)) throw new TypeError(`a lab with id ${id} is already mounted`);
  // By default links open the full lab, index.html beside this bundle.
  const base = new URL(linkBase ?? new URL('./', import.meta.url), document.baseURI);

  const idFor = (name) => `${id}-${name}`;
  const root = createLabMarkup(idFor);
  const part = (name) => root.querySelector(`[data-part="${name}"]`);
  removeUnshown(root, view);
  mountedIds.add(id);
  element.append(root);

  // Everything is built before the core arrives, so the lab shows its
  // controls at once and only the numbers wait.
  const state = createState(initial);
  let lastEdited = null;
  const controls = createControls(idFor, (key, value, text) => {
    lastEdited = key;
    state.set(releasingExplicit(typedPatch(key, value, text)));
  });
  for (const [name, keys] of Object.entries(CONTROL_GROUPS)) {
    controls.mount(part(name), keys.filter((key) => view.controls.includes(key)));
  }
  const choices = createChoices(
    { presetList: part('presets'), positionList: part('positions'), resetButton: part('reset') },
    state,
    { presets: view.presets, radioName: idFor('position') },
  );
  const switches = createSwitches(part, state);
  const menus = createMenus(part, state);
  const moreSamples = createMoreSamples(part('more-samples'), state);
  let latest = null;
  const pinControls = createPinControls({ pin: part('pin'), clear: part('clear-pins') }, state, () => Boolean(latest?.result.sweep));
  removeEmpty(root, view);

  const chart = createChart(part('plot'), {
    emptyNote: part('plot-empty'), captionText: part('plot-caption'), description: part('plot-description'),
    legend: part('legend'),
  });
  // Who revealed: the button, or the handle (reveal, setState); the
  // 'reveal' event says so, and the button moves focus to the caption, which
  // now says what was revealed.
  let revealedBy = 'handle';
  const waiting = createWaiting({ box: part('waiting'), text: part('waiting-text'), button: part('reveal') }, () => {
    revealedBy = 'button';
    state.set({ hide: [] });
    part('plot-caption').focus();
  });
  const readouts = createReadouts(part('readouts'));
  const pinReadouts = createPinReadouts({ group: part('pin-readouts'), list: part('pin-list') });
  const sampleReadouts = createSampleReadouts({
    group: part('sample-readouts'), title: part('sample-title'), sentence: part('sample-note'), legend: part('sample-legend'),
    range: root.querySelector('[data-readout="sampled-range"]'), coverage: root.querySelector('[data-readout="sample-coverage"]'),
  });
  const table = createPlotTable({ toggle: part('data-toggle'), region: part('data-table'), bandWords: part('data-band') });
  const announcer = createAnnouncer(part('announcer'));
  const link = () => new URL(queryFor(state.get(), view), base).href;
  const actions = part('actions') && createActions({
    container: part('actions'),
    copyLink: part('copy-link'),
    downloadPng: part('download-png'),
    downloadCsv: part('download-csv'),
    status: part('actions-status'),
    linkField: part('link-field'),
  }, { link, latest: () => latest });

  controls.sync(state.get());
  choices.sync(state.get());
  switches.sync(state.get());
  menus.sync(state.get());
  moreSamples.sync(state.get());
  pinControls.sync(state.get());
  actions?.render({});

  let core;
  try {
    core = await sharedCore();
  } catch (error) {
    showNote(part('global-error'), `The lab could not start: ${error.message}`);
    throw error;
  }
  function render(current) {
    const result = evaluate(core, current);
    latest = { state: current, result };
    // The chart first: Chart.js measures text, which makes the browser lay
    // out whatever changed before; done before this redraw's changes, that
    // is nothing, and the page is laid out once, at the next frame.
    chart.render(result, current);
    controls.sync(current);
    choices.sync(current);
    switches.sync(current);
    menus.sync(current);
    moreSamples.sync(current);
    pinControls.sync(current);
    waiting.render(current.hide);
    showNote(part('global-error'), controls.showErrors(result.errors, lastEdited).join(' '));
    readouts.render(result);
    sampleReadouts.render(result);
    pinReadouts.render(result);
    part('pin-legend').hidden = !result.pins?.length;
    table.render(result);
    actions?.render(result);
    announcer.render(result);
  }
  state.subscribe(render);
  render(state.get());
  root.dataset.ready = 'true';

  // 'reveal' listeners hear which parts a change showed again, after the redraw.
  const revealListeners = new Set();
  let hidden = state.get().hide;
  state.subscribe((current) => {
    const revealed = hidden.filter((part) => !current.hide.includes(part));
    const by = revealedBy;
    hidden = current.hide;
    revealedBy = 'handle';
    if (revealed.length) for (const listener of revealListeners) listener({ revealed, by });
  });

  let destroyed = false;
  const alive = () => {
    if (destroyed) throw new Error(`the lab ${id} was destroyed`);
  };
  const handle = Object.freeze({
    id,
    // The Chart.js instance, for reading the plotted datasets.
    chart: chart.chart,
    getState: () => publicState(state.get()),
    setState(patch) {
      alive();
      state.set(applyState(state.get(), patch));
    },
    // Shows every hidden part; hide(parts) holds back parts again ('all',
    // 'none' or a list of band, readouts, candidates, selected), for a next
    // question. Both are setState({ hide }).
    reveal() {
      handle.setState({ hide: [] });
    },
    hide(parts = 'all') {
      handle.setState({ hide: parts });
    },
    on(event, listener) {
      alive();
      if (!EVENTS.includes(event)) throw new TypeError(`unknown lab event ${String(event)}; there are only 'change' and 'reveal'`);
      if (typeof listener !== 'function') throw new TypeError(`on('${event}', listener) needs a function`);
      // A failing listener is reported, not thrown into the lab's redraw, so
      // a bug in the host page cannot leave this lab half drawn.
      const guarded = (...args) => {
        try {
          listener(...args);
        } catch (error) {
          reportError(error);
        }
      };
      if (event === 'change') return state.subscribe(() => guarded(handle.getState()));
      revealListeners.add(guarded);
      return () => revealListeners.delete(guarded);
    },
    link,
    // The sampled models as drawn (copies), or null: their accelerations at
    // the sweep's two ends and at the request, their range and coverage there.
    sampledModels() {
      const samples = latest?.result.samples;
      if (!samples) return null;
      const { atFrom, atTo, atRequest, range, band } = samples;
      return { ...samples, atFrom: atFrom.slice(), atTo: atTo.slice(), atRequest: atRequest.slice(), range: [...range], band: [...band] };
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      revealListeners.clear();
      announcer.destroy();
      table.destroy();
      chart.destroy();
      root.remove();
      mountedIds.delete(id);
    },
  });
  return handle;
}
