// SPDX-License-Identifier: BSD-3-Clause
// `sinew demo [--duration T] [--out DIR] [--seed N] [--quiet] [--json]`: the main job. A Franka
// Panda in the simulator at 1 kHz finds a hole by touch and inserts a peg with variable impedance
// (src/demo, include/tools/peg_in_hole.hpp); prints the phases, forces, depth, the verdict, the
// controller tick time and the real-time factor, and writes the trajectory, an HTML report and a
// 3-D replay into --out. The exit code is 0 on success, 3 when the insertion failed.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.hpp"
#include "tools/peg_in_hole.hpp"
#include "sinew/error.hpp"

namespace sinew::cli {

namespace {
struct DemoArgs {
  double duration = 20.0;
  std::string out = "sinew-out", solver = "convex";
  std::int64_t seed = 0;
  std::vector<double> hole{0.5, 0.0};
  bool quiet = false, json = false, no_outputs = false;
};

int run(const DemoArgs& a) {
  demo::PegInHoleConfig c;
  c.model_path = resolve_robot("panda_peg");
  c.duration = a.duration;
  c.seed = static_cast<std::uint64_t>(a.seed);
  if (!std::isfinite(a.hole[0]) || !std::isfinite(a.hole[1]) || std::abs(a.hole[0]) > 2.0 || std::abs(a.hole[1]) > 2.0)
    throw ArgumentError("--hole must be x,y on the table, each finite and within 2 m of the robot's base");
  c.hole = Vector3(a.hole[0], a.hole[1], 0.0);
  if (a.solver == "convex") c.solver = contact::SolverType::Convex;
  else if (a.solver == "pgs") c.solver = contact::SolverType::PGS;
  else throw sinew::ArgumentError("--solver must be convex or pgs, not '" + a.solver + "'");
  const bool bar = !a.quiet && !a.json && isatty(STDERR_FILENO);
  if (!a.quiet && !a.json)
    std::printf("sinew demo: a Franka Panda finds a %.1f mm hole by touch and inserts a peg (%.1f mm clearance per side)\n",
                20.0 + 2e3 * c.clearance, 1e3 * c.clearance);
  const demo::PegInHoleResult r = demo::run_peg_in_hole(c, [&](double f) {
    if (!bar) return;
    const int n = static_cast<int>(f * 40);
    std::fprintf(stderr, "\r  [%.*s%*s] %3.0f %% of %.0f s", n, "########################################", 40 - n, "", 100 * f,
                 a.duration);
    if (f >= 1.0) std::fprintf(stderr, "\r%70s\r", "");
  });
  std::vector<std::string> outputs;
  if (!a.no_outputs) outputs = demo::write_peg_in_hole_outputs(c, r, a.out);
  if (a.json) {
    nlohmann::json phases = nlohmann::json::array();
    for (const demo::PhaseRecord& p : r.phases) phases.push_back({{"name", p.name}, {"t_start", p.t_start}, {"t_end", p.t_end}});
    std::cout << nlohmann::json{{"success", r.success},
                                {"message", r.message},
                                {"insertion_depth", r.insertion_depth},
                                {"required_depth", c.required_depth},
                                {"peak_force", r.peak_force},
                                {"final_force", r.final_force},
                                {"tick_us_p50", r.tick_us_p50},
                                {"tick_us_p99", r.tick_us_p99},
                                {"real_time_factor", r.real_time_factor},
                                {"sim_time", r.sim_time},
                                {"hole", {r.true_hole.x(), r.true_hole.y()}},
                                {"phases", phases},
                                {"outputs", outputs}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("  true hole at (%.4f, %.4f) m, %.2f mm from the estimate\n\n", r.true_hole.x(), r.true_hole.y(),
                1e3 * (r.true_hole - c.hole).head<2>().norm());
    std::printf("  %-10s %8s %8s\n", "phase", "from s", "to s");
    for (const demo::PhaseRecord& p : r.phases) std::printf("  %-10s %8.3f %8.3f\n", p.name.c_str(), p.t_start, p.t_end);
    std::printf("\n  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  insertion depth   %.1f mm (required %.1f mm)\n", 1e3 * r.insertion_depth, 1e3 * c.required_depth);
    std::printf("  contact force     peak %.2f N, final %.2f N\n", r.peak_force, r.final_force);
    std::printf("  controller tick   median %.1f us, p99 %.1f us (this machine)\n", r.tick_us_p50, r.tick_us_p99);
    std::printf("  real-time factor  %.1f (%.2f s simulated in %.2f s)\n", r.real_time_factor, r.sim_time, r.wall_s);
    for (const std::string& o : outputs) std::printf("  wrote %s\n", o.c_str());
  }
  return r.success ? 0 : 3;
}
}  // namespace

void setup_demo(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "a simulated Panda finds a hole by touch and inserts a peg (report and 3-D replay)");
  cmd->add_option("--duration", args->duration, "longest simulated time (s)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--out", args->out, "directory for trajectory.csv, report.html and replay.html")->capture_default_str();
  cmd->add_option("--seed", args->seed, "random hole offset within 2 mm of where the robot is told it is (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--hole", args->hole, "where the robot is told the hole is: x,y on the table (m)")->delimiter(',')->expected(2);
  cmd->add_option("--solver", args->solver, "contact solver: convex or pgs")->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "print nothing (the exit code tells success)");
  cmd->add_flag("--no-outputs", args->no_outputs, "write no files");
  cmd->add_flag("--json", args->json, "the summary as JSON");
  cmd->callback([args] {
    const int code = run(*args);
    if (code != 0) {  // a failed insertion is a result, not an error: no message, exit code 3
      std::cout.flush();
      std::exit(code);
    }
  });
}

}  // namespace sinew::cli
