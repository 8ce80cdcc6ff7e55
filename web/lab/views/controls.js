// Labelled controls for numeric quantities: a slider and a number box kept in
// sync (drag for a feel, type for a precise value), the unit, and a slot for
// the core's message when the value breaks a rule. The sliders' keys and
// drags go through slider-steps.js. A quantity whose initial value is null
// (an explicit model value) may be left empty: its box then says what it
// follows instead. In a language that writes a decimal comma the box is a
// text box (inputmode decimal), as a number box would read "0,2" by the
// browser's locale, not the lab's: it shows the value with a comma and reads
// a typed "0,2" as the text "0.2" (decimal-comma.js), so certified mode gets
// the digits as typed; its ↓ ↑ step as a number box's do.
import { invariantNumber, localNumber, localNumbers, usesDecimalComma } from '../state/decimal-comma.js';
import { decimalsOf, fixedText, spoken } from './format.js';
import { hatNodes } from './hats.js';
import { translator } from '../state/i18n.js';
import { QUANTITIES, UNIT_SPOKEN } from '../state/quantities.js';
import { fineStep, inputTarget, keyTarget } from './slider-steps.js';
import { DECIMAL } from '../state/typed-numbers.js';
import { createControlMarkup } from './template.js';

// "requested acceleration 1.00 radians per second squared": the value with
// its step's decimals, or all of its own if it has more (a typed 0.123456).
// t: the lab's words (the name and the unit said in its language).
function valueText(key, value, t) {
  const spec = QUANTITIES[key];
  const name = t(`quantity.${key}`);
  if (!Number.isFinite(value)) return t('quantity.notANumber', { name });
  const fixed = fixedText(value, decimalsOf(spec.step));
  const text = Number(fixed) === value ? fixed : String(value);
  const unit = Object.keys(UNIT_SPOKEN).find((kind) => UNIT_SPOKEN[kind] === spec.unit.spoken && spec.unit.spoken);
  return [name, spoken(text), unit && t(`unit.${unit}`)].filter(Boolean).join(' ');
}

// The box's number and its invariant text: a number box's value, or the
// typed text read in the lab's language (NaN when it is no number).
function readBox(box) {
  if (box.type === 'number') return { value: box.valueAsNumber, text: box.value };
  const text = invariantNumber(box.value, box.dataset.lang);
  return { value: DECIMAL.test(text) ? Number(text) : NaN, text };
}

// A number box in English, a text box where the decimal mark is a comma.
function setBoxLanguage(box, lang) {
  if (box.dataset.lang === lang) return;
  const { value } = readBox(box);
  box.dataset.lang = lang;
  box.type = usesDecimalComma(lang) ? 'text' : 'number';
  box.value = Number.isNaN(value) ? '' : localNumber(String(value), lang);
}

// The slider's range and where it starts from: the state's value, or the
// thumb's while the box holds no number.
function rangeOf(control) {
  const { slider, spec, value } = control;
  return {
    value: Number.isFinite(value) ? value : slider.valueAsNumber,
    min: Number(slider.min),
    max: Number(slider.max),
    step: spec.step,
  };
}

function fillSymbol(element, symbol) {
  if (!symbol) {
    element.querySelector('.symbol').remove();
    return;
  }
  // The label says the quantity's name just after: a hat is only seen.
  element.querySelector('.symbol-base').replaceChildren(...hatNodes(symbol[0], { spoken: false }));
  element.querySelector('sub').textContent = symbol[1];
}

function buildControl(key, idFor, onInput) {
  const spec = QUANTITIES[key];
  const root = createControlMarkup();
  const label = root.querySelector('label');
  const slider = root.querySelector('input[type="range"]');
  const box = root.querySelector('input.number-box');
  const message = root.querySelector('.control-message');
  const ids = Object.fromEntries(['label', 'slider', 'box', 'message'].map((part) => [part, idFor(`${key}-${part}`)]));

  root.dataset.key = key;
  fillSymbol(label, spec.symbol);
  label.querySelector('.control-name').textContent = spec.name;
  label.id = ids.label;
  root.querySelector('.unit').textContent = spec.unit.text;
  message.id = ids.message;
  box.id = ids.box;
  box.step = String(spec.step);
  box.setAttribute('aria-labelledby', ids.label);
  box.setAttribute('aria-describedby', ids.message);
  // valueAsNumber is NaN for an empty or half-typed box; the state keeps
  // it, so the band disappears instead of showing the previous value. An
  // optional box left empty (not half typed) holds null. The text goes too:
  // certified mode reads a number as typed.
  const optional = spec.initial === null;
  if (optional) box.placeholder = spec.emptyText;
  const boxValue = () => (optional && box.value.trim() === '' && !box.validity.badInput ? null : readBox(box).value);
  box.addEventListener('input', () => onInput(key, boxValue(), readBox(box).text));
  // A text box steps by ↓ ↑ as a number box does, from the value it holds.
  box.addEventListener('keydown', (event) => {
    if (box.type === 'number' || box.readOnly || !['ArrowUp', 'ArrowDown'].includes(event.key)) return;
    const { key: pressed, ctrlKey, altKey, metaKey } = event;
    const to = keyTarget({ key: pressed, shiftKey: false, ctrlKey, altKey, metaKey },
      { value: Number.isFinite(control.value) ? control.value : 0, min: -Infinity, max: Infinity, step: spec.step });
    if (to === undefined) return;
    event.preventDefault();
    onInput(key, to);
  });

  const control = { key, spec, root, slider: null, box, message, inputs: [box], value: NaN };
  if (spec.slider === false) {
    slider.remove();
    label.htmlFor = ids.box;
    return control;
  }
  slider.id = ids.slider;
  label.htmlFor = ids.slider;
  slider.step = String(fineStep(spec.step));
  if (spec.min !== undefined) Object.assign(slider, { min: String(spec.min), max: String(spec.max) });
  slider.setAttribute('aria-describedby', ids.message);
  slider.addEventListener('keydown', (event) => {
    const to = keyTarget(event, rangeOf(control));
    if (to === undefined) return;
    event.preventDefault();
    onInput(key, to);
  });
  // A drag starts on the slider and may end anywhere.
  let dragging = false;
  const endDrag = () => { dragging = false; };
  slider.addEventListener('pointerdown', () => {
    dragging = true;
    for (const type of ['pointerup', 'pointercancel']) addEventListener(type, endDrag, { once: true });
  });
  slider.addEventListener('input', () => {
    onInput(key, inputTarget(slider.valueAsNumber, rangeOf(control), dragging));
    // When the value did not change, nothing redrew: put the thumb back on it.
    if (Number.isFinite(control.value)) slider.value = String(control.value);
  });
  Object.assign(control, { slider, inputs: [box, slider] });
  return control;
}

function syncControl(control, state) {
  const value = state[control.key];
  control.value = value;
  const { slider, box, spec } = control;
  setBoxLanguage(box, state.lang);
  // Rewriting the box while its text already means this value would move the
  // caret and eat a trailing "0" the student is typing. A text the number was
  // typed as (from a link) is shown as typed.
  const typed = state.typed[control.key];
  const absent = value === null || Number.isNaN(value);
  const boxHolds = Object.is(readBox(box).value, value) || (value === null && box.value === '');
  if (!boxHolds || (typed !== undefined && readBox(box).text !== typed)) box.value = localNumber(typed ?? (absent ? '' : String(value)), state.lang);
  if (!slider) return;
  if (spec.rangeKeys) {
    const [min, max] = spec.rangeKeys.map((key) => state[key]);
    if (min < max) Object.assign(slider, { min: String(min), max: String(max) });
  }
  if (Number.isFinite(value)) slider.value = String(value);
  slider.setAttribute('aria-valuetext', localNumbers(valueText(control.key, value, translator(state.lang)), state.lang));
}

// idFor makes the lab's ids, so two labs' controls never share one.
export function createControls(idFor, onInput) {
  const controls = new Map();
  return {
    // Builds the controls for keys into container, in that order.
    mount(container, keys) {
      for (const key of keys) {
        const control = buildControl(key, idFor, onInput);
        controls.set(key, control);
        container.append(control.root);
      }
    },
    sync(state) {
      for (const control of controls.values()) syncControl(control, state);
    },
    // Puts each message beside the control it names that the student touched
    // last (or the last one it names), marks every named control invalid, and
    // returns the messages that name no control.
    showErrors(errors, lastEdited, lang = 'en') {
      const messages = new Map();
      const invalid = new Set();
      const unplaced = [];
      for (const { message, keys } of errors) {
        const named = keys.filter((key) => controls.has(key));
        if (named.length === 0) {
          unplaced.push(message);
          continue;
        }
        const target = named.includes(lastEdited) ? lastEdited : named.at(-1);
        messages.set(target, [...(messages.get(target) ?? []), message]);
        named.forEach((key) => invalid.add(key));
      }
      for (const [key, control] of controls) {
        // The core's messages name Ĵ and B̂ (AccelInputError.lessonMessage), hatted as everywhere.
        control.message.replaceChildren(...hatNodes(localNumbers((messages.get(key) ?? []).join(' '), lang)));
        control.root.classList.toggle('is-invalid', invalid.has(key));
        control.inputs.forEach((input) => input.setAttribute('aria-invalid', String(invalid.has(key))));
      }
      return unplaced;
    },
  };
}
