#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is needed, builds and runs every test in two jobs:
#   1. Release (build/): every test: the C++ tests, the oracle tests against KDL and MuJoCo,
#      pytest (Python module and command line), the browser test, the install test, the
#      architecture tests and the fuzz-corpus replay.
#   2. Debug + AddressSanitizer + UndefinedBehaviorSanitizer (build-sanitize/): every C++ test
#      (gtest binaries, the debug size checks included), sanitizer errors fatal. The Python,
#      command-line, browser and install tests exercise the same code through other front ends
#      and run in job 1 only.
# SINEW_TEST_JOBS=release or sanitize runs one job.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/bootstrap.sh
jobs=${SINEW_TEST_JOBS:-release sanitize}
for job in $jobs; do
  t0=$(date +%s)
  case "$job" in
    release)
      SINEW_JOB=release bash scripts/build.sh
      bash scripts/web.sh  # npm ci in web/ (when the lock changed) and the page bundles, for the browser test
      ctest --test-dir "${SINEW_BUILD_DIR:-build}" -j2 --output-on-failure --timeout 900 ;;
    sanitize)
      SINEW_JOB=sanitize bash scripts/build.sh
      SINEW_JOB=sanitize bash scripts/web.sh  # the page bundles of this build tree (the demo's tests write pages)
      export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
      export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
      export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp}  # urdfdom's own leak on cyclic URDFs
      ctest --test-dir build-sanitize -j2 --output-on-failure --timeout 1800 -L gtest ;;
    *) echo "test.sh: unknown job '$job' (release, sanitize)" >&2; exit 2 ;;
  esac
  echo "scripts/test.sh: job $job done in $(( $(date +%s) - t0 )) s"
done
echo "scripts/test.sh: done in $(( $(date +%s) - start )) s"
