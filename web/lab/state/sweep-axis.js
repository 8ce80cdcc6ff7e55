// What the plot sweeps: the request a_des at the current v (sweep=aDes, the
// default), or the joint's speed v at the current a_des (sweep=v), each over
// its own range. Every line, marker, table, caption and export reads its
// x values, symbol and unit from here, so all of them follow the axis.
import { UNIT_ASCII, UNIT_TEXT } from './quantities.js';

export const SWEEP_AXES = Object.freeze(['aDes', 'v']);

const AXES = {
  aDes: {
    key: 'aDes', rangeKeys: ['aFrom', 'aTo'], symbol: 'a_des', heading: ['a', 'des'],
    unit: UNIT_TEXT.acceleration, ascii: UNIT_ASCII.acceleration, titleKey: 'chart.x',
  },
  v: {
    key: 'v', rangeKeys: ['vFrom', 'vTo'], symbol: 'v', heading: ['v', ''],
    unit: UNIT_TEXT.velocity, ascii: UNIT_ASCII.velocity, titleKey: 'chart.xV',
  },
};

export const axisOf = (state) => AXES[state.sweep];

// The core's sweep call for state's axis: its range argument and the state
// keys of that range's from and to (for messages).
export function sweepRange(state, points) {
  const axis = axisOf(state);
  const [fromKey, toKey] = axis.rangeKeys;
  const range = { from: state[fromKey], to: state[toKey], points };
  return { range: axis.key === 'v' ? { ...range, over: 'v' } : range, keys: { from: fromKey, to: toKey } };
}

// The sweep as the views read it: x, the swept values, beside the core's result.
export const withAxis = (sweep, state) => sweep && { ...sweep, x: sweep[axisOf(state).key], axis: axisOf(state) };
