// SPDX-License-Identifier: BSD-3-Clause
// `sinew trot [--robot R] [--feet FL,FR,RL,RR] [--height H] [--gait G] [--speed VX,VY,WZ]
//  [--duration S] [--push-force N] [--push-time S] [--json] [--out DIR]`: a quadruped in the
// simulator through gait, footholds, convex MPC and whole-body control (tools/trot.hpp).
// Repeated --gait / --speed / --duration chain segments (gait switches while moving). Exit 0 when
// it tracked the command, 3 when it fell or missed it.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "tools/robots.hpp"
#include "tools/trot.hpp"

namespace sinew::cli {
namespace {

struct TrotArgs {
  std::string robot = "go2", out;
  std::vector<std::string> feet, gait;
  std::vector<std::vector<double>> speed;
  std::vector<double> duration;
  double height = -1.0, foot_radius = -1.0, push_force = 0.0, push_time = -1.0, push_duration = 0.1, tolerance = 0.1;
  int horizon = 10;
  double period = -1.0, swing_height = -1.0;
  std::vector<double> push_direction{0.0, 1.0};
  bool json = false, quiet = false, no_mpc = false, no_wbc = false;
};

nlohmann::json v3(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

template <class T>
const T& pick(const std::vector<T>& v, std::size_t i) { return v[std::min(i, v.size() - 1)]; }

int run(const TrotArgs& a) {
  tools::TrotConfig c;
  c.robot = tools::find_robot(a.robot);
  if (!a.feet.empty()) {
    if (a.feet.size() != 4) throw ArgumentError("--feet: four foot frames FL,FR,RL,RR, not " + std::to_string(a.feet.size()));
    for (int i = 0; i < 4; ++i) c.feet[static_cast<std::size_t>(i)] = a.feet[static_cast<std::size_t>(i)];
  }
  c.height = a.height, c.foot_radius = a.foot_radius;
  const std::size_t nseg = std::max<std::size_t>({a.speed.size(), a.gait.size(), a.duration.size(), 1});
  c.segments.clear();
  for (std::size_t i = 0; i < nseg; ++i) {
    tools::TrotSegment s;
    if (!a.gait.empty()) s.gait = pick(a.gait, i);
    if (!a.speed.empty()) {
      const std::vector<double>& v = pick(a.speed, i);
      s.speed = Vector3(v[0], v[1], v[2]);
    }
    if (!a.duration.empty()) s.duration = pick(a.duration, i);
    c.segments.push_back(s);
  }
  c.push_force = a.push_force, c.push_time = a.push_time, c.push_duration = a.push_duration;
  c.push_direction = Vector3(a.push_direction[0], a.push_direction[1], 0.0);
  c.controller.mpc.horizon = a.horizon;
  c.period = a.period;
  c.tolerance = a.tolerance;
  c.swing_height = a.swing_height;
  c.controller.use_mpc = !a.no_mpc;
  c.controller.use_wbc = !a.no_wbc;
  if (a.no_mpc && a.no_wbc) throw ArgumentError("--no-mpc and --no-wbc: without both nothing computes the stance forces; keep one");
  c.record = !a.out.empty();
  const tools::TrotResult r = tools::run_trot(c, progress_bar(!a.quiet && !a.json));
  std::vector<std::string> outputs;
  if (!a.out.empty()) outputs = tools::write_trot_outputs(c, r, a.out);
  if (a.json) {
    std::cout << nlohmann::json{{"robot", a.robot},
                                {"success", r.success},
                                {"fell", r.fell},
                                {"gait", r.gait},
                                {"mean_velocity", v3(r.mean_velocity)},
                                {"velocity_error", r.velocity_error},
                                {"commanded", v3(c.segments.back().speed)},
                                {"distance", v3(r.distance)},
                                {"mpc_us_p50", r.mpc_us_p50},
                                {"mpc_us_p99", r.mpc_us_p99},
                                {"wbc_us_p50", r.wbc_us_p50},
                                {"wbc_us_p99", r.wbc_us_p99},
                                {"horizon_shortened", r.horizon_shortened},
                                {"mpc_fallbacks", r.mpc_fallbacks},
                                {"wbc_fallbacks", r.wbc_fallbacks},
                                {"touchdowns", r.touchdowns},
                                {"early_contacts", r.early_contacts},
                                {"late_contacts", r.late_contacts},
                                {"torque_ratio_max", r.torque_ratio_max},
                                {"mass", r.mass},
                                {"height", r.height},
                                {"max_speed", r.max_speed},
                                {"duration", r.duration},
                                {"message", r.message},
                                {"outputs", outputs}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("sinew trot on %s (%.1f kg, standing at %.3f m): %s\n", a.robot.c_str(), r.mass, r.height, r.gait.c_str());
    std::printf("  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  mean velocity     %.3f m/s, %.3f m/s, %.3f rad/s (last half of the last segment)\n", r.mean_velocity.x(),
                r.mean_velocity.y(), r.mean_velocity.z());
    std::printf("  distance          x %.2f m, y %.2f m, yaw %.2f rad\n", r.distance.x(), r.distance.y(), r.distance.z());
    std::printf("  contacts          %ld touch-downs, %ld early, %ld late\n", r.touchdowns, r.early_contacts, r.late_contacts);
    std::printf("  MPC               median %.1f us, p99 %.1f us, %ld solves, %ld fallbacks, horizon shortened %ld times\n",
                r.mpc_us_p50, r.mpc_us_p99, r.mpc_solves, r.mpc_fallbacks, r.horizon_shortened);
    std::printf("  WBC               median %.1f us, p99 %.1f us, %ld fallbacks\n", r.wbc_us_p50, r.wbc_us_p99, r.wbc_fallbacks);
    std::printf("  torque            largest %.1f %% of its joint's limit\n", 100 * r.torque_ratio_max);
    for (const std::string& o : outputs) std::printf("  wrote %s\n", o.c_str());
  }
  return r.success ? 0 : 3;
}

}  // namespace

void setup_trot(CLI::App& app) {
  auto a = std::make_shared<TrotArgs>();
  CLI::App* cmd = app.add_subcommand("trot", "a quadruped in the simulator: gait, footholds, convex MPC, whole-body control (report and replay)");
  cmd->add_option("--robot", a->robot, "bundled robot (go2, solo12) or a quadruped URDF path")->capture_default_str();
  cmd->add_option("--feet", a->feet, "the four foot frames FL,FR,RL,RR (default: the robot's usual names)")->delimiter(',');
  cmd->add_option("--height", a->height, "standing base height (m); default 0.75 of the straight legs' length")->check(CLI::Range(0.02, 5.0));
  cmd->add_option("--foot-radius", a->foot_radius, "radius of the spherical feet (m); default: the URDF's, else 0.02")->check(CLI::Range(0.001, 0.5));
  cmd->add_option("--gait", a->gait, "stand, trot, pace, bound, pronk or walk (default trot); repeat for segments");
  cmd->add_option("--speed", a->speed, "command VX,VY,WZ (m/s, m/s, rad/s; default 0.5,0,0); repeat for segments")
      ->delimiter(',')
      ->expected(3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--duration", a->duration, "seconds of each segment (default 10)")->check(CLI::Range(0.01, 3600.0));
  cmd->add_option("--period", a->period, "gait period (s); default: the gait's (trot 0.3 s at Go2's 0.32 m), scaled by sqrt(height / 0.32)")->check(CLI::Range(0.1, 5.0));
  cmd->add_option("--swing-height", a->swing_height, "apex of the swing feet above the ground (m); default 0.25 of the standing height")->check(CLI::Range(0.005, 0.5));
  cmd->add_option("--horizon", a->horizon, "MPC horizon, steps of 30 ms")->check(CLI::Range(2, 40))->capture_default_str();
  cmd->add_option("--tolerance", a->tolerance, "largest velocity error that counts as tracked")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--push-force", a->push_force, "push on the base (N)")->check(CLI::Range(0.0, 1e4));
  cmd->add_option("--push-time", a->push_time, "push start (s); default: the middle of the run")->check(CLI::Range(0.0, 1e4));
  cmd->add_option("--push-duration", a->push_duration, "push duration (s)")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--push-direction", a->push_direction, "push direction x,y (world)")->delimiter(',')->expected(2);
  cmd->add_flag("--no-mpc", a->no_mpc, "the WBC alone shares the load (no MPC force reference), for comparison");
  cmd->add_flag("--no-wbc", a->no_wbc, "no WBC: each leg applies the MPC's force or follows its swing alone (MIT Cheetah 3's leg control)");
  cmd->add_option("--out", a->out, "directory for report.html and replay.html");
  cmd->add_flag("--json", a->json, "the summary as JSON");
  cmd->add_flag("--quiet", a->quiet, "print nothing (the exit code tells success)");
  cmd->callback([a] {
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
