#!/usr/bin/env bash
# Checks that certified bounds give the same bits natively and in WebAssembly:
# builds tests/wasm/certified_digest.cpp with g++ and with em++ (same flags:
# -O2 -ffp-contract=off), runs both, and compares their digests.
set -euo pipefail
cd "$(dirname "$0")/.."

out=build/digest
mkdir -p "$out"
# Emscripten 3.1.6 emits CommonJS; the repository's package.json says "module".
echo '{"type": "commonjs"}' >"$out/package.json"
sources=(tests/wasm/certified_digest.cpp core/src/*.cpp)
flags=(-std=c++20 -O2 -ffp-contract=off -Icore/include)
g++ "${flags[@]}" "${sources[@]}" -o "$out/native"
# Debian's emcc runs its JS tools with the system node, which needs this path.
NODE_PATH=/usr/share/nodejs em++ "${flags[@]}" -sSINGLE_FILE=1 "${sources[@]}" -o "$out/wasm.js"
native=$("$out/native")
wasm=$(node "$out/wasm.js")
echo "certified digest: native $native, WebAssembly $wasm"
[ "$native" = "$wasm" ]
