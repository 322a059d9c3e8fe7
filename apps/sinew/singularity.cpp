// SPDX-License-Identifier: BSD-3-Clause
// `sinew singularity ROBOT --tip FRAME --from q... --to q... [--steps N]`: manipulability, condition
// number, smallest singular value, lost direction and singularity class along a joint-space path.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "sinew/kinematics/analysis.hpp"

namespace sinew::cli {

namespace {
struct SingularityArgs : RobotArgs {
  std::string tip;
  std::vector<double> from, to;
  int steps = 20;
  double tol = 1e-3;
};

void run(const SingularityArgs& a) {
  const Model m = load_robot(a);
  const VectorX q0 = configuration_arg(m, a.from), q1 = configuration_arg(m, a.to);
  const auto path = singularity_report_along(m, m.frame_id(a.tip), q0, q1, a.steps, a.tol);
  auto finite_or_null = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  if (a.json) {
    nlohmann::json pts = nlohmann::json::array();
    for (const PathPoint& p : path) {
      const SingularityReport& r = p.report;
      pts.push_back({{"s", p.s},
                     {"type", singularity_type_name(r.type)},
                     {"manipulability", r.manipulability},
                     {"condition_number", finite_or_null(p.condition_number)},
                     {"sigma_min", r.sigma_min},
                     {"sigma_max", r.sigma_max},
                     {"lost_direction", vector_json(r.lost_direction)}});
    }
    std::cout << nlohmann::json{{"robot", m.name}, {"tip", a.tip}, {"points", pts}}.dump(2) << "\n";
    return;
  }
  std::printf("singularity report of '%s' on '%s' along interpolate(from, to, s), %d steps\n\n", a.tip.c_str(), m.name.c_str(),
              a.steps);
  std::printf("  %5s %12s %12s %12s  %-12s %s\n", "s", "w", "cond", "sigma_min", "class", "lost direction [v; w]");
  for (const PathPoint& p : path) {
    const SingularityReport& r = p.report;
    std::printf("  %5.2f %12.4g %12.4g %12.4g  %-12s", p.s, r.manipulability, p.condition_number, r.sigma_min,
                singularity_type_name(r.type));
    for (int k = 0; k < 6; ++k) std::printf(" %6.3f", r.lost_direction[k]);
    std::printf("\n");
  }
}
}  // namespace

void setup_singularity(CLI::App& app) {
  auto args = std::make_shared<SingularityArgs>();
  CLI::App* cmd = app.add_subcommand("singularity", "manipulability and singularity classes along a joint-space path");
  add_robot_args(*cmd, *args);
  cmd->add_option("--tip", args->tip, "frame analysed")->required();
  cmd->add_option("--from", args->from, "start configuration (nq values)")->required()->delimiter(',')->allow_extra_args();
  cmd->add_option("--to", args->to, "end configuration (nq values)")->required()->delimiter(',')->allow_extra_args();
  cmd->add_option("--steps", args->steps, "intervals along the path")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--tol", args->tol, "near-singular when sigma_min < tol sigma_max")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
