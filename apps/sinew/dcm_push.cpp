// SPDX-License-Identifier: BSD-3-Clause
// `sinew dcm-push [--force N] [--duration S] [--direction X,Y] [--time S] [--walking]
//  [--no-step-adjustment] [--json] ...`: a push on the linear inverted pendulum under DCM tracking,
// standing or walking with step adjustment (tools/dcm_push.hpp). Prints the verdict and the
// measures; exit 0 when the scenario passed, 3 when it ran and failed (a fall, an unmet verdict),
// 1 for bad input (one line naming the option and its range), 2 for usage errors.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <cmath>
#include <limits>

#include "cli.hpp"
#include "tools/dcm_push.hpp"

namespace sinew::cli {
namespace {

struct DcmPushArgs {
  tools::DcmPushConfig c;
  double force = std::numeric_limits<double>::quiet_NaN(), duration = force, time = force;
  std::vector<double> direction, sole;
  bool no_step_adjustment = false, json = false, quiet = false;
};

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

int run(DcmPushArgs& a, CLI::App& cmd) {
  tools::DcmPushConfig& c = a.c;
  // given options, even out of range, reach the checks (exit 1 naming the option and its range)
  if (cmd.count("--force")) c.force = a.force;
  if (cmd.count("--duration")) c.duration = a.duration;
  if (cmd.count("--time")) c.time = a.time;
  if (!a.direction.empty()) c.direction = tools::Vector2(a.direction[0], a.direction[1]);
  if (!a.sole.empty()) c.sole_half_x = a.sole[0], c.sole_half_y = a.sole[1];
  c.step_adjustment = !a.no_step_adjustment;
  tools::check_dcm_push(c, "--");
  const tools::DcmPushResult r = tools::run_dcm_push(c);
  if (a.json) {
    std::cout << nlohmann::json{{"scenario", c.walking ? "walking" : "standing"},
                                {"success", r.success},
                                {"fell", r.fell},
                                {"message", r.message},
                                {"force", r.force},
                                {"duration", r.duration},
                                {"time", r.time},
                                {"direction", {r.direction.x(), r.direction.y()}},
                                {"step_adjustment", c.walking && c.step_adjustment},
                                {"dcm_error_final", r.dcm_error_final},
                                {"max_dcm_error", r.max_dcm_error},
                                {"overshoots", r.overshoots},
                                {"settle_time", num(r.settle_time)},
                                {"max_zmp_fraction", r.max_zmp_fraction},
                                {"steps_adjusted", r.steps_adjusted},
                                {"fall_time", r.fell ? num(r.fall_time) : nullptr},
                                {"ticks", r.ticks}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("sinew dcm-push %s: %.1f N for %.3f s at t = %.3f s along (%+.3f, %+.3f)%s\n",
                c.walking ? "walking" : "standing", r.force, r.duration, r.time, r.direction.x(), r.direction.y(),
                c.walking && !c.step_adjustment ? ", no step adjustment" : "");
    std::printf("  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  DCM error         final %.3f mm, largest %.1f mm\n", 1e3 * r.dcm_error_final, 1e3 * r.max_dcm_error);
    std::printf("  settle time       %.3f s (to within %.0f mm)\n", r.settle_time, 1e3 * c.settle_tolerance);
    std::printf("  overshoots        %d\n", r.overshoots);
    if (c.walking) std::printf("  steps adjusted    %d\n", r.steps_adjusted);
    else std::printf("  ZMP excursion     %.1f %% of the room along the push\n", 100 * r.max_zmp_fraction);
  }
  return r.success ? 0 : 3;
}

}  // namespace

void setup_dcm_push(CLI::App& app) {
  auto a = std::make_shared<DcmPushArgs>();
  CLI::App* cmd = app.add_subcommand("dcm-push", "a push on the linear inverted pendulum under DCM tracking, standing or walking");
  tools::DcmPushConfig& c = a->c;
  cmd->add_option("--force", a->force, "push force (N); default: standing, 70 % of the ZMP's room; walking, 150");
  cmd->add_option("--duration", a->duration, "push duration (s); default: standing 0.1, walking 0.05");
  cmd->add_option("--direction", a->direction, "push direction X,Y (world); default: standing 1,0, walking 0,1")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--time", a->time, "push start (s); default: standing 0.5, walking from --push-step and --phase");
  cmd->add_flag("--walking", c.walking, "walk (plan_footsteps, WalkingPattern) instead of standing");
  cmd->add_flag("--no-step-adjustment", a->no_step_adjustment, "walking: keep the planned footsteps");
  cmd->add_option("--push-step", c.push_step, "walking: the step in whose single support the push starts")->capture_default_str();
  cmd->add_option("--phase", c.phase, "walking: fraction of that single support elapsed at the push")->capture_default_str();
  cmd->add_option("--height", c.height, "LIP height (m)")->capture_default_str();
  cmd->add_option("--mass", c.mass, "mass (kg)")->capture_default_str();
  cmd->add_option("--kp", c.gains.kp, "DCM gain kp (1/s)")->capture_default_str();
  cmd->add_option("--ki", c.gains.ki, "DCM gain ki (1/s^2)")->capture_default_str();
  cmd->add_option("--kd", c.gains.kd, "DCM gain kd")->capture_default_str();
  cmd->add_option("--integrator-time-constant", c.gains.integrator_time_constant, "leak of the DCM integral (s)")
      ->capture_default_str();
  cmd->add_option("--sole", a->sole, "sole half-sides X,Y (m; 0.112,0.065)")->delimiter(',')->expected(2);
  cmd->add_option("--zmp-margin", c.zmp_margin, "the ZMP is kept this far inside the sole edges (m)")->capture_default_str();
  cmd->add_option("--width", c.width, "distance between the sole centres (m)")->capture_default_str();
  cmd->add_option("--speed", c.speed, "walking speed (m/s)")->capture_default_str();
  cmd->add_option("--steps", c.steps, "walking: footsteps")->capture_default_str();
  cmd->add_option("--single-support", c.single_support, "walking: single support (s)")->capture_default_str();
  cmd->add_option("--double-support", c.double_support, "walking: double support (s)")->capture_default_str();
  cmd->add_flag("--json", a->json, "the summary as JSON");
  cmd->add_flag("--quiet", a->quiet, "print nothing (the exit code tells success)");
  cmd->callback([a, cmd] {
    const int code = run(*a, *cmd);
    if (code != 0) {
      std::cout.flush();
      std::exit(code);
    }
  });
}

}  // namespace sinew::cli
