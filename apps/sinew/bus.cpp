// SPDX-License-Identifier: BSD-3-Clause
// `sinew bus --drives N`: a simulated EtherCAT bus of CiA 402 drives, taken to OP and run.
#include <iostream>

#include "cli.hpp"
#include "tools/bus_run.hpp"
#include "sinew/rt/clock.hpp"

namespace sinew::cli {

namespace {
struct BusArgs {
  fieldbus::BusRunOptions o;
  std::string period = "1ms", duration = "10s";
  bool json = false;
};

nlohmann::json pct(const rt::Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}, {"p999", p.p999}, {"max", p.max}}; }

void print(const fieldbus::BusRunOptions& o, const fieldbus::BusRunResult& r) {
  std::cout << "EtherCAT bus: " << o.drives << " CiA 402 drives (CSP sine " << o.amplitude_rad << " rad, "
            << o.frequency_hz << " Hz), period " << rt::format_duration(o.period_ns) << ", "
            << rt::format_duration(o.duration_ns) << ", over " << r.transport << "\n";
  if (!r.note.empty()) std::cout << "  " << r.note << "\n";
  std::cout << "  process image " << r.process_image_bytes << " bytes, cyclic frame " << r.frame_bytes << " bytes\n\n";
  for (const auto& l : r.log) std::cout << "  " << l << "\n";
  std::printf("\n  %-26s %9s %9s %9s %9s\n", "per cycle (us)", "p50", "p99", "p99.9", "max");
  for (auto [name, p] : {std::pair{"round trip", &r.rtt_us}, std::pair{"master CPU", &r.cpu_us},
                         std::pair{"loop wake-up latency", &r.latency_us}})
    std::printf("  %-26s %9.1f %9.1f %9.1f %9.1f\n", name, p->p50, p->p99, p->p999, p->max);
  std::cout << "\n  state " << r.state << (r.healthy ? " (every drive enabled)" : " (NOT healthy)") << ", " << r.cycles
            << " cycles, " << r.wkc_errors << " working-counter errors, " << r.lost_frames << " lost frames, " << r.faults
            << " faults, " << r.recoveries << " recoveries, " << r.overruns << " loop overruns";
  if (r.dc_max_difference_ns >= 0) std::cout << ", DC difference " << r.dc_max_difference_ns << " ns";
  std::cout << "\n  tracking error (max, mrad):";
  for (std::size_t i = 0; i < r.tracking_error_rad.size(); ++i)
    std::printf("%s %.2f", i % 10 == 0 ? "\n   " : "", r.tracking_error_rad[i] * 1e3);
  std::cout << "\n";
}
}  // namespace

void setup_bus(CLI::App& app) {
  auto a = std::make_shared<BusArgs>();
  CLI::App* cmd = app.add_subcommand("bus", "bring up a simulated EtherCAT bus of CiA 402 drives and run it");
  cmd->add_option("--drives", a->o.drives, "number of drives")->capture_default_str();
  cmd->add_option("--period", a->period, "cycle period")->capture_default_str();
  cmd->add_option("--duration", a->duration, "how long to run")->capture_default_str();
  cmd->add_option("--priority", a->o.priority, "SCHED_FIFO priority of the master loop (0: normal)")->capture_default_str();
  cmd->add_option("--cpu", a->o.master_cpu, "pin the master loop to this CPU")->capture_default_str();
  cmd->add_option("--slave-cpu", a->o.slave_cpu, "pin the simulated slaves to this CPU")->capture_default_str();
  cmd->add_option("--transport", a->o.transport, "veth, sim (in process) or auto")->capture_default_str();
  cmd->add_flag("--busy-poll", a->o.busy_poll, "spin on the sockets instead of sleeping (lower latency, busy CPUs)");
  cmd->add_flag("--faults", a->o.faults, "inject a lost frame, a wrong WKC, SAFE-OP, a drive fault and a pulled cable");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->callback([a] {
    a->o.period_ns = rt::parse_duration(a->period);
    a->o.duration_ns = rt::parse_duration(a->duration);
    const fieldbus::BusRunResult r = fieldbus::run_bus(a->o);
    for (const auto& w : r.warnings) std::cerr << "sinew: warning: " << w << "\n";
    if (!a->json) return print(a->o, r);
    nlohmann::json j = {{"state", r.state},         {"healthy", r.healthy},      {"transport", r.transport},
                        {"drives", a->o.drives},    {"cycles", r.cycles},        {"wkc_errors", r.wkc_errors},
                        {"lost_frames", r.lost_frames}, {"faults", r.faults},    {"recoveries", r.recoveries},
                        {"overruns", r.overruns},   {"rtt_us", pct(r.rtt_us)},   {"cpu_us", pct(r.cpu_us)},
                        {"latency_us", pct(r.latency_us)}, {"process_image_bytes", r.process_image_bytes},
                        {"frame_bytes", r.frame_bytes}, {"dc_max_difference_ns", r.dc_max_difference_ns},
                        {"tracking_error_rad", r.tracking_error_rad}, {"log", r.log}, {"warnings", r.warnings}};
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace sinew::cli
