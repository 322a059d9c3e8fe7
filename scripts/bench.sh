#!/usr/bin/env bash
# Builds the benchmarks in Release with -O3 -march=native (build-bench/) and runs them: sinew, KDL
# and MuJoCo in the same binary, with the ratios and the targets (kinematics, then dynamics).
#   scripts/bench.sh                 both tables (--table protocol, about a minute)
#   scripts/bench.sh kin [args]      only bench_kinematics, with its args (e.g. --models=panda7)
#   scripts/bench.sh dyn [args]      only bench_dynamics
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/sinew-ccache}
if [ ! -f build-bench/build.ninja ]; then
  cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DSINEW_NATIVE=ON -DSINEW_BUILD_BENCH=ON \
        -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_PYTHON=OFF -DPython3_EXECUTABLE=/usr/bin/python3
fi
cmake --build build-bench -j2 --target bench_kinematics bench_dynamics sinew_cli
lscpu | grep -E "Model name|^CPU\(s\)" || true
which=${1:-all}
case "$which" in
  kin) shift; exec build-bench/bench/bench_kinematics "${@:---table}" ;;
  dyn) shift; exec build-bench/bench/bench_dynamics "${@:---table}" ;;
  *)
    build-bench/bench/bench_kinematics --table "$@"
    build-bench/bench/bench_dynamics --table "$@" ;;
esac
