// SPDX-License-Identifier: BSD-3-Clause
// `sinew report-example [--out DIR] [--duration S] [--json]`: the sample run of the report and replay
// pages (include/tools/report_example.hpp): a UR5 under joint impedance control, a step in the
// desired joint position, written as DIR/report.html and DIR/replay.html (default ./sinew-out/).
#include <iostream>
#include <memory>
#include <sstream>

#include "cli.hpp"
#include "tools/report_example.hpp"

namespace sinew::cli {

namespace {
struct ReportExampleArgs {
  std::string out = "sinew-out", robot = "ur5";
  double duration = 2.0;
  bool json = false;
};

// 3 significant digits: 150, 5.71e-06.
std::string sci(double x) {
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

void run(const ReportExampleArgs& a) {
  const report::ExampleResult r = report::write_example(resolve_robot(a.robot), a.out, a.duration);
  if (a.json) {
    const nlohmann::json out = {{"report", r.report_path},           {"replay", r.replay_path},
                                {"final_joint_error", r.final_joint_error}, {"final_tool_error", r.final_tool_error},
                                {"peak_torque", r.peak_torque},      {"replay_frames", r.replay_frames}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "UR5 joint impedance, a step in the desired joint position at 0.5 s, " << fmt(a.duration, 4) << " s at 1 kHz\n"
            << "  final joint error  " << sci(r.final_joint_error) << " rad (max)\n"
            << "  final tool error   " << sci(r.final_tool_error) << " m\n"
            << "  peak torque        " << sci(r.peak_torque) << " Nm\n"
            << "report: " << r.report_path << "\nreplay: " << r.replay_path << " (" << r.replay_frames << " frames)\n";
}
}  // namespace

void setup_report_example(CLI::App& app) {
  auto a = std::make_shared<ReportExampleArgs>();
  CLI::App* cmd = app.add_subcommand("report-example", "write a sample HTML report and 3-D replay (UR5, joint impedance step)");
  cmd->add_option("--out", a->out, "output directory (created if missing)")->capture_default_str();
  cmd->add_option("--duration", a->duration, "simulated time [s]")->capture_default_str();
  cmd->add_option("--robot", a->robot, "a 6-joint arm with a tool0 frame: URDF path or bundled name")->capture_default_str();
  cmd->add_flag("--json", a->json, "print the paths and figures as JSON");
  cmd->callback([a] { run(*a); });
}

}  // namespace sinew::cli
