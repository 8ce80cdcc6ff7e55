#!/usr/bin/env bash
# The one test command (npm test): installs what is missing, builds, and runs
# every suite: C++ (CTest), the native-vs-WebAssembly digest, the fuzzers,
# Node (the JS API) and the browser (Chromium, then the engine subset in
# Firefox and WebKit). Each suite alone, after a build: npm run test:cpp,
# test:node, test:browser.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/ensure-deps.sh

echo "== Formatting (clang-format)"
git ls-files -z -- '*.cpp' '*.hpp' | xargs -0 -r clang-format --dry-run --Werror

bash scripts/build.sh

echo "== C++ tests (ctest)"
npm run --silent test:cpp

echo "== Certified bounds: the same bits natively and in WebAssembly"
bash scripts/certified-digest.sh

echo "== Fuzzing under AddressSanitizer and UndefinedBehaviorSanitizer (bounded)"
bash scripts/fuzz.sh

echo "== Node tests (JS API)"
npm run --silent test:node

echo "== Browser tests (Chromium)"
npm run --silent test:browser

# The engine subset (tests marked EVERY_ENGINE) in the other two engines.
echo "== Browser tests, engine subset (Firefox ESR, WebKitGTK)"
for engine in firefox webkit; do
  npm run --silent test:browser -- --engine "$engine"
done
