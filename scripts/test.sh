#!/usr/bin/env bash
# The one test command (npm test): installs what is missing, builds, and runs
# every suite: C++ (CTest), Node (the JS API) and the browser (Chromium, then
# the engine subset in Firefox and WebKit).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/ensure-deps.sh

echo "== Formatting (clang-format)"
git ls-files -z -- '*.cpp' '*.hpp' | xargs -0 -r clang-format --dry-run --Werror

bash scripts/build.sh

echo "== C++ tests (ctest)"
ctest --test-dir build --output-on-failure

echo "== Certified bounds: the same bits natively and in WebAssembly"
bash scripts/certified-digest.sh

echo "== Fuzzing under AddressSanitizer and UndefinedBehaviorSanitizer (bounded)"
FUZZ_SECONDS="${FUZZ_SECONDS:-30}" bash scripts/fuzz.sh

shopt -s nullglob
node_tests=(tests/node/*.test.mjs)
if [ ${#node_tests[@]} -gt 0 ]; then
  echo "== Node tests (JS API)"
  node --test "${node_tests[@]}"
fi
browser_tests=(tests/browser/*.test.mjs)
if [ ${#browser_tests[@]} -gt 0 ]; then
  echo "== Browser tests (Chromium)"
  node --test --test-concurrency=1 "${browser_tests[@]}"
fi

# The engine subset (tests marked EVERY_ENGINE) in the other two engines.
echo "== Browser tests, engine subset (Firefox ESR, WebKitGTK)"
for engine in firefox webkit; do
  node scripts/test-browser.mjs --engine "$engine"
done
