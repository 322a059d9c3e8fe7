// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `sinew rt-check`: a sinew loop and cyclictest with the same period and priority, run at the same
// time, and their wake-up latency distributions.
#include <string>
#include <vector>

#include "sinew/rt/loop.hpp"
#include "sinew/rt/setup.hpp"

namespace sinew::rt {

struct RtCheckOptions {
  Nanos period_ns = kMilli;
  Nanos duration_ns = 30 * kSecond;
  int priority = 90;
  bool load = false;           ///< synthetic compute in the sinew stages and a background CPU hog
  double load_fraction = 0.3;  ///< share of each stage budget the synthetic compute uses
  bool cyclictest = true;
  int cpu = -1;  ///< both loops on this CPU; -1: sinew on the last CPU, cyclictest on CPU 0 (2+ CPUs)
};

struct RtCheckSide {
  bool ran = false;
  std::string note;
  Percentiles latency_us;
  std::int64_t overruns = 0;
};

struct RtCheckResult {
  RtCheckSide sinew, cyclictest;
  std::vector<std::string> warnings;  ///< settings the OS refused
  std::vector<std::string> applied;
  std::string budget_table;
  std::string cyclictest_command;
  LoopStatus status = LoopStatus::Finished;
};

RtCheckResult run_rt_check(const RtCheckOptions& opt);

}  // namespace sinew::rt
