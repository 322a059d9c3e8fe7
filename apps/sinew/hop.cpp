// SPDX-License-Identifier: BSD-3-Clause
// `sinew hop [--speeds V1,V2,...] [--segment S] [--height H] [--no-sweep] [--json] [--out DIR]`:
// Raibert's planar one-legged hopper in the simulator (tools/hop.hpp): hops at each speed for S
// seconds, then the sweep for the lowest trackable speed. Exit 0 when it hopped without falling
// and tracked every speed within 10 hops, 3 when it fell or missed a speed, 2 for bad options.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.hpp"
#include "tools/hop.hpp"

namespace sinew::cli {
namespace {

struct HopArgs {
  std::vector<double> speeds{0.0, 0.5, 1.0};
  double segment = 10.0, height = 0.15;
  std::string out;
  bool json = false, quiet = false, no_sweep = false;
};

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

int run(const HopArgs& a) {
  tools::HopConfig c;
  c.speeds = a.speeds, c.segment = a.segment, c.height = a.height;
  c.sweep = !a.no_sweep;
  c.record = !a.out.empty();
  const tools::HopResult r = tools::run_hop(c, progress_bar(!a.quiet && !a.json));
  std::vector<std::string> outputs;
  if (!a.out.empty()) outputs = tools::write_hop_outputs(c, r, a.out);
  if (a.json) {
    nlohmann::json segs = nlohmann::json::array(), sweep = nlohmann::json::array();
    for (const tools::HopSegmentResult& s : r.segments)
      segs.push_back({{"speed_command", s.speed_command},
                      {"speed_mean", number(s.speed_mean)},
                      {"hops_to_track", s.hops_to_track},
                      {"tracked", s.tracked},
                      {"hops", s.hops},
                      {"speed_error_max", s.speed_error_max}});
    for (const tools::SweepPoint& p : r.sweep)
      sweep.push_back({{"speed", p.speed}, {"speed_mean", number(p.speed_mean)}, {"hops_to_track", p.hops_to_track}, {"tracked", p.tracked}});
    std::cout << nlohmann::json{{"stable", r.stable},
                                {"success", r.success},
                                {"acceptance", r.acceptance},
                                {"hops", r.hops},
                                {"segments", segs},
                                {"pitch_max", r.pitch_max},
                                {"height_command", c.height},
                                {"height_error", number(r.height_error)},
                                {"height_mean", number(r.height_mean)},
                                {"lowest_trackable_speed", number(r.lowest_trackable_speed)},
                                {"sweep", sweep},
                                {"max_slip", r.max_slip},
                                {"duration", r.duration},
                                {"message", r.message},
                                {"outputs", outputs}}
                     .dump(2)
              << "\n";
  } else if (!a.quiet) {
    std::printf("sinew hop: Raibert's planar hopper, %zu segments of %g s, hop height %g m\n", c.speeds.size(), c.segment, c.height);
    std::printf("  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  hops              %d (stable: %s)\n", r.hops, r.stable ? "yes" : "no");
    for (const tools::HopSegmentResult& s : r.segments)
      std::printf("  speed %5.2f m/s   mean %6.3f m/s, %d hops, tracked (+-%g m/s) from hop %d%s\n", s.speed_command, s.speed_mean, s.hops,
                  c.tolerance, s.hops_to_track, s.tracked ? "" : " (NOT TRACKED)");
    std::printf("  pitch             largest %.4f rad\n", r.pitch_max);
    std::printf("  hop height        mean %.4f m, largest error %.1f %% after %d hops\n", r.height_mean, 100 * r.height_error, c.settle_hops);
    if (c.sweep) {
      if (std::isfinite(r.lowest_trackable_speed))
        std::printf("  lowest trackable  %.2f m/s (sweep %g..%g m/s, tolerance max(%g m/s, %g %%))\n", r.lowest_trackable_speed, c.sweep_step,
                    c.sweep_max, c.sweep_abs, 100 * c.sweep_rel);
      else
        std::printf("  lowest trackable  none of the sweep %g..%g m/s\n", c.sweep_step, c.sweep_max);
    }
    for (const std::string& o : outputs) std::printf("  wrote %s\n", o.c_str());
  }
  return r.success ? 0 : 3;
}

}  // namespace

void setup_hop(CLI::App& app) {
  auto a = std::make_shared<HopArgs>();
  CLI::App* cmd = app.add_subcommand("hop", "Raibert's planar one-legged hopper in the simulator: height, speed and attitude control");
  cmd->add_option("--speeds", a->speeds, "forward speed commands V1,V2,... (m/s, each in [0, 2]), one segment each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--segment", a->segment, "seconds per speed, in (0, 600]")->capture_default_str();
  cmd->add_option("--height", a->height, "hop height command (m, in [0.05, 0.4]): the body's apex above its touch-down height")
      ->capture_default_str();
  cmd->add_flag("--no-sweep", a->no_sweep, "skip the sweep for the lowest trackable speed");
  cmd->add_option("--out", a->out, "directory for report.html and replay.html");
  cmd->add_flag("--json", a->json, "the summary as JSON");
  cmd->add_flag("--quiet", a->quiet, "print nothing (the exit code tells success)");
  cmd->callback([a] {
    // the ranges are usage errors (exit 2), one line naming the option and the range
    for (const double v : a->speeds)
      if (!(v >= 0.0 && v <= 2.0)) throw CLI::ValidationError("--speeds", "each speed must be in [0, 2] m/s, not " + std::to_string(v));
    if (!(a->segment > 0.0 && a->segment <= 600.0))
      throw CLI::ValidationError("--segment", "must be in (0, 600] s, not " + std::to_string(a->segment));
    if (!(a->segment * static_cast<double>(a->speeds.size()) <= 3600.0))
      throw CLI::ValidationError("--segment", "times the number of speeds must be at most 3600 s");
    if (!(a->height >= 0.05 && a->height <= 0.4))
      throw CLI::ValidationError("--height", "must be in [0.05, 0.4] m, not " + std::to_string(a->height));
    const int code = run(*a);
    if (code != 0) {
      std::cout.flush();
      std::exit(code);
    }
  });
}

}  // namespace sinew::cli
