// The parts a lab can hold back until the student reveals them (hide=...),
// so that a teacher or a lesson can ask for a prediction first. A hidden part
// is not rendered at all: its numbers are in no element, attribute, table,
// caption, announcement or export, which is more than hiding it from sight.
export const HIDEABLE_PARTS = Object.freeze(['band', 'readouts', 'candidates', 'selected']);

// How the waiting note names each part.
export const PART_WORDS = Object.freeze({
  band: 'the band',
  readouts: 'the readouts at a_des',
  candidates: 'the four candidates',
  selected: 'the selected model',
});

// { band: true, ... }: which parts the lab shows now.
export const shownParts = (hide) => Object.freeze(Object.fromEntries(HIDEABLE_PARTS.map((part) => [part, !hide.includes(part)])));

// "the band, the readouts at a_des and the selected model"
export function partsPhrase(parts) {
  const words = HIDEABLE_PARTS.filter((part) => parts.includes(part)).map((part) => PART_WORDS[part]);
  return words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} and ${words.at(-1)}`;
}
