#!/usr/bin/env bash
# The one test command (npm test): installs what is missing, builds, and runs
# every suite: C++ (CTest), the native-vs-WebAssembly digest, the fuzzers,
# Node (the JS API) and the browser (Chromium, then the engine subset in
# Firefox and WebKit). Each suite alone, after a build: npm run test:cpp,
# test:node, test:browser.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each section says how long it took, so the suite's 15-minute budget can be
# watched section by section.
section() {
  if [[ -n ${title:-} ]]; then echo "== $title: $((SECONDS - since)) s"; fi
  title=$1
  since=$SECONDS
  if [[ -n $title ]]; then echo "== $title"; fi
}

section "Dependencies (apt-get, npm ci)"
bash scripts/ensure-deps.sh

section "Formatting (clang-format)"
git ls-files -z -- '*.cpp' '*.hpp' | xargs -0 -r clang-format --dry-run --Werror

section "Build (native, WebAssembly, site)"
bash scripts/build.sh

section "C++ tests (ctest)"
npm run --silent test:cpp

section "Certified bounds: the same bits natively and in WebAssembly"
bash scripts/certified-digest.sh

section "Fuzzing under AddressSanitizer and UndefinedBehaviorSanitizer (bounded)"
bash scripts/fuzz.sh

section "Node tests (JS API)"
npm run --silent test:node

# Chromium runs every browser test; Firefox and WebKit the engine subset
# (tests marked EVERY_ENGINE). The three run side by side: their tests mostly
# wait on their browsers. Chromium's output is printed as it comes; the other
# two engines' is kept whole and printed after all three end.
section "Browser tests (Chromium; Firefox ESR and WebKitGTK subsets side by side)"
status=0
pids=()
for engine in firefox webkit; do
  npm run --silent test:browser -- --engine "$engine" > "build/test-browser-$engine.log" 2>&1 &
  pids+=($!)
done
npm run --silent test:browser || status=1
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
cat build/test-browser-firefox.log build/test-browser-webkit.log
section ""
echo "== npm test: $SECONDS s in all"
exit "$status"
