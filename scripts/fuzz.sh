#!/usr/bin/env bash
# Builds the certified-bounds fuzz target (libFuzzer, ASan, UBSan) into
# build/fuzz/ and runs it for FUZZ_SECONDS (default 30). Exits non-zero on a
# finding; the crashing input is saved in build/fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."

out=build/fuzz
mkdir -p "$out/corpus"
echo "fuzz: building $out/certified_fuzz"
clang++ -std=c++20 -O1 -g -ffp-contract=off -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=undefined -Icore/include \
  tests/fuzz/certified_fuzz.cpp core/src/*.cpp -lgmpxx -lgmp -o "$out/certified_fuzz"

# Seeds: the lesson's default case in both forms and with both commands (a
# mode byte: 1 half-widths, 2 a_des; then little-endian doubles), two decimals.
seed() { perl -e 'print pack("C", shift) . pack("d<*", @ARGV)' -- "$@"; }
seed 3 1 0.2 0.2 0.1 0.2 1 1 >"$out/corpus/half-widths-a-des"
seed 1 1 0.2 0.2 0.1 0.2 1 1.2 >"$out/corpus/half-widths-torque"
seed 2 1 0.2 0.8 0.4 0.1 0.2 -0.2 0.4 1 1 >"$out/corpus/ranges-a-des"
seed 0 1 0.2 0.8 0.4 0.1 0.2 -0.2 0.4 1 1.2 >"$out/corpus/ranges-torque"
printf '\x04-1.625e-3' >"$out/corpus/decimal"
printf '\x042.4703282292062327208828439643411068618252990130716238221279284125e-324' \
  >"$out/corpus/decimal-half-subnormal"

echo "fuzz: running for ${FUZZ_SECONDS:-30} s"
log="$out/fuzz.log"
if "$out/certified_fuzz" -max_total_time="${FUZZ_SECONDS:-30}" -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$out/" "$out/corpus" >"$log" 2>&1; then
  grep -E '^(Done|stat::number_of_executed_units|stat::new_units_added)' "$log"
else
  tail -n 60 "$log"
  echo "fuzz: FAILED; the input is saved under $out/, the whole log in $log" >&2
  exit 1
fi
