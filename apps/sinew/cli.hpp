// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared pieces of the `sinew` command: robot lookup and the subcommand entry points.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <functional>
#include <string>

#include "sinew/model/model.hpp"

namespace sinew::cli {

/// Options every robot-taking subcommand has.
struct RobotArgs {
  std::string robot;  ///< a URDF path, or the name of a bundled model ("ur5", "panda", ...)
  bool free_flyer = false;
  bool strict = false;
  bool json = false;
};
void add_robot_args(CLI::App& cmd, RobotArgs& args);
/// Path of the URDF the argument names; throws sinew::Error listing the bundled models.
std::string resolve_robot(const std::string& arg);
/// Loads the robot (its warnings are listed by `sinew info`, and are errors with --strict).
Model load_robot(const RobotArgs& args, std::string* path_out = nullptr);

/// q from --q values (model q order; neutral when empty): sizes, finite numbers, unit quaternions.
VectorX configuration_arg(const Model& m, const std::vector<double>& values, const char* option = "--q");
/// A velocity-sized vector from an option (zero when empty): size nv, finite numbers.
VectorX tangent_arg(const Model& m, const std::vector<double>& values, const char* option);

/// Parses and runs the command: usage errors exit through CLI11 (2), errors print one line
/// "sinew: error: ..." on stderr and return 1.
int run(CLI::App& app, int argc, char** argv);

nlohmann::json vector_json(const Eigen::Ref<const VectorX>& v);
std::string fmt(double x, int precision = 6);
/// A progress callback (fraction 0..1) drawing a 40-character bar on stderr when `enabled` and
/// stderr is a terminal, cleared at 1; otherwise it does nothing.
std::function<void(double)> progress_bar(bool enabled);

void setup_info(CLI::App& app);
void setup_fk(CLI::App& app);
void setup_bench(CLI::App& app);  ///< `sinew bench ...`: runs sinew-bench (apps/sinew/bench_forward.cpp)
void setup_bench_commands(CLI::App& bench);  ///< kin, dyn, qp, ik of sinew-bench (apps/sinew/bench.cpp)
void setup_qp(CLI::App& app);
void add_bench_qp(CLI::App& bench);  ///< `sinew bench qp FILE` (apps/sinew/qp.cpp)
void setup_dyn(CLI::App& app);
void setup_ik(CLI::App& app);
void setup_workspace(CLI::App& app);
void setup_singularity(CLI::App& app);
void add_bench_ik(CLI::App& bench);  ///< `sinew bench ik` (apps/sinew/bench_ik.cpp)
void setup_rt_check(CLI::App& app);
void setup_bus(CLI::App& app);
void setup_joint(CLI::App& app);  ///< `sinew joint` (apps/sinew/joint.cpp)
void setup_sim(CLI::App& app);    ///< `sinew sim` (apps/sinew/sim.cpp)
void setup_impedance(CLI::App& app);  ///< `sinew impedance` (apps/sinew/impedance.cpp)
void setup_demo(CLI::App& app);  ///< `sinew demo` (apps/sinew/demo.cpp)
void setup_wbc(CLI::App& app);   ///< `sinew wbc` (apps/sinew/wbc.cpp)
void setup_walk(CLI::App& app);  ///< `sinew walk` (apps/sinew/walk.cpp)
void setup_trot(CLI::App& app);  ///< `sinew trot` (apps/sinew/trot.cpp)
void setup_hop(CLI::App& app);   ///< `sinew hop` (apps/sinew/hop.cpp)
void setup_zmp_preview(CLI::App& app);  ///< `sinew zmp-preview` (apps/sinew/zmp_preview.cpp)
void setup_dcm_push(CLI::App& app);  ///< `sinew dcm-push` (apps/sinew/dcm_push.cpp)
void setup_report_example(CLI::App& app);  ///< `sinew report-example` (apps/sinew/report_example.cpp)

}  // namespace sinew::cli
