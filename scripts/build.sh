#!/usr/bin/env bash
# Builds everything: the native core, CLI and tests (build/), the WebAssembly
# core (build/wasm/) and the page (build/site/).
set -euo pipefail
cd "$(dirname "$0")/.."

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"

# Debian's emcc runs its JS tools with the system node, which needs this path.
export NODE_PATH=/usr/share/nodejs
emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/wasm -j "$(nproc)"

node scripts/build-site.mjs
