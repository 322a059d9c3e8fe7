// SPDX-License-Identifier: BSD-3-Clause
// `sinew walk [--robot R] [--speed VX,VY,WZ]... [--steps N]... [--push-force N] [--push-time S]
//  [--push-duration S] [--push-direction X,Y] [--no-step-adjustment] [--json] [--out DIR]`: a biped
// walking in the simulator through footsteps, the DCM and the whole-body controller
// (tools/walk.hpp). Repeated --speed / --steps pairs chain segments. Exit 0 when it walked as
// commanded, 3 when it fell or missed the command.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "tools/robots.hpp"
#include "tools/walk.hpp"

namespace sinew::cli {
namespace {

struct WalkArgs {
  std::string robot = "talos_reduced", out, posture, left_foot, right_foot;
  std::vector<std::vector<double>> speed;
  std::vector<int> steps;
  double push_force = 0.0, push_time = -1.0, push_duration = 0.1, step_time = 0.7, double_support = 0.1, step_height = 0.05;
  double width = -1.0;
  std::vector<double> push_direction{0.0, 1.0};
  bool json = false, quiet = false, no_adjustment = false;
};

nlohmann::json v3(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

int run(const WalkArgs& a) {
  tools::WalkConfig c;
  const tools::BipedRobot robot = tools::find_biped(a.robot, "--robot");
  c.robot = robot.path, c.srdf = robot.srdf;
  c.posture = a.posture, c.left_foot = a.left_foot, c.right_foot = a.right_foot;
  const std::size_t nseg = std::max<std::size_t>({a.speed.size(), a.steps.size(), 1});
  if (a.speed.size() > 1 && a.steps.size() > 1 && a.speed.size() != a.steps.size())
    throw ArgumentError("--speed and --steps: give one of each per segment (" + std::to_string(a.speed.size()) + " speeds, " +
                        std::to_string(a.steps.size()) + " step counts)");
  c.segments.clear();
  for (std::size_t i = 0; i < nseg; ++i) {
    tools::WalkSegment s;
    if (!a.speed.empty()) {
      const std::vector<double>& v = a.speed[std::min(i, a.speed.size() - 1)];
      s.speed = Vector3(v[0], v[1], v[2]);
    }
    if (!a.steps.empty()) s.steps = a.steps[std::min(i, a.steps.size() - 1)];
    c.segments.push_back(s);
  }
  if (!(a.double_support >= 0.0) || !(a.step_time - a.double_support >= 0.1))
    throw ArgumentError("--step-time must exceed --double-support by at least 0.1 s (the swing), not " + std::to_string(a.step_time) +
                        " and " + std::to_string(a.double_support));
  c.timing.single_support = a.step_time - a.double_support, c.timing.double_support = a.double_support;
  c.step_height = a.step_height, c.width = a.width;
  c.push_force = a.push_force, c.push_time = a.push_time, c.push_duration = a.push_duration;
  c.push_direction = Vector3(a.push_direction[0], a.push_direction[1], 0.0);
  c.step_adjustment = !a.no_adjustment;
  c.record = !a.out.empty();
  const tools::WalkResult r = tools::run_walk(c, progress_bar(!a.quiet && !a.json));
  std::vector<std::string> outputs;
  if (!a.out.empty()) outputs = tools::write_walk_outputs(c, r, a.out);
  if (a.json) {
    std::cout << nlohmann::json{{"robot", a.robot},
                                {"success", r.success},
                                {"fell", r.fell},
                                {"steps_planned", r.steps_planned},
                                {"steps_taken", r.steps_taken},
                                {"steps_adjusted", r.steps_adjusted},
                                {"steps_retimed", r.steps_retimed},
                                {"early_contacts", r.early_contacts},
                                {"late_contacts", r.late_contacts},
                                {"distance", v3(r.distance)},
                                {"commanded", v3(r.commanded)},
                                {"mean_speed", r.mean_speed},
                                {"max_foot_slip", r.max_foot_slip},
                                {"zmp_margin_min", r.zmp_margin_min},
                                {"max_dcm_error", r.max_dcm_error},
                                {"qp_failures", r.qp_failures},
                                {"torque_ratio_max", r.torque_ratio_max},
                                {"tick_us_p50", r.tick_us_p50},
                                {"tick_us_p99", r.tick_us_p99},
                                {"duration", r.duration},
                                {"message", r.message},
                                {"outputs", outputs}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("sinew walk on %s: %d steps planned\n", a.robot.c_str(), r.steps_planned);
    std::printf("  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  distance          x %.3f m, y %.3f m, yaw %.3f rad (commanded %.3f, %.3f, %.3f)\n", r.distance.x(), r.distance.y(),
                r.distance.z(), r.commanded.x(), r.commanded.y(), r.commanded.z());
    std::printf("  mean speed        %.3f m/s\n", r.mean_speed);
    std::printf("  steps             %d landed, %d adjusted (%d landing early), %d early and %d late contacts\n", r.steps_taken,
                r.steps_adjusted, r.steps_retimed, r.early_contacts, r.late_contacts);
    std::printf("  foot slip         %.2f mm in stance\n", 1e3 * r.max_foot_slip);
    std::printf("  ZMP margin        smallest %.1f mm (measured ZMP to the edge of the soles in contact)\n", 1e3 * r.zmp_margin_min);
    std::printf("  DCM error         largest %.1f mm\n", 1e3 * r.max_dcm_error);
    std::printf("  torque            largest %.1f %% of its joint's limit\n", 100 * r.torque_ratio_max);
    std::printf("  tick              median %.1f us, p99 %.1f us (footsteps + DCM + WBC)\n", r.tick_us_p50, r.tick_us_p99);
    for (const std::string& o : outputs) std::printf("  wrote %s\n", o.c_str());
  }
  return r.success ? 0 : 3;
}

}  // namespace

void setup_walk(CLI::App& app) {
  auto a = std::make_shared<WalkArgs>();
  CLI::App* cmd = app.add_subcommand("walk", "a biped walking in the simulator: footsteps, DCM, whole-body control (report and replay)");
  cmd->add_option("--robot", a->robot, "bundled robot, URDF path (an SRDF beside it gives the start posture), MJCF path or mujoco-humanoid")
      ->capture_default_str();
  cmd->add_option("--speed", a->speed, "command VX,VY,WZ (m/s, m/s, rad/s; default 0.3,0,0); repeat for segments")
      ->delimiter(',')
      ->expected(3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--steps", a->steps, "steps of each segment (default 20)")->check(CLI::Range(1, 1000));
  cmd->add_option("--step-time", a->step_time, "single + double support (s)")->check(CLI::Range(0.2, 5.0))->capture_default_str();
  cmd->add_option("--double-support", a->double_support, "double support (s)")->check(CLI::Range(0.0, 2.0))->capture_default_str();
  cmd->add_option("--step-height", a->step_height, "swing apex (m)")->check(CLI::Range(0.0, 0.3))->capture_default_str();
  cmd->add_option("--width", a->width, "distance between the soles (m); default: the start stance's")->check(CLI::Range(0.05, 1.0));
  cmd->add_option("--push-force", a->push_force, "push on the base (N)")->check(CLI::Range(0.0, 1e4));
  cmd->add_option("--push-time", a->push_time, "push start (s); default: the middle of step 4's single support")->check(CLI::Range(0.0, 1e4));
  cmd->add_option("--push-duration", a->push_duration, "push duration (s)")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--push-direction", a->push_direction, "push direction x,y (world)")->delimiter(',')->expected(2);
  cmd->add_flag("--no-step-adjustment", a->no_adjustment, "keep the planned footsteps whatever the DCM does");
  cmd->add_option("--posture", a->posture, "start posture: SRDF group_state (half_sitting) or MJCF keyframe");
  cmd->add_option("--left-foot", a->left_foot, "left sole frame (URDF) or foot body (MJCF)");
  cmd->add_option("--right-foot", a->right_foot, "right sole frame (URDF) or foot body (MJCF)");
  cmd->add_option("--out", a->out, "directory for report.html and replay.html");
  cmd->add_flag("--json", a->json, "the summary as JSON");
  cmd->add_flag("--quiet", a->quiet, "print nothing (the exit code tells success)");
  cmd->callback([a] {
    // expected(3) does not hold a delimited value to three numbers: each segment's are checked here
    // (a usage error, exit 2)
    for (const std::vector<double>& v : a->speed)
      if (v.size() != 3) throw CLI::ValidationError("--speed", "VX,VY,WZ: three numbers per segment, not " + std::to_string(v.size()));
    const int code = run(*a);
    if (code != 0) {
      std::cout.flush();
      std::exit(code);
    }
  });
}

}  // namespace sinew::cli
