// SPDX-License-Identifier: BSD-3-Clause
// Cycle accounting and the budget table of a periodic controller.
#include "sinew/rt/stats.hpp"

#include <cstdio>

namespace sinew::rt {

std::vector<Stage> humanoid_budget_1khz() {
  return {{"bus", 100 * kMicro},         {"sensors", 50 * kMicro}, {"estimation", 150 * kMicro},
          {"qp", 400 * kMicro},          {"feed-forward", 100 * kMicro}, {"safety", 50 * kMicro}};
}

CycleStats::CycleStats(std::vector<Stage> st, int bins, Nanos bin_ns)
    : stages(std::move(st)), latency(bins, bin_ns), compute(bins, bin_ns), stage(stages.size(), Histogram(bins, bin_ns)) {}

void CycleStats::reset() noexcept {
  latency.reset();
  compute.reset();
  for (auto& h : stage) h.reset();
  cycles = overruns = skipped = caught_up = watchdog_trips = 0;
}

std::string CycleStats::budget_table(Nanos period_ns) const {
  std::string out;
  char line[160];
  auto row = [&](const char* name, double budget, const Histogram& h) {
    const Percentiles p = h.percentiles();
    char b[16] = "-";
    if (budget > 0) std::snprintf(b, sizeof b, "%.1f", budget);
    std::snprintf(line, sizeof line, "  %-14s %9s %9.1f %9.1f %9.1f %8.1f%%\n", name, b, p.p50, p.p99, p.max,
                  100.0 * p.p99 * kMicro / static_cast<double>(period_ns));
    out += line;
  };
  std::snprintf(line, sizeof line, "  %-14s %9s %9s %9s %9s %9s\n", "stage", "budget", "p50", "p99", "max", "p99/T");
  out += line;
  Nanos used = 0;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    row(stages[i].name.c_str(), static_cast<double>(stages[i].budget_ns) / kMicro, stage[i]);
    used += stages[i].budget_ns;
  }
  if (!stages.empty()) {
    std::snprintf(line, sizeof line, "  %-14s %9.1f\n", "margin", static_cast<double>(period_ns - used) / kMicro);
    out += line;
  }
  row("cycle (compute)", static_cast<double>(period_ns) / kMicro, compute);
  row("wake-up latency", 0.0, latency);
  std::snprintf(line, sizeof line, "  %lld cycles, %lld overruns, %lld skipped, %lld caught up, %lld watchdog trips (us)\n",
                static_cast<long long>(cycles), static_cast<long long>(overruns), static_cast<long long>(skipped),
                static_cast<long long>(caught_up), static_cast<long long>(watchdog_trips));
  out += line;
  return out;
}

}  // namespace sinew::rt
