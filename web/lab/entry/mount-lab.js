// mountLab(element, options): one lab inside element. A lab owns everything
// under its root: the markup (from template.js), its ids (prefixed with its
// id), its state and its listeners, so two labs on one page never meet; they
// share only the core, whose calls are pure. The page, the embed, the single
// file and every host page mount labs this way. This module is also the
// mount API's bundle entry (build/site/accel-lab.js).
import { releasingExplicit } from '../state/actual-model.js';
import { createActions } from '../exports/actions.js';
import { createAnnouncer } from '../views/announcer.js';
import { withRangeForms } from '../state/beyond-box.js';
import { createBeyondView } from '../views/beyond-box-view.js';
import { createChart } from '../views/chart.js';
import { createChoices } from '../views/choices.js';
import { createControls } from '../views/controls.js';
import { sharedCore } from '../state/core.js';
import { evaluate } from '../state/evaluate.js';
import { showNote } from '../views/note.js';
import { CONTROL_NAMES, DEFAULT_VIEW } from '../state/option-schema.js';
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
import { createReadoutStrip } from '../views/readout-strip.js';
import { translator } from '../state/i18n.js';
import { localNumbers } from '../state/decimal-comma.js';
import { LAB_EVENTS, createLabEvents } from '../state/lab-events.js';
import { lockedChanges, studentPatch } from '../state/locks.js';
import { createLabTools } from '../views/lab-tools.js';
import { translateHats, translateLab } from '../views/lab-text.js';
import { createLockView } from '../views/lock-view.js';
import { createShareDialog } from '../views/share-dialog.js';
import { followTheme, themeOf } from '../views/theme.js';

// Where each quantity's control sits, in order.
const CONTROL_GROUPS = {
  'box-controls': ['jHat', 'rJ', 'bHat', 'rB', 'dMax'],
  'command-controls': ['v', 'aDes'],
  'sweep-controls': ['aFrom', 'aTo'],
  'v-sweep-controls': ['vFrom', 'vTo'],
  'position-controls': ['sJ', 'sB', 'sD'],
  'actual-controls': ACTUAL_KEYS,
  'sample-controls': SAMPLE_KEYS,
  // Beyond the box (beyond-box.js).
  'friction-controls': ['fcMin', 'fcMax', 'fcHat'],
  'error-controls': ['vErr'],
  'j-form-controls': ['pctJ', 'jMin', 'jMax'],
  'b-form-controls': ['pctB', 'bMin', 'bMax'],
  'd-form-controls': ['dMin'],
};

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
  // Sharing and embedding is the teacher's, on the full lab.
  if (view.embed) part('share')?.remove();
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
  // The core first: fetched and compiled (streaming, where served) while
  // the lab builds its markup.
  const loading = sharedCore();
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
  const events = createLabEvents(state);
  // What the student's inputs may set: never a locked value (locks.js).
  const studentState = { ...state, set: (patch) => state.set(studentPatch(state.get(), patch)) };
  const words = () => translator(state.get().lang);
  let lastEdited = null;
  const controls = createControls(idFor, (key, value, text) => {
    lastEdited = key;
    studentState.set(releasingExplicit(typedPatch(key, value, text)));
  });
  for (const [name, keys] of Object.entries(CONTROL_GROUPS)) {
    controls.mount(part(name), keys.filter((key) => view.controls.includes(key)));
  }
  const choices = createChoices(
    { presetList: part('presets'), positionList: part('positions'), resetButton: part('reset') },
    studentState,
    { presets: view.presets, radioName: idFor('position') },
  );
  // A preset button's press is an event of its own (lab-events.js).
  part('presets')?.addEventListener('click', (event) => {
    const slug = event.target.closest('button[data-preset]')?.dataset.preset;
    if (slug) events.applyingPreset(slug, 'button', () => {});
  });
  const switches = createSwitches(part, studentState);
  // A range's form switched keeps its range (beyond-box.js).
  const menus = createMenus(part, { ...studentState, set: (patch) => studentState.set(withRangeForms(state.get(), patch)) });
  const moreSamples = createMoreSamples(part('more-samples'), studentState);
  let latest = null;
  const pinControls = createPinControls({ pin: part('pin'), clear: part('clear-pins') }, studentState, () => Boolean(latest?.result.sweep));
  removeEmpty(root, view);
  const stopTheme = followTheme(root, themeOf(view), () => chart.repaint());
  const lockView = createLockView(root, idFor);
  const tools = createLabTools(part('tools'), {
    idFor, root, embed: view.embed, setLanguage: (lang) => state.set({ lang }),
  });

  const chart = createChart(part('plot'), {
    emptyNote: part('plot-empty'), captionText: part('plot-caption'), description: part('plot-description'),
    legend: part('legend'),
  });
  // The Reveal button moves focus to the caption, which now says what was
  // revealed; the 'reveal' event says who revealed (lab-events.js).
  const waiting = createWaiting({ box: part('waiting'), text: part('waiting-text'), button: part('reveal') }, () => {
    events.revealing('button', () => state.set({ hide: [] }));
    part('plot-caption').focus();
  });
  const readouts = createReadouts(part('readouts'));
  const beyondView = createBeyondView(root);
  const pinReadouts = createPinReadouts({ group: part('pin-readouts'), list: part('pin-list') });
  const sampleReadouts = createSampleReadouts({
    group: part('sample-readouts'), title: part('sample-title'), sentence: part('sample-note'), legend: part('sample-legend'),
    range: root.querySelector('[data-readout="sampled-range"]'), coverage: root.querySelector('[data-readout="sample-coverage"]'),
  });
  const table = createPlotTable({ toggle: part('data-toggle'), region: part('data-table'), bandWords: part('data-band') });
  const announcer = createAnnouncer(part('announcer'));
  const strip = createReadoutStrip(part('readout-strip'), root);
  const link = () => new URL(queryFor(state.get(), view), base).href;
  // The full lab on this case: the state (with what it hides and locks, in
  // its language), without the embed's choice of controls, presets and look.
  const fullLink = () => new URL(queryFor(state.get(), { ...view, embed: false, controls: DEFAULT_VIEW.controls,
    presets: DEFAULT_VIEW.presets, theme: null, events: false }), base).href;
  if (part('share')) createShareDialog(part('share'), { idFor, root, base, state: state.get, view, words });
  const actions = part('actions') && createActions({
    container: part('actions'),
    copyLink: part('copy-link'),
    downloadPng: part('download-png'),
    downloadCsv: part('download-csv'),
    status: part('actions-status'),
    linkField: part('link-field'),
  }, { link, latest: () => latest });

  let shownLang = null;
  // The words, in the lab's language: all of them when it changes.
  function renderWords(current) {
    const t = translator(current.lang);
    if (current.lang !== shownLang) {
      shownLang = current.lang;
      root.lang = current.lang;
      translateLab(root, t);
    }
    tools.render(current.lang, t, fullLink());
    lockView.render(current, t);
    return t;
  }
  controls.sync(state.get());
  choices.sync(state.get());
  switches.sync(state.get());
  menus.sync(state.get());
  moreSamples.sync(state.get());
  pinControls.sync(state.get());
  renderWords(state.get());
  actions?.render({});

  let core;
  try {
    core = await loading;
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
    waiting.render(current.hide, current.lang);
    showNote(part('global-error'), localNumbers(controls.showErrors(result.errors, lastEdited, current.lang).join(' '), current.lang));
    readouts.render(result);
    beyondView.render(current, result);
    sampleReadouts.render(result);
    pinReadouts.render(result);
    part('pin-legend').hidden = !result.pins?.length;
    table.render(result);
    actions?.render(result);
    announcer.render(result);
    strip.render(result);
    translateHats(root, renderWords(current));
  }
  state.subscribe(render);
  render(state.get());
  root.dataset.ready = 'true';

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
      const next = applyState(state.get(), patch);
      const locked = lockedChanges(state.get(), next);
      if (locked.length) throw new TypeError(`${locked.join(', ')} locked; unlock first (unlock(), or setState with lock)`);
      const apply = () => state.set(next);
      if (patch?.preset) events.applyingPreset(patch.preset, 'handle', apply);
      else apply();
    },
    // Locks keys (as lock=), or unlocks them ('all', the default, or a list).
    lock(keys) {
      handle.setState({ lock: keys });
    },
    unlock(keys = 'all') {
      const release = keys === 'all' ? state.get().lock : keys;
      handle.setState({ lock: state.get().lock.filter((key) => !release.includes(key)) });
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
      if (!LAB_EVENTS.includes(event)) throw new TypeError(`unknown lab event ${String(event)}; there are only ${LAB_EVENTS.join(', ')}`);
      if (typeof listener !== 'function') throw new TypeError(`on('${event}', listener) needs a function`);
      return events.on(event, event === 'change' ? () => listener(handle.getState()) : listener);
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
      events.clear();
      stopTheme();
      tools.destroy();
      announcer.destroy();
      table.destroy();
      chart.destroy();
      root.remove();
      mountedIds.delete(id);
    },
  });
  return handle;
}
