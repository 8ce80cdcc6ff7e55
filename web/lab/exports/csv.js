// The plotted band as CSV, for a spreadsheet or a notebook: '#' lines naming
// the case (each parameter with its unit, the selected model, the link that
// reopens it), a header row, then one row per plotted request. The values are
// the sweep the core returned for the screen, in shortest round-trip form, so
// a reader parses back exactly the doubles that were drawn: in certified mode
// a_min and a_max are the certified ends, full doubles, not the six-decimal
// text on screen. Units are ASCII because a spreadsheet may not read the file
// as UTF-8.
import { PARAMETER_KEYS, QUANTITIES, UNIT_ASCII } from '../state/quantities.js';

const COLUMNS = ['a_des', 'a_min', 'a_max', 'nominal', 'selected'];

// String(-0) is "0", which would lose the sign the core returned.
const number = (x) => (Object.is(x, -0) ? '-0' : String(x));

const CERTIFIED_LINE = 'certified band: each row\'s [a_min, a_max] contains the exact band for the parameters as '
  + 'typed (each decimal read as an exact real); its ends are full doubles, each on its outer side of the exact value';

function header({ model, certified }, state, link) {
  const lines = [
    'Acceleration band of a robot joint: J a = tau - B v + d under the nominal command tau = Jhat a_des + Bhat v',
    'a_min, a_max bound a over the box J in [jHat - rJ, jHat + rJ], B in [bHat - rB, bHat + rB], d in [-dMax, dMax]',
    ...(certified ? [CERTIFIED_LINE] : []),
    // Certified, each as the text it was read as.
    ...PARAMETER_KEYS.filter((key) => key !== 'aDes').map((key) => {
      const { name, unit } = QUANTITIES[key];
      return `${key} = ${(certified && state.typed[key]) || number(state[key])} ${unit.ascii} (${name})`;
    }),
  ];
  if (model) {
    const { inertia, damping, torque } = UNIT_ASCII;
    lines.push(`selected model: J = ${number(model.j)} ${inertia}, B = ${number(model.b)} ${damping}, `
      + `d = ${number(model.d)} ${torque} (position sJ = ${state.sJ}, sB = ${state.sB}, sD = ${state.sD})`);
  }
  lines.push(`link: ${link}`);
  return lines.map((line) => `# ${line}`);
}

// result is what evaluate() returned for state; it must have a sweep.
export function sweepCsv(result, state, link) {
  const { sweep } = result;
  const columns = [sweep.aDes, sweep.lo, sweep.hi, sweep.nominal, sweep.selected];
  const rows = Array.from(sweep.aDes, (_, i) => columns.map((column) => (column ? number(column[i]) : '')).join(','));
  const names = COLUMNS.map((name) => `${name} [${UNIT_ASCII.acceleration}]`).join(',');
  return `${[...header(result, state, link), names, ...rows].join('\r\n')}\r\n`;
}
