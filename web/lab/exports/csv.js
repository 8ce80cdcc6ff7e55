// The plotted band as CSV, for a spreadsheet or a notebook: '#' lines naming
// the case (each parameter with its unit, the selected model, the link that
// reopens it), a header row, then one row per plotted request. The values are
// the sweep the core returned for the screen, in shortest round-trip form, so
// a reader parses back exactly the doubles that were drawn: in certified mode
// a_min and a_max are the certified ends, full doubles, not the six-decimal
// text on screen. Units are ASCII because a spreadsheet may not read the file
// as UTF-8. A hidden part (hidden-parts.js) has no column and no line: the
// file holds no more than the screen shows.
import { POSITION_OF } from '../state/actual-model.js';
import { partsPhrase } from '../state/hidden-parts.js';
import { ACTUAL_KEYS, PARAMETER_KEYS, QUANTITIES, UNIT_ASCII } from '../state/quantities.js';
import { outsidePhrases } from '../views/model-text.js';
import { samplesSentence } from '../views/sample-readouts.js';

// Each column: its name, the part it belongs to, and its values in the sweep.
// The first is the swept quantity's: a_des [rad/s^2], or v [rad/s] (sweep-axis.js).
const COLUMNS = [
  { name: 'swept', values: (sweep) => sweep.x },
  { name: 'a_min', part: 'band', values: (sweep) => sweep.lo },
  { name: 'a_max', part: 'band', values: (sweep) => sweep.hi },
  { name: 'nominal', values: (sweep) => sweep.nominal },
  { name: 'selected', part: 'selected', values: (sweep) => sweep.selected },
];

// String(-0) is "0", which would lose the sign the core returned.
const number = (x) => (Object.is(x, -0) ? '-0' : String(x));

const CERTIFIED_LINE = 'certified band: each row\'s [a_min, a_max] contains the exact band for the parameters as '
  + 'typed (each decimal read as an exact real); its ends are full doubles, each on its outer side of the exact value';

// Where the selected model comes from: its position, or a value given for
// a component ("actualJ = 0.1, position sB = 0.5, sD = -0.5").
function modelSource(state) {
  const given = ACTUAL_KEYS.filter((key) => state[key] !== null).map((key) => `${key} = ${state[key]}`);
  const positions = ACTUAL_KEYS.filter((key) => state[key] === null).map((key) => `${POSITION_OF[key]} = ${state[POSITION_OF[key]]}`);
  return [...given, ...(positions.length ? [`position ${positions.join(', ')}`] : [])].join(', ');
}

function modelLine({ model, actual, bounds }, state) {
  const { inertia, damping, torque } = UNIT_ASCII;
  const where = actual.insideBox ? '' : `; outside the box: ${outsidePhrases(model, actual, bounds.box).join('; ')}`;
  return `selected model: J = ${number(model.j)} ${inertia}, B = ${number(model.b)} ${damping}, `
    + `d = ${number(model.d)} ${torque} (${modelSource(state)})${where}`;
}

function header(result, state, link) {
  const { certified, actual, shown } = result;
  const held = ['band', 'selected'].filter((part) => !shown[part]);
  const lines = [
    'Acceleration band of a robot joint: J a = tau - B v + d under the nominal command tau = Jhat a_des + Bhat v',
    ...(shown.band ? ['a_min, a_max bound a over the box J in [jHat - rJ, jHat + rJ], B in [bHat - rB, bHat + rB], d in [-dMax, dMax]'] : []),
    ...(certified && shown.band ? [CERTIFIED_LINE] : []),
    ...(held.length ? [`hidden until revealed: ${partsPhrase(held)}`] : []),
    ...(result.sweep.axis.key === 'v' ? ['the band over the joint velocity v at a fixed request a_des'] : []),
    // Certified, each as the text it was read as.
    ...PARAMETER_KEYS.filter((key) => key !== result.sweep.axis.key).map((key) => {
      const { name, unit } = QUANTITIES[key];
      return `${key} = ${(certified && state.typed[key]) || number(state[key])} ${unit.ascii} (${name})`;
    }),
  ];
  if (actual && shown.selected) lines.push(modelLine(result, state));
  (result.pins ?? []).forEach(({ label, error }, i) => lines.push(`pin ${i + 1}: ${label}${error ? ` (no band: ${error})` : ''}`));
  if (result.samples) lines.push(samplesSentence(result.samples, 'en', UNIT_ASCII.acceleration).replace(/’/g, "'"));
  lines.push(`link: ${link}`);
  return lines.map((line) => `# ${line}`);
}

// result is what evaluate() returned for state; it must have a sweep.
export function sweepCsv(result, state, link) {
  const { sweep, shown } = result;
  const columns = COLUMNS.filter(({ part }) => !part || shown[part]);
  // Each pin's band at the plotted points, from the core's trajectory bounds.
  const pinned = (result.pins ?? []).flatMap(({ columns: band }, i) => (band ? [
    { name: `pin${i + 1}_min`, values: () => band.lo }, { name: `pin${i + 1}_max`, values: () => band.hi }] : []));
  const all = [...columns, ...pinned];
  const values = all.map((column) => column.values(sweep));
  const rows = Array.from(sweep.x, (_, i) => values.map((column) => (column ? number(column[i]) : '')).join(','));
  const names = all.map(({ name }) => (name === 'swept' ? `${sweep.axis.symbol} [${sweep.axis.ascii}]`
    : `${name} [${UNIT_ASCII.acceleration}]`)).join(',');
  return `${[...header(result, state, link), names, ...rows].join('\r\n')}\r\n`;
}
