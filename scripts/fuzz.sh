#!/usr/bin/env bash
# Builds the fuzz targets (libFuzzer, ASan, UBSan) into build/fuzz/ and runs
# each for FUZZ_SECONDS (default 30):
#   certified_fuzz  certified bounds and decimal intervals vs an exact rational reference
#   batch_fuzz      the --batch line parser and the core's validation on arbitrary input
# Exits non-zero on a finding; the crashing input is saved in build/fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."

out=build/fuzz
flags=(-std=c++20 -O1 -g -ffp-contract=off -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -Icore/include -Icli)
core=(core/src/*.cpp)
cli=(cli/batch.cpp cli/json_line.cpp cli/json_writer.cpp cli/report.cpp)
mkdir -p "$out"/certified-corpus "$out"/batch-corpus

echo "fuzz: building $out/certified_fuzz and $out/batch_fuzz"
clang++ "${flags[@]}" tests/fuzz/certified_fuzz.cpp "${core[@]}" -lgmpxx -lgmp \
  -o "$out/certified_fuzz" &
clang++ "${flags[@]}" tests/fuzz/batch_fuzz.cpp "${core[@]}" "${cli[@]}" -o "$out/batch_fuzz" &
wait -n && wait -n

# Seeds for certified_fuzz: the lesson's default case in both forms and with
# both commands (a mode byte: 1 half-widths, 2 a_des; then little-endian
# doubles), and two decimals.
seed() { perl -e 'print pack("C", shift) . pack("d<*", @ARGV)' -- "$@"; }
c="$out/certified-corpus"
seed 3 1 0.2 0.2 0.1 0.2 1 1 >"$c/half-widths-a-des"
seed 1 1 0.2 0.2 0.1 0.2 1 1.2 >"$c/half-widths-torque"
seed 2 1 0.2 0.8 0.4 0.1 0.2 -0.2 0.4 1 1 >"$c/ranges-a-des"
seed 0 1 0.2 0.8 0.4 0.1 0.2 -0.2 0.4 1 1.2 >"$c/ranges-torque"
printf '\x04-1.625e-3' >"$c/decimal"
printf '\x042.4703282292062327208828439643411068618252990130716238221279284125e-324' \
  >"$c/decimal-half-subnormal"
# Seeds for batch_fuzz: a good line and a broken one (mode byte 0), certified
# lines (mode byte 0, and 2: as after --certified --batch), and the lesson's
# box as doubles (mode byte 1).
b="$out/batch-corpus"
printf '\x00{"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1}' >"$b/lesson"
printf '\x00{"jHat":1,"bHat":0.2,"rJ":"0.2","rB":0.1,"dMax":0.2,"v":1,"aDes":1,"certified":true}' \
  >"$b/certified"
printf '\x02{"jMin":"1e-300","jMax":1,"bMin":0,"bMax":0,"dMin":0,"dMax":0,"jHat":1,"bHat":0,"v":1,"torque":1e300}' \
  >"$b/certified-overflow"
printf '\x00{"jMin":0.8,"jMax":1.2,"bHat":0.2,"jHat":"x","v":-1e999,"aDes":1' >"$b/broken"
seed 1 1 0.2 0.2 0.1 0.2 1 1 0.5 0.5 -0.5 21 -2 2 >"$b/lesson-doubles"

for target in certified batch; do
  echo "fuzz: running ${target}_fuzz for ${FUZZ_SECONDS:-30} s"
  log="$out/${target}.log"
  status=0
  "$out/${target}_fuzz" -max_total_time="${FUZZ_SECONDS:-30}" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$out/${target}-" "$out/${target}-corpus" >"$log" 2>&1 || status=$?
  if [ "$status" -ne 0 ]; then
    # The finding's message, its stack and the saved input's name (base64 too, for CI logs).
    tail -n 80 "$log"
    for crash in "$out/${target}"-crash-* "$out/${target}"-leak-* "$out/${target}"-timeout-*; do
      if [ -f "$crash" ]; then echo "fuzz: input $crash (base64): $(base64 -w0 "$crash")"; fi
    done
    echo "fuzz: ${target}_fuzz found a problem (status $status)" >&2
    exit "$status"
  fi
  tail -n 6 "$log"
done
