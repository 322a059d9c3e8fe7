#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configures (once) and builds sinew. Two configurations:
#   default             build/: Release (-O3), baseline x86-64, warnings as errors, tests, Python module,
#                       sinew-bench and the fuzz-corpus replay
#   SINEW_JOB=sanitize  build-sanitize/: Debug (-O1 -g1, size checks on) with ASan and UBSan, the gtest
#                       binaries only (target sinew_gtests: no command line, Python module, benchmarks
#                       or fuzzers). -g1: line tables for the sanitizer reports, 30 % less compile time
# Extra args: targets. Benchmark figures come from scripts/bench.sh (-march=native, build-bench/).
# ccache is keyed on paths relative to the source tree, so a fresh clone elsewhere reuses it.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/sinew-ccache}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=1
job=${SINEW_JOB:-release}
case "$job" in
  release)
    BUILD_DIR=${SINEW_BUILD_DIR:-build}
    config=(-DCMAKE_BUILD_TYPE=Release -DSINEW_NATIVE=OFF -DSINEW_BUILD_TESTS=ON -DSINEW_BUILD_PYTHON=ON
            -DSINEW_BUILD_BENCH=ON -DSINEW_BUILD_FUZZ=ON) ;;
  sanitize)
    BUILD_DIR=${SINEW_BUILD_DIR:-build-sanitize}
    config=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" -DSINEW_SANITIZE=ON -DSINEW_NATIVE=OFF
            -DSINEW_BUILD_TESTS=ON -DSINEW_BUILD_PYTHON=OFF -DSINEW_BUILD_BENCH=OFF -DSINEW_BUILD_FUZZ=OFF) ;;
  *) echo "build.sh: SINEW_JOB must be release or sanitize, not '$job'" >&2; exit 2 ;;
esac
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DSINEW_WERROR=ON "${config[@]}" \
        -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
if [ "$job" = sanitize ] && [ ${#targets[@]} -eq 0 ]; then targets=(--target sinew_gtests); fi
cmake --build "$BUILD_DIR" -j2 "${targets[@]}"
