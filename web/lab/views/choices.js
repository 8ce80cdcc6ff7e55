// The named choices: preset buttons, the selected-model position radios and
// the reset button, each only if the view shows it. Which one is active is
// read back from the state, so a slider that leaves a preset also releases
// its button, and a preset set by a link lights its button up. A named
// position clears the explicit model values (actual-model.js); the reset
// sets everything back but what is hidden, so it reveals nothing.
import { releasingExplicit } from '../state/actual-model.js';
import { INITIAL_STATE } from '../state/quantities.js';
import { POSITIONS, PRESETS, matchingPosition, matchingPreset, presetParameters, presetSlug } from '../state/presets.js';

// presets: the slugs of the buttons to show. radioName groups the radios of
// this lab only: radios with one name form one group across the document.
export function createChoices({ presetList, positionList, resetButton }, state, { presets, radioName }) {
  const presetButtons = PRESETS.filter((preset) => presets.includes(presetSlug(preset))).map((preset) => {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'preset';
    button.textContent = preset.name;
    button.dataset.preset = presetSlug(preset);
    button.addEventListener('click', () => state.set(presetParameters(preset)));
    presetList.append(button);
    return { preset, button };
  });

  const positionRadios = positionList ? POSITIONS.map((position, index) => {
    const label = document.createElement('label');
    label.className = 'position';
    const radio = document.createElement('input');
    radio.type = 'radio';
    radio.name = radioName;
    radio.value = String(index);
    radio.addEventListener('change', () => state.set(releasingExplicit(position.at)));
    const name = document.createElement('span');
    name.textContent = position.name;
    label.append(radio, name);
    positionList.append(label);
    return { position, radio };
  }) : [];

  resetButton?.addEventListener('click', () => state.set({ ...INITIAL_STATE, hide: state.get().hide }));

  return {
    sync(current) {
      const preset = matchingPreset(current);
      for (const { preset: candidate, button } of presetButtons) {
        button.setAttribute('aria-pressed', String(candidate === preset));
      }
      const position = matchingPosition(current);
      for (const { position: candidate, radio } of positionRadios) radio.checked = candidate === position;
    },
  };
}
