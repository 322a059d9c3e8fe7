#!/usr/bin/env bash
# Configures (once) and builds sinew in build/: Release (-O3), baseline x86-64, warnings as errors,
# tests, Python module, the `sinew bench` command and the fuzz-corpus replay. Extra args: targets.
# Benchmark figures come from scripts/bench.sh, which builds with -march=native in build-bench/.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${SINEW_BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSINEW_WERROR=ON \
        -DSINEW_NATIVE=OFF -DSINEW_BUILD_TESTS=ON -DSINEW_BUILD_PYTHON=ON -DSINEW_BUILD_BENCH=ON \
        -DSINEW_BUILD_FUZZ=ON -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$BUILD_DIR" -j2 "${targets[@]}"
