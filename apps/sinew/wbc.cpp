// SPDX-License-Identifier: BSD-3-Clause
// `sinew wbc SCENARIO [--robot R] [--solver weighted|hierarchy] [--duration S] [--push-force N]
//  [--push-duration S] [--push-direction X,Y] [--com-offset X,Y,Z] [--sweep] [--left-foot F] [--right-foot F]
//  [--hand F] [--sole X,Y] [--posture NAME] [--json] [--out DIR]`: a humanoid (URDF, or MJCF scene)
// under whole-body control in the simulator (tools/wbc_scenarios.hpp). Prints the verdict and
// the measures; exit code 0 when the scenario passed, 3 when it ran and failed.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "tools/robots.hpp"
#include "tools/wbc_scenarios.hpp"

namespace sinew::cli {
namespace {

struct WbcArgs {
  std::string scenario, robot = "talos_reduced", solver = "weighted", out, posture;
  std::string left_foot, right_foot, hand;  // empty: the robot's defaults (tools/wbc_scenarios.hpp)
  std::vector<double> sole;                 // empty: 0.1,0.065 (URDF)
  double duration = -1.0, push_force = -1.0, push_duration = 0.1;  // push_force < 0: weight / 6
  double crouch = -1.0;  // < 0: 0.05 for straight legs, else 0
  std::vector<double> push_direction{0.0, 1.0}, com_offset;         // com_offset empty: over the left sole
  bool json = false, quiet = false, sweep = false;
};

int run_sweep(const WbcArgs& a, const tools::WbcScenarioConfig& c) {
  const tools::PushSweepResult s = tools::push_sweep(c, 8, 2000.0, 10.0, progress_bar(!a.quiet && !a.json));
  if (a.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t i = 0; i < s.direction.size(); ++i)
      rows.push_back({{"direction", {s.direction[i].x(), s.direction[i].y()}}, {"largest_force", s.largest_force[i]}});
    std::cout << nlohmann::json{{"scenario", "push"}, {"robot", a.robot}, {"solver", wbc::to_string(c.formulation)},
                                {"push_duration", c.push_duration}, {"sweep", rows}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("sinew wbc push --sweep on %s (%s): largest push survived for %.2f s, within 10 N\n", a.robot.c_str(),
                wbc::to_string(c.formulation), c.push_duration);
    for (std::size_t i = 0; i < s.direction.size(); ++i)
      std::printf("  direction (%+.3f, %+.3f)   %6.0f N\n", s.direction[i].x(), s.direction[i].y(), s.largest_force[i]);
  }
  return 0;
}

int run(const WbcArgs& a) {
  tools::WbcScenarioConfig c;
  c.scenario = a.scenario;
  const tools::BipedRobot robot = tools::find_biped(a.robot, "--robot");
  const bool mjcf = robot.mjcf;
  c.urdf = robot.path, c.srdf = robot.srdf;
  if (a.solver == "weighted") c.formulation = wbc::Formulation::Weighted;
  else if (a.solver == "hierarchy") c.formulation = wbc::Formulation::Hierarchy;
  else throw ArgumentError("--solver must be weighted or hierarchy, not '" + a.solver + "'");
  if (a.scenario == "reach" && a.solver == "weighted") c.formulation = wbc::Formulation::Hierarchy;  // strict levels
  c.duration = a.duration;
  c.left_foot = a.left_foot, c.right_foot = a.right_foot, c.hand = a.hand, c.posture = a.posture;
  if (!a.sole.empty()) {
    if (mjcf) throw ArgumentError("--sole is for URDF robots: an MJCF robot's soles come from its foot geometry");
    if (!(a.sole[0] > c.cop_margin) || !(a.sole[1] > c.cop_margin))
      throw ArgumentError("--sole: half-sides must be larger than the 0.01 m CoP margin");
    c.sole_half_x = a.sole[0], c.sole_half_y = a.sole[1];
  }
  c.push_force = a.push_force, c.push_duration = a.push_duration, c.crouch = a.crouch;
  c.push_direction = Vector3(a.push_direction[0], a.push_direction[1], 0.0);
  if (!a.com_offset.empty()) c.com_offset = Vector3(a.com_offset[0], a.com_offset[1], a.com_offset[2]);
  if (a.sweep) {
    if (a.scenario != "push") throw ArgumentError("--sweep is for the push scenario, not '" + a.scenario + "'");
    return run_sweep(a, c);
  }
  const tools::WbcScenarioResult r = tools::run_wbc_scenario(c, progress_bar(!a.quiet && !a.json));
  std::vector<std::string> outputs;
  if (!a.out.empty()) outputs = tools::write_wbc_outputs(c, r, a.out);
  if (a.json) {
    std::cout << nlohmann::json{{"scenario", a.scenario},
                                {"robot", a.robot},
                                {"solver", wbc::to_string(c.formulation)},
                                {"success", r.success},
                                {"fell", r.fell},
                                {"ticks", r.ticks},
                                {"qp_failures", r.qp_failures},
                                {"fallbacks", r.fallbacks},
                                {"max_foot_slip", r.max_foot_slip},
                                {"com_error_final", r.com_error_final},
                                {"zmp_margin_min", r.zmp_margin_min},
                                {"max_dtau", r.max_dtau}, {"max_dtau_time", r.max_dtau_time},
                                {"tick_us_p50", r.tick_us_p50},
                                {"tick_us_p99", r.tick_us_p99},
                                {"levels", r.levels},
                                {"level_residual", r.level_residual},
                                {"level_residual_max", r.level_residual_max},
                                {"hand_error_final", r.hand_error_final},
                                {"torque_ratio_max", r.torque_ratio_max},
                                {"com_error_max", r.com_error_max},
                                {"foot_lift_height", r.foot_lift_height},
                                {"release_monotonic", r.release_monotonic},
                                {"mass", r.mass},
                                {"crouch", r.crouch},
                                {"push_force", r.push_force},
                                {"com_offset", {r.com_offset.x(), r.com_offset.y(), r.com_offset.z()}},
                                {"soles", {{{"frame", r.foot_names[0]}, {"half", {r.sole_half[0].x(), r.sole_half[0].y()}}},
                                           {{"frame", r.foot_names[1]}, {"half", {r.sole_half[1].x(), r.sole_half[1].y()}}}}},
                                {"message", r.message},
                                {"outputs", outputs}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("sinew wbc %s on %s (%s)\n", a.scenario.c_str(), a.robot.c_str(), wbc::to_string(c.formulation));
    std::printf("  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  ticks             %ld (%ld without an optimal QP, %ld fallbacks)\n", r.ticks, r.qp_failures, r.fallbacks);
    std::printf("  foot slip         %.4f mm\n", 1e3 * r.max_foot_slip);
    std::printf("  CoM error         final %.3f mm, largest %.3f mm\n", 1e3 * r.com_error_final, 1e3 * r.com_error_max);
    std::printf("  ZMP margin        smallest %.1f mm\n", 1e3 * r.zmp_margin_min);
    std::printf("  torque step       largest %.2f Nm\n", r.max_dtau);
    std::printf("  torque            largest %.1f %% of its joint's limit\n", 100 * r.torque_ratio_max);
    std::printf("  tick              median %.1f us, p99 %.1f us (model %.1f, build %.1f, solve %.1f)\n", r.tick_us_p50,
                r.tick_us_p99, r.us_model_p50, r.us_build_p50, r.us_solve_p50);
    for (const std::string& o : outputs) std::printf("  wrote %s\n", o.c_str());
  }
  return r.success ? 0 : 3;
}

}  // namespace

void setup_wbc(CLI::App& app) {
  auto a = std::make_shared<WbcArgs>();
  CLI::App* cmd = app.add_subcommand("wbc", "a humanoid under whole-body control in the simulator (report and 3-D replay)");
  cmd->add_option("scenario", a->scenario, "stand, com-shift, lift-foot, push or reach")
      ->required()
      ->check(CLI::IsMember({"stand", "com-shift", "lift-foot", "push", "reach"}));
  cmd->add_option("--robot", a->robot,
                  "bundled robot, URDF path (an SRDF beside it gives the start posture), MJCF path (.xml) or mujoco-humanoid")
      ->capture_default_str();
  cmd->add_option("--solver", a->solver, "weighted or hierarchy")->check(CLI::IsMember({"weighted", "hierarchy"}))->capture_default_str();
  cmd->add_option("--duration", a->duration, "simulated time (s); default: the scenario's")->check(CLI::PositiveNumber);
  cmd->add_option("--push-force", a->push_force, "push: force on the base (N); default: a sixth of the robot's weight")
      ->check(CLI::Range(0.0, 1e4));
  cmd->add_option("--push-duration", a->push_duration, "push: duration (s)")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--push-direction", a->push_direction, "push: direction x,y (world)")->delimiter(',')->expected(2);
  cmd->add_option("--com-offset", a->com_offset, "com-shift: CoM displacement x,y,z (m); default: over the left sole")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--out", a->out, "directory for report.html and replay.html");
  cmd->add_option("--left-foot", a->left_foot,
                  "left foot: URDF sole frame (its z the sole normal; left_sole_link), MJCF body (*left_foot*)");
  cmd->add_option("--right-foot", a->right_foot, "right foot: URDF sole frame (right_sole_link), MJCF body (*right_foot*)");
  cmd->add_option("--hand", a->hand, "reach: the hand frame (URDF arm_right_7_link) or body (MJCF *right_hand*)");
  cmd->add_option("--sole", a->sole, "URDF: half-sides X,Y of the soles (m; 0.1,0.065)")->delimiter(',')->expected(2);
  cmd->add_option("--posture", a->posture,
                  "start posture: URDF, the SRDF group_state (half_sitting); MJCF, a keyframe (the file's initial state)");
  cmd->add_option("--crouch", a->crouch,
                  "lower the start posture by this fraction of the CoM height (IK, feet in place); "
                  "default 0.05 when the legs start straight, else 0")
      ->check(CLI::Range(0.0, 0.3));
  cmd->add_flag("--sweep", a->sweep, "push: the largest push survived in each of 8 directions (bisection)");
  cmd->add_flag("--json", a->json, "the summary as JSON");
  cmd->add_flag("--quiet", a->quiet, "print nothing (the exit code tells success)");
  cmd->callback([a] {
    const int code = run(*a);
    if (code != 0) {
      std::cout.flush();
      std::exit(code);
    }
  });
}

}  // namespace sinew::cli
