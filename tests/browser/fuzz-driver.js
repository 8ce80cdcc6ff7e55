// The fuzz test's driver, run inside the lab's page (fuzz.test.mjs serves it
// and the JS API, bundled on its own, from /__fuzz__/). A seeded stream of
// steps works the lab's real controls through DOM events: slider keys and
// drags, typed text (garbage too, and into the explicit model's boxes),
// preset and position clicks, the reset, the certified switch, the toggles,
// and hiding and revealing parts. After each step the page must show what a
// second, independent core (not the lab's, nor its evaluate code) gives for
// the page's state, or the error that core reports: in certified mode the
// certified bounds and band for the parameters as decimal text (the text last
// typed into a box, where it is still the number's source), printed by that
// core's formatter (an exact value's digits where certain, marked, else the
// enclosure rounded outward); and of a hidden part, nothing.
import { AccelInputError, loadCore } from './api.js';
import { textBeyondDouble } from './typed-numbers.js';

const PARAMETER_KEYS = ['jHat', 'bHat', 'rJ', 'rB', 'dMax', 'v', 'aDes'];
const POSITION_KEYS = ['sJ', 'sB', 'sD'];
const NUMBER_KEYS = [...PARAMETER_KEYS, ...POSITION_KEYS, 'aFrom', 'aTo'];
const SLIDER_KEYS = NUMBER_KEYS.filter((key) => key !== 'aFrom' && key !== 'aTo');
// The selected model's J, B, d given outright: null follows the position.
const ACTUAL_KEYS = { actualJ: 'j', actualB: 'b', actualD: 'd' };
const TYPED_KEYS = [...NUMBER_KEYS, ...Object.keys(ACTUAL_KEYS)];
const PARTS = ['band', 'readouts', 'candidates', 'selected'];
const SWEEP_POINTS = 201;
const UNITS = { torque: 'N·m', inertia: 'kg·m²', damping: 'N·m·s/rad', acceleration: 'rad/s²' };
const KEYS = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight', 'PageUp', 'PageDown', 'Home', 'End'];
const GARBAGE = ['', 'abc', '1e999', '-1e999', '-', '.', '1..2', '<script>window.pwned=1</script>', '0x10', ' 3', '1,5',
  '−1', 'NaN', 'Infinity', '١٢', '1e', '++1', '"\'`', 'javascript:alert(1)', '9'.repeat(400), '0.'.padEnd(10_000, '0')];
const EXTREMES = ['1e308', '-1e308', '5e-324', '-5e-324', '1e-300', '0', '-0', '1e21', '123456789.123456789', '-2.5e-7'];

// mulberry32: small, fast, and the same stream for the same seed everywhere.
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const six = (x) => {
  const text = x.toFixed(6);
  return Number(text) === 0 ? text.replace('-', '') : text;
};
const pick = (object, keys) => Object.fromEntries(keys.map((key) => [key, object[key]]));

// A typed text naming a nonzero number whose double is 0.
const zeroedText = (text) => Number(text) === 0 && /^[^eE]*[1-9]/.test(text);

// What the page must show for state, from the independent core; typed: the
// texts typed into the boxes since their numbers last came from elsewhere.
// Certified, each parameter goes as its typed text where that is another
// real than its double's shortest text (typed-numbers.js), or else as that
// shortest text, which messages show; the selected model stays plain. A
// typed nonzero number that reads as 0 is refused wherever the page holds it
// as a double.
function expected(core, state, typed) {
  const asTyped = (key) => (typed[key] === undefined ? undefined : textBeyondDouble(typed[key], state[key]))
    ?? String(state[key]);
  const nan = TYPED_KEYS.filter((key) => (key in ACTUAL_KEYS ? Number.isNaN(state[key]) : !Number.isFinite(state[key])));
  const zeroed = NUMBER_KEYS.filter((key) => typed[key] !== undefined && zeroedText(typed[key])
    && !(state.certified && PARAMETER_KEYS.includes(key)));
  if (nan.length || zeroed.length) return { nan, zeroed, errors: [] };
  const errors = [];
  const attempt = (call) => {
    try {
      return call();
    } catch (error) {
      if (!(error instanceof AccelInputError)) throw error;
      errors.push(error.lessonMessage);
      return undefined;
    }
  };
  const params = pick(state, PARAMETER_KEYS);
  const asked = state.certified
    ? { ...Object.fromEntries(PARAMETER_KEYS.map((key) => [key, asTyped(key)])), certified: true } : params;
  const bounds = attempt(() => core.bounds(asked));
  if (!bounds) return { nan, zeroed, errors };
  const atPosition = attempt(() => core.selectedModel(params, pick(state, POSITION_KEYS)));
  const model = atPosition && Object.fromEntries(Object.entries(ACTUAL_KEYS)
    .map(([key, component]) => [component, state[key] ?? atPosition[component]]));
  const actual = model && attempt(() => core.actual(params, model));
  // The plot sweeps a_des or v (sweep=v); x is the swept values.
  const range = state.sweep === 'v' ? { from: state.vFrom, to: state.vTo, points: SWEEP_POINTS, over: 'v' }
    : { from: state.aFrom, to: state.aTo, points: SWEEP_POINTS };
  const swept = attempt(() => core.sweep(asked, actual ? { ...range, model } : range));
  const sweep = swept && { ...swept, x: swept[state.sweep] };
  return { nan, zeroed, errors, bounds, model, actual, sweep };
}

// How a value prints: plain to the nearest; certified by the core's
// formatEnclosure, [text, marked certified].
function printerOf(core, certified) {
  const bracket = (pair) => `[${pair.join(', ')}]`;
  if (!certified) {
    return { value: (x) => [six(x), false], range: (pair) => [bracket(pair.map(six)), false], bound: (x) => [six(x), false],
      band: (lo, hi) => [six(lo), six(hi)] };
  }
  const text = (pair) => core.formatEnclosure(pair, 6);
  const value = (pair) => {
    const { digits, lo, hi } = text(pair);
    return digits === null ? [bracket([lo, hi]), false] : [digits, true];
  };
  return {
    value,
    range(hull, [min, max]) {
      const [low, high] = [text(min).digits, text(max).digits];
      if (low === null || high === null) return [bracket([text(hull).lo, text(hull).hi]), false];
      return [bracket([low, high]), true];
    },
    bound: (x, enclosure) => (text(enclosure).digits === null ? [`at most ${text([x, x]).hi}`, false] : value(enclosure)),
    band: (lo, hi) => [text([lo, hi]).lo, text([lo, hi]).hi],
  };
}

// The readouts' [text, data-value, marked] the expected result gives; a
// hidden group shows none of them. Outside the box, the words are checked apart.
function expectedReadouts({ bounds: all, model: any, actual: response }, print, hide) {
  const bounds = !hide.includes('readouts') && all;
  const [model, actual] = hide.includes('selected') ? [] : [any, response];
  const one = (x, u) => [`${six(x)} ${u}`, String(x), false];
  const none = ['—', '', false];
  const bound = (readout) => (bounds ? readout() : none);
  const ends = bounds?.ends ?? {};
  const shown = (value, [text, marked], u) => [`${text} ${u}`, String(value), marked];
  return {
    torque: bound(() => shown(bounds.torque, print.value(bounds.torque), UNITS.torque)),
    numerator: bound(() => shown(bounds.numerator, print.range(bounds.numerator, ends.numerator), UNITS.torque)),
    acceleration: bound(() => shown(bounds.acceleration, print.range(bounds.acceleration, ends.acceleration),
      UNITS.acceleration)),
    'worst-error': bound(() => shown(bounds.worstError, print.bound(bounds.worstError, ends.worstError), UNITS.acceleration)),
    'selected-j': model ? one(model.j, UNITS.inertia) : none,
    'selected-b': model ? one(model.b, UNITS.damping) : none,
    'selected-d': model ? one(model.d, UNITS.torque) : none,
    'selected-acceleration': actual ? one(actual.acceleration, UNITS.acceleration) : none,
    'selected-error': actual ? one(actual.error, UNITS.acceleration) : none,
    'selected-inside': actual ? [actual.insideBox ? 'inside the box' : null, String(actual.insideBox), false] : none,
  };
}

const sameNumbers = (a, b) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));

// Every difference between the page and want, as text; empty when they agree.
function differences(root, lab, state, want, core) {
  const found = [];
  const print = printerOf(core, state.certified);
  const marked = (element) => element.querySelector('.certified-mark') !== null;
  const shown = Object.fromEntries([...root.querySelectorAll('[data-readout]')].map((e) => [e.dataset.readout, e]));
  const hidden = (part) => state.hide.includes(part);
  for (const [name, [text, value, mark]] of Object.entries(expectedReadouts(want, print, state.hide))) {
    const element = shown[name];
    // null: the ranges the model leaves, in words (J = ... is below J_min = ...).
    const words = text === null ? /^[JBd] = \S+ is (below|above) \S+ = \S+(; [JBd] = \S+ is (below|above) \S+ = \S+)*$/ : null;
    const wrong = words ? !words.test(element.textContent) : element.textContent !== text;
    if (wrong || element.dataset.value !== value || marked(element) !== mark) {
      found.push(`${name}: shows "${element.textContent}" (${element.dataset.value}${marked(element) ? ', marked' : ''}), `
        + `the core gives "${text}" (${value}${mark ? ', marked' : ''})`);
    }
  }
  for (const cell of root.querySelectorAll('[data-candidate]')) {
    const [numerator, inertia] = cell.dataset.candidate.split('-');
    const candidate = !hidden('candidates') && want.bounds?.candidates.find((c) => c.numerator === numerator && c.inertia === inertia);
    const attains = candidate ? [candidate.attainsMin && 'min', candidate.attainsMax && 'max'].filter(Boolean).join(' ') : undefined;
    // Certified, a candidate is [lo, hi], whose String() is "lo,hi".
    const [text, mark] = candidate ? print.value(candidate.acceleration) : ['—', false];
    if (cell.dataset.value !== (candidate ? String(candidate.acceleration) : '') || cell.dataset.attains !== attains
      || cell.textContent !== text || marked(cell) !== mark) {
      found.push(`candidate ${cell.dataset.candidate}: "${cell.textContent}" ${cell.dataset.value} ${cell.dataset.attains}`);
    }
  }
  // The note beside the readouts shows while certified mode is on, and in plain
  // mode where the core's error bound reaches the sixth decimal shown.
  const bound = want.bounds?.errorBound;
  const rounding = Boolean(bound) && Math.max(...bound.acceleration, bound.worstError ?? 0) >= 5e-7;
  const noted = !hidden('readouts') && (state.certified || rounding);
  if (root.querySelector('[data-part="certified-note"]').hidden === noted) found.push('the readouts\' note');
  if (root.querySelector('[data-part="certified"] input').checked !== state.certified) found.push('the certified switch');
  // The messages: "Enter a number." beside each empty box, the core's message somewhere in the lab.
  // Each as a student reads it: a hatted letter (hats.js) as the letter and its hat, not its spoken name.
  const seen = (element) => {
    const copy = element.cloneNode(true);
    for (const hatted of copy.querySelectorAll('.hatted')) hatted.replaceWith(`${hatted.querySelector('.hat').firstChild.data}\u0302`);
    return copy.textContent.normalize('NFC');
  };
  const messages = [...root.querySelectorAll('.control-message, [data-part="global-error"]')].map(seen).join(' ');
  for (const key of want.nan) {
    if (root.querySelector(`#lab-${key}-message`).textContent !== 'Enter a number.') found.push(`no "Enter a number." beside ${key}`);
  }
  for (const key of want.zeroed) {
    if (!/rounds to 0/.test(root.querySelector(`#lab-${key}-message`).textContent)) found.push(`no "rounds to 0" beside ${key}`);
  }
  for (const message of want.errors) if (!messages.includes(message)) found.push(`the core's message is not shown: ${message}`);
  if (!want.nan.length && !want.zeroed.length && !want.errors.length && messages.trim()) {
    found.push(`a message with no error: ${messages.trim()}`);
  }
  // The plot: the core's sweep, or nothing.
  const sets = Object.fromEntries(lab.chart.data.datasets.map((set) => [set.label, set.data]));
  const { sweep } = want;
  const band = hidden('band') ? {} : sweep;
  for (const [label, ys] of [['a_min', band?.lo], ['a_max', band?.hi], ['nominal a', sweep?.nominal],
    ['selected a', hidden('selected') ? undefined : sweep?.selected]]) {
    const data = sets[label];
    // An infinite certified end is drawn at the plot's edge and keeps its value (chart.js).
    if (!sameNumbers(data.map((p) => p.value ?? p.y), ys ? Array.from(ys) : []) || (ys && !sameNumbers(data.map((p) => p.x), Array.from(sweep.x)))) {
      found.push(`the plotted ${label} is not the core's sweep`);
    }
  }
  // The data table on screen follows every step (out of sight it waits for a pause).
  const table = root.querySelector('[data-part="data-table"]');
  const rows = table.querySelector('tbody').rows;
  if (table.classList.contains('visually-hidden')) { /* checked once the input settles */ } else if (rows.length !== (sweep?.x.length ?? 0)) {
    found.push(`the data table has ${rows.length} rows`);
  } else if (sweep && !hidden('band') && rows[rows.length - 1].cells[2].textContent !== print.band(sweep.lo.at(-1), sweep.hi.at(-1))[1]) {
    found.push('the data table\'s last row');
  }
  // Each input shows the state; an explicit model value that is absent, an empty box.
  for (const key of TYPED_KEYS) {
    const box = root.querySelector(`#lab-${key}-box`);
    if (state[key] === null) {
      if (box.value !== '') found.push(`the ${key} box shows "${box.value}", the state holds null`);
      continue;
    }
    if (!Object.is(box.valueAsNumber, state[key]) && !(Number.isNaN(state[key]) && box.value === '')) {
      found.push(`the ${key} box shows "${box.value}", the state holds ${state[key]}`);
    }
  }
  return found;
}

export async function createFuzzer(seed, wasmUrl) {
  const core = await loadCore({ wasmUrl });
  const next = random(seed);
  const choose = (items) => items[Math.floor(next() * items.length)];
  const root = document.querySelector('.accel-lab');
  const lab = window.accelLab;
  const el = (selector) => root.querySelector(selector);
  const errors = [];
  addEventListener('error', (event) => errors.push(event.message));
  addEventListener('unhandledrejection', (event) => errors.push(String(event.reason)));

  const dispatch = (element, type) => element.dispatchEvent(new Event(type, { bubbles: true }));
  // The text each box was last typed with, dropped when its number comes from elsewhere.
  const typed = {};
  const forget = (keys) => keys.forEach((key) => delete typed[key]);
  const plausible = (key) => {
    const slider = el(`#lab-${key}-slider`);
    const [min, max] = slider ? [Number(slider.min), Number(slider.max)] : [-5, 5];
    const span = max - min || 1;
    return (min - 0.1 * span + next() * 1.2 * span).toFixed(Math.floor(next() * 7));
  };

  // Each step: what it did, for the failure message, and a check of the
  // state it must have left that the core cannot judge.
  const steps = [
    [30, () => {
      const key = choose(SLIDER_KEYS);
      const slider = el(`#lab-${key}-slider`);
      const before = lab.getState()[key];
      const init = { key: choose(KEYS), shiftKey: next() < 0.3, bubbles: true, cancelable: true };
      slider.dispatchEvent(new KeyboardEvent('keydown', init));
      forget([key]);
      const after = lab.getState()[key];
      const [min, max] = [Number(slider.min), Number(slider.max)];
      const up = ['ArrowRight', 'ArrowUp', 'PageUp'].includes(init.key);
      const ok = init.key === 'Home' ? after === min : init.key === 'End' ? after === max
        : Number.isNaN(before) || (up ? after >= Math.min(before, max) : after <= Math.max(before, min));
      return [`${init.shiftKey ? 'Shift+' : ''}${init.key} on the ${key} slider (${before} → ${after})`, ok];
    }],
    [12, () => {
      const key = choose(SLIDER_KEYS);
      const slider = el(`#lab-${key}-slider`);
      const [min, max] = [Number(slider.min), Number(slider.max)];
      slider.value = String(min + next() * (max - min));
      const raw = slider.valueAsNumber;
      dispatch(slider, 'input');
      dispatch(slider, 'change');
      forget([key]);
      const after = lab.getState()[key];
      return [`drag the ${key} slider to ${raw} (→ ${after})`, after >= min && after <= max];
    }],
    [28, () => {
      const key = choose(TYPED_KEYS);
      const roll = next();
      const text = roll < 0.8 ? plausible(key) : roll < 0.9 ? choose(EXTREMES) : choose(GARBAGE);
      const box = el(`#lab-${key}-box`);
      box.value = text;
      // An explicit model value's box left empty (a value the box refuses is emptied) holds null.
      const value = key in ACTUAL_KEYS && box.value === '' ? null : box.valueAsNumber;
      if (box.value === '') forget([key]);
      else typed[key] = box.value;
      dispatch(box, 'input');
      dispatch(box, 'change');
      return [`type "${text.length > 40 ? `${text.slice(0, 40)}…` : text}" into ${key}`, Object.is(lab.getState()[key], value)];
    }],
    [12, () => {
      const button = choose([...root.querySelectorAll('[data-preset]')]);
      button.click();
      forget(PARAMETER_KEYS);
      return [`click preset ${button.dataset.preset}`, button.getAttribute('aria-pressed') === 'true'];
    }],
    [8, () => {
      const radio = choose([...root.querySelectorAll('input[type="radio"]')]);
      radio.click();
      forget(POSITION_KEYS);
      return [`pick position ${radio.value}`, radio.checked];
    }],
    [3, () => {
      el('[data-part="reset"]').click();
      forget(NUMBER_KEYS);
      return ['reset', lab.getState().jHat === 1 && lab.getState().aTo === 2];
    }],
    [5, () => {
      const before = lab.getState().certified;
      el('[data-part="certified"] input').click();
      return [`switch certified ${before ? 'off' : 'on'}`, lab.getState().certified === !before];
    }],
    [5, () => {
      // Hide some parts through the handle, or reveal them (the button when it shows).
      const roll = next();
      const parts = PARTS.filter(() => next() < 0.4);
      const button = el('[data-action="reveal"]');
      if (roll < 0.5) lab.hide(parts);
      else if (roll < 0.8 && !button.closest('[hidden]')) button.click();
      else lab.reveal();
      const now = lab.getState().hide;
      const wanted = roll < 0.5 ? parts : [];
      return [roll < 0.5 ? `hide ${parts.join(',') || 'nothing'}` : 'reveal', now.join() === wanted.join()];
    }],
    [8, () => {
      const toggle = choose([el('[data-part="data-toggle"]'), el('.keyboard-help summary')]);
      const before = JSON.stringify(lab.getState());
      toggle.click();
      return [`toggle "${toggle.textContent}"`, JSON.stringify(lab.getState()) === before];
    }],
  ];
  const total = steps.reduce((sum, [weight]) => sum + weight, 0);
  const draw = () => {
    let roll = next() * total;
    return steps.find(([weight]) => (roll -= weight) < 0)[1];
  };

  let count = 0;
  // How many steps ended with a band, with only the readouts, with nothing;
  // how many of them certified.
  const seen = { band: 0, readouts: 0, none: 0, certified: 0 };
  return {
    // Runs n steps; stops at the first failure and says where.
    run(n) {
      for (let i = 0; i < n; i++) {
        count += 1;
        const [did, ok] = draw()();
        const state = lab.getState();
        const want = expected(core, state, typed);
        seen[want.sweep ? 'band' : want.bounds ? 'readouts' : 'none'] += 1;
        if (state.certified) seen.certified += 1;
        const found = ok ? differences(root, lab, state, want, core) : [`the step left the state wrong: ${JSON.stringify(state)}`];
        if (errors.length) found.push(...errors.splice(0).map((message) => `uncaught: ${message}`));
        if ('pwned' in window) found.push('a typed value ran as script');
        if (found.length) return { failed: { step: count, did, found, state } };
      }
      return { steps: count, seen };
    },
    // The JS heap after a collection, the lab's WebAssembly memory, and the
    // independent core's malloc and handle counts.
    memory() {
      window.gc();
      return {
        jsHeap: performance.memory.usedJSHeapSize,
        labWasm: window.wasmMemories.map((memory) => memory.buffer.byteLength),
        core: core.memoryUsage(),
      };
    },
  };
}
