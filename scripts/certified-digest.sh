#!/usr/bin/env bash
# Checks that certified bounds give the same bits natively and in WebAssembly:
# runs the certified_digest target of both builds (scripts/build.sh builds
# them) and compares their digests.
set -euo pipefail
cd "$(dirname "$0")/.."

native=$(build/digest/certified_digest)
wasm=$(node build/wasm/digest/certified_digest.js)
echo "certified digest: native $native, WebAssembly $wasm"
[ "$native" = "$wasm" ]
