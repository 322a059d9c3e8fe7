// SPDX-License-Identifier: BSD-3-Clause
// bench_kinematics: the kinematics rows of kin_bench.hpp for sinew, KDL and MuJoCo on ur5, panda7
// (panda without its fingers), solo12 and talos_reduced (free flyers), as Google Benchmark cases,
// then a table of ns per call, the ratios and the targets (Pinocchio 3.7 reference ratios, bench/README.md).
//
//   bench_kinematics [GB flags]           Google Benchmark (median of repetitions), then the table
//   bench_kinematics --table [--seconds=S] [--models=ur5,panda7,...]
//                                         run_kin_bench's own protocol (anchors section 4), no GB
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "bench_models.hpp"
#include "kin_cases.hpp"
#include "sinew/error.hpp"
#include "urdf_edit.hpp"

#ifndef SINEW_MODELS_DIR
#error "SINEW_MODELS_DIR must name the models directory"
#endif

namespace {

using namespace sinew::bench;

struct Target {
  const char* model;
  const char* algorithm;
  Library versus;
  double limit;  ///< sinew / reference must not exceed this
};
// Reference ratios: the ratios that make sinew faster than Pinocchio 3.7 on this machine.
const Target kTargets[] = {
    {"panda7", "fk_placements", Library::Kdl, 0.53},
    {"panda7", "frame_jacobian", Library::Kdl, 0.27},
    {"talos_reduced", "fk_placements", Library::Mujoco, 0.42},
    {"talos_reduced", "frame_jacobian", Library::Mujoco, 0.40},
};

using Prepared = sinew::bench::Prepared<KinCases, KinBenchRow>;


void print_tables(const std::vector<Prepared>& all, const char* how) {
  std::printf("\n# Kinematics: ns per call (median; %s)\n", how);
  for (const Prepared& p : all) {
    std::printf("\n## %s (nq %d, nv %d, EE %s%s)\n\n", p.model.name.c_str(), p.cases.nq, p.cases.nv,
                p.cases.ee_frame.c_str(), p.model.free_flyer ? ", free flyer" : "");
    std::printf("| row | sinew | KDL | MuJoCo | sinew/KDL | sinew/MuJoCo |\n|---|---:|---:|---:|---:|---:|\n");
    for (const KinBenchRow& r : p.rows)
      std::printf("| %s | %s | %s | %s | %s | %s |\n", r.algorithm.c_str(), fmt(r.sinew_ns).c_str(),
                  fmt(r.kdl_ns).c_str(), fmt(r.mujoco_ns).c_str(), fmt(ratio(r.sinew_ns, r.kdl_ns), "%.2f").c_str(),
                  fmt(ratio(r.sinew_ns, r.mujoco_ns), "%.2f").c_str());
    for (const std::string& n : p.cases.notes) std::printf("\n- %s", n.c_str());
    std::printf("\n");
  }
  std::printf("\n## Targets (Pinocchio 3.7 reference ratios)\n\n| model | row | ratio | value | target | status |\n"
              "|---|---|---|---:|---:|---|\n");
  for (const Target& t : kTargets) {
    std::optional<double> value;
    for (const Prepared& p : all)
      if (p.model.name == t.model)
        for (const KinBenchRow& r : p.rows)
          if (r.algorithm == t.algorithm) value = ratio(r.sinew_ns, t.versus == Library::Kdl ? r.kdl_ns : r.mujoco_ns);
    std::printf("| %s | %s | sinew/%s | %s | <= %.2f | %s |\n", t.model, t.algorithm,
                t.versus == Library::Kdl ? "KDL" : "MuJoCo", fmt(value, "%.3f").c_str(), t.limit,
                !value ? "not measured" : *value <= t.limit ? "met" : "NOT met");
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  return run_bench_main<KinCases, KinBenchRow>(
      argc, argv, "kin", "run_kin_bench protocol: 1000 samples, warm-up, ~1 ms repeats, median of repeats",
      [](const std::string& urdf, bool free_flyer, double seconds) {
        KinBenchOptions o;
        o.urdf_path = urdf;
        o.free_flyer = free_flyer;
        o.seconds_per_case = seconds;
        return make_kin_cases(o);
      },
      assemble_rows, print_tables, kKinSamples);
}
