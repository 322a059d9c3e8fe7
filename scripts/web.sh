#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the front-end packages of web/ (`npm ci` from web/package-lock.json, cache in ~/.npm) when
# web/node_modules does not match the lock file, then bundles the report and replay page scripts
# (CMake target sinew_web). Without node and npm it says so and stops: the pages cannot be written then.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "web.sh: node or npm not found (scripts/bootstrap.sh installs them): report and replay pages disabled"
  exit 0
fi
stamp=web/node_modules/.sinew-lock.sha256
want=$(sha256sum web/package-lock.json | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null || true)" != "$want" ]; then
  (cd web && npm ci --no-audit --no-fund --cache "$HOME/.npm")
  echo "$want" >"$stamp"
else
  echo "web.sh: web/node_modules matches web/package-lock.json"
fi
bash scripts/build.sh sinew_web
