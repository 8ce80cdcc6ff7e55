#!/usr/bin/env bash
# The benchmarks (npm run bench; not part of npm test). Builds the native
# benchmarks, the WebAssembly core with and without SIMD, and the page; runs
# each step, each writing build/bench/STEP.json (its own table goes to
# build/bench/STEP.log), then prints one table of every target, with every
# figure in build/bench/results.{json,md}.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/ensure-deps.sh
if ! dpkg-query -W -f='${Status}' libbenchmark-dev 2>/dev/null | grep -q 'install ok installed'; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "bench: needs libbenchmark-dev (Google Benchmark); install it or run as root" >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libbenchmark-dev >/dev/null
fi

echo "== Build: build/bench/native (benchmarks on), build/wasm and build/wasm-simd"
cmake -S . -B build/bench/native -DCMAKE_BUILD_TYPE=Release -DACCEL_BENCHMARKS=ON \
  -DBUILD_TESTING=OFF >/dev/null
cmake --build build/bench/native -j "$(nproc)" >/dev/null
# Debian's emcc runs its JS tools with the system node, which needs this path.
export NODE_PATH=/usr/share/nodejs
for variant in wasm:OFF wasm-simd:ON; do
  dir="build/${variant%%:*}"
  emcmake cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DACCEL_WASM_SIMD="${variant##*:}" >/dev/null
  cmake --build "$dir" -j "$(nproc)" >/dev/null
done
mkdir -p build/bench

# glibc gives freed arrays back to the kernel, and a fresh page costs this VM
# about 10 µs (core_bench measures it): without these every call of every
# contender would time page faults rather than the bound.
export GLIBC_TUNABLES=glibc.malloc.trim_threshold=4294967295:glibc.malloc.mmap_threshold=33554432

steps=()
echo "== Native: the core against the hand-written loop (Google Benchmark, CPU time)"
build/bench/native/bench/core_bench --benchmark_repetitions=7 --benchmark_min_time=0.2 \
  --benchmark_display_aggregates_only=true \
  --benchmark_out=build/bench/native.json --benchmark_out_format=json >build/bench/native.log
steps+=(build/bench/native.json)

echo "== WebAssembly in Node: the JS API against a plain-JS loop"
# V8's concurrent GC threads, competing for the two shared cores, made the
# small-array figures vary fivefold between runs; on the main thread the GC
# is still timed, and the figures repeat.
node --single-threaded-gc bench/wasm_bench.mjs >build/bench/wasm.log
steps+=(build/bench/wasm.json)

echo "== The CLI: accel-bounds --trajectory end to end"
node bench/cli_bench.mjs build/bench/native/accel-bounds >build/bench/cli.log
steps+=(build/bench/cli.json)

echo "== The page in Chromium: slider to redraw, cold load, bytes"
node scripts/build-site.mjs >/dev/null
# Chromium runs with glibc's usual settings, as on a student's machine.
env -u GLIBC_TUNABLES node bench/page_bench.mjs >build/bench/page.log
steps+=(build/bench/page.json)

echo "== All figures"
node bench/report.mjs "${steps[@]}"
