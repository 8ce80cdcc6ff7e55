// The words of the lab's markup (template.js) in the lab's language: each
// element the template words, by where it sits, and the message it shows,
// or the attribute that holds it. Applied when the lab is built and again
// whenever the language changes; the state and every number stay as they
// are. Elements a view removed are skipped.
import { POSITIONS, presetSlug } from '../state/presets.js';
import { QUANTITIES } from '../state/quantities.js';
import { plainText, setRichText } from './rich-text.js';

const HELP = ['tab', 'arrows', 'shift', 'page', 'ends', 'box', 'positions', 'certified', 'buttons'];
const readoutTerm = (name) => `.readout:has([data-readout="${name}"]) > dt`;

// [selector, message key] pairs, written as rich text.
const TEXTS = [
  ['[data-part="presets-panel"] > .group-title', 'presets.title'],
  ['[data-part="controls-panel"] > h2', 'controls.heading'],
  ['.keyboard-help > summary', 'help.summary'],
  ...HELP.flatMap((name, i) => [
    [`.keyboard-help dl > div:nth-child(${i + 1}) > dt`, `help.${name}.keys`],
    [`.keyboard-help dl > div:nth-child(${i + 1}) > dd`, `help.${name}`],
  ]),
  ['.keyboard-help > p', 'help.after'],
  ['[data-group="rounding"] > legend', 'rounding.legend'],
  ['[data-part="certified"] > span', 'certified.label'],
  ['[data-group="rounding"] > .hint', 'certified.hint'],
  ['[data-group="box"] > legend', 'box.legend'],
  ['[data-group="command"] > legend', 'command.legend'],
  ['[data-part="sweep"] > span', 'sweep.menu'],
  ['[data-part="sweep"] option[value="aDes"]', 'sweep.aDes'],
  ['[data-part="sweep"] option[value="v"]', 'sweep.v'],
  ['.sweep-title:nth-of-type(1)', 'sweep.aDesOver'],
  ['.sweep-title:nth-of-type(2)', 'sweep.vOver'],
  ['[data-part="beyond"] > summary', 'beyond.summary'],
  ['[data-part="beyond-hint"]', 'beyond.hint'],
  ['[data-part="vFrame"] > span', 'beyond.vFrame'],
  ...['v', 'measured'].map((name) => [`[data-part="vFrame"] option[value="${name}"]`, `beyond.vFrame.${name}`]),
  ...[['j', ['pm', 'range', 'pct']], ['b', ['pm', 'range', 'pct']], ['d', ['pm', 'range']]].flatMap(([p, forms]) => [
    [`[data-part="${p}Form"] > span`, `beyond.${p}Form`],
    ...forms.map((form) => [`[data-part="${p}Form"] option[value="${form}"]`, `beyond.${p}Form.${form}`]),
  ]),
  ['[data-group="position"] > legend', 'position.legend'],
  ['[data-group="position"] > p.hint:not([data-part])', 'position.hint'],
  ['[data-part="actual-hint"]', 'actual.hint'],
  ['[data-group="samples"] > legend', 'samples.legend'],
  ['[data-group="samples"] > .hint', 'samples.hint'],
  ['[data-part="sampleDist"] > span', 'samples.distribution'],
  ...['uniform', 'corners', 'normal'].map((name) => [`[data-part="sampleDist"] option[value="${name}"]`, `samples.dist.${name}`]),
  ['[data-part="more-samples"]', 'samples.more'],
  ['[data-part="reset"]', 'reset'],
  ['.figure > h2', 'figure.heading'],
  ['[data-part="reveal"]', 'reveal'],
  ...['band', 'nominal', 'selected'].map((name, i) => [`[data-part="legend"] > li:nth-child(${i + 1}) > span`, `legend.${name}`]),
  ['[data-part="sample-legend"] > span', 'legend.sampled'],
  ['[data-part="pin-legend"] > span', 'legend.pinned'],
  ['[data-part="gap-legend"] > span', 'legend.gap'],
  ['[data-part="legend"] > li:last-child > span', 'legend.marker'],
  ['[data-part="plot-empty"]', 'plot.empty'],
  ['[data-part="copy-link"]', 'actions.copyLink'],
  ['[data-part="share"]', 'actions.share'],
  ['[data-part="download-png"]', 'actions.png'],
  ['[data-part="download-csv"]', 'actions.csv'],
  ['[data-part="pin"]', 'pins.pin'],
  ['[data-part="clear-pins"]', 'pins.clear'],
  ['[data-part="yLock"] > span', 'pins.yLock'],
  ['[data-part="readouts"] > .panel-title', 'readouts.title'],
  ['[data-part="readouts-waiting"]', 'readouts.waiting'],
  [readoutTerm('torque'), 'readout.torque'],
  [readoutTerm('numerator'), 'readout.numerator'],
  [readoutTerm('acceleration'), 'readout.acceleration'],
  [readoutTerm('worst-error'), 'readout.worst'],
  [readoutTerm('pieces'), 'readout.pieces'],
  [readoutTerm('sampled-range'), 'samples.range'],
  [readoutTerm('sample-coverage'), 'samples.coverage'],
  ['[data-part="pin-readouts"] > .readout-subtitle', 'pins.title'],
  ['.readout-group[data-shows="selected"] > .readout-subtitle', 'selected.title'],
  [readoutTerm('selected-j'), 'selected.j'],
  [readoutTerm('selected-b'), 'selected.b'],
  [readoutTerm('selected-d'), 'selected.d'],
  [readoutTerm('selected-acceleration'), 'selected.a'],
  [readoutTerm('selected-error'), 'selected.error'],
  [readoutTerm('selected-inside'), 'selected.inside'],
  ['[data-part="outside-note"]', 'outside.note'],
  ['.candidates-group > .readout-subtitle', 'candidates.title'],
  ['[data-part="data-table"] caption', 'data.caption'],
  ['[data-part="lesson"] > .panel-title', 'lesson.heading'],
  ...['model', 'box', 'band'].map((name, i) => [`[data-part="lesson"] > p:nth-of-type(${i + 1})`, `lesson.${name}`]),
  ['[data-part="lesson"] > .readout-subtitle', 'lesson.try'],
  ...[1, 2, 3, 4].map((n) => [`[data-part="lesson"] .try > li:nth-child(${n})`, `lesson.try${n}`]),
];

// [selector, attribute, message key].
const ATTRIBUTES = [
  ['[data-part="positions"]', 'aria-label', 'positions.label'],
  ['[data-part="plot"]', 'aria-label', 'plot.label'],
  ['[data-part="actions"]', 'aria-label', 'actions.label'],
  ['[data-part="pins"]', 'aria-label', 'pins.label'],
  ['[data-part="link-field"]', 'aria-label', 'actions.linkField'],
];

// The hatted letters' spoken names (hats.js), in the lab's language.
const HAT_NAMES = { J: 'quantity.jHat', B: 'quantity.bHat', F: 'quantity.fcHat' };

export function translateHats(root, t) {
  for (const heard of root.querySelectorAll('.hatted > .visually-hidden')) {
    const key = HAT_NAMES[heard.previousElementSibling?.firstChild?.data];
    if (key && heard.textContent !== t(key)) heard.textContent = t(key);
  }
}

// Every word of root's markup in t's language.
export function translateLab(root, t) {
  for (const [selector, key] of TEXTS) {
    for (const element of root.querySelectorAll(selector)) setRichText(element, t(key));
  }
  for (const [selector, attribute, key] of ATTRIBUTES) {
    for (const element of root.querySelectorAll(selector)) element.setAttribute(attribute, plainText(t(key)));
  }
  for (const control of root.querySelectorAll('.control[data-key]')) {
    control.querySelector('.control-name').textContent = t(`quantity.${control.dataset.key}`);
    const box = control.querySelector('input.number-box');
    if (QUANTITIES[control.dataset.key].initial === null) box.placeholder = t('actual.empty');
  }
  for (const button of root.querySelectorAll('button[data-preset]')) button.textContent = t(`preset.${button.dataset.preset}`);
  for (const label of root.querySelectorAll('label.position')) {
    const position = POSITIONS[Number(label.querySelector('input').value)];
    label.querySelector('span').textContent = t(`position.${presetSlug(position)}`);
  }
  translateHats(root, t);
}
