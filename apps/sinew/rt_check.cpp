// SPDX-License-Identifier: BSD-3-Clause
// `sinew rt-check`: sinew's real-time loop and cyclictest, same period and priority, same run.
#include <iostream>

#include "cli.hpp"
#include "tools/rt_check.hpp"

namespace sinew::cli {

namespace {
struct RtCheckArgs {
  std::string period = "1ms", duration = "30s";
  int priority = 90, cpu = -1;
  bool load = false, json = false, no_cyclictest = false;
};

nlohmann::json side_json(const rt::RtCheckSide& s) {
  if (!s.ran) return {{"ran", false}, {"note", s.note}};
  const auto& p = s.latency_us;
  return {{"ran", true},      {"p50_us", p.p50},         {"p99_us", p.p99},  {"p999_us", p.p999},
          {"max_us", p.max},  {"mean_us", p.mean},       {"samples", p.count}, {"overruns", s.overruns}};
}

void print_table(const rt::RtCheckOptions& o, const rt::RtCheckResult& r) {
  std::cout << "wake-up latency, period " << rt::format_duration(o.period_ns) << ", "
            << rt::format_duration(o.duration_ns) << ", priority " << o.priority << (o.load ? ", with load" : "")
            << " (us; lower is better)\n\n";
  std::printf("  %-12s %9s %9s %9s %9s %9s %9s\n", "", "p50", "p99", "p99.9", "max", "overruns", "samples");
  for (const auto* s : {&r.sinew, &r.cyclictest}) {
    const char* name = s == &r.sinew ? "sinew" : "cyclictest";
    if (!s->ran) {
      std::printf("  %-12s %s\n", name, s->note.c_str());
      continue;
    }
    const auto& p = s->latency_us;
    std::printf("  %-12s %9.0f %9.0f %9.0f %9.0f %9lld %9lld\n", name, p.p50, p.p99, p.p999, p.max,
                static_cast<long long>(s->overruns), static_cast<long long>(p.count));
  }
  if (r.sinew.ran && r.cyclictest.ran && r.cyclictest.latency_us.p50 > 0 && r.cyclictest.latency_us.p99 > 0)
    std::printf("  %-12s %9.2f %9.2f\n", "ratio", r.sinew.latency_us.p50 / r.cyclictest.latency_us.p50,
                r.sinew.latency_us.p99 / r.cyclictest.latency_us.p99);
  std::cout << "\nsinew loop budget:\n" << r.budget_table;
  if (!r.applied.empty()) {
    std::cout << "granted:";
    for (const auto& a : r.applied) std::cout << " " << a << ";";
    std::cout << "\n";
  }
  if (!r.cyclictest_command.empty()) std::cout << "reference: " << r.cyclictest_command << "\n";
}
}  // namespace

void setup_rt_check(CLI::App& app) {
  auto a = std::make_shared<RtCheckArgs>();
  CLI::App* cmd = app.add_subcommand("rt-check", "measure wake-up latency of sinew's loop next to cyclictest");
  cmd->add_option("--period", a->period, "loop period (250us or more)")->capture_default_str();
  cmd->add_option("--duration", a->duration, "how long to run")->capture_default_str();
  cmd->add_option("--priority", a->priority, "SCHED_FIFO priority, 0 for the normal scheduler")->capture_default_str();
  cmd->add_option("--cpu", a->cpu, "pin both loops to this CPU (-1: sinew on the last CPU, cyclictest on CPU 0)")->capture_default_str();
  cmd->add_flag("--load", a->load, "synthetic compute in the stages and a CPU hog on every core");
  cmd->add_flag("--no-cyclictest", a->no_cyclictest, "run only sinew's loop");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->callback([a] {
    rt::RtCheckOptions o;
    o.period_ns = rt::parse_duration(a->period);
    o.duration_ns = rt::parse_duration(a->duration);
    o.priority = a->priority;
    o.cpu = a->cpu;
    o.load = a->load;
    o.cyclictest = !a->no_cyclictest;
    const rt::RtCheckResult r = rt::run_rt_check(o);
    for (const auto& w : r.warnings) std::cerr << "sinew: warning: " << w << "\n";
    if (a->json) {
      nlohmann::json j = {{"period_us", o.period_ns / 1000.0}, {"duration_s", o.duration_ns / 1e9},
                          {"priority", o.priority},        {"load", o.load},
                          {"status", rt::to_string(r.status)}, {"sinew", side_json(r.sinew)},
                          {"cyclictest", side_json(r.cyclictest)}, {"warnings", r.warnings}};
      std::cout << j.dump(2) << "\n";
    } else {
      print_table(o, r);
    }
  });
}

}  // namespace sinew::cli
