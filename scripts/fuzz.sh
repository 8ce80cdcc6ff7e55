#!/usr/bin/env bash
# Builds the fuzz targets (the CMake option ACCEL_FUZZERS, with clang) into
# build/fuzz/ and runs each for FUZZ_SECONDS (default 30), starting from the
# seeds in tests/fuzz/seeds/. The two run side by side, one a core. Exits
# non-zero on a finding; the crashing input is saved in build/fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."

out=build/fuzz
targets=(certified batch)
cmake -S . -B "$out" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DACCEL_FUZZERS=ON -DBUILD_TESTING=OFF >/dev/null
cmake --build "$out" -j "$(nproc)" --target "${targets[@]/%/_fuzz}" >/dev/null

run() {
  local target=$1 corpus="$out/$1-corpus"
  mkdir -p "$corpus"
  # New inputs go to the first corpus folder; the seeds stay as committed.
  "$out/${target}_fuzz" -max_total_time="${FUZZ_SECONDS:-30}" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$out/${target}-" "$corpus" "tests/fuzz/seeds/${target}" >"$out/${target}.log" 2>&1
}

declare -A pids
for target in "${targets[@]}"; do
  echo "fuzz: running ${target}_fuzz for ${FUZZ_SECONDS:-30} s"
  run "$target" &
  pids[$target]=$!
done

failed=0
for target in "${targets[@]}"; do
  status=0
  wait "${pids[$target]}" || status=$?
  log="$out/${target}.log"
  if [ "$status" -ne 0 ]; then
    # The finding's message, its stack and the saved input's name (base64 too, for CI logs).
    tail -n 80 "$log"
    for crash in "$out/${target}"-crash-* "$out/${target}"-leak-* "$out/${target}"-timeout-*; do
      if [ -f "$crash" ]; then echo "fuzz: input $crash (base64): $(base64 -w0 "$crash")"; fi
    done
    echo "fuzz: ${target}_fuzz found a problem (status $status)" >&2
    failed=$status
  else
    tail -n 6 "$log"
  fi
done
exit "$failed"
