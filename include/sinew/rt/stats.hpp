// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Per-cycle accounting of a real-time loop: wake-up latency, compute time of named stages, the
// whole cycle, overruns. All storage is sized at construction; record calls never allocate.
#include <array>
#include <string>
#include <vector>

#include "sinew/rt/histogram.hpp"

namespace sinew::rt {

/// A named share of the period, e.g. {"qp", 400 us}.
struct Stage {
  std::string name;
  Nanos budget_ns = 0;
};

/// The budget of a 1 kHz humanoid controller (bus, sensors, estimation, QP, feed-forward, safety,
/// and the margin left for jitter), the table engineers write by hand.
std::vector<Stage> humanoid_budget_1khz();

struct CycleStats {
  explicit CycleStats(std::vector<Stage> stages = {}, int bins = 20000, Nanos bin_ns = kMicro);

  std::vector<Stage> stages;
  Histogram latency;             ///< wake-up time minus deadline
  Histogram compute;             ///< wake-up to end of the step
  std::vector<Histogram> stage;  ///< one per stage
  std::int64_t cycles = 0;
  std::int64_t overruns = 0;     ///< steps that ended after the next deadline
  std::int64_t skipped = 0;      ///< periods dropped by OverrunPolicy::Skip
  std::int64_t caught_up = 0;    ///< cycles run late, back to back, by OverrunPolicy::CatchUp
  std::int64_t watchdog_trips = 0;

  void reset() noexcept;
  /// The budget table: per stage budget, p50, p99, max, and share of the period, in microseconds.
  std::string budget_table(Nanos period_ns) const;
};

}  // namespace sinew::rt
