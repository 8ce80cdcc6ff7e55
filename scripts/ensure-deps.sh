#!/usr/bin/env bash
# Installs what the build and the tests need and are missing: Debian packages
# with apt-get, npm packages from the committed lockfile. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
have_pkg() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }
# The browsers: Chromium, Firefox ESR, and WebKitGTK's MiniBrowser (in
# libwebkit2gtk-4.1-0) with its WebDriver, on an Xvfb display (xvfb-run needs xauth);
# poppler-utils' pdftoppm renders the printed handout to PNG (lesson.test.mjs).
for pkg in cmake g++ clang libclang-rt-14-dev clang-format libgtest-dev nlohmann-json3-dev libgmp-dev \
  emscripten chromium firefox-esr webkit2gtk-driver xvfb xauth poppler-utils; do
  have_pkg "$pkg" || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "ensure-deps: installing ${need[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "ensure-deps: need root to apt-get install ${need[*]} (or install them yourself)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq || { echo "ensure-deps: apt-get update failed" >&2; exit 1; }
  apt-get install -y -qq "${need[@]}" >/dev/null ||
    { echo "ensure-deps: apt-get install ${need[*]} failed" >&2; exit 1; }
fi

# npm ci only when the lockfile changed since the last install.
stamp=node_modules/.package-lock.json
if [ ! -f "$stamp" ] || [ package-lock.json -nt "$stamp" ]; then
  echo "ensure-deps: npm ci"
  # The tests drive the Debian browsers above; no npm package may fetch one.
  PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error ||
    { echo "ensure-deps: npm ci failed" >&2; exit 1; }
fi
