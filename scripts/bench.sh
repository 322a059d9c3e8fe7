#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the benchmarks in Release with -O3 -march=native (build-bench/) and runs them: sinew, KDL
# and MuJoCo in the same binary, with the ratios and the targets (kinematics, then dynamics). The
# output is also written to bench/results/DATE-CPU-NAME.txt (dated, with the machine).
#   scripts/bench.sh                 both tables (--table protocol, about a minute)
#   scripts/bench.sh kin [args]      only bench_kinematics, with its args (e.g. --models=panda7)
#   scripts/bench.sh dyn [args]      only bench_dynamics
#   scripts/bench.sh wbc             the whole-body-control tick (bench_wbc), three runs on CPU 1
#   scripts/bench.sh walk            the walking controller's tick (bench_walk: footsteps + DCM +
#                                    WBC on the TALOS walks), three runs on CPU 1, then bench_wbc's
#                                    WBC tick alone once for context
#   scripts/bench.sh mpc             the convex MPC's solve (bench_mpc: Go2 trot at 1 m/s, condensed
#                                    N = 10 and 16, sparse N = 10), three runs on CPU 1
#   scripts/bench.sh trot            the quadruped controller (bench_trot: MPC solve and WBC tick on
#                                    Go2 and solo12 in the simulator), three runs on CPU 1
#   scripts/bench.sh compare REV     this tree against the commit REV, built the same way, the two
#                                    run alternately in one session (bench/compare.py)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/sinew-ccache}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=1
configure() {  # source dir, build dir
  [ -f "$2/build.ninja" ] || cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSINEW_NATIVE=ON \
      -DSINEW_BUILD_BENCH=ON -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_PYTHON=OFF -DPython3_EXECUTABLE=/usr/bin/python3
}
configure . build-bench
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
tag=$(date +%F)-$(tr -cs 'A-Za-z0-9' '-' <<<"$cpu" | sed 's/-*$//' | cut -c1-40)
mkdir -p bench/results
# dirty: changes outside bench/results (the result file being written is one)
header() { echo "# $1, $(date -u '+%F %H:%M UTC'), $cpu, $(nproc) CPUs, $(c++ --version | head -1), commit $(git rev-parse --short HEAD)$(git diff --quiet -- . ':!bench/results' || echo '+dirty')"; }
which=${1:-all}
case "$which" in
  kin) shift
       cmake --build build-bench -j2 --target bench_kinematics
       { header bench_kinematics; build-bench/bench/bench_kinematics "${@:---table}"; } | tee "bench/results/$tag-kinematics.txt" ;;
  dyn) shift
       cmake --build build-bench -j2 --target bench_dynamics
       { header bench_dynamics; build-bench/bench/bench_dynamics "${@:---table}"; } | tee "bench/results/$tag-dynamics.txt" ;;
  wbc) cmake --build build-bench -j2 --target bench_wbc
       { header bench_wbc; for r in 1 2 3; do echo "## run $r, load: $(cut -d' ' -f1-3 /proc/loadavg)"
           taskset -c 1 build-bench/bench/bench_wbc; done; } | tee "bench/results/$tag-wbc.txt" ;;
  walk) cmake --build build-bench -j2 --target bench_walk bench_wbc
       { header bench_walk; for r in 1 2 3; do echo "## run $r, load: $(cut -d' ' -f1-3 /proc/loadavg)"
           taskset -c 1 build-bench/bench/bench_walk; done
         echo "## the WBC tick alone (bench_wbc, 3000 ticks), load: $(cut -d' ' -f1-3 /proc/loadavg)"
         taskset -c 1 build-bench/bench/bench_wbc; } | tee "bench/results/$tag-walk.txt" ;;
  trot) cmake --build build-bench -j2 --target bench_trot
       { header bench_trot; for r in 1 2 3; do echo "## run $r, load: $(cut -d' ' -f1-3 /proc/loadavg)"
           taskset -c 1 build-bench/bench/bench_trot; done; } | tee "bench/results/$tag-trot.txt" ;;
  mpc) cmake --build build-bench -j2 --target bench_mpc
       { header bench_mpc; for r in 1 2 3; do echo "## run $r, load: $(cut -d' ' -f1-3 /proc/loadavg)"
           taskset -c 1 build-bench/bench/bench_mpc; done; } | tee "bench/results/$tag-mpc.txt" ;;
  compare)
    rev=${2:?usage: scripts/bench.sh compare REV}
    sha=$(git rev-parse --short "$rev")
    src=/tmp/sinew-bench-$sha
    [ -d "$src" ] || git worktree add --detach "$src" "$sha"
    configure "$src" "$src/build-bench"
    cmake --build build-bench -j2 --target sinew_cli sinew_bench_cli
    cmake --build "$src/build-bench" -j2 --target sinew_cli
    /usr/bin/python3 bench/compare.py --before "$src/build-bench/apps/sinew" --after build-bench/apps/sinew \
        --label-before "$sha" --label-after "$(git rev-parse --short HEAD)$(git diff --quiet || echo '+dirty')" \
        --out "bench/results/$tag-compare-$sha.md" ;;
  *)
    cmake --build build-bench -j2 --target bench_kinematics bench_dynamics
    { header bench_kinematics; build-bench/bench/bench_kinematics --table "$@"; } | tee "bench/results/$tag-kinematics.txt"
    { header bench_dynamics; build-bench/bench/bench_dynamics --table "$@"; } | tee "bench/results/$tag-dynamics.txt" ;;
esac
