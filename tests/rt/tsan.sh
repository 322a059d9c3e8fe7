#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds tests/rt/test_rt_stress.cpp with -fsanitize=thread in its own build dir and runs it.
# Usage: tests/rt/tsan.sh [build-dir]   (default build-tsan)
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
dir="${1:-$src/build-tsan}"
cmake -S "$src" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINEW_SANITIZE=OFF -DSINEW_BUILD_PYTHON=OFF \
  -DSINEW_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build "$dir" --target test_rt_stress
TSAN_OPTIONS="halt_on_error=1" "$dir/tests/rt/test_rt_stress"
