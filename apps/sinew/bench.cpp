// SPDX-License-Identifier: BSD-3-Clause
// `sinew bench kin ROBOT` and `sinew bench dyn ROBOT`: sinew, KDL and MuJoCo timed in one run on any robot.
#include <iostream>
#include <optional>
#include <vector>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "dyn_bench.hpp"
#include "kin_bench.hpp"

namespace sinew::cli {

namespace {
// The rows of `bench kin` and `bench dyn` (same fields): JSON or a table with the ratios.
template <class Row>
void print_rows(const std::vector<Row>& rows, const RobotArgs& a, const std::string& path, const char* what, int width) {
  auto num = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  if (a.json) {
    nlohmann::json out = {{"robot", path}, {"free_flyer", a.free_flyer}, {"rows", nlohmann::json::array()}};
    for (const auto& r : rows)
      out["rows"].push_back({{"algorithm", r.algorithm}, {"sinew_ns", r.sinew_ns}, {"kdl_ns", num(r.kdl_ns)},
                             {"mujoco_ns", num(r.mujoco_ns)}});
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << what << " timings for " << path << " (ns per call, median; lower is better)\n\n";
  std::printf("  %-*s %10s %10s %10s %12s %12s\n", width, "algorithm", "sinew", "KDL", "MuJoCo", "sinew/KDL", "sinew/MuJoCo");
  auto cell = [](const std::optional<double>& x) { return x ? fmt(*x, 1) : std::string("-"); };
  for (const auto& r : rows) {
    std::printf("  %-*s %10s %10s %10s %12s %12s\n", width, r.algorithm.c_str(), fmt(r.sinew_ns, 1).c_str(),
                cell(r.kdl_ns).c_str(), cell(r.mujoco_ns).c_str(),
                r.kdl_ns ? fmt(r.sinew_ns / *r.kdl_ns, 2).c_str() : "-",
                r.mujoco_ns ? fmt(r.sinew_ns / *r.mujoco_ns, 2).c_str() : "-");
  }
}

struct BenchArgs : RobotArgs {
  std::string frame;
  double seconds = 0.2;
};

void run_kin(const BenchArgs& a) {
  sinew::bench::KinBenchOptions opt;
  opt.urdf_path = resolve_robot(a.robot);
  opt.free_flyer = a.free_flyer;
  opt.frame = a.frame;
  opt.seconds_per_case = a.seconds;
  print_rows(sinew::bench::run_kin_bench(opt), a, opt.urdf_path, "kinematics", 22);
}

// `sinew bench dyn`: the rows of bench/dyn_bench.hpp; JSON rows as for `bench kin`.
struct DynArgs : RobotArgs {
  std::string tip;
  double seconds = 0.2;
};

void run_dyn(const DynArgs& a) {
  sinew::bench::DynBenchOptions opt;
  opt.urdf_path = resolve_robot(a.robot);
  opt.free_flyer = a.free_flyer;
  opt.tip = a.tip;
  opt.seconds_per_case = a.seconds;
  print_rows(sinew::bench::run_dyn_bench(opt), a, opt.urdf_path, "dynamics", 16);
  if (a.json) return;
  std::cout << "\nKDL is timed on fixed-base serial chains only; MuJoCo with damping, friction loss and armature "
               "zeroed; aba is mj_forward for MuJoCo and ChainFdSolver_RNE for KDL.\n";
}
}  // namespace

void setup_bench_commands(CLI::App& bench) {
  bench.require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  CLI::App* kin = bench.add_subcommand("kin", "kinematics: placements, velocities, Jacobians, CoM Jacobian");
  add_robot_args(*kin, *args);
  kin->add_option("--frame", args->frame, "end-effector frame (default: chosen from the model)");
  kin->add_option("--seconds", args->seconds, "time per measured case")->check(CLI::PositiveNumber);
  kin->callback([args] { run_kin(*args); });
  auto dargs = std::make_shared<DynArgs>();
  CLI::App* dyn = bench.add_subcommand("dyn", "dynamics: RNEA, NLE, gravity, CRBA, Cholesky + solve, M^-1, ABA, centroidal, RNEA/ABA derivatives");
  add_robot_args(*dyn, *dargs);
  dyn->add_option("--tip", dargs->tip, "last link of the KDL chain (default: chosen from the model)");
  dyn->add_option("--seconds", dargs->seconds, "time per measured case (a small value for a quick run)")
      ->check(CLI::PositiveNumber);
  dyn->callback([dargs] { run_dyn(*dargs); });
  add_bench_qp(bench);
  add_bench_ik(bench);
}

}  // namespace sinew::cli
