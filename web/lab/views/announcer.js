// The lab's polite live region. Once the input has paused, it says what
// changed in the result ("Acceleration range now 0.583 to 1.625 radians per
// second squared, worst error 0.625."), so a screen reader hears what a
// slider did without a word on every keypress. Three decimals: enough to hear
// the band move, short enough to listen to; in certified mode as on screen,
// the exact digits where they are certain and otherwise rounded outward
// ("Certified acceleration range now 0.583 to 1.625 ..., worst error
// 0.625"). Errors are not repeated here: the message beside the control is
// an alert of its own. A hidden part is said to be hidden, so a reveal is
// news too.
import { fixedText, spoken } from './format.js';
import { localNumbers } from '../state/decimal-comma.js';
import { translator } from '../state/i18n.js';

const SETTLE_MS = 600;

const say = (x) => spoken(fixedText(x, 3));

// The result in parts, [subject, value], each compared with what was last said.
function parts({ certified, round, bounds, actual, sweep, shown }, t) {
  const unit = t('unit.acceleration');
  const hidden = t('say.hidden');
  const range = t(certified ? 'say.certifiedRange' : 'say.range');
  if (!bounds) return { band: [range, t('say.noBand')] };
  const band = round.range(bounds.acceleration, bounds.ends?.acceleration, 3);
  const [lo, hi] = [spoken(band.lo), spoken(band.hi)];
  const worst = round.bound(bounds.worstError, bounds.ends?.worstError, 3).text;
  const said = t(shown.readouts ? 'say.bandWorst' : 'say.bandOnly', { lo, hi, unit, worst });
  const selected = actual ? t(actual.insideBox ? 'say.selectedValue' : 'say.selectedOutside', { value: say(actual.acceleration), unit })
    : t('say.none');
  return {
    band: [range, shown.band ? said : hidden],
    selected: [t('say.selected'), shown.selected ? selected : hidden],
    plot: [t('say.plot'), t(sweep ? (shown.band ? 'say.showsBand' : 'say.showsNoBandYet') : 'say.showsNoBand')],
  };
}

// What changed since said, each "now"; if nothing did, the band "still". A
// subject changes too when certified mode or the language is switched.
const samePart = (a, b) => a?.[0] === b[0] && a?.[1] === b[1];
function announcement(current, said, t) {
  const changed = Object.entries(current).filter(([name, part]) => !samePart(said[name], part))
    .map(([, [subject, value]]) => t('say.now', { subject, value }));
  const [subject, value] = current.band;
  const text = changed.length ? changed.join('; ') : t('say.still', { subject, value });
  return `${text.charAt(0).toUpperCase()}${text.slice(1)}.`;
}

const sameShown = (a, b) => Object.keys(a).every((part) => a[part] === b[part]);

export function createAnnouncer(element) {
  let said = null;
  let timer = null;
  let shown = null;
  return {
    render(result) {
      const t = translator(result.lang);
      const current = parts(result, t);
      // A part just hidden takes the last announcement with it at once: it
      // may hold that part's numbers, and the next one waits for a pause.
      if (shown && !sameShown(shown, result.shown)) element.textContent = '';
      shown = result.shown;
      // The lab as it opens is on screen; only changes are news.
      if (said === null) {
        said = current;
        return;
      }
      clearTimeout(timer);
      timer = setTimeout(() => {
        element.textContent = localNumbers(announcement(current, said, t), result.lang);
        said = current;
      }, SETTLE_MS);
    },
    destroy() {
      clearTimeout(timer);
    },
  };
}
