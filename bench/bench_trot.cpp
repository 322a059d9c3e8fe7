// SPDX-License-Identifier: BSD-3-Clause
// The quadruped controller's costs in its 1 kHz loop (tools/trot.hpp), the simulator's step
// excluded: the convex MPC solve (condensed, horizon 10, every 10 ticks) and the whole-body
// control tick (one weighted QP: joint accelerations and the stance feet's forces), as run_trot
// times them, on Go2 trotting at 1.0 m/s, 0.5 m/s lateral, 1.5 rad/s yaw, bounding at 0.5 m/s,
// and solo12 at 0.5 m/s. Prints the median and p99 of each against the targets (MPC
// median <= 150 us, p99 <= 500 us; WBC tick median <= 15 us on go2): PASS / FAIL, never an exit
// code. No reference implementation of the same loop runs in this process (legged_control and
// the MIT Cheetah software are not in Debian); the anchors are their published budgets.
//   bench_trot [--models DIR] [--duration S]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tools/trot.hpp"

using namespace sinew;

namespace {

constexpr double kMpcMedian = 150.0, kMpcP99 = 500.0, kWbcMedian = 15.0;  // us
const char* verdict(double value, double target) { return value <= target ? "PASS" : "FAIL"; }

struct Run {
  const char* name;
  const char* robot;
  const char* gait;
  Vector3 speed;
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir = SINEW_MODELS_DIR;
  double duration = 10.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--models") && i + 1 < argc) dir = argv[++i];
    else if (!std::strcmp(argv[i], "--duration") && i + 1 < argc) duration = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_trot [--models DIR] [--duration S]\n");
      return 2;
    }
  }
  if (!(duration >= 1.0 && duration <= 600.0)) {
    std::fprintf(stderr, "bench_trot: --duration must be in [1, 600] s\n");
    return 2;
  }
  const Run runs[] = {
      {"go2, trot 1.0 m/s", "go2", "trot", Vector3(1.0, 0.0, 0.0)},
      {"go2, trot 0.5 m/s lateral", "go2", "trot", Vector3(0.0, 0.5, 0.0)},
      {"go2, trot 1.5 rad/s yaw", "go2", "trot", Vector3(0.0, 0.0, 1.5)},
      {"go2, bound 0.5 m/s", "go2", "bound", Vector3(0.5, 0.0, 0.0)},
      {"solo12, trot 0.5 m/s", "solo12", "trot", Vector3(0.5, 0.0, 0.0)},
  };
  std::printf("%-28s %10s %10s %10s %10s %8s %s\n", "run", "MPC p50", "MPC p99", "WBC p50", "WBC p99", "solves", "result");
  for (const Run& run : runs) {
    tools::TrotConfig c;
    c.robot = dir + "/" + run.robot + ".urdf";
    c.segments = {{run.gait, run.speed, duration}};
    c.record = false;
    const tools::TrotResult r = tools::run_trot(c);
    std::printf("%-28s %10.1f %10.1f %10.1f %10.1f %8ld %s\n", run.name, r.mpc_us_p50, r.mpc_us_p99, r.wbc_us_p50, r.wbc_us_p99,
                r.mpc_solves, r.fell ? "FELL" : r.success ? "tracked" : "missed");
    if (std::string(run.robot) == "go2")
      std::printf("%-28s MPC median %s (<= %.0f), p99 %s (<= %.0f); WBC median %s (<= %.0f)\n", "", verdict(r.mpc_us_p50, kMpcMedian),
                  kMpcMedian, verdict(r.mpc_us_p99, kMpcP99), kMpcP99, verdict(r.wbc_us_p50, kWbcMedian), kWbcMedian);
  }
  return 0;
}
