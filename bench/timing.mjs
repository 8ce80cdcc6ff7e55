// Timing shared by the JS benchmarks: repeated runs, the median, the spread.
// Plain JS with no Node imports, so that a page benchmark can use it too.

// CPU time where the runtime can tell it (Node), as Google Benchmark counts
// native time: on a shared machine wall time also counts other tenants' turns.
const cpuSeconds =
  typeof process === 'object' && typeof process.cpuUsage === 'function'
    ? () => {
        const { user, system } = process.cpuUsage();
        return (user + system) / 1e6;
      }
    : () => performance.now() / 1e3;

// Keeps each call's result observable, so that no engine drops the work.
export let sink = 0;

function seconds(run, calls) {
  const start = cpuSeconds();
  for (let i = 0; i < calls; ++i) sink += run();
  return cpuSeconds() - start;
}

export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
}

/**
 * Times run(), which handles `samples` samples a call and returns a number.
 * A warm-up of about `warmup` seconds lets the JIT and the heap's size settle
 * (a second: at 10^6 samples the heap took that long) and sizes each of the
 * `repetitions` timed runs to about `perRepetition` seconds.
 * Returns nanoseconds a sample: the median and the spread (max - min) / median.
 */
export function measure(run, samples, { repetitions = 7, warmup = 1, perRepetition = 0.15 } = {}) {
  let calls = 0;
  const start = cpuSeconds();
  while (cpuSeconds() - start < warmup) {
    sink += run();
    ++calls;
  }
  const callsPerRepetition = Math.max(1, Math.round((calls * perRepetition) / warmup));
  const perSample = Array.from(
    { length: repetitions },
    () => (seconds(run, callsPerRepetition) / callsPerRepetition / samples) * 1e9,
  );
  const middle = median(perSample);
  return {
    nsPerSample: middle,
    spread: (Math.max(...perSample) - Math.min(...perSample)) / middle,
    repetitions,
  };
}
