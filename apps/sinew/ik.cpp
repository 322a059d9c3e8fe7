// `sinew ik ROBOT --tip FRAME --target x y z qx qy qz qw [--seed ...]`: numerical IK of one frame.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::cli {

namespace {
struct IkArgs : RobotArgs {
  std::string tip;
  std::vector<double> target, seed;
  std::string mode = "pose", method = "lm";
  double tolerance = 1e-5, budget_ms = 20.0;
};

void run(const IkArgs& a) {
  const Model m = load_robot(a);
  const int tip = m.frame_id(a.tip);
  const bool position_only = a.mode == "position";
  if (a.target.size() != 7 && !(position_only && a.target.size() == 3))
    throw ArgumentError("--target takes x y z qx qy qz qw (or x y z with --mode position), got " + std::to_string(a.target.size()) + " values");
  for (double x : a.target)
    if (!std::isfinite(x)) throw ArgumentError("--target has a value that is not a finite number");
  IkTarget t;
  t.frame = tip;
  t.pose.translation = Vector3(a.target[0], a.target[1], a.target[2]);
  if (a.target.size() == 7) {
    const Quaternion Q(a.target[6], a.target[3], a.target[4], a.target[5]);
    if (std::abs(Q.norm() - 1.0) > 1e-6) throw ArgumentError("--target: the quaternion (qx qy qz qw) does not have unit norm");
    t.pose.rotation = Q.normalized().toRotationMatrix();
  }
  if (a.mode == "position") t.mode = IkTarget::Mode::Position;
  else if (a.mode == "orientation") t.mode = IkTarget::Mode::Orientation;
  else if (a.mode != "pose") throw ArgumentError("--mode must be pose, position or orientation");
  IkOptions opt;
  opt.method = a.method == "dls" ? IkMethod::DampedLeastSquares : IkMethod::LevenbergMarquardt;
  if (a.method != "dls" && a.method != "lm") throw ArgumentError("--method must be lm or dls");
  opt.tolerance = a.tolerance;
  opt.time_budget = a.budget_ms * 1e-3;
  IkSolver solver(m, opt);
  VectorX seed = configuration_arg(m, a.seed);
  if (a.seed.empty())  // midpoint of the limits, as in the TRAC-IK benchmark
    for (int k = 0; k < m.nq; ++k)
      if (std::isfinite(m.lower_position_limit[k]) && std::isfinite(m.upper_position_limit[k]))
        seed[k] = 0.5 * (m.lower_position_limit[k] + m.upper_position_limit[k]);
  const IkResult& r = solver.solve(t, seed);
  if (a.json) {
    const nlohmann::json out = {{"status", ik_status_name(r.status)}, {"converged", r.status == IkStatus::Converged},
                                {"q", vector_json(r.q)}, {"error", r.error}, {"iterations", r.iterations},
                                {"restarts", r.restarts}, {"time_us", r.seconds * 1e6}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("IK of '%s' on '%s' (%s, %s): %s after %d iterations, %d restarts, %.0f us\n", a.tip.c_str(), m.name.c_str(),
                a.mode.c_str(), a.method.c_str(), ik_status_name(r.status), r.iterations, r.restarts, r.seconds * 1e6);
    std::printf("largest error component %.3g (m / rad; tolerance %.3g)\nq = [", r.error, a.tolerance);
    for (Eigen::Index i = 0; i < r.q.size(); ++i) std::printf("%s%s", i ? " " : "", fmt(r.q[i], 6).c_str());
    std::printf("]\n");
  }
  if (r.status != IkStatus::Converged) throw Error(std::string("ik: ") + ik_status_name(r.status) + ", best error " + fmt(r.error, 3));
}
}  // namespace

void setup_ik(CLI::App& app) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* cmd = app.add_subcommand("ik", "inverse kinematics of one frame (Levenberg-Marquardt or DLS, joint limits)");
  add_robot_args(*cmd, *args);
  cmd->add_option("--tip", args->tip, "frame to place")->required();
  cmd->add_option("--target", args->target, "goal: x y z qx qy qz qw in the world (x y z with --mode position)")
      ->required()->delimiter(',')->allow_extra_args();
  cmd->add_option("--seed", args->seed, "initial configuration, nq values (default: middle of the limits)")
      ->delimiter(',')->allow_extra_args();
  cmd->add_option("--mode", args->mode, "pose, position or orientation")->capture_default_str();
  cmd->add_option("--method", args->method, "lm or dls")->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "per error component (m, rad)")->capture_default_str();
  cmd->add_option("--budget-ms", args->budget_ms, "time budget in milliseconds")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
