// SPDX-License-Identifier: BSD-3-Clause
// bench_dynamics: the dynamics rows of dyn_bench.hpp for sinew, KDL and MuJoCo on ur5, panda7
// (panda without its fingers), solo12 and talos_reduced (free flyers), as Google Benchmark cases,
// then a table of ns per call, the ratios and the targets (Pinocchio 3.7 reference ratios, bench/README.md).
//
//   bench_dynamics [GB flags]           Google Benchmark (median of repetitions), then the table
//   bench_dynamics --table [--seconds=S] [--models=ur5,panda7,...]
//                                       run_dyn_bench's own protocol (anchors section 4), no GB
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "bench_models.hpp"
#include "dyn_cases.hpp"
#include "sinew/error.hpp"
#include "urdf_edit.hpp"

#ifndef SINEW_MODELS_DIR
#error "SINEW_MODELS_DIR must name the models directory"
#endif

namespace {

using namespace sinew::bench;

enum class Versus { Kdl, Mujoco, OwnRnea, OwnAba };
struct Target {
  const char* model;
  const char* algorithm;
  Versus versus;
  double limit;  ///< sinew / reference must not exceed this
};
// Target: 1.25x faster than Pinocchio 3.7, translated through the reference ratios of bench/README.md
// into ratios against KDL (panda7) and MuJoCo (talos_reduced) timed in the same run; for M^-1 and
// the centroidal matrix and the derivatives, Pinocchio's ratio to its own RNEA (ABA derivatives: to
// its own ABA); sinew's ratio to its own RNEA (ABA) must not be larger.
const Target kTargets[] = {
    {"panda7", "rnea", Versus::Kdl, 0.50},
    {"panda7", "nle", Versus::Kdl, 0.26},
    {"panda7", "gravity", Versus::Kdl, 0.32},
    {"panda7", "crba", Versus::Kdl, 0.21},
    {"panda7", "aba", Versus::Kdl, 0.44},
    {"talos_reduced", "rnea", Versus::Mujoco, 0.57},
    {"talos_reduced", "nle", Versus::Mujoco, 0.61},
    {"talos_reduced", "crba", Versus::Mujoco, 0.38},
    {"talos_reduced", "aba", Versus::Mujoco, 0.78},
    {"panda7", "minverse", Versus::OwnRnea, 1.5},
    {"talos_reduced", "minverse", Versus::OwnRnea, 2.0},
    {"panda7", "centroidal", Versus::OwnRnea, 0.69},
    {"talos_reduced", "centroidal", Versus::OwnRnea, 0.66},
    {"panda7", "rnea_derivatives", Versus::OwnRnea, 3.5},
    {"talos_reduced", "rnea_derivatives", Versus::OwnRnea, 3.8},
    {"panda7", "aba_derivatives", Versus::OwnAba, 2.3},
    {"talos_reduced", "aba_derivatives", Versus::OwnAba, 2.9},
};

using Prepared = sinew::bench::Prepared<DynCases, DynBenchRow>;


const char* versus_name(Versus v) {
  return v == Versus::Kdl ? "KDL" : v == Versus::Mujoco ? "MuJoCo" : v == Versus::OwnRnea ? "own RNEA" : "own ABA";
}

void print_tables(const std::vector<Prepared>& all, const char* how) {
  std::printf("\n# Dynamics: ns per call (median; %s)\n", how);
  for (const Prepared& p : all) {
    std::printf("\n## %s (nq %d, nv %d%s%s)\n\n", p.model.name.c_str(), p.cases.nq, p.cases.nv,
                p.model.free_flyer ? ", free flyer" : "", p.model.free_flyer ? "" : (", KDL chain to " + p.cases.tip).c_str());
    std::optional<double> own_rnea;
    for (const DynBenchRow& r : p.rows)
      if (r.algorithm == "rnea") own_rnea = r.sinew_ns;
    std::printf("| row | sinew | KDL | MuJoCo | sinew/KDL | sinew/MuJoCo | sinew/own RNEA |\n"
                "|---|---:|---:|---:|---:|---:|---:|\n");
    for (const DynBenchRow& r : p.rows)
      std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", r.algorithm.c_str(), fmt(r.sinew_ns).c_str(),
                  fmt(r.kdl_ns).c_str(), fmt(r.mujoco_ns).c_str(), fmt(ratio(r.sinew_ns, r.kdl_ns), "%.2f").c_str(),
                  fmt(ratio(r.sinew_ns, r.mujoco_ns), "%.2f").c_str(), fmt(ratio(r.sinew_ns, own_rnea), "%.2f").c_str());
    for (const std::string& n : p.cases.notes) std::printf("\n- %s", n.c_str());
    std::printf("\n");
  }
  std::printf("\n## Targets (Pinocchio 3.7 reference ratios)\n\n| model | row | ratio | value | target | status |\n"
              "|---|---|---|---:|---:|---|\n");
  for (const Target& t : kTargets) {
    std::optional<double> value;
    for (const Prepared& p : all) {
      if (p.model.name != t.model) continue;
      std::optional<double> own_rnea, own_aba;
      for (const DynBenchRow& r : p.rows) {
        if (r.algorithm == "rnea") own_rnea = r.sinew_ns;
        if (r.algorithm == "aba") own_aba = r.sinew_ns;
      }
      for (const DynBenchRow& r : p.rows)
        if (r.algorithm == t.algorithm)
          value = ratio(r.sinew_ns, t.versus == Versus::Kdl       ? r.kdl_ns
                                    : t.versus == Versus::Mujoco  ? r.mujoco_ns
                                    : t.versus == Versus::OwnRnea ? own_rnea
                                                                  : own_aba);
    }
    std::printf("| %s | %s | sinew/%s | %s | <= %.2f | %s |\n", t.model, t.algorithm, versus_name(t.versus),
                fmt(value, "%.3f").c_str(), t.limit, !value ? "not measured" : *value <= t.limit ? "met" : "NOT met");
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  return run_bench_main<DynCases, DynBenchRow>(
      argc, argv, "dyn", "run_dyn_bench protocol: 1000 samples, warm-up, ~1 ms repeats, median of repeats",
      [](const std::string& urdf, bool free_flyer, double seconds) {
        DynBenchOptions o;
        o.urdf_path = urdf;
        o.free_flyer = free_flyer;
        o.seconds_per_case = seconds;
        return make_dyn_cases(o);
      },
      assemble_dyn_rows, print_tables, kKinSamples);
}
