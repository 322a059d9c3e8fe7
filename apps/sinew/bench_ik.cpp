// SPDX-License-Identifier: BSD-3-Clause
// `sinew bench ik ROBOT --base LINK --tip LINK [--n N] [--solver NAME] [--json]`: the TRAC-IK
// protocol (bench/ik_bench.hpp) for sinew's solvers and KDL's NR_JL and LMA on the same targets.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "ik_bench.hpp"

namespace sinew::cli {

namespace {
struct BenchIkArgs : RobotArgs {
  std::string base, tip, solver = "all";
  int n = 10000;
  double timeout_ms = 5.0;
};

void run(const BenchIkArgs& a) {
  bench::IkBenchOptions o;
  o.urdf_path = resolve_robot(a.robot);
  o.base = a.base;
  o.tip = a.tip;
  o.n = a.n;
  o.solver = a.solver;
  o.timeout = a.timeout_ms * 1e-3;
  const auto stats = bench::run_ik_bench(o);
  if (stats.empty()) throw ArgumentError("--solver must be all, sinew_lm, sinew_dls, sinew_sqp, sinew_race, sinew_race_1t, sinew_analytic (6R arms of those families), kdl_nr_jl or kdl_lma");
  if (a.json) {
    nlohmann::json out = {{"robot", o.urdf_path}, {"base", a.base}, {"tip", a.tip}, {"n", a.n}, {"solvers", nlohmann::json::array()}};
    for (const auto& s : stats)
      out["solvers"].push_back({{"name", s.name}, {"success_rate", s.success_rate}, {"mean_us", s.mean_us},
                                {"median_us", s.median_us}, {"p99_us", s.p99_us}, {"max_error", s.max_error}});
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("IK on %s, %s -> %s: %d targets uniform in the limits (mt19937_64 seed 42), seed = middle of the limits,\n"
              "tolerance 1e-5 per pose component, %.1f ms budget; success checked by FK and the limits\n\n",
              o.urdf_path.c_str(), a.base.c_str(), a.tip.c_str(), a.n, a.timeout_ms);
  std::printf("  %-14s %9s %10s %10s %10s %10s\n", "solver", "success", "mean us", "median us", "p99 us", "max error");
  for (const auto& s : stats)
    std::printf("  %-14s %8.2f%% %10.1f %10.1f %10.1f %10.1e\n", s.name.c_str(), 100 * s.success_rate, s.mean_us, s.median_us,
                s.p99_us, s.max_error);
}
}  // namespace

void add_bench_ik(CLI::App& bench) {
  auto args = std::make_shared<BenchIkArgs>();
  CLI::App* cmd = bench.add_subcommand("ik", "inverse kinematics on the TRAC-IK protocol, sinew against KDL NR_JL and LMA");
  add_robot_args(*cmd, *args);
  cmd->add_option("--base", args->base, "first link of the chain")->required();
  cmd->add_option("--tip", args->tip, "last link of the chain")->required();
  cmd->add_option("--n", args->n, "number of targets")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--solver", args->solver, "all, sinew_lm, sinew_dls, sinew_sqp, sinew_race (two threads), sinew_race_1t (interleaved), sinew_analytic, kdl_nr_jl or kdl_lma")->capture_default_str();
  cmd->add_option("--timeout-ms", args->timeout_ms, "time budget per solve")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
