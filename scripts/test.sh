#!/usr/bin/env bash
# Installs what is needed, builds everything, runs every test (ctest runs the C++ tests,
# the oracle tests against KDL and MuJoCo, pytest, the install test and the fuzz-corpus replay).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/bootstrap.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/sinew-ccache}
bash scripts/build.sh
bash scripts/web.sh  # npm ci in web/ (when the lock changed) and the page bundles, for the browser test
ctest --test-dir "${SINEW_BUILD_DIR:-build}" -j2 --output-on-failure --timeout 900
echo "scripts/test.sh: done in $(( $(date +%s) - start )) s"
