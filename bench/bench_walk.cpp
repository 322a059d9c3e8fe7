// SPDX-License-Identifier: BSD-3-Clause
// The walking controller's tick (tools/walk.hpp: footsteps + DCM + whole-body controller, as
// run_walk times it, the simulator's step excluded) on the TALOS walks of issue 16: 20 steps
// forward at 0.3 m/s, 10 steps turning at 0.3 rad/s (0.1 m/s forward), 6 side steps at 0.1 m/s,
// and 8 steps at 0.3 m/s with a 100 N lateral push for 0.1 s in step 4's single support. Prints,
// per walk and over all of them, the median, p90, p99 and max of the tick against the targets
// (median <= 80 us, p99 <= 200 us: PASS / FAIL, never an exit code).
// run_walk reports the median, p99 and max over every tick; the p90 comes from the recorded
// samples (every 10th tick), and so does the distribution over all the walks.
//   bench_walk [--models DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "tools/walk.hpp"

using namespace sinew;

namespace {

constexpr double kMedianTarget = 80.0, kP99Target = 200.0;  // us

double pct(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(x.size()))) - 1;
  return x[std::min(k, x.size() - 1)];
}

const char* verdict(double value, double target) { return value <= target ? "PASS" : "FAIL"; }

struct Walk {
  const char* name;
  Vector3 speed;
  int steps;
  double push_force;
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir = SINEW_MODELS_DIR;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--models") && i + 1 < argc) dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_walk [--models DIR]\n");
      return 2;
    }
  }
  const Walk walks[] = {
      {"forward, 20 steps at 0.3 m/s", Vector3(0.3, 0.0, 0.0), 20, 0.0},
      {"turning, 10 steps at 0.3 rad/s", Vector3(0.1, 0.0, 0.3), 10, 0.0},
      {"sideways, 6 steps at 0.1 m/s", Vector3(0.0, 0.1, 0.0), 6, 0.0},
      {"push, 100 N lateral, 8 steps", Vector3(0.3, 0.0, 0.0), 8, 100.0},
  };
  std::vector<double> all;  // every 10th tick of every walk
  double all_max = 0;
  long all_ticks = 0;
  bool all_walked = true;
  std::printf("%-36s %7s %7s %7s %7s %8s  %-10s %s\n", "walk (tick: footsteps + DCM + WBC)", "median", "p90*", "p99", "max", "ticks",
              "walked", "targets (median <= 80, p99 <= 200 us)");
  for (const Walk& w : walks) {
    tools::WalkConfig c;
    c.robot = dir + "/talos_reduced.urdf", c.srdf = dir + "/talos_reduced.srdf";
    c.segments = {tools::WalkSegment{w.speed, w.steps}};
    c.push_force = w.push_force, c.push_direction = Vector3::UnitY();
    c.record = true;  // the samples carry every 10th tick's time
    const tools::WalkResult r = tools::run_walk(c);
    std::vector<double> sampled;
    for (const tools::WalkSample& s : r.samples) sampled.push_back(s.tick_us);
    all.insert(all.end(), sampled.begin(), sampled.end());
    all_max = std::max(all_max, r.tick_us_max), all_ticks += r.ticks;
    all_walked = all_walked && r.success;
    std::printf("%-36s %7.1f %7.1f %7.1f %7.1f %8ld  %-10s median %s, p99 %s\n", w.name, r.tick_us_p50, pct(sampled, 0.9), r.tick_us_p99,
                r.tick_us_max, r.ticks, r.success ? "yes" : "NO", verdict(r.tick_us_p50, kMedianTarget), verdict(r.tick_us_p99, kP99Target));
    if (!r.success) std::printf("  %s\n", r.message.c_str());
  }
  const double m = pct(all, 0.5), p99 = pct(all, 0.99);
  std::printf("%-36s %7.1f %7.1f %7.1f %7.1f %8ld  %-10s median %s, p99 %s\n", "all walks*", m, pct(all, 0.9), p99, all_max, all_ticks,
              all_walked ? "yes" : "NO", verdict(m, kMedianTarget), verdict(p99, kP99Target));
  std::printf("* from every 10th tick (%zu samples; the walks' own median, p99 and max are over every tick)\n", all.size());
  return 0;
}
