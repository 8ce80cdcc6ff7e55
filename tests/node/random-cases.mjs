// Random cases shared by the suites that compare the WebAssembly core with
// the native one or with an exact reference.

// Seeded, so that a failure can be rerun; 53 random bits per uniform draw.
export function generator(seed) {
  let state = seed >>> 0;
  const next32 = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = Math.imul(state ^ (state >>> 15), state | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (t ^ (t >>> 14)) >>> 0;
  };
  const uniform = () => (next32() * 2 ** 21 + (next32() >>> 11)) / 2 ** 53;
  const between = (lo, hi) => lo + (hi - lo) * uniform();
  return { uniform, between, sign: () => (next32() & 1 ? 1 : -1) };
}

// Mostly valid boxes, some breaking a rule; both velocity signs; commands
// chosen so that many numerator ranges straddle zero.
export function randomCase(r) {
  const jHat = r.between(0.05, 5);
  const bHat = r.between(0, 2);
  const v = r.uniform() < 0.05 ? 0 : r.sign() * r.between(0, 5);
  let box;
  if (r.uniform() < 0.7) {
    const [rJ, rB, dMax] = [r.between(0, 1.1) * jHat, r.between(0, 1.1) * bHat, r.between(-0.1, 2)];
    box = { jHat, bHat, rJ, rB, dMax };
  } else {
    const [jMin, bMin, dMin] = [r.between(-0.1, 3), r.between(-0.1, 2), r.between(-2, 0.1)];
    box = { jHat, bHat, jMin, jMax: jMin + r.between(-0.1, 2), bMin, bMax: bMin + r.between(-0.1, 1),
      dMin, dMax: dMin + r.between(-0.1, 3) };
  }
  // N = tau + offset; between the two offsets' zeros N_min < 0 < N_max.
  const [bLo, bHi] = 'rB' in box ? [bHat - box.rB, bHat + box.rB] : [box.bMin, box.bMax];
  const [dLo, dHi] = 'rB' in box ? [-box.dMax, box.dMax] : [box.dMin, box.dMax];
  const withB = [-bLo * v, -bHi * v];
  const straddling = r.between(-(Math.max(...withB) + dHi), -(Math.min(...withB) + dLo));
  const torque = r.uniform() < 0.6 ? straddling : r.between(-8, 8);
  if (r.uniform() < 0.2) return { ...box, v, torque };
  return { ...box, v, aDes: (torque - bHat * v) / jHat };
}
