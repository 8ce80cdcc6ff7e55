#!/usr/bin/env bash
# The one run command (npm start): installs what is missing, builds, and
# serves the lab on localhost (PORT overrides the port).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/ensure-deps.sh
bash scripts/build.sh
exec node scripts/serve.mjs
