// The sampled models beside the band: the range they reach at the current
// request and the share of the band's width they cover (both the core's),
// the sentence that keeps them in their place, the plot's legend entry, and
// the controls' "Add 100 more" button.
import { MAX_SAMPLES, MORE_SAMPLES } from '../state/sampled-models.js';
import { UNIT_TEXT } from '../state/quantities.js';
import { NEAREST, bandText } from './format.js';
import { countText, localNumbers } from '../state/decimal-comma.js';
import { translate } from '../state/i18n.js';

// A share below 1 never reads 100 %: it is cut, not rounded, to a tenth of a percent.
export function coverageText(coverage) {
  const tenths = Math.floor(coverage * 1000) / 10;
  return `${coverage === 1 ? '100' : tenths.toFixed(1)} %`;
}

// "10,000 uniform models (seed 1)", "300 corner models (seed 1)"; a count, not
// a number of the core's, so it is grouped as the language groups digits
// (countText: "10 000" where the decimal mark is a comma).
export function samplesPhrase({ count, distribution, seed }, lang = 'en') {
  const key = `samples.${distribution}${count === 1 ? 'One' : ''}`;
  return translate(lang, key, { count: countText(count, lang), seed });
}

// For the plot's description and the CSV: what the samples reach at the request.
export function samplesSentence(samples, lang = 'en', unit = UNIT_TEXT.acceleration) {
  if (!samples) return '';
  return translate(lang, 'samples.sentence', {
    models: samplesPhrase(samples, lang), range: bandText(...samples.range, unit, NEAREST), coverage: coverageText(samples.coverage),
  });
}

export function createSampleReadouts({ group, range, coverage, sentence, legend, title }) {
  return {
    render({ samples, lang }) {
      group.hidden = !samples;
      legend.hidden = !samples;
      if (!samples) {
        for (const element of [range, coverage]) Object.assign(element, { textContent: '' }).dataset.value = '';
        return;
      }
      range.textContent = localNumbers(bandText(...samples.range, UNIT_TEXT.acceleration, NEAREST), lang);
      range.dataset.value = samples.range.map(String).join(',');
      coverage.textContent = localNumbers(coverageText(samples.coverage), lang);
      coverage.dataset.value = String(samples.coverage * 100);
      title.textContent = translate(lang, 'samples.title', { models: samplesPhrase(samples, lang) });
      sentence.textContent = translate(lang, samples.distribution === 'corners' ? 'samples.atCorners' : 'samples.inside');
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
