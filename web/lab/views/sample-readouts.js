// The sampled models beside the band: the range they reach at the current
// request and the share of the band's width they cover (both the core's),
// the sentence that keeps them in their place, the plot's legend entry, and
// the controls' "Add 100 more" button.
import { MAX_SAMPLES, MORE_SAMPLES } from '../state/sampled-models.js';
import { UNIT_TEXT } from '../state/quantities.js';
import { NEAREST, bandText } from './format.js';

// A share below 1 never reads 100 %: it is cut, not rounded, to a tenth of a percent.
export function coverageText(coverage) {
  const tenths = Math.floor(coverage * 1000) / 10;
  return `${coverage === 1 ? '100' : tenths.toFixed(1)} %`;
}

const INSIDE = 'Samples can only show the band from inside: however many are drawn, no finite set proves where it ends. '
  + 'Its ends come from corners of the box (J at an end, B and d at theirs), which random models almost never hit.';
const AT_CORNERS = 'Corners only: these models reach the band’s ends, because each end is attained at a corner of the box. '
  + 'They still prove nothing about the models between the corners; the four-quotient argument does.';

const KIND = { uniform: 'uniform', corners: 'corner', normal: 'normal' };

// "10,000 uniform models (seed 1)", "300 corner models (seed 1)"
export function samplesPhrase({ count, distribution, seed }) {
  return `${count.toLocaleString('en-US')} ${KIND[distribution]} ${count === 1 ? 'model' : 'models'} (seed ${seed})`;
}

// For the plot's description and the CSV: what the samples reach at the request.
export function samplesSentence(samples, unit = UNIT_TEXT.acceleration) {
  if (!samples) return '';
  return `${samplesPhrase(samples)} are drawn under the band, not as a bound; at the current request they reach `
    + `${bandText(...samples.range, unit, NEAREST)}, ${coverageText(samples.coverage)} of the band’s width.`;
}

export function createSampleReadouts({ group, range, coverage, sentence, legend, title }) {
  return {
    render({ samples }) {
      group.hidden = !samples;
      legend.hidden = !samples;
      if (!samples) {
        for (const element of [range, coverage]) Object.assign(element, { textContent: '' }).dataset.value = '';
        return;
      }
      range.textContent = bandText(...samples.range, UNIT_TEXT.acceleration, NEAREST);
      range.dataset.value = samples.range.map(String).join(',');
      coverage.textContent = coverageText(samples.coverage);
      coverage.dataset.value = String(samples.coverage * 100);
      title.textContent = `Sampled: ${samplesPhrase(samples)}`;
      sentence.textContent = samples.distribution === 'corners' ? AT_CORNERS : INSIDE;
    },
  };
}

// "Add 100 more": grows the sample, and is off at the most the core draws.
export function createMoreSamples(more, state) {
  more?.addEventListener('click', () => {
    const { samples } = state.get();
    if (Number.isFinite(samples)) state.set({ samples: Math.min(MAX_SAMPLES, samples + MORE_SAMPLES) });
  });
  return {
    sync(current) {
      if (more) more.disabled = !(Number.isFinite(current.samples) && current.samples < MAX_SAMPLES);
    },
  };
}
