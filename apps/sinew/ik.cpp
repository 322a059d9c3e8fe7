// SPDX-License-Identifier: BSD-3-Clause
// `sinew ik ROBOT --tip FRAME --target x y z qx qy qz qw [--seed ...] [--all]`: numerical IK of one
// frame, or with --all every closed-form solution (6R spherical wrist / UR family, planar 2R / 3R).
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "sinew/ik/analytic6r.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/ik/planar_analytic.hpp"
#include "sinew/ik/race.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::cli {

namespace {
struct IkArgs : RobotArgs {
  std::string tip;
  std::vector<double> target, seed;
  std::string mode = "pose", method = "lm";
  double tolerance = 1e-5, budget_ms = 20.0;
  bool all = false;
};

// --all: every closed-form solution, closest to the seed first.
void run_all(const IkArgs& a, const Model& m, const SE3& target, const VectorX& seed) {
  std::vector<VectorX> sols;
  std::vector<double> dist;
  std::string solver, status;
  const int tip = m.frame_id(a.tip);
  if (const auto arm = detect_analytic_6r(m, tip)) {
    Analytic6RSolutions s;
    analytic_6r_ik(*arm, target, seed, s);
    solver = std::string("analytic 6R (") + analytic_6r_kind_name(arm->kind) + ")";
    status = to_string(s.status);
    for (int k = 0; k < s.count; ++k) {
      VectorX q = seed;
      set_chain_configuration(*arm, s.q[k], q);
      sols.push_back(q);
      dist.push_back(s.distance[k]);
    }
  } else if (const auto planar = detect_planar_arm(m, tip)) {
    const PlanarSolutions s = planar_ik(m, *planar, target, seed);
    solver = "analytic planar " + std::to_string(planar->dof) + "R";
    status = s.count > 0 ? "solved" : "no solution";
    for (int k = 0; k < s.count; ++k) {
      sols.push_back(s.q[k]);
      dist.push_back((s.q[k] - seed).norm());
    }
  } else {
    throw ArgumentError("--all: the chain to '" + a.tip + "' is not one of the closed-form families (6R with a spherical wrist, "
                        "UR-type 6R, planar 2R / 3R)");
  }
  if (a.json) {
    nlohmann::json out = {{"solver", solver}, {"status", status}, {"count", sols.size()}, {"solutions", nlohmann::json::array()}};
    for (std::size_t k = 0; k < sols.size(); ++k) out["solutions"].push_back({{"q", vector_json(sols[k])}, {"distance", dist[k]}});
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("IK of '%s' on '%s', %s: %s, %zu solution(s), closest to the seed first\n", a.tip.c_str(), m.name.c_str(),
                solver.c_str(), status.c_str(), sols.size());
    for (std::size_t k = 0; k < sols.size(); ++k) {
      std::printf("  %zu  distance %-9s q = [", k + 1, fmt(dist[k], 4).c_str());
      for (Eigen::Index i = 0; i < sols[k].size(); ++i) std::printf("%s%s", i ? " " : "", fmt(sols[k][i], 6).c_str());
      std::printf("]\n");
    }
  }
  if (sols.empty()) throw Error("ik --all: " + status);
}

void run(const IkArgs& a) {
  // before any solve: a NaN or infinite budget never ran out
  if (!(a.budget_ms > 0.0 && a.budget_ms <= 60000.0))
    throw ArgumentError("--budget-ms must be in (0, 60000], not " + std::to_string(a.budget_ms));
  if (!(a.tolerance > 0.0 && a.tolerance <= 1.0))
    throw ArgumentError("--tolerance must be in (0, 1] (m, rad), not " + std::to_string(a.tolerance));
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
  VectorX seed = configuration_arg(m, a.seed, "--seed");
  if (a.seed.empty())  // midpoint of the limits, as in the TRAC-IK benchmark
    for (int k = 0; k < m.nq; ++k)
      if (std::isfinite(m.lower_position_limit[k]) && std::isfinite(m.upper_position_limit[k]))
        seed[k] = 0.5 * (m.lower_position_limit[k] + m.upper_position_limit[k]);
  if (a.all) {
    if (t.mode != IkTarget::Mode::Pose) throw ArgumentError("--all solves full poses only (--mode pose)");
    run_all(a, m, t.pose, seed);
    return;
  }
  if (a.method == "race" || a.method == "race-distance" || a.method == "race-manipulability") {
    if (t.mode != IkTarget::Mode::Pose) throw ArgumentError("--method race solves full poses only (--mode pose)");
    RaceOptions ro;
    ro.mode = a.method == "race" ? RaceMode::Speed : a.method == "race-distance" ? RaceMode::Distance : RaceMode::Manipulability;
    ro.tolerance = a.tolerance;
    ro.time_budget = a.budget_ms * 1e-3;
    RacingIkSolver race(m, ro);
    const RaceResult& r = race.solve(t, seed);
    const char* winner = r.winner == 0 ? "lm" : r.winner == 1 ? "sqp" : "none";
    if (a.json) {
      const nlohmann::json out = {{"status", to_string(r.status)}, {"converged", r.status == IkStatus::Converged},
                                  {"q", vector_json(r.q)}, {"error", r.error}, {"winner", winner}, {"solutions", r.solutions},
                                  {"distance", r.distance}, {"manipulability", r.manipulability}, {"time_us", r.seconds * 1e6}};
      std::cout << out.dump(2) << "\n";
    } else {
      std::printf("IK of '%s' on '%s' (%s): %s, won by %s, %d converged solution(s) seen, %.0f us\n", a.tip.c_str(),
                  m.name.c_str(), a.method.c_str(), to_string(r.status), winner, r.solutions, r.seconds * 1e6);
      std::printf("largest error component %.3g (m / rad; tolerance %.3g), distance to the seed %.4g\nq = [", r.error,
                  a.tolerance, r.distance);
      for (Eigen::Index i = 0; i < r.q.size(); ++i) std::printf("%s%s", i ? " " : "", fmt(r.q[i], 6).c_str());
      std::printf("]\n");
    }
    if (r.status != IkStatus::Converged) throw Error(std::string("ik: ") + to_string(r.status) + ", best error " + fmt(r.error, 3));
    return;
  }
  IkOptions opt;
  opt.method = a.method == "dls" ? IkMethod::DampedLeastSquares : IkMethod::LevenbergMarquardt;
  if (a.method != "dls" && a.method != "lm")
    throw ArgumentError("--method must be lm, dls, race, race-distance or race-manipulability");
  opt.tolerance = a.tolerance;
  opt.time_budget = a.budget_ms * 1e-3;
  IkSolver solver(m, opt);
  const IkResult& r = solver.solve(t, seed);
  if (a.json) {
    const nlohmann::json out = {{"status", to_string(r.status)}, {"converged", r.status == IkStatus::Converged},
                                {"q", vector_json(r.q)}, {"error", r.error}, {"iterations", r.iterations},
                                {"restarts", r.restarts}, {"time_us", r.seconds * 1e6}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("IK of '%s' on '%s' (%s, %s): %s after %d iterations, %d restarts, %.0f us\n", a.tip.c_str(), m.name.c_str(),
                a.mode.c_str(), a.method.c_str(), to_string(r.status), r.iterations, r.restarts, r.seconds * 1e6);
    std::printf("largest error component %.3g (m / rad; tolerance %.3g)\nq = [", r.error, a.tolerance);
    for (Eigen::Index i = 0; i < r.q.size(); ++i) std::printf("%s%s", i ? " " : "", fmt(r.q[i], 6).c_str());
    std::printf("]\n");
  }
  if (r.status != IkStatus::Converged) throw Error(std::string("ik: ") + to_string(r.status) + ", best error " + fmt(r.error, 3));
}
}  // namespace

void setup_ik(CLI::App& app) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* cmd = app.add_subcommand("ik", "inverse kinematics of one frame (LM, DLS, LM racing SQP, or every closed-form solution)");
  add_robot_args(*cmd, *args);
  cmd->add_option("--tip", args->tip, "frame to place")->required();
  cmd->add_option("--target", args->target, "goal: x y z qx qy qz qw in the world (x y z with --mode position)")
      ->required()->delimiter(',')->allow_extra_args();
  cmd->add_option("--seed", args->seed, "initial configuration, nq values (default: middle of the limits)")
      ->delimiter(',')->allow_extra_args();
  cmd->add_option("--mode", args->mode, "pose, position or orientation")->capture_default_str();
  cmd->add_option("--method", args->method, "lm, dls, race (LM against SQP, first wins), race-distance, race-manipulability")
      ->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "per error component (m, rad)")->capture_default_str();
  cmd->add_option("--budget-ms", args->budget_ms, "time budget in milliseconds")->capture_default_str();
  cmd->add_flag("--all", args->all, "every closed-form solution (6R spherical wrist / UR family, planar 2R / 3R)");
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
