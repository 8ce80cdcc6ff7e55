// Practice numbers from a seed: the same seed gives the same exercise on any
// machine (lesson.html?practice=1&seed=N). The generator is mulberry32, a
// 32-bit PRNG small enough to restate exactly in docs/lesson.md; each draw
// picks from short lists of round numbers, so every product and sum can be
// worked by hand and every quotient written as a fraction.
//
// The kinds follow the lesson's two exercises and its worked example:
//   inertia only  (r_B = D = 0, as exercise 1),
//   zero command  (a_des = 0 with the whole box, as exercise 2),
//   whole box     (every uncertainty and a nonzero request).

export const MAX_SEED = 2 ** 32 - 1;

export function mulberry32(seed) {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 2 ** 32;
  };
}

const KINDS = ['inertia only', 'zero command', 'whole box'];
const J_HATS = [0.5, 1, 1.5, 2, 2.5, 4];
// r_J at most half of Ĵ, so J_min >= Ĵ/2 > 0.
const R_JS = [0.1, 0.2, 0.25, 0.5, 1];
const B_HATS = [0.1, 0.2, 0.3, 0.4, 0.5];
// r_B at most B̂, so B_min >= 0.
const R_BS = [0.05, 0.1, 0.2];
const D_MAXES = [0.1, 0.2, 0.3, 0.5];
const VELOCITIES = [-3, -2, -1, 1, 2, 3];
const REQUESTS = [-2, -1, -0.5, 0.5, 1, 2];

/** The exercise of seed (an integer in [0, MAX_SEED]): { seed, kind, params }. */
export function practiceCase(seed) {
  if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED) {
    throw new RangeError(`seed must be an integer from 0 to ${MAX_SEED}, got ${seed}`);
  }
  const random = mulberry32(seed);
  const pick = (list) => list[Math.floor(random() * list.length)];
  const kind = pick(KINDS);
  const jHat = pick(J_HATS);
  const rJ = pick(R_JS.filter((r) => r <= jHat / 2));
  const bHat = pick(B_HATS);
  const rB = pick(R_BS.filter((r) => r <= bHat));
  const dMax = pick(D_MAXES);
  const v = pick(VELOCITIES);
  const aDes = pick(REQUESTS);
  const params = { jHat, bHat, rJ, rB, dMax, v, aDes };
  if (kind === 'inertia only') Object.assign(params, { rB: 0, dMax: 0 });
  if (kind === 'zero command') params.aDes = 0;
  return { seed, kind, params };
}

// A seed read from a link: decimal digits only, in range; else undefined.
export function readSeed(text) {
  if (typeof text !== 'string' || !/^\d{1,10}$/.test(text)) return undefined;
  const seed = Number(text);
  return seed <= MAX_SEED ? seed : undefined;
}
